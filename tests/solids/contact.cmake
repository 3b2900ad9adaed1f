# Tests of DEM contact (libraries/solids contact.cmake): the narrow phase on hand-computed
# cases, the broad phase against brute force, the law, the `contact` block of solidsDict;
# then pure-DEM stepping: head-on collisions (restitution, contact time), bodies resting
# on the floor, friction on an incline, energy and a settling box of spheres, the contact
# state of a restart (<time>/contacts). Host only.
gcsph_add_test(solidsContactTest
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/ContactDetectionTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ContactBroadPhaseTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ContactLawTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ContactDictionaryTest.cpp
  DEPENDS gcsph::solids gcsph::geometry gcsph::core)
gcsph_add_test(solidsDemTest
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/DemCollisionTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/DemRestingTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/DemFrictionTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/DemSettlingTest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ContactStateTest.cpp
  DEPENDS gcsph::solids gcsph::geometry gcsph::io gcsph::core)
