lc3sim_module(batch
  SOURCES batch.cpp
  DEPENDS lc3sim::metrics lc3sim::scenario)
find_package(Threads REQUIRED)
target_link_libraries(lc3sim_batch PRIVATE Threads::Threads)
