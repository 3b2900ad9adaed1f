# The particle store (resize, copies between memory spaces, reorder) and its cloud I/O.
# Run per back-end; the CUDA cases skip themselves without a GPU (label gpu).
gcsph_add_test(gcsphParticleStoreTest SOURCES ParticleStoreTest.cpp DEPENDS gcsph::particles LABELS gpu)
gcsph_add_test(gcsphCloudIOTest SOURCES CloudIOTest.cpp DEPENDS gcsph::particles LABELS gpu)
# The host mirror of a write (a kernel source: a slow kernel runs while it captures).
gcsph_add_test(gcsphHostMirrorTest KERNEL_SOURCES HostMirrorTest.cpp DEPENDS gcsph::particles LABELS gpu)
