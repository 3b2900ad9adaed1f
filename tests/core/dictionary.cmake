# The OpenFOAM-syntax dictionary: typed lookup, macros, includes, writer round trip,
# and the table of malformed inputs with their exact messages.
gcsph_add_test(gcsphDictionaryTest SOURCES DictionaryTest.cpp DictionaryErrorTest.cpp DEPENDS gcsph::core)
