# Utilities that work on any case file.
gcsph_add_executable(gcsphDictionary SOURCES gcsphDictionary/gcsphDictionary.cpp DEPENDS gcsph::core)
