# Without figures, without_figures.cpp stands in for render, plot and report.
set(cli_sources fk_command.cpp bench_command.cpp run_command.cpp replay_command.cpp commands.cpp)
set(cli_depends lc3sim::gate lc3sim::replay lc3sim::batch lc3sim::metrics lc3sim::scenario lc3sim::control lc3sim::bench)
if(LC3SIM_WITH_FIGURES)
  list(APPEND cli_sources figure_commands.cpp report_command.cpp)
  list(APPEND cli_depends lc3sim::report lc3sim::figures)
else()
  list(APPEND cli_sources without_figures.cpp)
endif()
lc3sim_module(cli
  SOURCES ${cli_sources}
  DEPENDS ${cli_depends}
  PRIVATE_DEPENDS CLI11::CLI11)

# The only executable; it lands in build/lc3sim and installs as bin/lc3sim.
add_executable(lc3sim main.cpp)
target_link_libraries(lc3sim PRIVATE lc3sim::cli)
if(LC3SIM_WITH_LPSOLVE)
  target_link_libraries(lc3sim PRIVATE lc3sim::lpsolve)  # main() registers it
endif()
target_compile_definitions(lc3sim PRIVATE LC3SIM_WITH_LPSOLVE=$<BOOL:${LC3SIM_WITH_LPSOLVE}>)
target_include_directories(lc3sim PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(lc3sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
lc3sim_warnings(lc3sim)
install(TARGETS lc3sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
