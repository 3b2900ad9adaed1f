# Host only (no kernels): reads the bodies' series and writes tables.
gcsph_add_executable(gcsphDrag
  SOURCES gcsphDrag.cpp
  DEPENDS gcsph::io gcsph::core)
