# parallel: the execution back-ends. Files that launch kernels (or call CUB) are
# KERNEL_SOURCES, compiled by nvcc when the CUDA back-end is built.
gcsph_add_library(parallel
  SOURCES Workspace.cpp
  KERNEL_SOURCES Backend.cpp DeviceMemory.cpp CopyStream.cpp Algorithms.cpp StageTimer.cpp)
if(GCSPH_ENABLE_CUDA)
  find_package(CUDAToolkit REQUIRED)
  target_link_libraries(gcsph_parallel PUBLIC CUDA::cudart_static)
endif()
