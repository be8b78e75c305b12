lc3sim_module(batch
  SOURCES batch.cpp run_outputs.cpp batch_outputs.cpp statistics.cpp batch_file.cpp output_folder.cpp
  DEPENDS lc3sim::metrics lc3sim::scenario
  PRIVATE_DEPENDS lc3sim::json)
target_compile_definitions(lc3sim_batch PRIVATE
  LC3SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LC3SIM_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(lc3sim_batch PRIVATE Threads::Threads)
