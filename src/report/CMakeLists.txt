lc3sim_module(report
  SOURCES claim_definition.cpp evaluators.cpp claims.cpp report.cpp
  DEPENDS lc3sim::batch lc3sim::gate lc3sim::bench lc3sim::figures
  PRIVATE_DEPENDS yaml-cpp)
