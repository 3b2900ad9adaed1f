# gcsphSolve: host-only driver (dictionaries, time loop, output); the kernels it runs live
# in libraries/sph (FluidSolver.cpp, a kernel source).
gcsph_add_executable(gcsphSolve
  SOURCES gcsphSolve.cpp SolveControl.cpp
  DEPENDS gcsph::sph gcsph::geometry gcsph::particles gcsph::core)
