# `cmake --install build --prefix P` (README "Using lc3sim as a library"):
#   P/include/lc3sim/{common,kinematics,control,urdf,lpsolve}/   public headers
#   P/lib/liblc3sim_*.a                                          the static libraries
#   P/lib/cmake/lc3sim/                                          find_package(lc3sim)
#   P/lib/pkgconfig/lc3sim.pc                                    the control core
#   P/bin/lc3sim, P/share/lc3sim/robots/                         the CLI and its robots
# The modules are installed by lc3sim_module(... EXPORT set) (cmake/Lc3simHelpers.cmake).
include(CMakePackageConfigHelpers)
set(lc3sim_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/lc3sim)

# One export set per component, so that a program using the control core alone needs
# Eigen alone (lc3simConfig.cmake finds each component's dependencies).
set(lc3sim_export_sets lc3simCoreTargets lc3simUrdfTargets)
if(LC3SIM_WITH_LPSOLVE)
  list(APPEND lc3sim_export_sets lc3simLpSolveTargets)
endif()
foreach(export_set IN LISTS lc3sim_export_sets)
  install(EXPORT ${export_set} NAMESPACE lc3sim:: DESTINATION ${lc3sim_config_dir})
endforeach()

configure_package_config_file(cmake/lc3simConfig.cmake.in ${PROJECT_BINARY_DIR}/lc3simConfig.cmake
  INSTALL_DESTINATION ${lc3sim_config_dir})
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lc3simConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lc3simConfig.cmake ${PROJECT_BINARY_DIR}/lc3simConfigVersion.cmake
              cmake/FindTinyXML.cmake cmake/FindLpSolve.cmake
        DESTINATION ${lc3sim_config_dir})

# pkg-config, relocatable: the prefix is found from the .pc file's own folder.
file(RELATIVE_PATH lc3sim_pc_prefix /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" lc3sim_pc_prefix "${lc3sim_pc_prefix}")
configure_file(cmake/lc3sim.pc.in ${PROJECT_BINARY_DIR}/lc3sim.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/lc3sim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The built-in robots for an installed CLI (scenario::RobotsDirectory()).
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lc3sim/robots)
