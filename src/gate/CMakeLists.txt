lc3sim_module(gate
  SOURCES gate.cpp claims_file.cpp
  DEPENDS lc3sim::metrics lc3sim::batch
  PRIVATE_DEPENDS lc3sim::json)
