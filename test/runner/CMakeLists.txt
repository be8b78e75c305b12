lc3sim_test(runner_test
  SOURCES batch_test.cpp
  DEPENDS lc3sim::metrics lc3sim::scenario)
target_compile_definitions(runner_test PRIVATE LC3SIM_EXECUTABLE="$<TARGET_FILE:lc3sim>")
add_dependencies(runner_test lc3sim)
