// Corrected SPH interpolation (Interpolation.hpp): exact for linear fields at arbitrary
// points, next to a wall included (one-sided support); a point without support gets NaN
// and is counted. The uncorrected Shepard average is shown to fail for the same field.
// The second-order quadratic fit (QuadraticInterpolation.hpp) is exact for quadratic
// fields, next to the wall too, where the first-order form is shown to fail.
#include "common/Backends.hpp"
#include "sph/common/ExactnessCases.hpp"
#include "sph/common/OperatorRun.hpp"
#include "sph/common/ParticleSets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace gcsph::test {
namespace {

class Interpolation : public ::testing::TestWithParam<parallel::Backend> {};

template <class Real>
void checkInterpolation(parallel::Backend backend)
{
  const ParticleSet set = flatWall(0.2);
  const PolynomialFields fields = PolynomialFields::random(77, false, Vec3d{0, 0, 1});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5), w(0, 1.5);
  std::vector<Vec3d> points;
  for (int k = 0; k < 40; ++k) points.push_back(Vec3d{u(rng), u(rng), w(rng)});
  points.push_back(Vec3d{0.3, -0.2, 0});        // on the wall
  points.push_back(Vec3d{100, 100, 100});       // far from every particle
  const InterpolationResults<Real> r = runInterpolation<Real>(set, backend, fields.sample(set), points, set.delta0);
  EXPECT_EQ(r.unsupported, 1);
  EXPECT_TRUE(std::isnan(r.values.back()));
  double err = 0, errShepard = 0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k)
    err = std::max(err, relativeError(static_cast<double>(r.values[k]), fields.f.value(points[k]), 1.0));
  EXPECT_LT(err, exactTolerance<Real>());
  // The plain Shepard average sum V W f_j / sum V W (no gradient term) near the wall.
  const double h = set.delta0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    double num = 0, den = 0;
    for (Index j = 0; j < set.size(); ++j) {
      const double q = norm(points[k] - set.positions[j]) / h;
      const double wj = q < 3 ? std::pow(3 - q, 5) - (q < 2 ? 6 * std::pow(2 - q, 5) : 0) + (q < 1 ? 15 * std::pow(1 - q, 5) : 0) : 0;
      num += wj * fields.f.value(set.positions[j]);
      den += wj;
    }
    errShepard = std::max(errShepard, relativeError(num / den, fields.f.value(points[k]), 1.0));
  }
  std::printf("[%s %s] corrected interpolation max error %.2e, Shepard %.2e\n",
              std::string(parallel::backendName(backend)).c_str(), sizeof(Real) == 8 ? "double" : "float", err, errShepard);
  EXPECT_GT(errShepard, 1e-2);
}

TEST_P(Interpolation, ExactForLinearFieldsDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkInterpolation<double>(GetParam());
}

TEST_P(Interpolation, ExactForLinearFieldsFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkInterpolation<float>(GetParam());
}

template <class Real>
void checkQuadratic(parallel::Backend backend)
{
  const ParticleSet set = flatWall(0.2);
  const PolynomialFields fields = PolynomialFields::random(91, true, Vec3d{0, 0, 1});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.2, 1.2), w(0, 1.2);
  std::vector<Vec3d> points;
  for (int k = 0; k < 40; ++k) points.push_back(Vec3d{u(rng), u(rng), w(rng)});
  points.push_back(Vec3d{0.3, -0.2, 0}); // on the wall
  const auto err = [&](bool secondOrder) {
    const InterpolationResults<Real> r =
        runInterpolation<Real>(set, backend, fields.sample(set), points, set.delta0, secondOrder);
    EXPECT_EQ(r.unsupported, 0);
    EXPECT_EQ(r.firstOrder, 0);
    double e = 0;
    for (std::size_t k = 0; k < points.size(); ++k)
      e = std::max(e, relativeError(static_cast<double>(r.values[k]), fields.f.value(points[k]), 1.0));
    return e;
  };
  const double first = err(false), second = err(true);
  std::printf("[%s %s] quadratic field: first-order interpolation %.2e, second-order %.2e\n",
              std::string(parallel::backendName(backend)).c_str(), sizeof(Real) == 8 ? "double" : "float", first, second);
  EXPECT_LT(second, exactTolerance<Real>());
  EXPECT_GT(first, 1e-3);
}

TEST_P(Interpolation, SecondOrderExactForQuadraticFieldsDouble)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkQuadratic<double>(GetParam());
}

TEST_P(Interpolation, SecondOrderExactForQuadraticFieldsFloat)
{
  GCSPH_SKIP_IF_UNAVAILABLE(GetParam());
  checkQuadratic<float>(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Backends, Interpolation, ::testing::ValuesIn(allBackends()), backendParamName);

}  // namespace
}  // namespace gcsph::test
