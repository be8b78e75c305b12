# Modules in dependency order; each folder's CMakeLists.txt defines lc3sim::<module>.
# The library a program can use alone (installed, cmake/Lc3simInstall.cmake): common,
# kinematics and control need Eigen only; urdf adds urdfdom, lpsolve lp_solve.
add_subdirectory(common)
add_subdirectory(kinematics)
add_subdirectory(urdf)
add_subdirectory(control)
if(LC3SIM_WITH_LPSOLVE)
  add_subdirectory(lpsolve)
endif()
# The simulator behind the lc3sim executable.
add_subdirectory(sim)
add_subdirectory(scenario)
add_subdirectory(runner)
add_subdirectory(metrics)
add_subdirectory(batch)
add_subdirectory(bench)
if(LC3SIM_WITH_FIGURES)
  add_subdirectory(render)
  add_subdirectory(figures)
  add_subdirectory(report)
endif()
add_subdirectory(cli)
