lc3sim_test(replay_test
  SOURCES joint_log_test.cpp replay_test.cpp
  DEPENDS lc3sim::replay lc3sim::batch lc3sim::metrics)
target_compile_definitions(replay_test PRIVATE LC3SIM_EXECUTABLE="$<TARGET_FILE:lc3sim>")
add_dependencies(replay_test lc3sim)
