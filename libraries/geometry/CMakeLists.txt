gcsph_add_library(geometry
  SOURCES BoxDomain.cpp BoxDomainReader.cpp BoxLattice.cpp WallImages.cpp LatticeDisorder.cpp SupportRadius.cpp
          MassProperties.cpp Shape.cpp PlanarPolygon.cpp PolygonClipping.cpp PolygonSampling.cpp
          PolyhedronMassProperties.cpp ConvexPolyhedron.cpp PolyhedronBuilders.cpp Sphere.cpp
          ConvexOverlap.cpp CompoundShape.cpp CompoundBuilders.cpp
          TriangleGeometry.cpp VertexWelding.cpp TriangleShadow.cpp TriangleMesh.cpp TriangleMeshSampling.cpp
  DEPENDS gcsph::core gcsph::parallel Eigen3::Eigen)
# The STL/OBJ reader needs assimp (GCSPH_WITH_ASSIMP); the rest of geometry builds without.
# assimp stays private: only TriangleMeshReader.cpp includes its headers.
if(GCSPH_WITH_ASSIMP)
  target_sources(gcsph_geometry PRIVATE TriangleMeshReader.cpp)
  target_link_libraries(gcsph_geometry PRIVATE assimp::assimp)
  target_compile_definitions(gcsph_geometry PUBLIC GCSPH_HAVE_ASSIMP=1)
endif()
