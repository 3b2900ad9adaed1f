# The coupled step of gcsphSolve (issue 5): CoupledSolver (host: a sph::FluidSolver, the
# bodies' motion, the loads and the kinematics in the order of ARCHITECTURE.md) and the
# penetration guard at the bodies (a particle kernel: KERNEL_SOURCES, nvcc with CUDA on).
list(APPEND GCSPH_SOLIDS_SOURCES ${CMAKE_CURRENT_LIST_DIR}/CoupledSolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SolidsSeriesRows.cpp)
list(APPEND GCSPH_SOLIDS_KERNEL_SOURCES ${CMAKE_CURRENT_LIST_DIR}/SolidSurfaceGuard.cpp)
# Symmetry-layer particles a body covers: marked per step, left out of the fluid's sums.
list(APPEND GCSPH_SOLIDS_KERNEL_SOURCES ${CMAKE_CURRENT_LIST_DIR}/CoveredSymmetryParticles.cpp)
