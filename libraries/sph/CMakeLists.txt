# sph: kernels, neighbour search, corrections, operators. Each part lists its sources in
# a part file <part>.cmake beside this one (GCSPH_SPH_SOURCES, GCSPH_SPH_KERNEL_SOURCES).
set(GCSPH_SPH_SOURCES)
set(GCSPH_SPH_KERNEL_SOURCES)
file(GLOB gcsphSphParts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${gcsphSphParts})
  include(${part})
endforeach()
gcsph_add_library(sph SOURCES ${GCSPH_SPH_SOURCES} KERNEL_SOURCES ${GCSPH_SPH_KERNEL_SOURCES}
  DEPENDS gcsph::particles gcsph::parallel gcsph::core)
