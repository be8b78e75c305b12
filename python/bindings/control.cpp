// DLS and LC³ (docs/controllers.md) with every parameter, one step at a time.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings/bindings.h"
#include "lc3sim/control/dls.h"
#include "lc3sim/control/lc3.h"

namespace py = pybind11;

namespace lc3sim::python {
namespace {

using namespace control;

// "7" for a vector (n × 1 or 1 × n, as numpy's 1-D arrays and row vectors arrive),
// "r × c" otherwise.
std::string Shape(const Eigen::MatrixXd& a) {
  if (a.cols() == 1) return std::to_string(a.rows());
  return std::to_string(a.rows()) + " × " + std::to_string(a.cols());
}

bool IsVector(const Eigen::MatrixXd& a, Eigen::Index size) {
  return a.size() == size && (a.cols() == 1 || a.rows() == 1);
}

// A pose in the chain's base frame: a 4 × 4 homogeneous transform, last row [0 0 0 1].
void CheckPose(const Eigen::MatrixXd& X, const char* name) {
  const std::string prefix = std::string("step: ") + name + ": ";
  if (X.rows() != 4 || X.cols() != 4) {
    throw py::value_error(prefix + "expected a 4 × 4 homogeneous transform, got " + Shape(X));
  }
  if (X.row(3) != Eigen::RowVector4d(0.0, 0.0, 0.0, 1.0)) {
    throw py::value_error(prefix + "the last row of a homogeneous transform must be [0 0 0 1]");
  }
  // A rigid transform: its 3 × 3 block a rotation (RᵀR = I, det R = +1), to 1e-6 (a pose
  // through float32 passes). Non-finite entries are the step's invalid input, not this.
  const Eigen::Matrix3d R = X.topLeftCorner<3, 3>();
  if (!R.allFinite()) return;
  const double orthogonality =
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-6 || R.determinant() < 0.0) {
    throw py::value_error(prefix + "the 3 × 3 block is not a rotation (|RᵀR − I| up to " +
                          std::to_string(orthogonality) + ", det " +
                          std::to_string(R.determinant()) +
                          "): expected a rigid transform, e.g. chain.fk(q)");
  }
}

// A controller with its caller-owned input and output, sized once (as the runner does).
class SteppedController {
 public:
  explicit SteppedController(std::unique_ptr<Controller> controller)
      : controller_(std::move(controller)),
        input_(controller_->dof()),
        output_(controller_->dof()) {}

  // One Step() on q, q̇ (n), J (6 × n) and the poses X_BE, X_BR (4 × 4) in the chain's
  // base frame, V_ff (6) [m/s; rad/s]; returns q̇_u (n) [rad/s] and the status name. The
  // arrays arrive at any shape, so that a wrong one is a ValueError naming the argument
  // instead of pybind11's list of signatures.
  std::pair<Eigen::VectorXd, std::string> Step(const Eigen::MatrixXd& q, const Eigen::MatrixXd& dq,
                                               const Eigen::MatrixXd& J,
                                               const Eigen::MatrixXd& X_BE,
                                               const Eigen::MatrixXd& X_BR,
                                               const Eigen::MatrixXd& V_ff) {
    const int n = controller_->dof();
    if (!IsVector(q, n) || !IsVector(dq, n) || J.rows() != 6 || J.cols() != n) {
      throw py::value_error("step: expected q and dq of " + std::to_string(n) +
                            " values and J of 6 × " + std::to_string(n) + ", got " + Shape(q) +
                            ", " + Shape(dq) + " and " + Shape(J));
    }
    CheckPose(X_BE, "X_BE");
    CheckPose(X_BR, "X_BR");
    if (!IsVector(V_ff, 6)) {
      throw py::value_error("step: V_ff: expected 6 values, got " + Shape(V_ff));
    }
    input_.q = q.reshaped();
    input_.dq = dq.reshaped();
    input_.J = J;
    input_.X_BE.matrix() = X_BE;
    input_.X_BR.matrix() = X_BR;
    input_.V_BR_feedforward = V_ff.reshaped();
    const StepStatus status = controller_->Step(input_, output_);
    return {output_.dq_command, ToString(status)};
  }

  Controller& controller() { return *controller_; }
  const ControllerOutput& output() const { return output_; }

 private:
  std::unique_ptr<Controller> controller_;
  ControllerInput input_;
  ControllerOutput output_;
};

py::dict Counters(const ControllerCounters& c) {
  py::dict d;
  d["steps"] = c.steps;
  d["lp_solves"] = c.lp_solves;
  d["infeasible"] = c.infeasible;
  d["recovered"] = c.recovered;
  d["solver_failed"] = c.solver_failed;
  d["invalid_input"] = c.invalid_input;
  d["velocity_fallbacks"] = c.velocity_fallbacks;
  d["jerk_relaxed"] = c.jerk_relaxed;
  d["direction_blocked"] = c.direction_blocked;
  d["task_priority"] = c.task_priority;
  return d;
}

// An enum member of a parameter struct as its scenario-file name.
template <typename Struct, typename Enum>
void EnumProperty(py::class_<Struct>& c, const char* name, Enum Struct::*member,
                  std::vector<Enum> values) {
  c.def_property(
      name, [member](const Struct& s) { return std::string(ToString(s.*member)); },
      [member, name, values = std::move(values)](Struct& s, const std::string& text) {
        s.*member = ParseEnum(text, name, values);
      });
}

void BindTask(py::module_& m) {
  py::class_<TaskParameters> task(m, "TaskParameters", "The task and the pseudo-inverse");
  task.def(py::init<>())
      .def_readwrite("dt", &TaskParameters::dt, "control period Δt [s]")
      .def_readwrite("gains", &TaskParameters::gains, "K per axis of [v; ω] (6) [1/s]")
      .def_readwrite("damping", &TaskParameters::damping, "λ of the LU pseudo-inverse [-]")
      .def_readwrite("singular_threshold", &TaskParameters::singular_threshold,
                     "s_ε of the SVD pseudo-inverse and the exact projector [-]");
  EnumProperty(task, "pose_error", &TaskParameters::pose_error,
               {PoseErrorKind::kDualQuaternionLog, PoseErrorKind::kSplit});
  EnumProperty(task, "pseudo_inverse", &TaskParameters::pseudo_inverse,
               {PseudoInverseMethod::kLu, PseudoInverseMethod::kSvd});
  EnumProperty(task, "axes", &TaskParameters::axes, {TaskAxes::kPose, TaskAxes::kPosition});
}

void BindParameters(py::module_& m) {
  py::class_<DlsParameters> dls(m, "DlsParameters", "DLS: q̇_u = J⁺Ẋ_r + g N q̇_rn");
  dls.def(py::init<>())
      .def_readwrite("task", &DlsParameters::task)
      .def_readwrite("nullspace_gain", &DlsParameters::nullspace_gain, "g [-]");
  EnumProperty(dls, "nullspace", &DlsParameters::nullspace,
               {NullspaceProjector::kDamped, NullspaceProjector::kExact});

  py::class_<Lc3Parameters> lc3(m, "Lc3Parameters", "LC³; paper() or robust(), then adjust");
  lc3.def(py::init<>())
      .def_static("paper", &Lc3Parameters::Paper)
      .def_static("robust", &Lc3Parameters::Robust)
      .def_readwrite("task", &Lc3Parameters::task)
      .def_readwrite("nullspace_weight", &Lc3Parameters::nullspace_weight, "C_u [-]")
      .def_readwrite("k_max", &Lc3Parameters::k_max, "upper bound of k [-]")
      .def_readwrite("recovery", &Lc3Parameters::recovery)
      .def_readwrite("viability", &Lc3Parameters::viability)
      .def_readwrite("velocity_tolerance", &Lc3Parameters::velocity_tolerance, "[rad/s]")
      .def_readwrite("velocity_filter_gain", &Lc3Parameters::velocity_filter_gain, "α [-]")
      .def_readwrite("jerk_limit", &Lc3Parameters::jerk_limit,
                     "bound the command's jerk by the limits' jerk_max (needs recovery)");
  EnumProperty(lc3, "objective", &Lc3Parameters::objective,
               {Lc3Objective::kBox, Lc3Objective::kDirection, Lc3Objective::kAligned,
                Lc3Objective::kLinearFirst});
  EnumProperty(lc3, "nullspace", &Lc3Parameters::nullspace,
               {NullspaceProjector::kDamped, NullspaceProjector::kExact});
  EnumProperty(lc3, "velocity_source", &Lc3Parameters::velocity_source,
               {VelocitySource::kMeasured, VelocitySource::kCommanded, VelocitySource::kFiltered});
  lc3.def_property(
      "lp_backend",
      [](const Lc3Parameters& p) {
        return p.lp_backend == LpBackend::kSimplex ? "simplex" : "lpsolve";
      },
      [](Lc3Parameters& p, const std::string& text) {
        if (text != "simplex" && text != "lpsolve")
          throw py::value_error("lp_backend: expected one of simplex, lpsolve, got '" + text + "'");
        p.lp_backend = text == "simplex" ? LpBackend::kSimplex : LpBackend::kLpSolve;
      });
}

void BindController(py::module_& m) {
  py::class_<SteppedController>(m, "Controller", "A controller; see DlsController, Lc3Controller")
      .def(py::init([](const DlsParameters& p, const JointLimits& limits) {
             return SteppedController(std::make_unique<DlsController>(p, limits));
           }),
           py::arg("parameters"), py::arg("limits"))
      .def(py::init([](const Lc3Parameters& p, const JointLimits& limits) {
             return SteppedController(std::make_unique<Lc3Controller>(p, limits));
           }),
           py::arg("parameters"), py::arg("limits"))
      .def("step", &SteppedController::Step, py::arg("q"), py::arg("dq"), py::arg("J"),
           py::arg("X_BE"), py::arg("X_BR"), py::arg("V_ff") = Eigen::MatrixXd::Zero(6, 1).eval())
      .def("set_current_command",
           [](SteppedController& s, const Eigen::VectorXd& dq) {
             if (dq.size() != s.controller().dof()) {
               throw py::value_error("set_current_command: dq: expected " +
                                     std::to_string(s.controller().dof()) + " values, got " +
                                     std::to_string(dq.size()));
             }
             s.controller().SetCurrentCommand(dq);
           })
      .def_property_readonly(
          "name", [](SteppedController& s) { return std::string(s.controller().name()); })
      .def_property_readonly(
          "mode", [](SteppedController& s) { return std::string(s.controller().mode()); })
      .def_property_readonly("dof", [](SteppedController& s) { return s.controller().dof(); })
      .def_property_readonly(
          "counters", [](SteppedController& s) { return Counters(s.controller().counters()); })
      .def_property_readonly("pose_error",
                             [](const SteppedController& s) { return s.output().pose_error; })
      .def_property_readonly("reference_velocity",
                             [](const SteppedController& s) { return s.output().V_reference; })
      .def_property_readonly("nullspace_gain",
                             [](const SteppedController& s) { return s.output().nullspace_gain; })
      .def_property_readonly("task_scale",
                             [](const SteppedController& s) { return s.output().task_scale; })
      .def_property_readonly("step_duration_us", [](const SteppedController& s) {
        return s.output().step_duration_us;
      });
}

}  // namespace

void BindControl(py::module_& m) {
  BindTask(m);
  BindParameters(m);
  BindController(m);
}

}  // namespace lc3sim::python
