#pragma once
// The soft-contact law of DEM (NUMERICS.md "Solids (2.6)": F_c, M_c of (34)-(35), "a soft
// contact law (spring-dashpot with a restitution coefficient and Coulomb friction)").
//
// Normal: a linear spring-dashpot on the overlap delta >= 0 (ContactGeometry.hpp),
//   F_n = k delta + c d(delta)/dt,
// with k and c from the pair's restitution e and contact time t_c (ContactSettings.hpp) and
// the effective mass m* = m_a m_b / (m_a + m_b) (m* = m_a against a wall or a body that
// does not move by contact). Why: m* x'' + c x' + k x = 0 is a damped oscillator with
// w0^2 = k / m*, zeta = c / (2 sqrt(k m*)); a collision lasts half its damped period,
// t_c = pi / w_d with w_d = w0 sqrt(1 - zeta^2), and ends with the approach speed times
// e = exp(-c t_c / (2 m*)). Solved for k and c:
//   c = -2 m* ln(e) / t_c,      k = m* (pi^2 + ln(e)^2) / t_c^2.
// These are exact for the law as written, which pulls (F_n < 0) for a moment at the end of
// a damped collision, while the dashpot outweighs the spring; clipping F_n at 0 would end the
// collision early and give a larger e than asked (the force's pull lasts a fraction of
// t_c and is bounded by c |d delta/dt|). The overlap at rest under a load F is F / k, i.e.
// g t_c^2 / (pi^2 + ln^2 e) of a body's own weight on a wall (twice that between two equal
// bodies, m* = m / 2): choose t_c so that this is small next to the bodies.
// k scales with m*, so every pair of the same parameters collides in the same t_c whatever
// the masses: one sub-step serves all (DemStepper.hpp).
//
// Pairs that touch at several places (the parts of compounds, the spheres of a mesh: one
// contact each) have one spring-dashpot, shared: contact k takes the weight
// w_k = phi_k / sum_j phi_j of the pair's k and c (and k_t, c_t), phi the sub-step mean of
// the spring alone at its overlap (meanNormalForce with c = 0). Equal overlaps share
// equally, so a ring lying flat on the floor on its 12 segments collides and rests like one
// contact (e and t_c as set, the static overlap m g / k); a contact that begins enters
// with weight 0, so the forces stay continuous as contacts come and go; a deeper contact
// carries more, which gives the moment that rights a rocking body. Why: with 12 springs
// of their own the ring would be 12 times stiffer (colliding in t_c / sqrt(12)) and damped
// by 12 c, a damping rate 12 c h / m = 0.83 per sub-step at t_c / 20 and e = 0.5, against
// which the explicit stepping went unstable (the ring, set down flat, chattered off the
// floor within 2,000 sub-steps), and a mesh touching a wall through a hundred spheres would
// fare worse. The price: where the
// overlaps differ the force depends on their ratios and is not exactly conservative (a
// rocking body); the dashpot outweighs that. A pin squeezed from two sides in one pair
// (a compound's slot) gets the shared spring too, so it is softer than two contacts.
//
// Sub-steps. The force of a sub-step of length h is the mean of the law over the interval
// [-h/2, h/2] the kick-drift-kick scheme lets it act for (DemStepper.hpp), with the overlap
// linear in time there, delta(s) = delta + delta' s, and the force zero where delta(s) <= 0
// (meanNormalForce). Why: the dashpot's force jumps from 0 to c v at first touch (and from
// c e v back to 0 at the end), and a whole sub-step of it, or none, misplaces an impulse of
// up to c v h / 2, which at h = t_c / 20 is |ln e| / 20 of the approach momentum. With the
// law taken at the sub-step's positions instead, e = 0.1 came out between 0.5 % low and
// 25 % high depending on where in a sub-step the touch began (e = 0.5: up to 7 % high; a
// model oscillator stepped as DemStepper does, 34 phases); with the mean the phase no
// longer matters (DemStepper.hpp has what is left). Inside a contact the mean is the law
// itself.
//
// Tangential: a spring on the tangential displacement xi of the contact, with a dashpot,
// capped by Coulomb's law (Cundall and Strack 1979, as LIGGGHTS's history model):
//   xi <- xi projected onto the current tangent plane (its length kept) + v_t h,
//   F_t = -k_t xi - c_t v_t,   k_t = kappa k, c_t = kappa c (kappa: tangentialStiffnessRatio);
//   if |F_t| > mu max(F_n, 0): F_t scaled to mu max(F_n, 0), xi = -(F_t + c_t v_t) / k_t,
// so a sliding contact carries exactly mu F_n against its slip. xi lives as long as the
// contact (ContactHistory.hpp), across sub-steps and fluid steps, and starts from zero at a
// new touch.
//
// Rolling (optional: rollingFriction mu_r > 0): the same spring-slider on the relative
// rotation, the elastic-plastic spring-dashpot model of Ai et al. (2011, Powder Technol.
// 206, 269), with omega_r the tangential part of w_b - w_a (w_a = 0 for a wall):
//   theta_r <- theta_r projected as xi is + omega_r h,
//   M_r = -k_r theta_r - c_r omega_r,   k_r = k_t R^2, c_r = c_t R^2,
//   capped at |M_r| <= mu_r R max(F_n, 0),
// on the second body (minus that on the first), R = R_a R_b / (R_a + R_b) with R_i the
// distance from body i's centre to the contact point (a wall: R = R_b). A sphere rolling on
// a floor decelerates at (5/7) mu_r g and then stays at rest (the spring holds what the
// constant-torque model would flip back and forth); tests/solids/DemFrictionTest. Host
// code, double.
#include <Eigen/Core>

namespace gcsph::solids {

struct NormalLaw {
  double stiffness = 0.0; // k [N/m]
  double damping = 0.0;   // c [N s/m]
};

// m_a m_b / (m_a + m_b); an infinite mass (a wall, a body contact does not move) gives the
// other. Both infinite: infinity.
double effectiveMass(double ma, double mb);

// k and c of the linear spring-dashpot from e in (0, 1], t_c > 0 and m* > 0 (finite).
// core::Error naming the value otherwise.
NormalLaw linearSpringDashpot(double restitution, double contactTime, double effectiveMass);

// The mean over [-h/2, h/2] of k delta(s) + c delta' where delta(s) = depth + depthRate s
// > 0, zero elsewhere (see above). h > 0.
double meanNormalForce(const NormalLaw& law, double depth, double depthRate, double h);

// The tangential force of a contact with unit normal n and tangential relative velocity
// vt (of the second body against the first, at the contact point) over a sub-step h, with
// the spring xi updated in place (see above). frictionLimit = mu max(F_n, 0).
Eigen::Vector3d tangentialForce(Eigen::Vector3d& spring, const Eigen::Vector3d& n, const Eigen::Vector3d& vt,
                                double stiffness, double damping, double frictionLimit, double h);

} // namespace gcsph::solids
