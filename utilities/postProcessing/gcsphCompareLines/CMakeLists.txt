# Host only (no kernels). The gcsph source tree's etc/referenceData is the last place a
# reference file is looked for (after the case, -referenceDir and $GCSPH_ROOT).
gcsph_add_executable(gcsphCompareLines
  SOURCES gcsphCompareLines.cpp
  DEPENDS gcsph::io gcsph::core)
target_compile_definitions(gcsphCompareLines PRIVATE GCSPH_REFERENCE_DATA_DIR="${GCSPH_SOURCE_ROOT}/etc/referenceData")
