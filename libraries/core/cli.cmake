# Command line, banner and log shared by every executable.
list(APPEND GCSPH_CORE_SOURCES CommandLine.cpp Banner.cpp Log.cpp)
