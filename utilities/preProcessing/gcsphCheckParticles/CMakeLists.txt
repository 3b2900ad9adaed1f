gcsph_add_executable(gcsphCheckParticles
  KERNEL_SOURCES gcsphCheckParticles.cpp
  DEPENDS gcsph::sph gcsph::geometry gcsph::particles gcsph::core)
