lc3sim_module(kinematics
  SOURCES robot_model.cpp chain.cpp joint_limits.cpp
  DEPENDS lc3sim::common Eigen3::Eigen
  EXPORT lc3simCoreTargets)
