# lp_solve as control's LpBackend::kLpSolve, registered by lpsolve::RegisterLpSolveBackend().
lc3sim_module(lpsolve
  SOURCES lpsolve.cpp
  DEPENDS lc3sim::control
  PRIVATE_DEPENDS LpSolve::LpSolve
  EXPORT lc3simLpSolveTargets)
