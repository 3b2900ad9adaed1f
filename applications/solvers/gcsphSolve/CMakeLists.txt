# gcsphSolve: host-only driver (dictionaries, time loop, output); the kernels it runs live
# in libraries/sph (FluidSolver.cpp, a kernel source) and libraries/solids (the coupled
# step with rigid bodies: CoupledSolver and its kernel sources).
gcsph_add_executable(gcsphSolve
  SOURCES gcsphSolve.cpp SolveControl.cpp SolidsControl.cpp DemRun.cpp
  DEPENDS gcsph::solids gcsph::io gcsph::sph gcsph::geometry gcsph::particles gcsph::core)
