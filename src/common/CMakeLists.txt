lc3sim_module(common
  SOURCES input_error.cpp atomic_file.cpp input_file.cpp safe_name.cpp decimal.cpp heap.cpp
    split.cpp quantile.cpp edit_distance.cpp
  EXPORT lc3simCoreTargets)
