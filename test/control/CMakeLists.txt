# Without lc3sim::lpsolve: MakeLpSolver() and the scenario loader say that lp_solve is missing.
lc3sim_test(lp_backend_test
  SOURCES lp_backend_test.cpp
  DEPENDS lc3sim::control lc3sim::scenario)

# The controller and LP tests cross-validate the simplex against lp_solve.
if(NOT LC3SIM_WITH_LPSOLVE)
  message(STATUS "lc3sim: control_test and lp_test need lp_solve (LC3SIM_WITH_LPSOLVE=ON); not built")
  return()
endif()
lc3sim_test(control_test
  SOURCES pose_error_test.cpp pseudo_inverse_test.cpp dls_test.cpp lc3_test.cpp
          lc3_property_test.cpp lc3_fuzz_test.cpp lc3_jerk_test.cpp no_allocation_test.cpp
          task_axes_test.cpp
          ../support/allocation_counter.cpp ../support/lpsolve_environment.cpp
  DEPENDS lc3sim::control lc3sim::lpsolve lc3sim::scenario)

lc3sim_test(lp_test
  SOURCES lp_test.cpp ../support/allocation_counter.cpp ../support/lpsolve_environment.cpp
  DEPENDS lc3sim::control lc3sim::lpsolve)
