# gcsph: gradient-corrected weakly compressible SPH for particle-fluid flow.
# Top-level build. Presets (CMakePresets.json): cpu, cuda, debug, cuda-device.
cmake_minimum_required(VERSION 3.25)
project(gcsph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GCSPH_ENABLE_CUDA "Build the CUDA back-end (needs nvcc)" OFF)
option(GCSPH_WITH_VTK "Build the VTK output (gcsphToVTK)" ON)
option(GCSPH_WITH_ASSIMP "Build STL/OBJ import through assimp" ON)
option(GCSPH_STATIC_RUNTIME "Link Boost, libstdc++ and libgomp statically (binaries for the GPU machine)" OFF)
option(GCSPH_ENABLE_SANITIZERS "AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GCSPH_BUILD_TESTS "Build the unit tests" ON)
option(GCSPH_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(GCSPH_BUILD_FUZZERS "Build libFuzzer targets (clang only)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GcsphHelpers)

if(GCSPH_ENABLE_CUDA)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    # sm_90 machine code for the H100 plus compute_90 PTX for anything newer.
    set(CMAKE_CUDA_ARCHITECTURES 90-real 90-virtual)
  endif()
  enable_language(CUDA)
  # CMake 3.25 does not know nvcc 13's C++20 flag: tell it.
  set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
  set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
  set(CMAKE_CUDA_STANDARD 20)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  set(CMAKE_CUDA_RUNTIME_LIBRARY Static)
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(GCSPH_STATIC_RUNTIME)
  set(Boost_USE_STATIC_LIBS ON)
endif()
find_package(Boost 1.74 REQUIRED COMPONENTS program_options filesystem)
if(GCSPH_WITH_VTK)
  find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
endif()
if(GCSPH_WITH_ASSIMP)
  find_package(assimp REQUIRED)
endif()

# Version and git revision for the banner of every executable.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  OUTPUT_VARIABLE GCSPH_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GCSPH_GIT_REVISION)
  set(GCSPH_GIT_REVISION "unknown")
endif()

if(GCSPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(libraries)
add_subdirectory(applications)
add_subdirectory(utilities)
if(GCSPH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GCSPH_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
