lc3sim_test(urdf_test
  SOURCES urdf_test.cpp
  DEPENDS lc3sim::urdf)
