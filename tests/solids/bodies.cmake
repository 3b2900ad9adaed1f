# Tests of the body description (libraries/solids bodies.cmake).
gcsph_add_test(solidsBodiesTest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/RigidBodyTest.cpp
  DEPENDS gcsph::solids gcsph::core)
