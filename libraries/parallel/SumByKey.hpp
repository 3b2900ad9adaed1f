#pragma once
// SumByKey: out[k] = sum of value(i) over the i in [0, n) with key(i) == k, for every k in
// [0, nKeys), in about one pass whatever nKeys is (a segmented reduction, DualSPHysics'
// FtPartsSumAce; STYLE.md). Indices with key(i) >= nKeys are ignored (and counted).
// Used for the per-body force and moment sums (31)-(32) over the solid-surface particles,
// which the cell sort scatters through the store.
//
// How: the keys (clamped to nKeys) are sorted stably with the indices (stableSortByKey,
// bit_width(nKeys) key bits: one radix pass up to 255 keys), each key's segment
// [offsets[k], offsets[k+1]) of the sorted order is found by a binary search, and each
// segment is summed in a fixed order:
// - CPU: segment by segment, each in fixed chunks of cpuReduceChunk (reduceSum's scheme);
// - CUDA: one block per key, each thread a fixed stride of the segment, then a fixed
//   shared-memory tree; no atomics.
// So the result is deterministic: the same bits run after run and, on the CPU, whatever the
// thread count (the stable sort keeps each segment in index order); CPU and CUDA agree to
// rounding (their summation trees differ).
//
// T: default-constructible to zero, trivially copyable, with a GCSPH_HD operator+ (double,
// Vec3d, or a small struct of them). value and key are GCSPH_HD functors of the index; key
// returns std::uint32_t. The CUDA path exists only in translation units compiled by nvcc
// (KERNEL_SOURCES), as for reduceSum.
//
// A SumByKey owns its scratch (keys, order, offsets, a Workspace), grown on demand and never
// shrunk: a time loop calling it on the same sizes allocates nothing after the first call.
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/DeviceMemory.hpp"
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/Macros.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Reduce.hpp"
#include "parallel/Span.hpp"
#include "parallel/Workspace.hpp"

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__CUDACC__)
#include "parallel/CudaCheck.hpp"
#endif

namespace gcsph::parallel {

namespace detail {

template <class KeyF> struct ClampedKeys {
  KeyF key;
  std::uint32_t nKeys;
  Span<std::uint32_t> keys;
  Span<Index> order;
  GCSPH_HD void operator()(Index i) const
  {
    const std::uint32_t k = key(i);
    keys[i] = k < nKeys ? k : nKeys;
    order[i] = i;
  }
};

// offsets[k] = the first sorted position whose key is >= k (lower bound), k in [0, nKeys + 1].
struct SegmentOffsets {
  Span<const std::uint32_t> keys;
  Span<Index> offsets;
  GCSPH_HD void operator()(Index k) const
  {
    Index lo = 0;
    Index hi = keys.size();
    while (lo < hi) {
      const Index mid = lo + (hi - lo) / 2;
      if (keys[mid] < static_cast<std::uint32_t>(k))
        lo = mid + 1;
      else
        hi = mid;
    }
    offsets[k] = lo;
  }
};

// value at a sorted position: value(order[first + s]).
template <class ValueF> struct SortedValue {
  ValueF value;
  const Index* order;
  Index first;
  GCSPH_HD auto operator()(Index s) const { return value(order[first + s]); }
};

#if defined(__CUDACC__)
template <class T, class ValueF>
__global__ void __launch_bounds__(cudaReduceBlock) segmentSumKernel(const Index* offsets, const Index* order,
                                                                    ValueF value, T* out)
{
  __shared__ alignas(alignof(T)) unsigned char raw[cudaReduceBlock * sizeof(T)];
  T* s = reinterpret_cast<T*>(raw);
  const Index lo = offsets[blockIdx.x];
  const Index hi = offsets[blockIdx.x + 1];
  T acc{};
  for (Index i = lo + static_cast<Index>(threadIdx.x); i < hi; i += cudaReduceBlock)
    acc = acc + static_cast<T>(value(order[i]));
  s[threadIdx.x] = acc;
  __syncthreads();
  for (int w = cudaReduceBlock / 2; w > 0; w /= 2) {
    if (static_cast<int>(threadIdx.x) < w)
      s[threadIdx.x] = s[threadIdx.x] + s[threadIdx.x + w];
    __syncthreads();
  }
  if (threadIdx.x == 0)
    out[blockIdx.x] = s[0];
}
#endif

} // namespace detail

class SumByKey {
public:
  explicit SumByKey(Backend space) : keys_(space), order_(space), offsets_(space), ws_(space) {}

  Backend space() const { return ws_.space(); }

  // out (nKeys entries, in exec's memory space) gets the per-key sums; nothing else is
  // written. Throws std::invalid_argument when out has the wrong size or this SumByKey
  // belongs to another back-end.
  template <class T, class KeyF, class ValueF>
  void operator()(const Exec& exec, Index n, std::uint32_t nKeys, const KeyF& key, const ValueF& value, Span<T> out)
  {
    detail::checkWorkspace(exec, ws_, "SumByKey");
    if (out.size() != static_cast<Index>(nKeys))
      throw std::invalid_argument("SumByKey: out has " + std::to_string(out.size()) + " entries for " +
                                  std::to_string(nKeys) + " keys");
    if (n < 0)
      throw std::invalid_argument("SumByKey: negative size " + std::to_string(n));
    counts_.assign(static_cast<std::size_t>(nKeys) + 1, 0);
    if (nKeys == 0) {
      counts_[0] = n;
      return;
    }
    keys_.resize(n);
    order_.resize(n);
    offsets_.resize(static_cast<Index>(nKeys) + 2);
    parallelFor(exec, n, detail::ClampedKeys<KeyF>{key, nKeys, keys_.view(), order_.view()});
    stableSortByKey(exec, keys_.view(), order_.view(), ws_, static_cast<int>(std::bit_width(nKeys)));
    parallelFor(exec, static_cast<Index>(nKeys) + 2, detail::SegmentOffsets{keys_.cview(), offsets_.view()});
    offsets_.copyToHost(offsetsHost_);
    for (std::uint32_t k = 0; k <= nKeys; ++k)
      counts_[k] = offsetsHost_[k + 1] - offsetsHost_[k];

    if (exec.backend == Backend::cuda) {
#if defined(__CUDACC__)
      detail::segmentSumKernel<T><<<nKeys, detail::cudaReduceBlock>>>(offsets_.data(), order_.data(), value,
                                                                      out.data());
      GCSPH_CUDA_CHECK(cudaGetLastError());
      return;
#else
      detail::throwNoCudaInThisUnit("SumByKey");
#endif
    }
    for (std::uint32_t k = 0; k < nKeys; ++k) {
      const Index first = offsetsHost_[k];
      out[static_cast<Index>(k)] =
          detail::reduce<T>(exec, counts_[k], detail::SortedValue<ValueF>{value, order_.data(), first},
                            detail::SumOp{}, T{}, ws_, "SumByKey");
    }
  }

  // After a call: counts()[k] indices had key k (k < nKeys); counts()[nKeys] were ignored.
  const std::vector<Index>& counts() const { return counts_; }

  // The sort workspace's allocation count, for checks that a warm time loop allocates
  // nothing (the key, order and offset arrays never shrink either).
  long workspaceAllocations() const { return ws_.allocationCount(); }

private:
  DeviceArray<std::uint32_t> keys_;
  DeviceArray<Index> order_;
  DeviceArray<Index> offsets_;
  Workspace ws_;
  std::vector<Index> offsetsHost_;
  std::vector<Index> counts_;
};

} // namespace gcsph::parallel
