lc3sim_test(sim_test
  SOURCES body_tree_test.cpp bullet_engine_test.cpp kinematic_engine_test.cpp engine_reference_test.cpp
          ../support/allocation_counter.cpp
  DEPENDS lc3sim::sim lc3sim::urdf)

# The whole loop over the shipped batch against recorded traces (needs the runner).
lc3sim_test(sim_trace_test
  SOURCES shipped_batch_trace_test.cpp
  DEPENDS lc3sim::runner lc3sim::scenario)
