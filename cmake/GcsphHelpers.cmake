# Helpers shared by every CMakeLists of gcsph.
#
# Kernel sources: a translation unit that launches particle kernels through
# parallelFor/reductions is listed under KERNEL_SOURCES. With GCSPH_ENABLE_CUDA it is
# compiled by nvcc (LANGUAGE CUDA), so the same source serves the CPU (OpenMP) and the
# CUDA back-end; without CUDA it is an ordinary C++ file. One source, two back-ends.

set(GCSPH_SOURCE_ROOT ${CMAKE_CURRENT_LIST_DIR}/..)

function(gcsph_apply_common target)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${GCSPH_SOURCE_ROOT}/libraries>)
  target_include_directories(${target} PRIVATE ${GCSPH_SOURCE_ROOT}/tests)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>
    $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda --expt-relaxed-constexpr -Xcompiler=-fopenmp -Xcompiler=-Wall>)
  if(GCSPH_ENABLE_CUDA)
    target_compile_definitions(${target} PUBLIC GCSPH_HAVE_CUDA=1)
  endif()
  if(GCSPH_ENABLE_SANITIZERS)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined>)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
  target_link_libraries(${target} PUBLIC OpenMP::OpenMP_CXX)
  if(GCSPH_STATIC_RUNTIME)
    target_link_options(${target} PUBLIC -static-libstdc++ -static-libgcc)
  endif()
endfunction()

function(gcsph_mark_kernel_sources)
  if(GCSPH_ENABLE_CUDA)
    set_source_files_properties(${ARGN} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTIES LANGUAGE CUDA)
  endif()
endfunction()

# gcsph_add_library(name SOURCES ... [KERNEL_SOURCES ...] [DEPENDS ...])
function(gcsph_add_library name)
  cmake_parse_arguments(A "" "" "SOURCES;KERNEL_SOURCES;DEPENDS" ${ARGN})
  add_library(gcsph_${name} STATIC ${A_SOURCES} ${A_KERNEL_SOURCES})
  add_library(gcsph::${name} ALIAS gcsph_${name})
  gcsph_mark_kernel_sources(${A_KERNEL_SOURCES})
  gcsph_apply_common(gcsph_${name})
  set_target_properties(gcsph_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON CUDA_SEPARABLE_COMPILATION OFF)
  target_link_libraries(gcsph_${name} PUBLIC ${A_DEPENDS})
endfunction()

# gcsph_add_executable(name SOURCES ... [KERNEL_SOURCES ...] [DEPENDS ...])
function(gcsph_add_executable name)
  cmake_parse_arguments(A "" "" "SOURCES;KERNEL_SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${A_SOURCES} ${A_KERNEL_SOURCES})
  gcsph_mark_kernel_sources(${A_KERNEL_SOURCES})
  gcsph_apply_common(${name})
  target_link_libraries(${name} PRIVATE ${A_DEPENDS})
  # All executables in <build>/bin, the folder the tutorials put on PATH.
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

# gcsph_add_test(name SOURCES ... [KERNEL_SOURCES ...] [DEPENDS ...] [LABELS ...])
# One GoogleTest executable, registered with ctest through gtest_discover_tests.
# Tests that need a GPU carry the label "gpu" and skip themselves (GTEST_SKIP) when no
# CUDA device is present, so CI (no GPU) reports them as skipped, never as passed.
function(gcsph_add_test name)
  cmake_parse_arguments(A "" "" "SOURCES;KERNEL_SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${A_SOURCES} ${A_KERNEL_SOURCES})
  gcsph_mark_kernel_sources(${A_KERNEL_SOURCES})
  gcsph_apply_common(${name})
  target_link_libraries(${name} PRIVATE ${A_DEPENDS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GCSPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    GCSPH_SOURCE_DIR="${GCSPH_SOURCE_ROOT}")
  include(GoogleTest)
  set(labels unit ${A_LABELS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS "${labels}")
endfunction()
