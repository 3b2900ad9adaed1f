# Rigid-body motion (34)-(35) with (28) in the fluid's predictor-corrector (20)-(23)
# (host, double), the surface particles' kinematics (33) and the hydrodynamic loads
# (31)-(32) (particle kernels: KERNEL_SOURCES, nvcc with CUDA on; the host parts that touch
# Eigen stay out of them).
list(APPEND GCSPH_SOLIDS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/PrescribedMotionCalculus.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RigidBodyMotion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BodyKinematicsTable.cpp
  ${CMAKE_CURRENT_LIST_DIR}/HydrodynamicLoads.cpp)
list(APPEND GCSPH_SOLIDS_KERNEL_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/SolidSurfaceKinematics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SurfaceTraction.cpp)
