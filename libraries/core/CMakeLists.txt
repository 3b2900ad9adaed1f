# core is host-only (no kernel sources). Its parts (dictionary, case directory and field
# I/O, command line) each list their sources in a part file <part>.cmake beside this one.
set(GCSPH_CORE_SOURCES Error.cpp)
file(GLOB gcsphCoreParts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${gcsphCoreParts})
  include(${part})
endforeach()
gcsph_add_library(core SOURCES ${GCSPH_CORE_SOURCES})
target_link_libraries(gcsph_core PUBLIC Boost::program_options Boost::filesystem Threads::Threads)
target_compile_definitions(gcsph_core PRIVATE GCSPH_VERSION="${PROJECT_VERSION}" GCSPH_GIT_REVISION="${GCSPH_GIT_REVISION}")
