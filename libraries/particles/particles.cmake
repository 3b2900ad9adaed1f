# The particle store (ParticleStore.cpp launches the reorder kernel, so it is a kernel
# source), its time-folder I/O and its host mirror for writes (host only).
list(APPEND GCSPH_PARTICLES_SOURCES CloudIO.cpp HostMirror.cpp)
list(APPEND GCSPH_PARTICLES_KERNEL_SOURCES ParticleStore.cpp)
