# Case directory, time names, atomic time-folder writing and field I/O (DESIGN.md, Case directory).
list(APPEND GCSPH_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/TimeName.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CaseDirectory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TimeFolderWriter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/FieldIO.cpp)
