# Tests of the coupled step (libraries/solids coupling.cmake): buoyancy on a fixed sphere,
# a neutrally buoyant free sphere at rest, a sinking sphere with a bitwise restart, the
# instability stop of a body, shifting next to a solid surface, the guard at the bodies,
# set-up errors; the CUDA case compares with the CPU and skips without a device.
# CoupledSolver runs its kernels in the libraries; this source launches one on the CPU
# only (the shifting check), so it needs no nvcc.
gcsph_add_test(solidsCoupledSolverTest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/CoupledSolverTest.cpp
  DEPENDS gcsph::solids gcsph::sph gcsph::geometry gcsph::particles gcsph::parallel gcsph::core)
# Contact in the coupled step: a heavy sphere comes to rest on the floor, a sphere that
# touches nothing runs bit for bit as without contact, a scene of other bodies is an error.
gcsph_add_test(solidsCoupledContactTest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/CoupledContactTest.cpp
  DEPENDS gcsph::solids gcsph::sph gcsph::geometry gcsph::particles gcsph::parallel gcsph::core)
# A warm coupled step allocates nothing (issue 7), counted by the aligned_alloc interposer
# of tests/common (its own executable: the interposer is process-wide).
gcsph_add_test(solidsCoupledStepAllocationTest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/CoupledStepAllocationTest.cpp ${CMAKE_CURRENT_LIST_DIR}/../common/HostAllocationCounter.cpp
  DEPENDS gcsph::solids gcsph::sph gcsph::geometry gcsph::particles gcsph::parallel gcsph::core)
target_link_libraries(solidsCoupledStepAllocationTest PRIVATE ${CMAKE_DL_LIBS})
# The symmetry-layer particles a body covers (a kernel of the library; this source only
# launches it through the library's launcher, so it needs no nvcc): the square prism's section.
gcsph_add_test(solidsCoveredSymmetryParticlesTest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/CoveredSymmetryParticlesTest.cpp
  DEPENDS gcsph::solids gcsph::sph gcsph::particles gcsph::parallel gcsph::core)
