add_test(NAME gcsphFillFluid.commandLine
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gcsphFillFluidTest.sh ${CMAKE_BINARY_DIR}/bin ${GCSPH_SOURCE_ROOT})
set_tests_properties(gcsphFillFluid.commandLine PROPERTIES LABELS "unit;utilities")
add_test(NAME gcsphMeshSolids.commandLine
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gcsphMeshSolidsTest.sh ${CMAKE_BINARY_DIR}/bin ${GCSPH_SOURCE_ROOT})
set_tests_properties(gcsphMeshSolids.commandLine PROPERTIES LABELS "unit;utilities")
