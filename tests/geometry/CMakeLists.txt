gcsph_add_test(geometryTests
  SOURCES BoxLatticeTest.cpp
          MassPropertiesTest.cpp
  DEPENDS gcsph::geometry)
