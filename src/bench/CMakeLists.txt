lc3sim_module(bench
  SOURCES bench.cpp
  DEPENDS lc3sim::control lc3sim::scenario
  PRIVATE_DEPENDS lc3sim::urdf nlohmann_json::nlohmann_json)
