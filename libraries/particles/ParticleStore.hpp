#pragma once
// The particle store: structure of arrays, all resident in one memory space (host memory
// for the CPU back-end, device memory for CUDA; DESIGN.md, particles; STYLE.md, "Structure
// of arrays with named fields"). Kernels take a View (plain Spans, captured by value);
// data crosses memory spaces only through the copying constructor / assign, for output.
//
// Every array has size() entries; the store keeps that invariant (arrays are read-only
// from outside, written through views). Fields, per particle i, SI units:
//   position  r_i   [m]       Vec3
//   velocity  u_i   [m/s]     Vec3
//   rho       rho_i [kg/m^3]  density; integrated for fluid (20)-(24), from the inverse
//                             of (4) for boundary particles (NUMERICS.md, 2.5)
//   p         p_i   [Pa]      pressure, from the equation of state (4) or (25)/(27)
//   mass      m_i   [kg]      constant; the volume is V_i = m_i / rho_i
//   kind                      ParticleKind: fluid | wall | symmetry | solidSurface
//   normal    n_i   [-]       unit normal pointing out of the wall or solid, into the
//                             fluid; meaningful for boundary particles only (0 for fluid)
//   area      dS_i  [m^2]     the surface area a boundary particle stands for (31)-(32);
//                             0 for fluid
//   bodyId                    index of the rigid body of a solidSurface particle; -1 for
//                             none (fluid, wall, symmetry)
//   bodyPosition X_i [m]      a solidSurface particle's position in its body's frame, and
//   bodyNormal   N_i [-]      its unit normal there (solids/RigidBody.hpp: x = position +
//                             q X, n = q N, so world positions and normals never drift);
//                             0 for the other kinds
//
// The two body-frame fields exist only in a store with a body frame (hasBodyFrame(),
// switched on by setBodyFrame(true), e.g. when a cloud with solidSurface particles is
// read): otherwise their arrays and spans have length 0, so that a fluid-only case
// carries, copies and reorders nothing for them (DESIGN.md, "skip what a scene doesn't
// need"). Kernels touch them only where solids exist.
#include "parallel/CopyStream.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/Span.hpp"
#include "parallel/Vec3.hpp"
#include "particles/ParticleKind.hpp"

#include <cstdint>

namespace gcsph::particles {

template <class Real>
class ParticleStore {
public:
  using Vec = Vec3<Real>;
  template <class T>
  using Array = parallel::DeviceArray<T>;
  template <class T>
  using Span = parallel::Span<T>;

  // The fields as Spans of the store's memory space; cheap to copy into kernels. On the
  // CPU back-end the host code may write through it directly (e.g. to fill a store).
  struct View {
    Index n = 0;
    Span<Vec> position;
    Span<Vec> velocity;
    Span<Real> rho;
    Span<Real> p;
    Span<Real> mass;
    Span<ParticleKind> kind;
    Span<Vec> normal;
    Span<Real> area;
    Span<std::int32_t> bodyId;
    Span<Vec> bodyPosition;  // length 0 without a body frame
    Span<Vec> bodyNormal;    // length 0 without a body frame
  };
  struct ConstView {
    Index n = 0;
    Span<const Vec> position;
    Span<const Vec> velocity;
    Span<const Real> rho;
    Span<const Real> p;
    Span<const Real> mass;
    Span<const ParticleKind> kind;
    Span<const Vec> normal;
    Span<const Real> area;
    Span<const std::int32_t> bodyId;
    Span<const Vec> bodyPosition;  // length 0 without a body frame
    Span<const Vec> bodyNormal;    // length 0 without a body frame
  };

  explicit ParticleStore(parallel::Backend space = parallel::Backend::cpu, Index n = 0);
  // A copy of `other` in memory space `space` (cpu <-> cuda, or the same space).
  ParticleStore(const ParticleStore& other, parallel::Backend space);

  parallel::Backend space() const { return space_; }
  Index size() const { return n_; }
  bool empty() const { return n_ == 0; }

  // Resizes every field; keeps the first min(old, n) particles, new ones uninitialised.
  // Never shrinks an allocation (DeviceArray::resize).
  void resize(Index n);

  // Copies every field of `src` (any memory space) into this store, in this store's
  // memory space, resizing it to src.size(); the body frame too (on or off as in src).
  void assign(const ParticleStore& src);
  // The same, every field's copy queued on `stream` (parallel/CopyStream.hpp): src must
  // stay unchanged until stream.synchronize(), and this store unread till then.
  void assign(const ParticleStore& src, parallel::CopyStream& stream);

  // Whether the store holds the body-frame fields bodyPosition and bodyNormal. Switching
  // on sizes them to size() and zeroes them; switching off releases them. resize, assign
  // and reorder then keep them with the other fields.
  bool hasBodyFrame() const { return bodyFrame_; }
  void setBodyFrame(bool on);

  // Gathers every field by `permutation`: particle i of the result is particle
  // permutation[i] of the store before the call (used to keep particles sorted by cell).
  // `permutation` must hold each of 0..size()-1 once and live in the store's memory
  // space; `exec` must run there. Throws std::invalid_argument on a size or space
  // mismatch. Runs as a parallelFor kernel on the back-end of `exec`.
  void reorder(const parallel::Exec& exec, const Array<Index>& permutation);
  // The same with a permutation in the memory space of `exec` that the store does not own
  // (NeighbourSearch::sort's result), so that nobody copies it first.
  void reorder(const parallel::Exec& exec, parallel::Span<const Index> permutation);

  View view();
  ConstView view() const;
  ConstView cview() const { return view(); }

  // The arrays, read-only (write through view()).
  const Array<Vec>& position() const { return position_; }
  const Array<Vec>& velocity() const { return velocity_; }
  const Array<Real>& rho() const { return rho_; }
  const Array<Real>& p() const { return p_; }
  const Array<Real>& mass() const { return mass_; }
  const Array<ParticleKind>& kind() const { return kind_; }
  const Array<Vec>& normal() const { return normal_; }
  const Array<Real>& area() const { return area_; }
  const Array<std::int32_t>& bodyId() const { return bodyId_; }
  const Array<Vec>& bodyPosition() const { return bodyPosition_; }  // size 0 without a body frame
  const Array<Vec>& bodyNormal() const { return bodyNormal_; }      // size 0 without a body frame

private:
  // assign's body: copyField(dst, src) for every field, then the sizes and the body frame.
  template <class CopyField>
  void assignFields(const ParticleStore& src, CopyField&& copyField);

  parallel::Backend space_;
  Index n_ = 0;
  Array<Vec> position_, velocity_, normal_;
  Array<Real> rho_, p_, mass_, area_;
  Array<ParticleKind> kind_;
  Array<std::int32_t> bodyId_;
  bool bodyFrame_ = false;
  Array<Vec> bodyPosition_, bodyNormal_;
  // Scratch for reorder, one per element type, kept between calls so that a periodic
  // re-sort allocates nothing; empty (size 0) outside reorder, so copies stay cheap.
  Array<Vec> scratchVec_;
  Array<Real> scratchReal_;
  Array<ParticleKind> scratchKind_;
  Array<std::int32_t> scratchLabel_;
};

// Defined in ParticleStore.cpp (a kernel source: nvcc compiles it with CUDA on).
extern template class ParticleStore<float>;
extern template class ParticleStore<double>;

}  // namespace gcsph::particles
