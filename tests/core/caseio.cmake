# Case directory, time names, atomic time folders and field I/O of libraries/core (caseio part):
# exact-message tables, the 10^6-entry round trips, the SIGKILL-mid-write test and the
# background task that writes time folders while the solver goes on.
gcsph_add_test(gcsphCoreCaseIOTest
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/TimeNameTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/CaseDirectoryTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/TimeFolderWriterTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/FieldIOTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/BackgroundTaskTest.cpp
  DEPENDS gcsph::core)
