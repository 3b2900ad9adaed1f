gcsph_add_test(geometryTests
  SOURCES BoxLatticeTest.cpp
          WallImagesTest.cpp
          SupportRadiusTest.cpp
          LatticeDisorderTest.cpp
          MassPropertiesTest.cpp
          PolygonClippingTest.cpp
          PolygonSamplingTest.cpp
          PolyhedronMassPropertiesTest.cpp
          ConvexPolyhedronTest.cpp
          PolyhedronBuildersTest.cpp
          SphereTest.cpp
          CompoundShapeTest.cpp
          CompoundBuildersTest.cpp
          TriangleMeshTest.cpp
  DEPENDS gcsph::geometry)
# The STL/OBJ reader's tests write their files into a temporary folder; only with assimp.
if(GCSPH_WITH_ASSIMP)
  target_sources(geometryTests PRIVATE TriangleMeshReaderTest.cpp)
endif()
