lc3sim_module(metrics
  SOURCES metrics.cpp metric_table.cpp metrics_json.cpp
  DEPENDS lc3sim::runner
  PRIVATE_DEPENDS lc3sim::json)
