gcsph_add_test(ioTablesTest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/TableTest.cpp ${CMAKE_CURRENT_LIST_DIR}/ReferenceTableTest.cpp
          ${CMAKE_CURRENT_LIST_DIR}/SampleSetTest.cpp ${CMAKE_CURRENT_LIST_DIR}/ProfileComparisonTest.cpp
          ${CMAKE_CURRENT_LIST_DIR}/PvdSeriesTest.cpp
  DEPENDS gcsph::io gcsph::core)
