# The OpenFOAM-syntax dictionary: lexer, parser, typed lookup, writer, settings report.
list(APPEND GCSPH_CORE_SOURCES
  Lexer.cpp Parser.cpp Dictionary.cpp DictionaryEntry.cpp DictionaryItem.cpp DictionaryConvert.cpp
  DictionaryWriter.cpp Spelling.cpp)
