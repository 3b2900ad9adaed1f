# Unit tests of the io library. Parts: <part>.cmake beside this file.
file(GLOB gcsphIoTestParts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${gcsphIoTestParts})
  include(${part})
endforeach()
