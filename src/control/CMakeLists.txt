# Eigen only: the LP is the built-in simplex; lp_solve is the optional lc3sim::lpsolve.
lc3sim_module(control
  SOURCES pose_error.cpp pseudo_inverse.cpp controller.cpp dls.cpp lc3.cpp
          lp.cpp lp_simplex.cpp lp_planar.cpp lp_vertex_walk.cpp
  DEPENDS lc3sim::kinematics
  EXPORT lc3simCoreTargets)
