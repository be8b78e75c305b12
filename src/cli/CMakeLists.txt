lc3sim_module(cli
  SOURCES fk_command.cpp bench_command.cpp run_command.cpp figure_commands.cpp report_command.cpp commands.cpp
  DEPENDS lc3sim::report lc3sim::gate lc3sim::batch lc3sim::metrics lc3sim::scenario lc3sim::control lc3sim::figures
  PRIVATE_DEPENDS CLI11::CLI11)

# The only executable (STYLE §1); it lands in build/lc3sim.
add_executable(lc3sim main.cpp)
target_link_libraries(lc3sim PRIVATE lc3sim::cli)
target_include_directories(lc3sim PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(lc3sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
lc3sim_warnings(lc3sim)
