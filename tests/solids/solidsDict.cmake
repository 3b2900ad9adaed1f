# Tests of the solids' pre-processing (libraries/solids solidsDict.cmake): constant/solidsDict,
# <time>/solids, bodies in the world, the placement checks and the fluid carve-out.
gcsph_add_test(solidsPreProcessingTest
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/SolidsDictTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/SolidsStateTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/PlacementTest.cpp
  DEPENDS gcsph::solids gcsph::geometry gcsph::core)
