gcsph_add_library(parallel
  KERNEL_SOURCES Backend.cpp DeviceMemory.cpp)
if(GCSPH_ENABLE_CUDA)
  find_package(CUDAToolkit REQUIRED)
  target_link_libraries(gcsph_parallel PUBLIC CUDA::cudart_static)
endif()
