// Compiled by nvcc when the CUDA back-end is built (KERNEL_SOURCES): the CUDA paths use
// CUB (DeviceScan, DeviceRadixSort) and parallelFor; the CPU paths use OpenMP.
#include "parallel/Algorithms.hpp"

#include "parallel/DeviceMemory.hpp"
#include "parallel/ParallelFor.hpp"

#include <cstdint>
#include <cstring>
#include <limits>
#include <omp.h>
#include <stdexcept>
#include <string>
#include <utility>

#if defined(__CUDACC__)
#include "parallel/CudaCheck.hpp"

#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_scan.cuh>
#endif

namespace gcsph::parallel {

namespace detail {
void checkWorkspace(const Exec& exec, const Workspace& ws, const char* what)
{
  if (ws.space() != exec.backend)
    throw std::invalid_argument(std::string(what) + ": the Workspace belongs to the " +
                                std::string(backendName(ws.space())) + " back-end but the call runs on " +
                                std::string(backendName(exec.backend)) +
                                "; create the Workspace with the Exec's back-end");
}
} // namespace detail

namespace {

// Slots of the Workspace used here (reductions use detail::reduceSlot = 0).
constexpr int altKeysSlot = 0;
constexpr int altValuesSlot = 1;
constexpr int tempSlot = 2;

// Below this size one thread is faster than waking a team.
constexpr Index cpuParallelThreshold = Index{1} << 15;

int cpuThreadsFor(Index n)
{
  return n < cpuParallelThreshold ? 1 : omp_get_max_threads();
}

template <class T> void checkScanTotal(std::int64_t total)
{
  if (total > std::numeric_limits<T>::max() || total < std::numeric_limits<T>::min())
    throw std::overflow_error("exclusiveScan: the total " + std::to_string(total) +
                              " exceeds the range of the Index scan; use the int64 overload");
}

template <class T> struct LoadAsInt64 {
  const T* p;
  GCSPH_HD std::int64_t operator()(Index i) const { return static_cast<std::int64_t>(p[i]); }
};

// ----- exclusive scan, CPU: two passes over per-chunk sums (chunk sums in int64 so that
// the Index overload can detect overflow before writing anything).
template <class T> T cpuExclusiveScan(const T* in, T* out, Index n, Workspace& ws)
{
  const int chunks = cpuThreadsFor(n);
  if (chunks == 1) {
    std::int64_t acc = 0;
    for (Index i = 0; i < n; ++i)
      acc += in[i];
    checkScanTotal<T>(acc);
    T run = 0;
    for (Index i = 0; i < n; ++i) {
      const T v = in[i];
      out[i] = run;
      run += v;
    }
    return run;
  }
  auto* partials = ws.scratchAs<std::int64_t>(tempSlot, static_cast<std::size_t>(chunks) + 1);
  const auto chunkBegin = [n, chunks](int c) { return static_cast<Index>(static_cast<std::int64_t>(n) * c / chunks); };
#pragma omp parallel for schedule(static, 1)
  for (int c = 0; c < chunks; ++c) {
    std::int64_t acc = 0;
    for (Index i = chunkBegin(c), e = chunkBegin(c + 1); i < e; ++i)
      acc += in[i];
    partials[c] = acc;
  }
  std::int64_t total = 0;
  for (int c = 0; c < chunks; ++c) {
    const std::int64_t s = partials[c];
    partials[c] = total;
    total += s;
  }
  checkScanTotal<T>(total);
#pragma omp parallel for schedule(static, 1)
  for (int c = 0; c < chunks; ++c) {
    T run = static_cast<T>(partials[c]);
    for (Index i = chunkBegin(c), e = chunkBegin(c + 1); i < e; ++i) {
      const T v = in[i]; // read before write: in and out may be the same array
      out[i] = run;
      run += v;
    }
  }
  return static_cast<T>(total);
}

template <class T> T exclusiveScanImpl(const Exec& exec, Span<const T> in, Span<T> out, Workspace& ws)
{
  detail::checkWorkspace(exec, ws, "exclusiveScan");
  if (in.size() != out.size())
    throw std::invalid_argument("exclusiveScan: in has " + std::to_string(in.size()) + " entries but out has " +
                                std::to_string(out.size()) + "; they must be equal");
  const Index n = in.size();
  if (n == 0)
    return T{0};
  if (exec.backend == Backend::cuda) {
#if defined(__CUDACC__)
    // The total first, in int64 (one read of in, one 8-byte copy back), so that the Index
    // overload reports an overflow before writing anything, as the CPU path does.
    const std::int64_t total = detail::reduce<std::int64_t>(exec, n, LoadAsInt64<T>{in.data()}, detail::SumOp{},
                                                            std::int64_t{0}, ws, "exclusiveScan");
    checkScanTotal<T>(total);
    std::size_t tempBytes = 0;
    GCSPH_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(nullptr, tempBytes, in.data(), out.data(), n));
    void* temp = ws.scratch(tempSlot, tempBytes);
    GCSPH_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(temp, tempBytes, in.data(), out.data(), n));
    return static_cast<T>(total);
#else
    detail::throwNoCudaInThisUnit("exclusiveScan");
#endif
  }
  return cpuExclusiveScan(in.data(), out.data(), n, ws);
}

// ----- stable sort, CPU: parallel LSD radix sort on 8-bit digits. Each thread counts
// the digits of its contiguous chunk; offsets run digit-major, then thread order, so
// every thread scatters its chunk in input order: each pass is stable, hence the sort is.
constexpr int radixBits = 8;
constexpr int radixSize = 1 << radixBits;

void cpuRadixSort(std::uint32_t* keys, Index* values, Index n, int keyBits, Workspace& ws)
{
  const int threads = cpuThreadsFor(n);
  auto* altKeys = ws.scratchAs<std::uint32_t>(altKeysSlot, static_cast<std::size_t>(n));
  auto* altValues = ws.scratchAs<Index>(altValuesSlot, static_cast<std::size_t>(n));
  auto* hist = ws.scratchAs<Index>(tempSlot, static_cast<std::size_t>(threads) * radixSize);
  std::uint32_t* srcK = keys;
  Index* srcV = values;
  std::uint32_t* dstK = altKeys;
  Index* dstV = altValues;
  const auto chunkBegin = [n, threads](int t) {
    return static_cast<Index>(static_cast<std::int64_t>(n) * t / threads);
  };
  for (int shift = 0; shift < keyBits; shift += radixBits) {
    const int bits = keyBits - shift < radixBits ? keyBits - shift : radixBits;
    const std::uint32_t mask = (std::uint32_t{1} << bits) - 1u;
    bool skip = false;
#pragma omp parallel num_threads(threads)
    {
      // Work is split by chunk index, not by thread id, so a smaller team than asked
      // for still covers every chunk.
#pragma omp for schedule(static, 1)
      for (int t = 0; t < threads; ++t) {
        Index* h = hist + static_cast<std::size_t>(t) * radixSize;
        for (int d = 0; d < radixSize; ++d)
          h[d] = 0;
        for (Index i = chunkBegin(t), e = chunkBegin(t + 1); i < e; ++i)
          ++h[(srcK[i] >> shift) & mask];
      }
#pragma omp single
      {
        Index run = 0;
        for (int d = 0; d < radixSize; ++d) {
          for (int t = 0; t < threads; ++t) {
            Index& h = hist[static_cast<std::size_t>(t) * radixSize + d];
            const Index c = h;
            if (c == n)
              skip = true; // every key has this digit: the pass would copy
            h = run;
            run += c;
          }
        }
      }
      if (!skip) {
#pragma omp for schedule(static, 1)
        for (int t = 0; t < threads; ++t) {
          Index* h = hist + static_cast<std::size_t>(t) * radixSize;
          for (Index i = chunkBegin(t), e = chunkBegin(t + 1); i < e; ++i) {
            const std::uint32_t k = srcK[i];
            const Index pos = h[(k >> shift) & mask]++;
            dstK[pos] = k;
            dstV[pos] = srcV[i];
          }
        }
      }
    }
    if (!skip) {
      std::swap(srcK, dstK);
      std::swap(srcV, dstV);
    }
  }
  if (srcK != keys) {
    std::memcpy(keys, srcK, static_cast<std::size_t>(n) * sizeof(std::uint32_t));
    std::memcpy(values, srcV, static_cast<std::size_t>(n) * sizeof(Index));
  }
}

// ----- iota, gather, fill: named functors (nvcc's extended lambdas are not needed).
struct IotaFunctor {
  Index* values;
  GCSPH_HD void operator()(Index i) const { values[i] = i; }
};

template <class Word> struct GatherFunctor {
  const Word* src;
  const Index* map;
  Word* dst;
  int words;
  GCSPH_HD void operator()(Index i) const
  {
    const Word* s = src + static_cast<std::size_t>(map[i]) * static_cast<std::size_t>(words);
    Word* d = dst + static_cast<std::size_t>(i) * static_cast<std::size_t>(words);
    for (int k = 0; k < words; ++k)
      d[k] = s[k];
  }
};

template <class Word> struct FillFunctor {
  Word* dst;
  int words;
  Word pattern[detail::maxFillBytes / sizeof(Word)];
  GCSPH_HD void operator()(Index i) const
  {
    Word* d = dst + static_cast<std::size_t>(i) * static_cast<std::size_t>(words);
    for (int k = 0; k < words; ++k)
      d[k] = pattern[k];
  }
};

template <class Word> void gatherAs(const Exec& exec, const void* src, Span<const Index> map, void* dst, int words)
{
  parallelFor(exec, map.size(),
              GatherFunctor<Word>{static_cast<const Word*>(src), map.data(), static_cast<Word*>(dst), words});
}

template <class Word> void fillAs(const Exec& exec, void* dst, Index n, const void* value, int words)
{
  FillFunctor<Word> f{static_cast<Word*>(dst), words, {}};
  std::memcpy(f.pattern, value, static_cast<std::size_t>(words) * sizeof(Word));
  parallelFor(exec, n, f);
}

void checkWordSize(const char* what, int wordBytes, int words)
{
  if (wordBytes != 1 && wordBytes != 2 && wordBytes != 4 && wordBytes != 8)
    throw std::invalid_argument(std::string(what) + ": word size " + std::to_string(wordBytes) +
                                " is not 1, 2, 4 or 8 bytes");
  if (words < 1)
    throw std::invalid_argument(std::string(what) + ": an element must hold at least one word, got " +
                                std::to_string(words));
}

} // namespace

Index exclusiveScan(const Exec& exec, Span<const Index> in, Span<Index> out, Workspace& ws)
{
  return exclusiveScanImpl<Index>(exec, in, out, ws);
}

std::int64_t exclusiveScan(const Exec& exec, Span<const std::int64_t> in, Span<std::int64_t> out, Workspace& ws)
{
  return exclusiveScanImpl<std::int64_t>(exec, in, out, ws);
}

void stableSortByKey(const Exec& exec, Span<std::uint32_t> keys, Span<Index> values, Workspace& ws, int keyBits)
{
  detail::checkWorkspace(exec, ws, "stableSortByKey");
  if (keys.size() != values.size())
    throw std::invalid_argument("stableSortByKey: " + std::to_string(keys.size()) + " keys but " +
                                std::to_string(values.size()) + " values; they must be equal");
  if (keyBits < 1 || keyBits > 32)
    throw std::invalid_argument("stableSortByKey: keyBits " + std::to_string(keyBits) + " is outside [1, 32]");
  const Index n = keys.size();
  if (n <= 1)
    return;
  if (exec.backend == Backend::cuda) {
#if defined(__CUDACC__)
    auto* altKeys = ws.scratchAs<std::uint32_t>(altKeysSlot, static_cast<std::size_t>(n));
    auto* altValues = ws.scratchAs<Index>(altValuesSlot, static_cast<std::size_t>(n));
    cub::DoubleBuffer<std::uint32_t> k(keys.data(), altKeys);
    cub::DoubleBuffer<Index> v(values.data(), altValues);
    std::size_t tempBytes = 0;
    GCSPH_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, tempBytes, k, v, n, 0, keyBits));
    void* temp = ws.scratch(tempSlot, tempBytes);
    GCSPH_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(temp, tempBytes, k, v, n, 0, keyBits));
    if (k.Current() != keys.data()) {
      GCSPH_CUDA_CHECK(cudaMemcpyAsync(keys.data(), k.Current(), static_cast<std::size_t>(n) * sizeof(std::uint32_t),
                                       cudaMemcpyDeviceToDevice));
      GCSPH_CUDA_CHECK(cudaMemcpyAsync(values.data(), v.Current(), static_cast<std::size_t>(n) * sizeof(Index),
                                       cudaMemcpyDeviceToDevice));
    }
    return;
#else
    detail::throwNoCudaInThisUnit("stableSortByKey");
#endif
  }
  cpuRadixSort(keys.data(), values.data(), n, keyBits, ws);
}

void iota(const Exec& exec, Span<Index> values)
{
  parallelFor(exec, values.size(), IotaFunctor{values.data()});
}

namespace detail {

void gatherWords(const Exec& exec, const void* src, Span<const Index> map, void* dst, int wordBytes,
                 int wordsPerElement)
{
  checkWordSize("gather", wordBytes, wordsPerElement);
  switch (wordBytes) {
  case 8:
    gatherAs<std::uint64_t>(exec, src, map, dst, wordsPerElement);
    break;
  case 4:
    gatherAs<std::uint32_t>(exec, src, map, dst, wordsPerElement);
    break;
  case 2:
    gatherAs<std::uint16_t>(exec, src, map, dst, wordsPerElement);
    break;
  default:
    gatherAs<std::uint8_t>(exec, src, map, dst, wordsPerElement);
    break;
  }
}

void fillWords(const Exec& exec, void* dst, Index n, const void* value, int wordBytes, int wordsPerElement)
{
  checkWordSize("fill", wordBytes, wordsPerElement);
  if (static_cast<std::size_t>(wordsPerElement) * static_cast<std::size_t>(wordBytes) > maxFillBytes)
    throw std::invalid_argument("fill: elements larger than " + std::to_string(maxFillBytes) +
                                " bytes are not supported");
  switch (wordBytes) {
  case 8:
    fillAs<std::uint64_t>(exec, dst, n, value, wordsPerElement);
    break;
  case 4:
    fillAs<std::uint32_t>(exec, dst, n, value, wordsPerElement);
    break;
  case 2:
    fillAs<std::uint16_t>(exec, dst, n, value, wordsPerElement);
    break;
  default:
    fillAs<std::uint8_t>(exec, dst, n, value, wordsPerElement);
    break;
  }
}

} // namespace detail

} // namespace gcsph::parallel
