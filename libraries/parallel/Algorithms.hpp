#pragma once
// The data-parallel algorithms of gcsph beside parallelFor: reductions, exclusive scans,
// a stable sort by key, iota, gather and fill, each for the CPU (OpenMP) and CUDA
// (DESIGN.md, "parallel"). Every result is deterministic: the same input gives the same
// output run after run, and the integer algorithms (scan, sort, gather, fill, integer
// reductions) give bit-identical results on the CPU and on CUDA.
//
// Where each can be called from:
// - reduceSum/Min/Max take a functor, so they are templates (Reduce.hpp). Their CUDA path
//   exists only in translation units compiled by nvcc (KERNEL_SOURCES); called with a
//   CUDA Exec from a host-only unit they throw, as parallelFor does.
// - exclusiveScan, stableSortByKey, iota, gather and fill are implemented in
//   Algorithms.cpp (compiled by nvcc when CUDA is built), so any translation unit may
//   call them with either back-end.
//
// All arrays passed to an algorithm must live in the memory space of exec, and the
// Workspace must belong to the same back-end; a mismatch of the latter throws.
#include "parallel/Exec.hpp"
#include "parallel/Index.hpp"
#include "parallel/Reduce.hpp"
#include "parallel/Span.hpp"
#include "parallel/Workspace.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace gcsph::parallel {

// out[i] = sum_{k<i} in[k]; returns the total sum_{k<n} in[k]. in and out may be the
// same array (in place) but must not overlap otherwise; out.size() must equal in.size().
// The Index overload throws std::overflow_error, before writing anything, when the total
// exceeds the Index range (use the int64 overload for counts that can, e.g. neighbour
// pairs beyond 2^31). On CUDA the total is reduced first (one extra read of in).
Index exclusiveScan(const Exec& exec, Span<const Index> in, Span<Index> out, Workspace& ws);
std::int64_t exclusiveScan(const Exec& exec, Span<const std::int64_t> in, Span<std::int64_t> out, Workspace& ws);

// Sorts keys ascending and permutes values with them. STABLE (equal keys keep their
// order), so the resulting permutation is unique: the CPU (parallel LSD radix sort, 8-bit
// digits) and CUDA (cub::DeviceRadixSort, also a stable LSD radix sort) give the same one.
// Only the low keyBits bits of the keys are compared (1..32); pass the bits the keys
// really use (e.g. ceil(log2(cell count))) to skip radix passes.
void stableSortByKey(const Exec& exec, Span<std::uint32_t> keys, Span<Index> values, Workspace& ws, int keyBits = 32);

// values[i] = i
void iota(const Exec& exec, Span<Index> values);

namespace detail {
// Type-erased gather and fill on words of wordBytes (1, 2, 4 or 8) bytes, wordsPerElement
// words per element: one compiled kernel serves every trivially copyable T.
void gatherWords(const Exec& exec, const void* src, Span<const Index> map, void* dst, int wordBytes,
                 int wordsPerElement);
void fillWords(const Exec& exec, void* dst, Index n, const void* value, int wordBytes, int wordsPerElement);

// The widest word that both divides sizeof(T) and is no more aligned than T.
template <class T> constexpr int wordBytesOf()
{
  for (int w = 8; w > 1; w /= 2)
    if (sizeof(T) % w == 0 && alignof(T) >= static_cast<std::size_t>(w))
      return w;
  return 1;
}
// Largest element fill() accepts: the value travels in the kernel's parameters.
constexpr std::size_t maxFillBytes = 64;
} // namespace detail

// dst[i] = src[map[i]] for i in [0, dst.size()); used to reorder particle fields after a
// sort. map.size() must equal dst.size(), every map[i] must index src, and src and dst
// must not overlap.
template <class T> void gather(const Exec& exec, Span<const T> src, Span<const Index> map, Span<T> dst)
{
  static_assert(std::is_trivially_copyable_v<T>, "gather moves trivially copyable types only");
  if (map.size() != dst.size())
    throw std::invalid_argument("gather: the map has " + std::to_string(map.size()) + " entries but dst has " +
                                std::to_string(dst.size()) + "; they must be equal");
  constexpr int w = detail::wordBytesOf<T>();
  detail::gatherWords(exec, src.data(), map, dst.data(), w, static_cast<int>(sizeof(T) / w));
}

// dst[i] = value for every i.
template <class T> void fill(const Exec& exec, Span<T> dst, T value)
{
  static_assert(std::is_trivially_copyable_v<T>, "fill writes trivially copyable types only");
  static_assert(sizeof(T) <= detail::maxFillBytes, "fill: elements larger than 64 bytes are not supported");
  constexpr int w = detail::wordBytesOf<T>();
  detail::fillWords(exec, dst.data(), dst.size(), &value, w, static_cast<int>(sizeof(T) / w));
}

} // namespace gcsph::parallel
