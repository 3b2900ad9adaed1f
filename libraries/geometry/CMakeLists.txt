gcsph_add_library(geometry
  SOURCES BoxDomain.cpp BoxDomainReader.cpp BoxLattice.cpp
          MassProperties.cpp Shape.cpp PlanarPolygon.cpp PolygonClipping.cpp PolygonSampling.cpp
          PolyhedronMassProperties.cpp ConvexPolyhedron.cpp PolyhedronBuilders.cpp Sphere.cpp
          ConvexOverlap.cpp CompoundShape.cpp CompoundBuilders.cpp
          TriangleGeometry.cpp VertexWelding.cpp TriangleShadow.cpp TriangleMesh.cpp TriangleMeshSampling.cpp
  DEPENDS gcsph::core gcsph::parallel Eigen3::Eigen)
