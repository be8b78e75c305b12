lc3sim_test(cli_test
  SOURCES cli_test.cpp reliability_test.cpp
  DEPENDS lc3sim::common)
target_compile_definitions(cli_test PRIVATE LC3SIM_EXECUTABLE="$<TARGET_FILE:lc3sim>"
  LC3SIM_WITH_FIGURES=$<BOOL:${LC3SIM_WITH_FIGURES}> LC3SIM_WITH_LPSOLVE=$<BOOL:${LC3SIM_WITH_LPSOLVE}>)
add_dependencies(cli_test lc3sim)
