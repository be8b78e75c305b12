lc3sim_test(report_test
  SOURCES report_test.cpp claims_test.cpp
  DEPENDS lc3sim::report)
target_compile_definitions(report_test PRIVATE LC3SIM_EXECUTABLE="$<TARGET_FILE:lc3sim>")
add_dependencies(report_test lc3sim)
