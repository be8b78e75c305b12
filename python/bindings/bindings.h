#pragma once
// The parts of the Python module lc3sim._lc3sim (README, "lc3sim from Python"); each adds
// its classes and functions to the module.
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace lc3sim::python {

// Robots from URDF, chains, forward kinematics, Jacobians and joint limits.
void BindKinematics(pybind11::module_& m);
// DLS and LC³ with their parameters, one step at a time.
void BindControl(pybind11::module_& m);
// Batches of scenario runs and log replays, with the GIL released.
void BindBatch(pybind11::module_& m);

// The enum value whose ToString() is `text`; ValueError naming `field` and the choices
// otherwise. The names are the scenario files' (docs/scenarios.md).
template <typename Enum>
Enum ParseEnum(const std::string& text, const char* field, const std::vector<Enum>& values) {
  std::string choices;
  for (Enum value : values) {
    if (text == ToString(value)) return value;
    choices += (choices.empty() ? "" : ", ") + std::string(ToString(value));
  }
  throw pybind11::value_error(std::string(field) + ": expected one of " + choices + ", got '" +
                              text + "'");
}

}  // namespace lc3sim::python
