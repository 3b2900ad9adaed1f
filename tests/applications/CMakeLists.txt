# Command-line tests of the applications (gcsphSolve).
add_test(NAME gcsphSolve.commandLine
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gcsphSolveTest.sh ${CMAKE_BINARY_DIR}/bin ${GCSPH_SOURCE_ROOT})
set_tests_properties(gcsphSolve.commandLine PROPERTIES LABELS "unit;applications" TIMEOUT 300)
# gcsphSolve with a rigid body (issue 5): series, <time>/solids, bitwise restart, errors.
add_test(NAME gcsphSolve.solids
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gcsphSolveSolidsTest.sh ${CMAKE_BINARY_DIR}/bin ${GCSPH_SOURCE_ROOT})
set_tests_properties(gcsphSolve.solids PROPERTIES LABELS "unit;applications" TIMEOUT 300)
# gcsphSolve with contact (issue 6): two prisms touching in fluid, the contact log, errors.
add_test(NAME gcsphSolve.contact
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gcsphSolveContactTest.sh ${CMAKE_BINARY_DIR}/bin ${GCSPH_SOURCE_ROOT})
set_tests_properties(gcsphSolve.contact PROPERTIES LABELS "unit;applications" TIMEOUT 300)
