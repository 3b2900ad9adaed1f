# Command-line tests of the utilities: each runs the executable on temporary copies of
# test cases and compares its output and the files it writes.
add_test(NAME gcsphDictionaryCommandLine
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gcsphDictionaryTest.sh $<TARGET_FILE:gcsphDictionary>
          ${GCSPH_SOURCE_ROOT}/tests/core/dictionaryCases ${CMAKE_CURRENT_BINARY_DIR}/gcsphDictionaryTest)
set_tests_properties(gcsphDictionaryCommandLine PROPERTIES LABELS "unit;utilities" TIMEOUT 60)
