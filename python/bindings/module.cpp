// lc3sim._lc3sim, the compiled part of the Python package lc3sim (python/lc3sim/).
#include "bindings/bindings.h"
#include "lc3sim/common/safe_name.h"
#if LC3SIM_WITH_LPSOLVE
#include "lc3sim/lpsolve/lpsolve.h"
#endif

PYBIND11_MODULE(_lc3sim, m) {
  m.doc() =
      "lc3sim: LC³, robust LC³ and DLS Cartesian controllers, robot chains from URDF, "
      "scenario batches and log replays (README, \"lc3sim from Python\")";
#if LC3SIM_WITH_LPSOLVE
  // lp_backend "lpsolve", as in the lc3sim executable.
  lc3sim::lpsolve::RegisterLpSolveBackend();
#endif
  m.attr("has_lpsolve") = static_cast<bool>(LC3SIM_WITH_LPSOLVE);
  // the scenario files' rule for names (write_log's chain names follow it too)
  m.def("_is_safe_name", [](const std::string& name) { return lc3sim::IsSafeName(name); });
  lc3sim::python::BindKinematics(m);
  lc3sim::python::BindControl(m);
  lc3sim::python::BindBatch(m);
}
