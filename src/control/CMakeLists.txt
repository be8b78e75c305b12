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
# Every controller function starts on a 64-byte line, so that a function's loops sit where
# its own code puts them, not where the code linked before it happens to end: without it a
# change to lc3.cpp that left the paper LP's instructions as they were (17,060 per UR10
# step in cachegrind's count) moved its time from 2.99-3.00 to 3.15-3.18x DLS-LU in
# alternated `lc3sim bench` runs; with it both versions measure alike (docs/performance.md,
# "Viability's shortcut from constants"). Alignment only: the same bits.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(lc3sim_control PRIVATE $<$<CONFIG:Release>:-falign-functions=64>)
endif()
