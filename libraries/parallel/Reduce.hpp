#pragma once
// reduceSum / reduceMin / reduceMax of f(i) over [0, n) on the CPU (OpenMP) or CUDA.
// T is float, double, int32, int64 (any arithmetic type) or Vec3 (component-wise).
//
// Determinism: the order of combination depends only on n, never on the thread count or
// on timing. The CPU sums fixed chunks of cpuReduceChunk indices sequentially and then the
// chunk partials in chunk order; CUDA reduces with a fixed grid (a function of n only) and
// a fixed shared-memory tree, in two kernels, without atomics. So a floating-point sum is
// the same bit for bit run after run on one back-end; CPU and CUDA agree to rounding, and
// exactly for integers.
//
// An empty range gives the identity: 0 for a sum, +inf (floating) or the largest value
// (integers) for a min, -inf or the lowest value for a max.
//
// f must be a GCSPH_HD functor or lambda (it runs on the host for the CPU back-end).
// The CUDA path exists only in translation units compiled by nvcc (KERNEL_SOURCES).
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/Vec3.hpp"
#include "parallel/Workspace.hpp"

#include <limits>
#include <type_traits>

#if defined(__CUDACC__)
#include "parallel/CudaCheck.hpp"
#endif

namespace gcsph::parallel {

namespace detail {
[[noreturn]] void throwNoCudaInThisUnit(const char* what);
// Throws std::invalid_argument when ws does not belong to exec's back-end.
void checkWorkspace(const Exec& exec, const Workspace& ws, const char* what);

// Indices summed sequentially per chunk on the CPU: large enough to amortise the OpenMP
// scheduling, small enough to balance 2..128 threads at 10^5..10^7 particles.
constexpr Index cpuReduceChunk = 4096;
constexpr int cudaReduceBlock = 256;
constexpr Index cudaReduceMaxBlocks = 1024;
constexpr int reduceSlot = 0;

template <class T> struct ReduceLimits {
  static T lowest()
  {
    return std::numeric_limits<T>::has_infinity ? -std::numeric_limits<T>::infinity()
                                                : std::numeric_limits<T>::lowest();
  }
  static T highest()
  {
    return std::numeric_limits<T>::has_infinity ? std::numeric_limits<T>::infinity() : std::numeric_limits<T>::max();
  }
};
template <class Real> struct ReduceLimits<Vec3<Real>> {
  static Vec3<Real> lowest()
  {
    return Vec3<Real>{ReduceLimits<Real>::lowest(), ReduceLimits<Real>::lowest(), ReduceLimits<Real>::lowest()};
  }
  static Vec3<Real> highest()
  {
    return Vec3<Real>{ReduceLimits<Real>::highest(), ReduceLimits<Real>::highest(), ReduceLimits<Real>::highest()};
  }
};

template <class T> GCSPH_HD GCSPH_FORCEINLINE T minOf(const T& a, const T& b)
{
  return b < a ? b : a;
}
template <class Real> GCSPH_HD GCSPH_FORCEINLINE Vec3<Real> minOf(const Vec3<Real>& a, const Vec3<Real>& b)
{
  return Vec3<Real>{minOf(a.x, b.x), minOf(a.y, b.y), minOf(a.z, b.z)};
}
template <class T> GCSPH_HD GCSPH_FORCEINLINE T maxOf(const T& a, const T& b)
{
  return a < b ? b : a;
}
template <class Real> GCSPH_HD GCSPH_FORCEINLINE Vec3<Real> maxOf(const Vec3<Real>& a, const Vec3<Real>& b)
{
  return Vec3<Real>{maxOf(a.x, b.x), maxOf(a.y, b.y), maxOf(a.z, b.z)};
}

struct SumOp {
  template <class T> GCSPH_HD T operator()(const T& a, const T& b) const { return a + b; }
};
struct MinOp {
  template <class T> GCSPH_HD T operator()(const T& a, const T& b) const { return minOf(a, b); }
};
struct MaxOp {
  template <class T> GCSPH_HD T operator()(const T& a, const T& b) const { return maxOf(a, b); }
};

#if defined(__CUDACC__)
// Each block folds a grid-stride range per thread, then a shared-memory tree of fixed
// shape; out[blockIdx.x] gets the block's partial. The order depends on n and the grid only.
template <class T, class Op, class F>
__global__ void __launch_bounds__(cudaReduceBlock) reduceKernel(Index n, F f, Op op, T identity, T* out)
{
  // Raw bytes: T (e.g. Vec3 with member initialisers) may not be trivially constructible.
  __shared__ alignas(alignof(T)) unsigned char raw[cudaReduceBlock * sizeof(T)];
  T* s = reinterpret_cast<T*>(raw);
  T acc = identity;
  const long long stride = static_cast<long long>(gridDim.x) * cudaReduceBlock;
  for (long long i = static_cast<long long>(blockIdx.x) * cudaReduceBlock + threadIdx.x; i < n; i += stride)
    acc = op(acc, static_cast<T>(f(static_cast<Index>(i))));
  s[threadIdx.x] = acc;
  __syncthreads();
  for (int w = cudaReduceBlock / 2; w > 0; w /= 2) {
    if (static_cast<int>(threadIdx.x) < w)
      s[threadIdx.x] = op(s[threadIdx.x], s[threadIdx.x + w]);
    __syncthreads();
  }
  if (threadIdx.x == 0)
    out[blockIdx.x] = s[0];
}

template <class T> struct LoadPartial {
  const T* p;
  GCSPH_HD T operator()(Index i) const { return p[i]; }
};
#endif

template <class T, class Op, class F>
T reduce(const Exec& exec, Index n, const F& f, Op op, T identity, Workspace& ws, const char* what)
{
  checkWorkspace(exec, ws, what);
  if (n <= 0)
    return identity;
  if (exec.backend == Backend::cuda) {
#if defined(__CUDACC__)
    const Index blocks = (n + cudaReduceBlock - 1) / cudaReduceBlock < cudaReduceMaxBlocks
                             ? (n + cudaReduceBlock - 1) / cudaReduceBlock
                             : cudaReduceMaxBlocks;
    T* partials = ws.scratchAs<T>(reduceSlot, static_cast<std::size_t>(blocks) + 1);
    reduceKernel<T><<<static_cast<unsigned>(blocks), cudaReduceBlock>>>(n, f, op, identity, partials);
    GCSPH_CUDA_CHECK(cudaGetLastError());
    reduceKernel<T><<<1, cudaReduceBlock>>>(blocks, LoadPartial<T>{partials}, op, identity, partials + blocks);
    GCSPH_CUDA_CHECK(cudaGetLastError());
    T result = identity;
    GCSPH_CUDA_CHECK(cudaMemcpy(&result, partials + blocks, sizeof(T), cudaMemcpyDeviceToHost));
    return result;
#else
    throwNoCudaInThisUnit(what);
#endif
  }
  const Index chunks = (n + cpuReduceChunk - 1) / cpuReduceChunk;
  if (chunks == 1) {
    T acc = identity;
    for (Index i = 0; i < n; ++i)
      acc = op(acc, static_cast<T>(f(i)));
    return acc;
  }
  T* partials = ws.scratchAs<T>(reduceSlot, static_cast<std::size_t>(chunks));
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < chunks; ++c) {
    const Index lo = c * cpuReduceChunk;
    const Index hi = n - lo < cpuReduceChunk ? n : lo + cpuReduceChunk;
    T acc = identity;
    for (Index i = lo; i < hi; ++i)
      acc = op(acc, static_cast<T>(f(i)));
    partials[c] = acc;
  }
  T acc = identity;
  for (Index c = 0; c < chunks; ++c)
    acc = op(acc, partials[c]);
  return acc;
}
} // namespace detail

template <class T, class F> T reduceSum(const Exec& exec, Index n, F f, Workspace& ws)
{
  return detail::reduce<T>(exec, n, f, detail::SumOp{}, T{}, ws, "reduceSum");
}
template <class T, class F> T reduceMin(const Exec& exec, Index n, F f, Workspace& ws)
{
  return detail::reduce<T>(exec, n, f, detail::MinOp{}, detail::ReduceLimits<T>::highest(), ws, "reduceMin");
}
template <class T, class F> T reduceMax(const Exec& exec, Index n, F f, Workspace& ws)
{
  return detail::reduce<T>(exec, n, f, detail::MaxOp{}, detail::ReduceLimits<T>::lowest(), ws, "reduceMax");
}

} // namespace gcsph::parallel
