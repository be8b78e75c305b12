# Eigen only: the LP is the built-in simplex; lp_solve is the optional lc3sim::lpsolve.
lc3sim_module(control
  SOURCES pose_error.cpp pseudo_inverse.cpp controller.cpp dls.cpp lc3.cpp
          lp.cpp lp_simplex.cpp lp_planar.cpp lp_vertex_walk.cpp
  DEPENDS lc3sim::kinematics
  EXPORT lc3simCoreTargets)
# The simplex's loops over its fixed LC³ shapes: GCC's -O3 unrolls them completely into
# twice the code of -O2 (233 KB of text against 126 KB; cachegrind's 32 KB instruction cache
# had 557 misses per Baxter paper-LP step against 185), which the paper LP's step does not
# keep in cache. Complete unrolling only for small loop bodies keeps most of -O3's saving
# in instructions at a near -O2 size (146 KB). Four `lc3sim bench` runs alternated, paper
# LP on the simplex against DLS-LU, UR10 / Baxter arm: random states 2.99–3.02 / 3.20–3.25×
# (-O2: 3.08–3.10 / 3.24–3.28×; -O3, other runs: 3.11–3.18 / 3.25–3.27×), servo 2.67–2.69 /
# 2.86–2.90× (-O2: 2.60–2.62 / 2.67–2.70×). Same arithmetic, so the same bits.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(lp_simplex.cpp PROPERTIES
    COMPILE_OPTIONS "$<$<CONFIG:Release>:--param=max-completely-peeled-insns=40>")
endif()
