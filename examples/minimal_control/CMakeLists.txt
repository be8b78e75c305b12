# Programs that use an installed lc3sim (README "Using lc3sim as a library"):
#   cmake -S examples/minimal_control -B build-example -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-example && build-example/minimal_control
cmake_minimum_required(VERSION 3.25)
project(lc3sim_minimal_control LANGUAGES CXX)

# The control core needs Eigen only.
find_package(lc3sim 0.1 REQUIRED COMPONENTS control)
add_executable(minimal_control minimal_control.cpp)
target_link_libraries(minimal_control PRIVATE lc3sim::control)

# A robot from a URDF (lc3sim::urdf: urdfdom), its LP also on lp_solve (lc3sim::lpsolve).
find_package(lc3sim 0.1 REQUIRED COMPONENTS urdf lpsolve)
add_executable(urdf_control urdf_control.cpp)
target_link_libraries(urdf_control PRIVATE lc3sim::urdf lc3sim::lpsolve lc3sim::control)
