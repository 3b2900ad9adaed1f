# The quick stability subset of issue 8 (tests/stability/README.md): tiny cavity runs that
# must stay stable and runs and adversarial scenes that must stop cleanly, on the CPU.
# Needs gcsphSolve, gcsphFillFluid, gcsphDictionary, gcsphCheckParticles and gcsphMeshSolids.
add_test(NAME stability.quick
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quickStability.sh ${CMAKE_BINARY_DIR}/bin ${GCSPH_SOURCE_ROOT})
set_tests_properties(stability.quick PROPERTIES LABELS "unit;stability" TIMEOUT 300)

# The accuracy study's two phases on a tiny cavity (tests/benchmarks/accuracy/quickAccuracy.sh):
# settings reach the case, both runs end, analyse tabulates them. Needs gcsphSample and
# gcsphCompareLines as well.
add_test(NAME accuracy.quick
  COMMAND ${GCSPH_SOURCE_ROOT}/tests/benchmarks/accuracy/quickAccuracy.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(accuracy.quick PROPERTIES LABELS "unit;accuracy" TIMEOUT 300)

# planeTables on a map of real runs (maps/, 2026-12-17): a cell of the table it must print,
# and a file that is not a map refused.
add_test(NAME stability.planeTables
  COMMAND bash -c "python3 '${CMAKE_CURRENT_SOURCE_DIR}/planeTables' '${CMAKE_CURRENT_SOURCE_DIR}/maps/cavity-d0.1-courantGamma.dat' | grep -qF '| 0.4 | 0.298 s (step 82) (0.16, 0.84) | 96.4 s (step 26503) (0.04, 0.96) | 7.2 s (step 1980) (0.04, 0.92) |' && ! python3 '${CMAKE_CURRENT_SOURCE_DIR}/planeTables' '${CMAKE_CURRENT_SOURCE_DIR}/README.md' 2>/dev/null")
set_tests_properties(stability.planeTables PROPERTIES LABELS "unit;stability" TIMEOUT 60)
