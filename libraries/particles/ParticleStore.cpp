// A kernel source (KERNEL_SOURCES): compiled by nvcc when the CUDA back-end is built, so
// that reorder's gather runs on either back-end from this one source.
#include "particles/ParticleStore.hpp"

#include "parallel/Macros.hpp"
#include "parallel/ParallelFor.hpp"

#include <stdexcept>
#include <string>

namespace gcsph::particles {

namespace detail {
// dst[i] = src[permutation[i]]. A named functor rather than a lambda: nvcc restricts
// extended lambdas inside member functions of class templates.
template <class T>
struct Gather {
  parallel::Span<T> dst;
  parallel::Span<const T> src;
  parallel::Span<const Index> permutation;

  GCSPH_HD void operator()(Index i) const { dst[i] = src[permutation[i]]; }
};

template <class T>
void gather(const parallel::Exec& exec, parallel::Span<const Index> permutation, parallel::DeviceArray<T>& field,
            parallel::DeviceArray<T>& scratch)
{
  scratch.resize(field.size());
  parallel::parallelFor(exec, field.size(), Gather<T>{scratch.view(), field.cview(), permutation});
  field.swap(scratch);
  scratch.resize(0);  // keeps the allocation for the next reorder
}
}  // namespace detail

template <class Real>
ParticleStore<Real>::ParticleStore(parallel::Backend space, Index n)
    : space_(space), position_(space), velocity_(space), normal_(space), rho_(space), p_(space), mass_(space),
      area_(space), kind_(space), bodyId_(space), bodyPosition_(space), bodyNormal_(space), scratchVec_(space),
      scratchReal_(space), scratchKind_(space), scratchLabel_(space)
{
  resize(n);
}

template <class Real>
ParticleStore<Real>::ParticleStore(const ParticleStore& other, parallel::Backend space) : ParticleStore(space, 0)
{
  assign(other);
}

template <class Real>
void ParticleStore<Real>::resize(Index n)
{
  if (n < 0) throw std::invalid_argument("ParticleStore::resize: negative particle count " + std::to_string(n));
  position_.resize(n);
  velocity_.resize(n);
  normal_.resize(n);
  rho_.resize(n);
  p_.resize(n);
  mass_.resize(n);
  area_.resize(n);
  kind_.resize(n);
  bodyId_.resize(n);
  if (bodyFrame_) {
    bodyPosition_.resize(n);
    bodyNormal_.resize(n);
  }
  n_ = n;
}

template <class Real>
void ParticleStore<Real>::setBodyFrame(bool on)
{
  if (on == bodyFrame_) return;
  bodyFrame_ = on;
  if (on) {
    bodyPosition_.resize(n_);
    bodyNormal_.resize(n_);
    bodyPosition_.zero();
    bodyNormal_.zero();
  } else {
    bodyPosition_.release();
    bodyNormal_.release();
  }
}

template <class Real>
template <class CopyField>
void ParticleStore<Real>::assignFields(const ParticleStore& src, CopyField&& copyField)
{
  copyField(position_, src.position_);
  copyField(velocity_, src.velocity_);
  copyField(normal_, src.normal_);
  copyField(rho_, src.rho_);
  copyField(p_, src.p_);
  copyField(mass_, src.mass_);
  copyField(area_, src.area_);
  copyField(kind_, src.kind_);
  copyField(bodyId_, src.bodyId_);
  bodyFrame_ = src.bodyFrame_;
  copyField(bodyPosition_, src.bodyPosition_);  // size 0 when src has no body frame
  copyField(bodyNormal_, src.bodyNormal_);
  n_ = src.n_;
}

template <class Real>
void ParticleStore<Real>::assign(const ParticleStore& src)
{
  if (&src == this) return;
  assignFields(src, [](auto& dst, const auto& from) { dst.assign(from); });
}

template <class Real>
void ParticleStore<Real>::assign(const ParticleStore& src, parallel::CopyStream& stream)
{
  if (&src == this) return;
  assignFields(src, [&stream](auto& dst, const auto& from) { dst.assign(from, stream); });
}

template <class Real>
void ParticleStore<Real>::reorder(const parallel::Exec& exec, const Array<Index>& permutation)
{
  if (permutation.space() != space_ || exec.backend != space_)
    throw std::invalid_argument(
        std::string("ParticleStore::reorder: the store lives in ") + std::string(parallel::backendName(space_)) +
        " memory, the permutation in " + std::string(parallel::backendName(permutation.space())) +
        " memory, and the kernel would run on " + std::string(parallel::backendName(exec.backend)) +
        "; all three must match");
  reorder(exec, permutation.cview());
}

template <class Real>
void ParticleStore<Real>::reorder(const parallel::Exec& exec, parallel::Span<const Index> permutation)
{
  if (permutation.size() != n_)
    throw std::invalid_argument("ParticleStore::reorder: the permutation has " + std::to_string(permutation.size()) +
                                " entries for " + std::to_string(n_) + " particles");
  if (exec.backend != space_)
    throw std::invalid_argument(std::string("ParticleStore::reorder: the store lives in ") +
                                std::string(parallel::backendName(space_)) + " memory and the kernel would run on " +
                                std::string(parallel::backendName(exec.backend)) + "; they must match");
  detail::gather(exec, permutation, position_, scratchVec_);
  detail::gather(exec, permutation, velocity_, scratchVec_);
  detail::gather(exec, permutation, normal_, scratchVec_);
  detail::gather(exec, permutation, rho_, scratchReal_);
  detail::gather(exec, permutation, p_, scratchReal_);
  detail::gather(exec, permutation, mass_, scratchReal_);
  detail::gather(exec, permutation, area_, scratchReal_);
  detail::gather(exec, permutation, kind_, scratchKind_);
  detail::gather(exec, permutation, bodyId_, scratchLabel_);
  if (bodyFrame_) {
    detail::gather(exec, permutation, bodyPosition_, scratchVec_);
    detail::gather(exec, permutation, bodyNormal_, scratchVec_);
  }
}

template <class Real>
typename ParticleStore<Real>::View ParticleStore<Real>::view()
{
  return View{n_,           position_.view(), velocity_.view(), rho_.view(),          p_.view(),
              mass_.view(), kind_.view(),     normal_.view(),   area_.view(),         bodyId_.view(),
              bodyPosition_.view(), bodyNormal_.view()};
}

template <class Real>
typename ParticleStore<Real>::ConstView ParticleStore<Real>::view() const
{
  return ConstView{n_,            position_.cview(), velocity_.cview(), rho_.cview(),          p_.cview(),
                   mass_.cview(), kind_.cview(),     normal_.cview(),   area_.cview(),         bodyId_.cview(),
                   bodyPosition_.cview(), bodyNormal_.cview()};
}

template class ParticleStore<float>;
template class ParticleStore<double>;

}  // namespace gcsph::particles
