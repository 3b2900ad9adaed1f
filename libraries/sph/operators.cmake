# Operators: kernels (quintic, Wendland C2), correction tensors B (10) and Bhat (11), the
# corrected gradient / divergence / Laplacian, raw operators for comparison, corrected
# interpolation. Header templates over the kernel and the neighbour view; the production
# configurations are instantiated (and compiled by nvcc when CUDA is on) here.
list(APPEND GCSPH_SPH_KERNEL_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/OperatorsInstantiation.cpp)
