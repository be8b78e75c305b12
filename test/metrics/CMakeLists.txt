lc3sim_test(metrics_test
  SOURCES metrics_json_test.cpp metrics_test.cpp
  DEPENDS lc3sim::metrics nlohmann_json::nlohmann_json)
