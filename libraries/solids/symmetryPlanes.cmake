# Bodies lying on symmetry planes (tutorials/settlingCylinder: the prism spans the slab):
# which surface samples lie on a symmetry face of the domain and get no particle, and the
# mirror images of the others across such a face (host).
list(APPEND GCSPH_SOLIDS_SOURCES ${CMAKE_CURRENT_LIST_DIR}/SymmetryPlaneFaces.cpp)
list(APPEND GCSPH_SOLIDS_SOURCES ${CMAKE_CURRENT_LIST_DIR}/SymmetryPlaneImages.cpp)
