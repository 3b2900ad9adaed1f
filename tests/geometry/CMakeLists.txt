gcsph_add_test(geometryTests
  SOURCES BoxLatticeTest.cpp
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
