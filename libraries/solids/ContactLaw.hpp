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
// Hertz (model hertz): F_n = k_h delta^(3/2) + c_h delta^(1/4) d(delta)/dt, the elastic
// force of two smooth elastic bodies (Hertz 1882) with the damping of Tsuji et al. (1992),
//   k_h = (4/3) E* sqrt(R*),   c_h = alpha(e) sqrt(m* k_h),
//   E* = E / (2 (1 - nu^2)) (both surfaces of the pair's E and nu),
//   R* = R_a R_b / (R_a + R_b) (a wall: R* = R_b; R: a sphere's radius, another shape's
//        bounding radius, an approximation: Hertz's law is for smooth curved surfaces).
// With x = delta / L and tau = t / T for the impact's scales, m* x'' + ... becomes
// x'' + alpha x^(1/4) x' + x^(3/2) = 0 whatever the speed: the restitution depends on
// alpha alone, and hertzDampingRatio solves that ODE for the alpha of a given e (RK4,
// bisection, once per pair of materials). The collision lasts
//   t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5)
// undamped at impact speed v (a little longer with damping), which sets the sub-step from
// the pair's impactSpeed (DemStepper.hpp): a faster impact is shorter as v^(-1/5) (ten
// times faster: 0.63 t_c, 13 sub-steps instead of 20). The sub-step mean of the law has the
// closed forms of delta(s)^(5/2) and delta(s)^(5/4); the tangential spring and dashpot are
// kappa times the normal ones at the current overlap (k_t = kappa (3/2) k_h delta^(1/2),
// c_t = kappa c_h delta^(1/4)); the spring energy is (2/5) k_h delta^(5/2). A body at rest
// on a wall under a load F sits (F / k_h)^(2/3) deep.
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

// The normal law's form: linear (above) or Hertz's (below, "Hertz").
enum class NormalModel { linear, hertz };

struct NormalLaw {
  NormalModel model = NormalModel::linear;
  double stiffness = 0.0; // linear: k [N/m]; hertz: k_h [N/m^1.5] of k_h delta^1.5
  double damping = 0.0;   // linear: c [N s/m]; hertz: c_h [N s/m^1.25] of c_h delta^0.25 delta'
};

// m_a m_b / (m_a + m_b); an infinite mass (a wall, a body contact does not move) gives the
// other. Both infinite: infinity.
double effectiveMass(double ma, double mb);

// k and c of the linear spring-dashpot from e in (0, 1], t_c > 0 and m* > 0 (finite).
// core::Error naming the value otherwise.
NormalLaw linearSpringDashpot(double restitution, double contactTime, double effectiveMass);

// alpha of Hertz's damping for the restitution e in (0, 1] (see Hertz above; 0 for e = 1).
// core::Error naming e otherwise.
double hertzDampingRatio(double restitution);

// k_h and c_h of Hertz's law from alpha (hertzDampingRatio), E* > 0, R* > 0 and m* > 0.
NormalLaw hertzSpringDashpot(double dampingRatio, double effectiveModulus, double effectiveRadius,
                             double effectiveMass);

// E* of two surfaces of Young's modulus E and Poisson ratio nu: E / (2 (1 - nu^2)).
double hertzEffectiveModulus(double youngsModulus, double poissonRatio);

// The undamped Hertz contact time at impact speed v > 0 (see above).
double hertzContactTime(double effectiveModulus, double effectiveRadius, double effectiveMass, double speed);

// The spring's stiffness dF/d(delta) at the overlap (linear: k; hertz: (3/2) k_h delta^(1/2)),
// the dashpot's coefficient there (c; c_h delta^(1/4)) and the spring's energy
// (k delta^2 / 2; (2/5) k_h delta^(5/2)); zero for delta <= 0 (hertz).
double normalStiffness(const NormalLaw& law, double depth);
double normalDamping(const NormalLaw& law, double depth);
double normalEnergy(const NormalLaw& law, double depth);

// The mean over [-h/2, h/2] of k delta(s) + c delta' (hertz: k_h delta(s)^(3/2) +
// c_h delta(s)^(1/4) delta') where delta(s) = depth + depthRate s > 0, zero elsewhere (see
// above). h > 0.
double meanNormalForce(const NormalLaw& law, double depth, double depthRate, double h);

// The tangential force of a contact with unit normal n and tangential relative velocity
// vt (of the second body against the first, at the contact point) over a sub-step h, with
// the spring xi updated in place (see above). frictionLimit = mu max(F_n, 0).
Eigen::Vector3d tangentialForce(Eigen::Vector3d& spring, const Eigen::Vector3d& n, const Eigen::Vector3d& vt,
                                double stiffness, double damping, double frictionLimit, double h);

} // namespace gcsph::solids
