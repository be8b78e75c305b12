lc3sim_test(bench_test
  SOURCES sim_bench_test.cpp timing_summary_test.cpp
  DEPENDS lc3sim::bench)
target_link_libraries(bench_test PRIVATE nlohmann_json::nlohmann_json)
