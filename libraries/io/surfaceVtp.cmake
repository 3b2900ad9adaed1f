# The VTK XML PolyData (.vtp) writer of body surfaces, polygons (needs VTK 9).
if(GCSPH_WITH_VTK)
  list(APPEND GCSPH_IO_SOURCES ${CMAKE_CURRENT_LIST_DIR}/SurfaceVtp.cpp)
endif()
