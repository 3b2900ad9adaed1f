# particles: the particle store (structure of arrays in one memory space) and its I/O to
# time folders. Parts list their sources in part files <part>.cmake beside this one:
# GCSPH_PARTICLES_SOURCES (host only) and GCSPH_PARTICLES_KERNEL_SOURCES (files that
# launch kernels; compiled by nvcc when the CUDA back-end is built).
set(GCSPH_PARTICLES_SOURCES)
set(GCSPH_PARTICLES_KERNEL_SOURCES)
file(GLOB gcsphParticlesParts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${gcsphParticlesParts})
  include(${part})
endforeach()
gcsph_add_library(particles
  SOURCES ${GCSPH_PARTICLES_SOURCES}
  KERNEL_SOURCES ${GCSPH_PARTICLES_KERNEL_SOURCES}
  DEPENDS gcsph::core gcsph::parallel)
