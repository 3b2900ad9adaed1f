# The fluid solver (issue 4): equations of state (4), time step (24), continuity (12)/(14),
# momentum (13), boundary conditions (25)/(27), shifting (17)-(19), predictor-corrector
# (20)-(23) as GCSPH_HD headers, orchestrated by FluidSolver (a kernel source: nvcc
# compiles it with CUDA on). FluidSolver works on a particles::ParticleStore (sph
# depends on particles, see libraries/sph/CMakeLists.txt).
list(APPEND GCSPH_SPH_KERNEL_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/FluidSolver.cpp)
