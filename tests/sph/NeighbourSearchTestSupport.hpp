#pragma once
// Test support for the neighbour-search tests: particle sets (random, lattice, faces,
// coincident), an O(N^2) brute-force reference on the host with the minimum image, and a
// kernel that collects what a neighbour view reports on any back-end.
#include "parallel/Algorithms.hpp"
#include "parallel/DeviceArray.hpp"
#include "parallel/Exec.hpp"
#include "parallel/ParallelFor.hpp"
#include "parallel/Vec3.hpp"
#include "sph/NeighbourSearch.hpp"
#include "sph/PeriodicBox.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace gcsph::test {

struct Pair {
  Index i = 0;
  Index j = 0;
  double r2 = 0;
  Vec3d rij{};
  bool operator<(const Pair& o) const { return i != o.i ? i < o.i : j < o.j; }
};

// A named particle set in a box, generated in double and cast to Real.
struct Scenario {
  std::string name;
  sph::PeriodicBox<double> box;
  double radius = 0;
  std::vector<Vec3d> positions;
};

template <class Real>
sph::PeriodicBox<Real> castBox(const sph::PeriodicBox<double>& b)
{
  sph::PeriodicBox<Real> r;
  r.lower = b.lower.cast<Real>();
  r.length = b.length.cast<Real>();
  for (int k = 0; k < 3; ++k) r.periodic[k] = b.periodic[k];
  return r;
}

template <class Real>
std::vector<Vec3<Real>> castPositions(const std::vector<Vec3d>& x)
{
  std::vector<Vec3<Real>> r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) r[i] = x[i].cast<Real>();
  return r;
}

inline sph::PeriodicBox<double> makeBox(Vec3d lower, Vec3d length, bool px, bool py, bool pz)
{
  sph::PeriodicBox<double> b;
  b.lower = lower;
  b.length = length;
  b.periodic[0] = px;
  b.periodic[1] = py;
  b.periodic[2] = pz;
  return b;
}

inline std::vector<Vec3d> randomIn(const sph::PeriodicBox<double>& b, int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3d> x(static_cast<std::size_t>(n));
  for (auto& p : x)
    for (int k = 0; k < 3; ++k) {
      // Periodic axes: [lower, lower + L); others: the closed box.
      p[k] = b.lower[k] + u(rng) * b.length[k];
    }
  return x;
}

// The particle sets every brute-force test runs on.
inline std::vector<Scenario> scenarios()
{
  std::vector<Scenario> s;
  {
    Scenario c{"open box", makeBox({-0.5, 0, 0.25}, {1, 0.7, 0.6}, false, false, false), 0.1, {}};
    c.positions = randomIn(c.box, 1500, 1);
    s.push_back(c);
  }
  {
    Scenario c{"fully periodic", makeBox({0, -1, 0}, {1, 0.8, 0.6}, true, true, true), 0.13, {}};
    c.positions = randomIn(c.box, 1500, 2);
    s.push_back(c);
  }
  {
    Scenario c{"periodic x and z", makeBox({0, 0, 0}, {0.9, 0.7, 0.5}, true, false, true), 0.11, {}};
    c.positions = randomIn(c.box, 1500, 3);
    s.push_back(c);
  }
  {
    // 2 and 3 cells across the periodic axes (the fewest a period of at least 2R allows
    // without a skin): no neighbour may be seen twice.
    Scenario c{"small periodic grids 2/2/3 cells", makeBox({0, 0, 0}, {0.2, 0.25, 0.32}, true, true, true), 0.1, {}};
    c.positions = randomIn(c.box, 300, 4);
    s.push_back(c);
  }
  {
    // Periodic lengths exactly 2R (the shortest accepted) and 3R, one open axis.
    Scenario c{"periodic lengths 2R and 3R", makeBox({0, 0, 0}, {0.5, 0.75, 1}, true, true, false), 0.25, {}};
    c.positions = randomIn(c.box, 300, 5);
    s.push_back(c);
  }
  {
    // Dyadic lattice: spacing R/2 so pairs lie exactly at R (excluded) and on cell faces;
    // points on all domain faces, and slightly outside on the open axes (within the margin).
    Scenario c{"cell and domain faces, open", makeBox({0, 0, 0}, {1, 1, 1}, false, false, false), 0.25, {}};
    for (int a = 0; a <= 8; ++a)
      for (int b = 0; b <= 8; ++b)
        for (int e = 0; e <= 8; ++e) c.positions.push_back(Vec3d{a * 0.125, b * 0.125, e * 0.125});
    c.positions.push_back(Vec3d{-0.0625, 0.5, 0.5});
    c.positions.push_back(Vec3d{1.0625, 1.0, 0.0});
    c.positions.push_back(Vec3d{0.5, -0.25, 1.2});  // on the margin's lower face, inside its upper
    s.push_back(c);
  }
  {
    // The same lattice in a periodic box: the points at 1.0 are images of those at 0.
    Scenario c{"cell and domain faces, periodic", makeBox({0, 0, 0}, {1, 1, 1}, true, true, false), 0.25, {}};
    for (int a = 0; a <= 8; ++a)
      for (int b = 0; b <= 8; ++b)
        for (int e = 0; e <= 4; ++e) c.positions.push_back(Vec3d{a * 0.125, b * 0.125, e * 0.25});
    s.push_back(c);
  }
  {
    Scenario c{"coincident particles", makeBox({0, 0, 0}, {1, 1, 1}, true, false, false), 0.2, {}};
    c.positions = randomIn(c.box, 200, 6);
    for (int r = 0; r < 5; ++r)
      for (int m = 0; m < 10; ++m) c.positions.push_back(Vec3d{0.1 + 0.2 * r, 0.5, 0.5});
    c.positions.push_back(Vec3d{0, 0, 0});
    c.positions.push_back(Vec3d{0, 0, 0});
    s.push_back(c);
  }
  {
    // Flat (2-D) set: zero length on an open axis.
    Scenario c{"flat, zero height", makeBox({0, 0, 0}, {1, 1, 0}, true, false, false), 0.12, {}};
    c.positions = randomIn(c.box, 600, 7);
    s.push_back(c);
  }
  s.push_back(Scenario{"empty", makeBox({0, 0, 0}, {1, 1, 1}, true, false, false), 0.2, {}});
  s.push_back(Scenario{"one particle", makeBox({0, 0, 0}, {1, 1, 1}, true, true, true), 0.3, {Vec3d{0.5, 0.5, 0.5}}});
  return s;
}

// All (i, j), j != i, with |minimumImage(x_i - x_j)|^2 < R^2, sorted by (i, j), computed on
// the host in Real with the same PeriodicBox arithmetic as the search.
template <class Real>
std::vector<Pair> bruteForce(const sph::PeriodicBox<Real>& box, const std::vector<Vec3<Real>>& x, Real radius)
{
  std::vector<Pair> pairs;
  const Real r2max = radius * radius;
  const Index n = static_cast<Index>(x.size());
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j) {
      if (i == j) continue;
      const Vec3<Real> d = box.minimumImage(x[i] - x[j]);
      const Real r2 = norm2(d);
      if (r2 < r2max) pairs.push_back(Pair{i, j, double(r2), d.template cast<double>()});
    }
  return pairs;
}

// Neighbours of arbitrary points (probe semantics: every j, no exclusion).
template <class Real>
std::vector<Pair> bruteForcePoints(const sph::PeriodicBox<Real>& box, const std::vector<Vec3<Real>>& x,
                                   const std::vector<Vec3<Real>>& points, Real radius)
{
  std::vector<Pair> pairs;
  for (Index p = 0; p < static_cast<Index>(points.size()); ++p)
    for (Index j = 0; j < static_cast<Index>(x.size()); ++j) {
      const Vec3<Real> d = box.minimumImage(points[p] - x[j]);
      const Real r2 = norm2(d);
      if (r2 < radius * radius) pairs.push_back(Pair{p, j, double(r2), d.template cast<double>()});
    }
  return pairs;
}

// Runs a view on the back-end and records what it reports, up to `capacity` per particle.
template <class Real, class NV>
struct CollectNeighbours {
  NV view;
  Index capacity;
  parallel::Span<Index> counts;
  parallel::Span<Index> js;
  parallel::Span<Vec3<Real>> rijs;
  parallel::Span<Real> r2s;
  GCSPH_HD void operator()(Index i) const
  {
    Index c = 0;
    const Index base = i * capacity;
    const Index cap = capacity;
    const parallel::Span<Index> outJ = js;
    const parallel::Span<Vec3<Real>> outR = rijs;
    const parallel::Span<Real> outR2 = r2s;
    view.forEachNeighbour(i, [&c, base, cap, outJ, outR, outR2](Index j, const Vec3<Real>& rij, Real r2) {
      if (c < cap) {
        outJ[base + c] = j;
        outR[base + c] = rij;
        outR2[base + c] = r2;
      }
      ++c;
    });
    counts[i] = c;
  }
};

template <class Real, class NV>
struct CollectPointNeighbours {
  NV view;
  parallel::Span<const Vec3<Real>> points;
  Index capacity;
  parallel::Span<Index> counts;
  parallel::Span<Index> js;
  parallel::Span<Vec3<Real>> rijs;
  parallel::Span<Real> r2s;
  GCSPH_HD void operator()(Index p) const
  {
    Index c = 0;
    const Index base = p * capacity;
    const Index cap = capacity;
    const parallel::Span<Index> outJ = js;
    const parallel::Span<Vec3<Real>> outR = rijs;
    const parallel::Span<Real> outR2 = r2s;
    view.forEachNeighbourOfPoint(points[p], [&c, base, cap, outJ, outR, outR2](Index j, const Vec3<Real>& rij, Real r2) {
      if (c < cap) {
        outJ[base + c] = j;
        outR[base + c] = rij;
        outR2[base + c] = r2;
      }
      ++c;
    });
    counts[p] = c;
  }
};

// Pairs in the order the view gave them (i ascending, then the view's j order).
template <class Real>
std::vector<Pair> toPairs(Index n, Index capacity, const parallel::DeviceArray<Index>& counts,
                          const parallel::DeviceArray<Index>& js, const parallel::DeviceArray<Vec3<Real>>& rijs,
                          const parallel::DeviceArray<Real>& r2s)
{
  const auto c = counts.toHost();
  const auto j = js.toHost();
  const auto r = rijs.toHost();
  const auto r2 = r2s.toHost();
  std::vector<Pair> pairs;
  for (Index i = 0; i < n; ++i) {
    EXPECT_LE(c[i], capacity) << "test capacity too small for particle " << i;
    for (Index k = 0; k < std::min(c[i], capacity); ++k) {
      const Index q = i * capacity + k;
      pairs.push_back(Pair{i, j[q], double(r2[q]), r[q].template cast<double>()});
    }
  }
  return pairs;
}

template <class Real, class NV>
std::vector<Pair> collect(const parallel::Exec& exec, const NV& view, Index n, Index capacity = 160)
{
  parallel::DeviceArray<Index> counts(exec, n), js(exec, n * capacity);
  parallel::DeviceArray<Vec3<Real>> rijs(exec, n * capacity);
  parallel::DeviceArray<Real> r2s(exec, n * capacity);
  parallel::parallelFor(exec, n,
                        CollectNeighbours<Real, NV>{view, capacity, counts.view(), js.view(), rijs.view(), r2s.view()});
  parallel::synchronize(exec);
  return toPairs<Real>(n, capacity, counts, js, rijs, r2s);
}

template <class Real, class NV>
std::vector<Pair> collectPoints(const parallel::Exec& exec, const NV& view, const std::vector<Vec3<Real>>& points,
                                Index capacity = 160)
{
  const Index n = static_cast<Index>(points.size());
  parallel::DeviceArray<Vec3<Real>> p(exec.backend, points);
  parallel::DeviceArray<Index> counts(exec, n), js(exec, n * capacity);
  parallel::DeviceArray<Vec3<Real>> rijs(exec, n * capacity);
  parallel::DeviceArray<Real> r2s(exec, n * capacity);
  parallel::parallelFor(exec, n,
                        CollectPointNeighbours<Real, NV>{view, p.cview(), capacity, counts.view(), js.view(),
                                                         rijs.view(), r2s.view()});
  parallel::synchronize(exec);
  return toPairs<Real>(n, capacity, counts, js, rijs, r2s);
}

// Checks that each particle's j come in strictly ascending order (no repeats).
inline void expectAscendingPerParticle(const std::vector<Pair>& pairs)
{
  for (std::size_t k = 1; k < pairs.size(); ++k)
    if (pairs[k].i == pairs[k - 1].i) {
      ASSERT_LT(pairs[k - 1].j, pairs[k].j) << "neighbours of " << pairs[k].i << " not strictly ascending";
    }
}

// The two pair sets must be equal as sorted (i, j) lists. On CUDA the device may contract
// x*x + y*y + z*z into FMAs, so a pair within `tolerance` (relative) of R^2 may be found
// by one side only: such pairs are tolerated, every other difference fails. rij and r2
// must agree to a few ulps of R.
template <class Real>
void expectSamePairs(std::vector<Pair> actual, std::vector<Pair> expected, double radius, double tolerance)
{
  std::sort(actual.begin(), actual.end());
  std::sort(expected.begin(), expected.end());
  const double r2max = radius * radius;
  const double eps = 64 * double(std::numeric_limits<Real>::epsilon());
  std::size_t a = 0, e = 0;
  int failures = 0;
  while ((a < actual.size() || e < expected.size()) && failures < 10) {
    if (e == expected.size() || (a < actual.size() && actual[a] < expected[e])) {
      if (std::abs(actual[a].r2 - r2max) > tolerance * r2max) {
        ADD_FAILURE() << "extra pair (" << actual[a].i << ", " << actual[a].j << ") r2 " << actual[a].r2;
        ++failures;
      }
      ++a;
    } else if (a == actual.size() || expected[e] < actual[a]) {
      if (std::abs(expected[e].r2 - r2max) > tolerance * r2max) {
        ADD_FAILURE() << "missing pair (" << expected[e].i << ", " << expected[e].j << ") r2 " << expected[e].r2;
        ++failures;
      }
      ++e;
    } else {
      const Pair& p = actual[a];
      const Pair& q = expected[e];
      for (int k = 0; k < 3; ++k)
        if (std::abs(p.rij[k] - q.rij[k]) > eps * radius) {
          ADD_FAILURE() << "pair (" << p.i << ", " << p.j << ") rij[" << k << "] " << p.rij[k] << " expected "
                        << q.rij[k];
          ++failures;
        }
      if (std::abs(p.r2 - q.r2) > eps * r2max) {
        ADD_FAILURE() << "pair (" << p.i << ", " << p.j << ") r2 " << p.r2 << " expected " << q.r2;
        ++failures;
      }
      ++a;
      ++e;
    }
  }
}

// Relative tolerance on r2 for pairs at the cut-off on a back-end (0: exact on the CPU).
template <class Real>
double cutoffTolerance(parallel::Backend b)
{
  return b == parallel::Backend::cuda ? 16 * double(std::numeric_limits<Real>::epsilon()) : 0.0;
}

// Sorts a scenario's particles with the search and returns the sorted positions on the
// back-end (the caller's reorder step).
template <class Real>
parallel::DeviceArray<Vec3<Real>> sortAndReorder(sph::NeighbourSearch<Real>& search,
                                                 const parallel::DeviceArray<Vec3<Real>>& positions)
{
  const auto perm = search.sort(positions.cview());
  parallel::DeviceArray<Vec3<Real>> sorted(search.exec(), positions.size());
  parallel::gather(search.exec(), positions.cview(), perm, sorted.view());
  return sorted;
}

}  // namespace gcsph::test
