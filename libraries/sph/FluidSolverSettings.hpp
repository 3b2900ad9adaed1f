#pragma once
// The settings of the fluid solver (FluidSolver.hpp), resolved from the case dictionaries
// by the application (gcsphSolve documents the keys and their defaults). SI units.
#include "parallel/Vec3.hpp"
#include "sph/CellGrid.hpp"
#include "sph/CorrectionSettings.hpp"
#include "sph/NeighbourListLayout.hpp"
#include "sph/WallViscousTerm.hpp"

#include <array>
#include <optional>

namespace gcsph::sph {

struct FluidSolverSettings {
  // Particles and kernel.
  double delta0 = 0;  // lattice spacing [m] (system/particleDict)
  double support = 3; // R / delta0 (system/sphSchemes support); quintic: h = R / 3
  CorrectionSettings correction{};
  // Fluid (constant/transportProperties).
  double rho0 = 1000; // [kg/m^3]
  double nu = 0;      // [m^2/s]
  double cs = 10;     // [m/s]
  double gamma = 7;   // (4)
  Vec3d gFluid{};     // body force on the fluid [m/s^2], 0 in every case of the paper
  // Scheme (system/sphSchemes).
  double Gamma = 1;   // mass correction (14); 0: off
  double beta = 0.01; // shifting (17); 0: off
  bool profile = false;    // time each stage of the step (parallel::StageTimer; gcsphSolve -profile)
  bool shiftMirror = true; // (17) over mirror images in the box faces (Shifting.hpp)
  // The fluid's sums at the symmetry planes (sphSchemes symmetryPlanes layer | mirror):
  // false (layer): over the one layer of symmetry particles with (27)'s values, as NUMERICS.md
  // 2.5; true (mirror): over the mirrored domain, every neighbour reflected in the near
  // planes and the layer left out (MirroredNeighbourView.hpp says why).
  bool mirrorSymmetryPlanes = false;
  double dt = 0;      // time step (24), fixed
  WallViscousTerm wallViscousTerm = WallViscousTerm::boundary; // the viscous term of (25)
  // grad^c u and lap^c u in their own neighbour pass after the correction pass (false:
  // VelocityDerivatives.hpp) or inside it (true: CorrectionVelocityPass.hpp, one walk fewer,
  // 68 accumulators instead of 41). The same to round-off; which is faster is measured on
  // each back-end (sphSchemes velocityDerivatives ownPass | correctionPass).
  bool velocityInCorrectionPass = false;
  // B (10), Bhat (11) and the volumes V = m / rho they are built with, once per step (true:
  // at the first evaluation of F after the step's list, the predictor-corrector's second
  // stage reuses them) or at every stage (false, NUMERICS.md "Time integration" allows
  // both; sphSchemes correctionTensors perStage | perStep). The positions do not change
  // between the stages, only V does, by O(dt div u): perStep keeps every operator of a
  // stage exact for linear fields (B and the sums share V). With velocityInCorrectionPass
  // off it saves one neighbour walk per step (the second stage's correction pass); with it
  // on, the second stage's fused pass becomes grad u, lap u's own pass: as many walks, a
  // lighter one. The stage-2 rates differ by O(dt V div u) (tests/sph/FluidStepTest: under
  // 1 % of the run's own time-step error; tests/benchmarks/RESULTS.md the CPU ratio).
  bool correctionsPerStep = false;
  // Cells of the neighbour search per support radius (CellGrid::reach: 1, 2 or 3; sphSchemes
  // neighbourCellsPerSupport): a speed choice, the neighbours found are the same.
  int neighbourCellsPerSupport = defaultCellsPerSupport;
  // Layout of the stored neighbour list (CsrNeighbourView.hpp; sphSchemes neighbourList
  // auto | rows | slices): a speed choice, the same neighbours in the same order (bit for
  // bit the same run). Empty (auto): defaultNeighbourListLayout of the back-end.
  std::optional<NeighbourListLayout> neighbourListLayout;
  // Skin of the stored neighbour list, in delta0 (issue 7; sphSchemes neighbourListSkin):
  // 0 sorts and rebuilds the list every step (exact for the step's positions). s > 0
  // builds it for R + s delta0 and keeps it, and the cell order, over the steps until a
  // particle has moved s delta0 / 2 since the build (a Verlet list): every pair within R is
  // still in it, the passes skip the pairs beyond R. The same neighbours, summed in the
  // order of the last sort: without shifting the run agrees with s = 0 to round-off (not bit
  // for bit); with it, to 3.3e-6 m/s (max |u| 1 m/s) in the test: shifting (17), a sum cut
  // hard at R, runs after the position update and sees the pairs within R there, where a
  // list of every step holds those of the step's start (tests/sph/NeighbourListSkinTest.cpp).
  double neighbourListSkin = 0;
  // Kernels specialised on the scene (issue 7; sphSchemes specialisedKernels yes | no): a
  // box without periodic axes runs the neighbour build and every pass of the step without
  // the minimum image (CsrNeighbourView<Real, false>); bit for bit the general path's
  // result. false: the general path (the benchmark's baseline).
  bool specialisedKernels = true;
  // Domain box: walls on the non-periodic axes (the guard), minimum image on periodic ones.
  Vec3d lower{}, upper{};
  std::array<bool, 3> periodic{false, false, false};
  // The box faces that are symmetry planes (2 a: the lower face of axis a, 2 a + 1 the
  // upper): the boundary values (25), (27) sum the fluid's mirror images across them
  // (BoundaryValues.hpp). All false: no images.
  std::array<bool, 6> symmetryFace{false, false, false, false, false, false};
  // Instability stop (NUMERICS.md, Diagnostics): |rho/rho0 - 1| above this, |u| > cs, NaN.
  double densityLimit = 0.1;
};

} // namespace gcsph::sph
