# The particle store (ParticleStore.cpp launches the reorder kernel, so it is a kernel
# source) and its time-folder I/O (host only).
list(APPEND GCSPH_PARTICLES_SOURCES CloudIO.cpp)
list(APPEND GCSPH_PARTICLES_KERNEL_SOURCES ParticleStore.cpp)
