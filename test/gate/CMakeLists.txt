lc3sim_test(gate_test
  SOURCES gate_test.cpp
  DEPENDS lc3sim::gate)
target_compile_definitions(gate_test PRIVATE LC3SIM_EXECUTABLE="$<TARGET_FILE:lc3sim>")
add_dependencies(gate_test lc3sim)
