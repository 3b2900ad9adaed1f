# The VTK XML PolyData (.vtp) writer of particle clouds (needs VTK 9).
if(GCSPH_WITH_VTK)
  list(APPEND GCSPH_IO_SOURCES ${CMAKE_CURRENT_LIST_DIR}/ParticleVtp.cpp ${CMAKE_CURRENT_LIST_DIR}/PolyDataFile.cpp)
endif()
