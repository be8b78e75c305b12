// Robots from URDF, chains cut from them, forward kinematics, Jacobians and joint limits.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <memory>

#include "bindings/bindings.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/kinematics/chain.h"
#include "lc3sim/kinematics/joint_limits.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/urdf/urdf.h"

namespace py = pybind11;

namespace lc3sim::python {
namespace {

using kinematics::ChainModel;
using kinematics::JointLimits;
using kinematics::RobotModel;

// A chain with its own kinematics scratch and the limits a controller of it uses.
class Chain {
 public:
  Chain(ChainModel model, JointLimits limits)
      : model_(std::move(model)), data_(model_), limits_(std::move(limits)) {}

  const ChainModel& model() const { return model_; }
  const JointLimits& limits() const { return limits_; }

  std::vector<std::string> JointNames() const {
    std::vector<std::string> names;
    for (const auto& joint : model_.joints()) names.push_back(joint.name);
    return names;
  }
  // X_BT (4 × 4) at q (n) [rad].
  Eigen::Matrix4d Fk(const Eigen::VectorXd& q) {
    Check(q);
    kinematics::ForwardKinematics(model_, q, data_);
    return data_.X_BT.matrix();
  }
  // J_BT_B (6 × n), rows [v; ω], at q (n) [rad].
  kinematics::Jacobian Jacobian(const Eigen::VectorXd& q) {
    Check(q);
    kinematics::ForwardKinematics(model_, q, data_);
    kinematics::ComputeJacobian(model_, data_);
    return data_.J_BT_B;
  }

 private:
  void Check(const Eigen::VectorXd& q) const {
    if (q.size() != model_.dof()) {
      throw py::value_error("q: expected " + std::to_string(model_.dof()) + " values, got " +
                            std::to_string(q.size()));
    }
  }

  ChainModel model_;
  kinematics::ChainData data_;
  JointLimits limits_;
};

// "[a, b, c]" with %g: a limit vector as the repr of JointLimits shows it.
std::string FormatVector(const Eigen::VectorXd& values) {
  std::string text = "[";
  char number[32];
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    std::snprintf(number, sizeof number, "%g", values[i]);
    text += (i ? ", " : "") + std::string(number);
  }
  return text + "]";
}

// Every field, so that a missing limit (±inf) shows before a controller refuses it.
std::string LimitsRepr(const JointLimits& limits) {
  std::string text = "JointLimits(" + std::to_string(limits.size()) + " joints";
  const std::pair<const char*, const Eigen::VectorXd*> fields[] = {
      {"q_min", &limits.q_min},   {"q_max", &limits.q_max},      {"dq_min", &limits.dq_min},
      {"dq_max", &limits.dq_max}, {"ddq_min", &limits.ddq_min},  {"ddq_max", &limits.ddq_max},
      {"effort", &limits.effort}, {"jerk_max", &limits.jerk_max}};
  for (const auto& [name, values] : fields) {
    text += std::string(", ") + name + "=" + FormatVector(*values);
  }
  const std::string problem = kinematics::CheckLimits(limits, limits.size());
  return text + (problem.empty() ? ")" : "; not usable by a controller: " + problem + ")");
}

void BindLimits(py::module_& m) {
  py::class_<JointLimits>(m, "JointLimits",
                          "Per-joint limits, each an array of n: q [rad], dq [rad/s], ddq "
                          "[rad/s²], effort [N·m], jerk_max [rad/s³] (+inf: none)")
      .def(py::init<>())
      .def_readwrite("q_min", &JointLimits::q_min)
      .def_readwrite("q_max", &JointLimits::q_max)
      .def_readwrite("dq_min", &JointLimits::dq_min)
      .def_readwrite("dq_max", &JointLimits::dq_max)
      .def_readwrite("ddq_min", &JointLimits::ddq_min)
      .def_readwrite("ddq_max", &JointLimits::ddq_max)
      .def_readwrite("effort", &JointLimits::effort)
      .def_readwrite("jerk_max", &JointLimits::jerk_max)
      .def_property_readonly("size", &JointLimits::size)
      .def("__repr__", &LimitsRepr)
      .def(
          "check",
          [](const JointLimits& limits) { return kinematics::CheckLimits(limits, limits.size()); },
          "'' when a controller can use these limits, else the first problem");
}

void BindChain(py::module_& m) {
  py::class_<Chain>(m, "Chain", "A serial chain base → tip; frames and rows as in lc3sim (B: base)")
      .def_property_readonly("dof", [](const Chain& c) { return c.model().dof(); })
      .def_property_readonly("base_link", [](const Chain& c) { return c.model().base_link(); })
      .def_property_readonly("tip_link", [](const Chain& c) { return c.model().tip_link(); })
      .def_property_readonly("joint_names", &Chain::JointNames)
      .def_property_readonly(
          "limits", [](const Chain& c) { return JointLimits(c.limits()); },
          "the joint limits: the URDF's, with the limits file's accelerations "
          "for load_chain(); a copy")
      .def("__repr__",
           [](const Chain& c) {
             std::string joints;
             for (const std::string& name : c.JointNames()) {
               joints += (joints.empty() ? "" : ", ") + name;
             }
             return "Chain('" + c.model().base_link() + "' -> '" + c.model().tip_link() + "', " +
                    std::to_string(c.model().dof()) + " joints: " + joints + ")";
           })
      .def("fk", &Chain::Fk, py::arg("q"), "tip pose X_BT (4 × 4) at q (n) [rad]")
      .def("jacobian", &Chain::Jacobian, py::arg("q"),
           "geometric Jacobian of the tip in B (6 × n), rows [v; ω], at q (n) [rad]");
}

void BindRobot(py::module_& m) {
  py::class_<RobotModel, std::shared_ptr<RobotModel>>(m, "Robot", "A robot model from a URDF file")
      .def(py::init([](const std::string& path) {
             return std::make_shared<RobotModel>(urdf::LoadUrdf(path));
           }),
           py::arg("urdf_path"))
      .def_property_readonly("name", &RobotModel::name)
      .def_property_readonly("source", &RobotModel::source)
      .def_property_readonly("link_names",
                             [](const RobotModel& r) {
                               std::vector<std::string> names;
                               for (const auto& link : r.links()) names.push_back(link.name);
                               return names;
                             })
      .def_property_readonly("joint_names",
                             [](const RobotModel& r) {
                               std::vector<std::string> names;
                               for (const auto& joint : r.joints()) names.push_back(joint.name);
                               return names;
                             })
      .def(
          "chain",
          [](const RobotModel& r, const std::string& base, const std::string& tip) {
            ChainModel model = kinematics::MakeChain(r, base, tip);
            JointLimits limits = kinematics::LimitsFromChain(model);
            return Chain(std::move(model), std::move(limits));
          },
          py::arg("base_link"), py::arg("tip_link"),
          "the chain base_link → tip_link, with the URDF's limits (accelerations ±inf)");
}

}  // namespace

void BindKinematics(py::module_& m) {
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  BindLimits(m);
  BindChain(m);
  BindRobot(m);
  m.def(
      "load_chain",
      [](const std::string& robot, const std::string& base, const std::string& tip,
         const std::string& limits_file) {
        scenario::LoadedChain loaded = scenario::LoadChain(robot, base, tip, limits_file);
        for (const std::string& warning : loaded.warnings) {
          if (PyErr_WarnEx(PyExc_UserWarning, warning.c_str(), 1) != 0)
            throw py::error_already_set();
        }
        return Chain(std::move(loaded.chain), std::move(loaded.limits));
      },
      py::arg("robot"), py::arg("base_link"), py::arg("tip_link"), py::arg("limits_file") = "",
      "a chain of a built-in robot (ur10, baxter, panda) or a URDF path, with the limits of its "
      "limits.yaml, as scenarios use them (empty base_link: the URDF's root); limits_file: this "
      "file's limits instead, lc3sim's format or MoveIt's joint_limits.yaml, as a scenario's "
      "robots[i].limits_file (a joint the robot does not have: an error in lc3sim's format, a "
      "UserWarning in MoveIt's)");
  m.def("builtin_robots", &scenario::BuiltinRobots);
  m.def("robots_directory", &scenario::RobotsDirectory);
}

}  // namespace lc3sim::python
