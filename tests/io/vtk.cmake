if(GCSPH_WITH_VTK)
  gcsph_add_test(ioParticleVtpTest
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/ParticleVtpTest.cpp
    DEPENDS gcsph::io gcsph::core VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
endif()
