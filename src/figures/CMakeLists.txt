lc3sim_module(figures
  SOURCES trace.cpp run_data.cpp snapshot.cpp joint_plot.cpp bench_chart.cpp figure.cpp
    comparison.cpp
  DEPENDS lc3sim::render lc3sim::scenario lc3sim::metrics lc3sim::bench lc3sim::replay
  PRIVATE_DEPENDS lc3sim::urdf lc3sim::json yaml-cpp)
