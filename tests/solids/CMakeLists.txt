# Each part of the solids library's tests lives in a part file <part>.cmake beside this one.
file(GLOB gcsphTestParts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${gcsphTestParts})
  include(${part})
endforeach()
