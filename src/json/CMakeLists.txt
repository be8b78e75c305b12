lc3sim_module(json
  SOURCES reader.cpp
  DEPENDS lc3sim::common nlohmann_json::nlohmann_json)
