# Tests of the rigid-body motion and the coupling kernels (libraries/solids motion.cmake).
# The kernel tests run on every back-end; their CUDA cases compare with the CPU on the
# same input and skip without a device.
gcsph_add_test(solidsMotionTest
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/RigidBodyMotionTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/PrescribedMotionCalculusTest.cpp
  DEPENDS gcsph::solids gcsph::core)
gcsph_add_test(solidsCouplingKernelsTest
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/SolidSurfaceKinematicsTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/HydrodynamicLoadsTest.cpp
  DEPENDS gcsph::solids gcsph::geometry gcsph::particles gcsph::parallel gcsph::core)
