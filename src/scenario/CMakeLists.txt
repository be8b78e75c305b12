lc3sim_module(scenario
  SOURCES yaml_reader.cpp robot_library.cpp scenario.cpp
  DEPENDS lc3sim::kinematics lc3sim::control lc3sim::sim
  PRIVATE_DEPENDS lc3sim::urdf yaml-cpp)
# Built-in robots (RobotsDirectory()): an installed lc3sim finds them from its executable
# (bin/ → share/lc3sim/robots, cmake/Lc3simInstall.cmake), a built one in the source tree.
file(RELATIVE_PATH robots_from_executable /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/lc3sim/robots)
target_compile_definitions(lc3sim_scenario PRIVATE
  LC3SIM_SOURCE_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
  LC3SIM_ROBOTS_DIR_FROM_EXECUTABLE="${robots_from_executable}")
