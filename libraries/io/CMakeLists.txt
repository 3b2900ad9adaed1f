# io: output for ParaView and the tabular files of postProcessing (DESIGN.md, Libraries).
# Host only; I/O knows nothing of kernels. Parts list their sources in part files
# <part>.cmake beside this one (GCSPH_IO_SOURCES): tables.cmake (always), vtk.cmake
# (only with GCSPH_WITH_VTK: the .vtp writer needs VTK 9).
set(GCSPH_IO_SOURCES)
file(GLOB gcsphIoParts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${gcsphIoParts})
  include(${part})
endforeach()
gcsph_add_library(io SOURCES ${GCSPH_IO_SOURCES} DEPENDS gcsph::core)
if(GCSPH_WITH_VTK)
  target_link_libraries(gcsph_io PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
  target_compile_definitions(gcsph_io PUBLIC GCSPH_HAVE_VTK=1)
endif()
