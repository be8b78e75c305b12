lc3sim_module(bench
  SOURCES bench.cpp sim_bench.cpp
  DEPENDS lc3sim::control lc3sim::scenario lc3sim::runner lc3sim::sim
  PRIVATE_DEPENDS lc3sim::urdf nlohmann_json::nlohmann_json)
