# libFuzzer targets (preset `fuzz`: clang, GCSPH_BUILD_FUZZERS=ON). The library under test
# is instrumented for coverage (-fsanitize=fuzzer-no-link) so libFuzzer can steer by it.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GCSPH_BUILD_FUZZERS needs clang (libFuzzer): use `cmake --preset fuzz`")
endif()
set(gcsphFuzzFlags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
target_compile_options(gcsph_core PRIVATE ${gcsphFuzzFlags})
target_link_options(gcsph_core PUBLIC -fsanitize=address,undefined)

add_executable(gcsphDictionaryFuzz DictionaryFuzz.cpp)
gcsph_apply_common(gcsphDictionaryFuzz)
target_compile_options(gcsphDictionaryFuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(gcsphDictionaryFuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(gcsphDictionaryFuzz PRIVATE gcsph::core)
