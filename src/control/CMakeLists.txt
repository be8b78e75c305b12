# Eigen only: the LP is the built-in simplex; lp_solve is the optional lc3sim::lpsolve.
lc3sim_module(control
  SOURCES pose_error.cpp pseudo_inverse.cpp controller.cpp dls.cpp lc3.cpp
          lp.cpp lp_simplex.cpp lp_planar.cpp lp_vertex_walk.cpp
  DEPENDS lc3sim::kinematics
  EXPORT lc3simCoreTargets)
# The simplex at -O2 in Release: -O3 unrolled its fixed LC³ shapes into twice the code
# (233 KB of text against 126 KB; cachegrind's 32 KB instruction cache: 557 against 185
# misses per Baxter paper-LP step), which on `lc3sim bench` was no faster on the random
# states and slower on the servo sequence (2.85 / 2.98× against 2.60 / 2.70× DLS-LU, UR10 /
# Baxter arm). Same arithmetic, so the same bits.
set_source_files_properties(lp_simplex.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O2>")
