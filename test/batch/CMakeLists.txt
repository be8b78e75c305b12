lc3sim_test(batch_test
  SOURCES batch_file_test.cpp statistics_test.cpp
  DEPENDS lc3sim::batch nlohmann_json::nlohmann_json)
target_compile_definitions(batch_test PRIVATE LC3SIM_EXECUTABLE="$<TARGET_FILE:lc3sim>")
add_dependencies(batch_test lc3sim)
