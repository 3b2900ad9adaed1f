gcsph_add_test(geometryTests
  SOURCES BoxLatticeTest.cpp
  DEPENDS gcsph::geometry)
