# The Python package lc3sim (README, "lc3sim from Python"): the pybind11 extension
# lc3sim._lc3sim and the package's pure-Python part (lc3sim/*.py).
#   build tree: build/python/lc3sim/          (PYTHONPATH=build/python)
#   installed:  PREFIX/${LC3SIM_PYTHON_INSTALL_DIR}/lc3sim/  (lib/python3/dist-packages)
set(LC3SIM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the Python package, relative to the prefix")
set(package_dir ${PROJECT_BINARY_DIR}/python/lc3sim)

pybind11_add_module(lc3sim_python MODULE
  bindings/module.cpp bindings/kinematics.cpp bindings/control.cpp bindings/batch.cpp)
set_target_properties(lc3sim_python PROPERTIES OUTPUT_NAME _lc3sim
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(lc3sim_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lc3sim_python PRIVATE
  lc3sim::replay lc3sim::batch lc3sim::scenario lc3sim::control lc3sim::urdf lc3sim::kinematics)
if(LC3SIM_WITH_LPSOLVE)
  target_link_libraries(lc3sim_python PRIVATE lc3sim::lpsolve)
endif()
target_compile_definitions(lc3sim_python PRIVATE LC3SIM_WITH_LPSOLVE=$<BOOL:${LC3SIM_WITH_LPSOLVE}>)
lc3sim_warnings(lc3sim_python)

# The pure-Python modules beside the extension, copied when they change.
set(python_sources __init__.py outputs.py controllers.py)
foreach(source IN LISTS python_sources)
  configure_file(lc3sim/${source} ${package_dir}/${source} COPYONLY)
endforeach()
list(TRANSFORM python_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/lc3sim/)
install(TARGETS lc3sim_python LIBRARY DESTINATION ${LC3SIM_PYTHON_INSTALL_DIR}/lc3sim)
install(FILES ${python_sources} DESTINATION ${LC3SIM_PYTHON_INSTALL_DIR}/lc3sim)
