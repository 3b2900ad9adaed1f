# Tests of the fluid solver (libraries/sph solver.cmake): equation of state (4), time step
# (24), the mass correction's stability bound, wall pressure (25), symmetry (27), both in one
# pass, continuity (12)/(14), shifting
# (17)-(19), the penetration guard, and whole steps of
# FluidSolver (fluid at rest, hydrostatic box, the cavity). The FluidStep tests run on
# every back-end (CUDA cases skip without a device); the others on the CPU.
gcsph_add_test(sphSolverTest
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/EquationOfStateTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/TimeStepTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/MassCorrectionStabilityTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/WallPressureTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/SymmetryTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/BoundaryValuesTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ContinuityRateTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ShiftingTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/FluidStepGuardTest.cpp
  DEPENDS gcsph::sph gcsph::particles gcsph::geometry gcsph::parallel gcsph::core)
# FluidSolver runs its kernels in the library; this test source launches none itself.
gcsph_add_test(sphFluidStepTest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/FluidStepTest.cpp
  DEPENDS gcsph::sph gcsph::particles gcsph::geometry gcsph::parallel gcsph::core)
# A warm FluidSolver step allocates nothing (issue 7), counted by the aligned_alloc
# interposer of tests/common (its own executable: the interposer is process-wide).
gcsph_add_test(sphFluidStepAllocationTest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/FluidStepAllocationTest.cpp ${CMAKE_CURRENT_LIST_DIR}/../common/HostAllocationCounter.cpp
  DEPENDS gcsph::sph gcsph::particles gcsph::geometry gcsph::parallel gcsph::core)
target_link_libraries(sphFluidStepAllocationTest PRIVATE ${CMAKE_DL_LIBS})
# The neighbour list kept over steps with a skin (a kernel source: it counts the list's
# neighbours on the back-end).
gcsph_add_test(sphNeighbourListSkinTest
  KERNEL_SOURCES ${CMAKE_CURRENT_LIST_DIR}/NeighbourListSkinTest.cpp
  DEPENDS gcsph::sph gcsph::particles gcsph::geometry gcsph::parallel gcsph::core)
# Boundary particles beyond a symmetry plane take their mirror partner's values
# (sph/MirrorPartners.hpp; a kernel source: the functors run on the back-end).
gcsph_add_test(sphMirrorPartnersTest
  KERNEL_SOURCES ${CMAKE_CURRENT_LIST_DIR}/MirrorPartnersTest.cpp
  DEPENDS gcsph::sph gcsph::particles gcsph::geometry gcsph::parallel gcsph::core)
# The fluid passes over whole mirror images at the symmetry planes equal those over the
# explicitly mirrored domain (sph/MirroredNeighbourView.hpp; a kernel source).
gcsph_add_test(sphMirroredNeighbourViewTest
  KERNEL_SOURCES ${CMAKE_CURRENT_LIST_DIR}/MirroredNeighbourViewTest.cpp
  DEPENDS gcsph::sph gcsph::particles gcsph::geometry gcsph::parallel gcsph::core)
