# Neighbour search: periodic box, cell grid, cell-linked list (count / scan / stable sort),
# cell walk and CSR neighbour views. Files that launch kernels are KERNEL_SOURCES.
list(APPEND GCSPH_SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/CellGrid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DomainCheckError.cpp)
list(APPEND GCSPH_SPH_KERNEL_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/DomainCheck.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SortByCell.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CellList.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CsrNeighbourList.cpp
  ${CMAKE_CURRENT_LIST_DIR}/NeighbourSearch.cpp)
