# Every dependency is a Debian 12 package (scripts/setup.sh installs them), looked for
# only when a module that needs it is built (README "Dependencies").
find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # common, kinematics, control: nothing else
find_package(urdfdom REQUIRED)               # urdf
find_package(TinyXML REQUIRED)               # urdf: line numbers (cmake/FindTinyXML.cmake)
if(LC3SIM_WITH_LPSOLVE)
  find_package(LpSolve REQUIRED)             # lpsolve (cmake/FindLpSolve.cmake)
endif()
find_package(yaml-cpp REQUIRED)              # scenario
find_package(CLI11 REQUIRED)                 # cli
find_package(nlohmann_json 3 REQUIRED)       # metrics, batch, bench, figures, report, cli
find_package(Threads REQUIRED)               # batch
find_package(PkgConfig REQUIRED)

# Bullet in double precision (a robot simulator wants it); only its pkg-config file
# carries the -DBT_USE_DOUBLE_PRECISION flag that must match the library build.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)  # sim

if(LC3SIM_WITH_FIGURES)  # render: offscreen GL, text and plots, meshes, PNG
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  find_package(assimp REQUIRED)
  find_package(PNG REQUIRED)
endif()

if(LC3SIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
