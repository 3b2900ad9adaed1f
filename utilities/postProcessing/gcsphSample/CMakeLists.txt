# SampleInterpolator.cpp launches the kernels (correction pass, corrected gradient,
# interpolation); gcsphSample.cpp is host code (Boost, files) and never sees a kernel.
gcsph_add_executable(gcsphSample
  SOURCES gcsphSample.cpp
  KERNEL_SOURCES SampleInterpolator.cpp
  DEPENDS gcsph::io gcsph::sph gcsph::geometry gcsph::particles gcsph::core)
