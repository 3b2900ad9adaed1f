# The body description shared by the tools and the solver (RigidBody.hpp).
list(APPEND GCSPH_SOLIDS_SOURCES ${CMAKE_CURRENT_LIST_DIR}/RigidBody.cpp)
