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
