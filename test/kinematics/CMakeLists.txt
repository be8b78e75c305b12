lc3sim_test(kinematics_test
  SOURCES chain_test.cpp vendor_fk_test.cpp panda_model_test.cpp
  DEPENDS lc3sim::kinematics lc3sim::urdf lc3sim::scenario)
