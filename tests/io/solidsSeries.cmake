# The bodies' time series (writer, reader, merge) and gcsphDrag's analysis: terminal window,
# drag coefficients (36)-(37), Morrison's correlation (38).
gcsph_add_test(ioSolidsSeriesTest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/SolidsSeriesTest.cpp ${CMAKE_CURRENT_LIST_DIR}/DragAnalysisTest.cpp
          ${CMAKE_CURRENT_LIST_DIR}/MorrisonDragTest.cpp
  DEPENDS gcsph::io gcsph::core)
