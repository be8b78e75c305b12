lc3sim_test(kinematics_test
  SOURCES robot_model_test.cpp chain_test.cpp vendor_fk_test.cpp panda_model_test.cpp
  DEPENDS lc3sim::kinematics lc3sim::scenario)
