# FindLpSolve: lp_solve 5.5 (Debian: liblpsolve55-dev), which ships neither a CMake nor a
# pkg-config file. Defines LpSolve::LpSolve. Debian has static archives only; the _pic one
# can go into a position-independent executable or a shared library.
find_path(LPSOLVE_INCLUDE_DIR lpsolve/lp_lib.h)
find_library(LPSOLVE_LIBRARY NAMES lpsolve55_pic lpsolve55)
find_library(COLAMD_LIBRARY colamd)  # lp_solve's ordering routines
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LpSolve REQUIRED_VARS LPSOLVE_LIBRARY LPSOLVE_INCLUDE_DIR COLAMD_LIBRARY)
if(LpSolve_FOUND AND NOT TARGET LpSolve::LpSolve)
  add_library(LpSolve::LpSolve INTERFACE IMPORTED)
  target_include_directories(LpSolve::LpSolve INTERFACE ${LPSOLVE_INCLUDE_DIR})
  target_link_libraries(LpSolve::LpSolve INTERFACE ${LPSOLVE_LIBRARY} ${COLAMD_LIBRARY} ${CMAKE_DL_LIBS} m)
endif()
mark_as_advanced(LPSOLVE_INCLUDE_DIR LPSOLVE_LIBRARY COLAMD_LIBRARY)
