# Post-processing executables that work on written time folders (DESIGN.md, Executables).
add_subdirectory(gcsphSample)
add_subdirectory(gcsphCompareLines)
add_subdirectory(gcsphDrag)
if(GCSPH_WITH_VTK)
  add_subdirectory(gcsphToVTK)
endif()
