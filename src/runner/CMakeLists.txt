lc3sim_module(runner
  SOURCES run.cpp replay.cpp world.cpp reference.cpp measurement.cpp
  DEPENDS lc3sim::scenario lc3sim::sim lc3sim::control
  PRIVATE_DEPENDS lc3sim::urdf)
