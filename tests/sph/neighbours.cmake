# Neighbour search tests (brute-force comparisons on every back-end). Kernel sources: the
# tests launch the views in kernels, so nvcc compiles them when CUDA is built.
gcsph_add_test(gcsphNeighbourSearchTests
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/PeriodicBoxTest.cpp
  KERNEL_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/CellListTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/CsrNeighbourListTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/SortByCellTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/NeighbourSearchTest.cpp
  DEPENDS gcsph::sph gcsph::parallel gcsph::core)
