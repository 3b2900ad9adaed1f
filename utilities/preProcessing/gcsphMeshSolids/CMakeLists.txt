gcsph_add_executable(gcsphMeshSolids
  SOURCES gcsphMeshSolids.cpp
  DEPENDS gcsph::solids gcsph::io gcsph::geometry gcsph::particles gcsph::core)
