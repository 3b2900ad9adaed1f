# The .vtp writer of polygonal surfaces (libraries/io surfaceVtp.cmake; needs VTK).
if(GCSPH_WITH_VTK)
  gcsph_add_test(ioSurfaceVtpTest
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/SurfaceVtpTest.cpp
    DEPENDS gcsph::io gcsph::core VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
endif()
