// Field-file throughput (FieldIO.hpp): write and read of 10^6-entry scalar and vector
// fields, ascii and binary. Reports bytes/s of the file (MB/s) and entries/s. Files go to
// the system's temporary folder, so the numbers are those of formatting and parsing plus
// the page cache, not of a disk.
#include "core/FieldIO.hpp"

#include <benchmark/benchmark.h>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>

namespace gcsph::core {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t entries = 1000000;

// A scratch folder for the whole run, removed at exit.
class Scratch {
public:
  Scratch()
  {
    std::string pattern = (fs::temp_directory_path() / "gcsph-fieldio-bench-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~Scratch()
  {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

// Field-like values: uniform doubles need the full 17 digits in ascii, as a solver's do.
std::vector<double> scalars(std::size_t n)
{
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for (auto& x : v)
    x = u(rng);
  return v;
}

std::vector<Vector> vectors(std::size_t n)
{
  const auto flat = scalars(3 * n);
  std::vector<Vector> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return v;
}

void setCounters(benchmark::State& state, const fs::path& file)
{
  const auto bytes = static_cast<std::int64_t>(fs::file_size(file));
  state.SetBytesProcessed(state.iterations() * bytes);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(entries));
  state.counters["fileMB"] = static_cast<double>(bytes) / 1e6;
}

template <WriteFormat format> void writeScalar(benchmark::State& state)
{
  const Scratch scratch;
  const auto values = scalars(entries);
  const fs::path file = scratch.path() / "p";
  for (auto _ : state)
    writeScalarField(file, values, format);
  setCounters(state, file);
}

template <WriteFormat format> void readScalar(benchmark::State& state)
{
  const Scratch scratch;
  const fs::path file = scratch.path() / "p";
  writeScalarField(file, scalars(entries), format);
  for (auto _ : state)
    benchmark::DoNotOptimize(readScalarField(file));
  setCounters(state, file);
}

template <WriteFormat format> void writeVector(benchmark::State& state)
{
  const Scratch scratch;
  const auto values = vectors(entries);
  const fs::path file = scratch.path() / "U";
  for (auto _ : state)
    writeVectorField(file, values, format);
  setCounters(state, file);
}

template <WriteFormat format> void readVector(benchmark::State& state)
{
  const Scratch scratch;
  const fs::path file = scratch.path() / "U";
  writeVectorField(file, vectors(entries), format);
  for (auto _ : state)
    benchmark::DoNotOptimize(readVectorField(file));
  setCounters(state, file);
}

// Wall-clock rates (UseRealTime): file I/O waits are part of what a user waits for.
#define GCSPH_FIELD_BENCHMARK(f)                                                                                       \
  BENCHMARK_TEMPLATE(f, WriteFormat::ascii)->Unit(benchmark::kMillisecond)->UseRealTime();                             \
  BENCHMARK_TEMPLATE(f, WriteFormat::binary)->Unit(benchmark::kMillisecond)->UseRealTime()
GCSPH_FIELD_BENCHMARK(writeScalar);
GCSPH_FIELD_BENCHMARK(readScalar);
GCSPH_FIELD_BENCHMARK(writeVector);
GCSPH_FIELD_BENCHMARK(readVector);

} // namespace
} // namespace gcsph::core

BENCHMARK_MAIN();
