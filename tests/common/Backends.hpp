#pragma once
// One test source, instantiated per back-end (Cabana's test harness). A back-end that is
// not built, or has no device here, is skipped with GTEST_SKIP() and a reason, so a
// machine without a GPU reports the CUDA cases as skipped, never as passed.
#include "parallel/Backend.hpp"
#include "parallel/Exec.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

namespace gcsph::parallel {
// How GoogleTest prints a back-end parameter (and so how ctest names the case).
inline void PrintTo(Backend b, std::ostream* os)
{
  *os << backendName(b);
}
}  // namespace gcsph::parallel

namespace gcsph::test {

inline std::vector<parallel::Backend> allBackends()
{
  return {parallel::Backend::cpu, parallel::Backend::cuda};
}

inline std::string backendParamName(const ::testing::TestParamInfo<parallel::Backend>& info)
{
  return std::string(parallel::backendName(info.param));
}

}  // namespace gcsph::test

// Skips the current test when the back-end cannot run here.
#define GCSPH_SKIP_IF_UNAVAILABLE(backend)                                                        \
  do {                                                                                           \
    if ((backend) == ::gcsph::parallel::Backend::cuda) {                                         \
      if (!::gcsph::parallel::cudaCompiled()) GTEST_SKIP() << "CUDA back-end not built";        \
      if (!::gcsph::parallel::cudaAvailable()) GTEST_SKIP() << "no CUDA device on this machine"; \
    }                                                                                            \
  } while (0)
