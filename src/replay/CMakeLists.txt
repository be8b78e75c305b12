# lc3sim replay: recorded joint-state logs (joint_log.cpp) fed open loop through a
# scenario's controllers (runner::ReplayRun), written by the batch's writer (replay.cpp).
lc3sim_module(replay
  SOURCES joint_log.cpp replay.cpp
  DEPENDS lc3sim::batch lc3sim::runner lc3sim::scenario)
