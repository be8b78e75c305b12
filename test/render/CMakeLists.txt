lc3sim_test(render_test
  SOURCES render_test.cpp
  DEPENDS lc3sim::render lc3sim::urdf)
