# The particle store (resize, copies between memory spaces, reorder) and its cloud I/O.
# Run per back-end; the CUDA cases skip themselves without a GPU (label gpu).
gcsph_add_test(gcsphParticleStoreTest SOURCES ParticleStoreTest.cpp DEPENDS gcsph::particles LABELS gpu)
gcsph_add_test(gcsphCloudIOTest SOURCES CloudIOTest.cpp DEPENDS gcsph::particles LABELS gpu)
