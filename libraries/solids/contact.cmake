# DEM contact (issue 6; NUMERICS.md "Solids (2.6)": F_c, M_c of (34)-(35)): contact shapes,
# the narrow phase (spheres, convex polyhedra by separating axes and clipping, compounds
# through their parts, meshes through surface spheres, walls), the broad phase, the law
# (spring-dashpot from e and t_c, Coulomb friction with a tangential spring), the
# `contact` block of constant/solidsDict and the pure-DEM sub-stepping (DemStepper).
# Host only, double: bodies are few, so contact runs on the host.
list(APPEND GCSPH_SOLIDS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/ContactShape.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PosedContactShape.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SphereContact.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ConvexContact.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContactDetection.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContactBroadPhase.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContactWall.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContactLaw.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContactSettings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContactDictionary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DemStepper.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContactLogRows.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ContactState.cpp)
