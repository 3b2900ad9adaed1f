#pragma once
// SphKernel: what the correction pass and the operators need from a smoothing kernel.
// A kernel is a small trivially copyable value (captured by value in GPU kernels) giving
// its smoothing length h, its support radius R (W = 0 for r >= R), W(r) and dW/dr(r).
// grad W_ij = dW/dr(r) e_ij (NUMERICS.md, Notation). QuinticKernel and WendlandC2Kernel
// satisfy it; a new kernel needs nothing else.
#include <concepts>
#include <type_traits>

namespace gcsph::sph {

template <class K>
concept SphKernel = std::is_trivially_copyable_v<K> && requires(const K k, typename K::RealType r) {
  { k.h() } -> std::convertible_to<typename K::RealType>;
  { k.supportRadius() } -> std::convertible_to<typename K::RealType>;
  { k.w(r) } -> std::convertible_to<typename K::RealType>;
  { k.dwdr(r) } -> std::convertible_to<typename K::RealType>;
};

}  // namespace gcsph::sph
