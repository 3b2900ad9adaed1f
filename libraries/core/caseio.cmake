# Case directory, time names, atomic time-folder writing, field I/O (DESIGN.md, Case directory)
# and the background task that writes time folders while the solver goes on.
list(APPEND GCSPH_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/TimeName.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CaseDirectory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TimeFolderWriter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/FieldIO.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BackgroundTask.cpp)
