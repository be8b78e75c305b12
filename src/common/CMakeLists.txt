lc3sim_module(common
  SOURCES input_error.cpp atomic_file.cpp heap.cpp
  EXPORT lc3simCoreTargets)
