gcsph_add_test(geometryTests
  SOURCES BoxLatticeTest.cpp
          MassPropertiesTest.cpp PolygonClippingTest.cpp PolygonSamplingTest.cpp
  DEPENDS gcsph::geometry)
