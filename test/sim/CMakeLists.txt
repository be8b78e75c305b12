lc3sim_test(sim_test
  SOURCES body_tree_test.cpp bullet_engine_test.cpp kinematic_engine_test.cpp
          ../support/allocation_counter.cpp
  DEPENDS lc3sim::sim lc3sim::urdf)
