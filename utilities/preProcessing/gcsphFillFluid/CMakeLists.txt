gcsph_add_executable(gcsphFillFluid
  SOURCES gcsphFillFluid.cpp
  DEPENDS gcsph::solids gcsph::geometry gcsph::particles gcsph::core)
