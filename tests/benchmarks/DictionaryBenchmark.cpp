// Dictionary parse throughput: a list of 10^5 vectors and one of 10^5 scalars (3 MB of
// text), parsed and converted (Dictionary::parse + get). Host only.
#include "BenchmarkSupport.hpp"
#include "core/Dictionary.hpp"

#include <array>
#include <string>
#include <vector>

namespace {

void parseLargeLists(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  std::string text = "points " + std::to_string(n) + "\n(\n";
  for (int i = 0; i < n; ++i) text += "(" + std::to_string(i) + " 0.5 -1.25e-3)\n";
  text += ");\nvalues " + std::to_string(n) + "(";
  for (int i = 0; i < n; ++i) text += std::to_string(i * 0.001) + " ";
  text += ");\n";
  for (auto _ : state) {
    const auto d = gcsph::core::Dictionary::parse(text);
    benchmark::DoNotOptimize(d.get<std::vector<std::array<double, 3>>>("points"));
    benchmark::DoNotOptimize(d.get<std::vector<double>>("values"));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}

}  // namespace

int main(int argc, char** argv)
{
  return gcsph::bench::benchmarkMain(argc, argv, "gcsphDictionaryBenchmark", [](gcsph::parallel::Backend) {
    benchmark::RegisterBenchmark("parseLargeLists", parseLargeLists)->Arg(100000)->Unit(benchmark::kMillisecond);
  });
}
