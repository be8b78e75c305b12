#pragma once
/// \file
/// The one controller interface (docs/controllers.md): DLS and LC³ both implement
/// `StepStatus Step(const ControllerInput&, ControllerOutput&)`, which never throws, logs
/// or does I/O, and never allocates with the built-in simplex LP backend (the default; LC³
/// with lp_backend = kLpSolve allocates inside lp_solve's own solve).
/// Inputs and outputs are caller-owned and sized once.
///
/// Threads: a controller is not thread-safe (Step() updates its state and scratch), so
/// one thread at a time may use it; independent controllers on separate threads are fine
/// (they share no mutable state: two threads give the same commands, bit for bit, as a
/// serial run). DlsController is copyable and movable; Lc3Controller is movable but not
/// copyable (it owns its LP solvers): hold one per arm in a std::vector or a
/// std::unique_ptr.
///
/// Frames: B is the chain's base frame, the frame the paper's Eq. (16) writes the poses
/// in; E the end effector (tip), R the reference. The Jacobian, poses and twists are all
/// expressed in B.

#include <Eigen/Geometry>
#include <cstdint>
#include <string_view>

#include "lc3sim/control/pose_error.h"
#include "lc3sim/control/pseudo_inverse.h"
#include "lc3sim/kinematics/joint_limits.h"

namespace lc3sim::control {

using kinematics::JointLimits;

/// What happened in one control step.
enum class StepStatus {
  kOk,            ///< the command solves the controller's problem as specified
  kRecovered,     ///< robust LC³: the state was outside its envelope, or the jerk bound
                  ///< had to give way; recovery was used
  kInfeasible,    ///< paper LC³: the LP was infeasible; the command is zero (as the original)
  kSolverFailed,  ///< the LP solver failed (DLS: its command was not finite); a safe
                  ///< fallback command was used
  kInvalidInput,  ///< NaN/Inf in the measured state (a safe braking command was used), or
                  ///< an input or output of the wrong size (the output is left as it was)
};

/// "ok", "recovered", "infeasible", "solver_failed", "invalid_input".
const char* ToString(StepStatus status);

/// Measured state and task, given to Step(). Poses and twists in the chain's base frame B.
struct ControllerInput {
  /// Throws std::invalid_argument for dof < 0.
  explicit ControllerInput(int dof);

  Eigen::VectorXd q;   ///< measured joint positions q_a (n) [rad]
  Eigen::VectorXd dq;  ///< measured joint velocities q̇_a (n) [rad/s]
  Jacobian J;          ///< geometric Jacobian J_BE_B (6 × n), rows [v; ω], at q
  Eigen::Isometry3d X_BE = Eigen::Isometry3d::Identity();  ///< end-effector pose at q
  Eigen::Isometry3d X_BR = Eigen::Isometry3d::Identity();  ///< reference pose
  Vector6d V_BR_feedforward = Vector6d::Zero();  ///< reference twist Ẋ_ff in B [m/s; rad/s]
};

/// Result of Step().
struct ControllerOutput {
  /// Throws std::invalid_argument for dof < 0.
  explicit ControllerOutput(int dof);

  Eigen::VectorXd dq_command;               ///< commanded joint velocity q̇_u (n) [rad/s]
  Vector6d pose_error = Vector6d::Zero();   ///< e of Eq. (16) [m; rad]
  Vector6d V_reference = Vector6d::Zero();  ///< Ẋ_r = Ẋ_ff + K ∘ e [m/s; rad/s]
  double nullspace_gain = 0.0;              ///< k (LC³), or the fixed gain (DLS) [-]
  double task_scale = 1.0;                  ///< LC³ direction objective: s of Ẍ_u = s Ẍ_r [-]
  StepStatus status = StepStatus::kOk;
  double step_duration_us = 0.0;  ///< wall time of this Step() [µs] (not deterministic)
};

/// Per-controller counts since construction or Reset().
struct ControllerCounters {
  std::int64_t steps = 0;
  std::int64_t lp_solves = 0;      ///< LPs handed to the solver
  std::int64_t infeasible = 0;     ///< LPs the solver found infeasible
  std::int64_t recovered = 0;      ///< steps where robust recovery moved a violated joint
  std::int64_t solver_failed = 0;  ///< LPs the solver gave up on (DLS: non-finite commands)
  std::int64_t invalid_input = 0;  ///< steps with a non-finite measured state
  /// LC³ with the commanded velocity source: steps where some joint's measurement was
  /// more than the tolerance away from its previous command, so v followed the measurement
  std::int64_t velocity_fallbacks = 0;
  /// LC³ with the jerk limit: steps where some joint's jerk window did not meet its
  /// acceleration, velocity or position bounds and the jerk bound gave way (the step's
  /// status is kRecovered)
  std::int64_t jerk_relaxed = 0;
  /// LC³ with the direction objective: steps where a joint with no room the way the task
  /// needs it held the scale s near zero and the linear-first LP commanded instead
  std::int64_t direction_blocked = 0;
  /// Of those, the steps where the task went to the joints that are not blocked (they were
  /// fewer than the task's rows, or the linear-first LP on J⁺ could move no part): the
  /// linear-first LP then kept the position first and turned the tool with what was left
  /// (docs/controllers.md, "Where the joints left cannot carry the task")
  std::int64_t task_priority = 0;
};

/// The rows of the task [v; ω] a controller tracks (docs/controllers.md, "Task axes").
enum class TaskAxes {
  kPose,      ///< all six: the tip's position and orientation
  kPosition,  ///< the three linear rows: the tip's point; its orientation is left free
};

/// 6 for kPose, 3 for kPosition.
inline int TaskRows(TaskAxes axes) { return axes == TaskAxes::kPosition ? 3 : 6; }

/// "pose", "position".
const char* ToString(TaskAxes axes);

/// The longest control period Δt a controller takes [s] (a scenario's sim.dt, alike).
constexpr double kMaxDt = 0.1;

/// Parameters shared by every controller: the task and the pseudo-inverse.
struct TaskParameters {
  double dt = 1e-3;                          ///< control period Δt, in (0, kMaxDt] [s]
  Vector6d gains = Vector6d::Constant(1.0);  ///< K per axis of [v; ω] [1/s]
  PoseErrorKind pose_error = PoseErrorKind::kDualQuaternionLog;
  PseudoInverseMethod pseudo_inverse = PseudoInverseMethod::kLu;
  double damping = 0.05;             ///< λ of the LU pseudo-inverse [-]
  double singular_threshold = 0.05;  ///< s_ε of the SVD pseudo-inverse [-]
  TaskAxes axes = TaskAxes::kPose;   ///< the rows of [v; ω] tracked
};

/// A workspace controller for one chain.
class Controller {
 public:
  virtual ~Controller() = default;

  /// One control step: checks the sizes (kInvalidInput on a mismatch), times itself into
  /// output.step_duration_us and runs ComputeStep(). Never throws, logs or does I/O; never
  /// allocates with the simplex LP backend (lp_solve allocates in its solve). Not
  /// thread-safe: one Step() at a time per controller (see the file comment).
  StepStatus Step(const ControllerInput& input, ControllerOutput& output) noexcept;

  /// "dls" or "lc3".
  virtual std::string_view name() const = 0;
  /// "baseline" (DLS), "paper", "robust" or "custom" (LC³ with its options mixed).
  virtual std::string_view mode() const = 0;

  int dof() const { return static_cast<int>(limits_.q_min.size()); }
  const JointLimits& limits() const { return limits_; }
  const TaskParameters& task() const { return task_; }
  const ControllerCounters& counters() const { return counters_; }
  void ResetCounters() { counters_ = ControllerCounters{}; }

  /// The joint velocity the actuators are commanded to hold before the first Step(), e.g.
  /// a simulation's start velocity or the last command sent before this controller took
  /// over (n) [rad/s]. A controller that builds on its previous command (LC³ with the
  /// commanded or filtered velocity source) starts from it; others ignore it.
  virtual void SetCurrentCommand(const Eigen::VectorXd& dq_command) { (void)dq_command; }

 protected:
  // Copies and moves are the derived classes' to allow (no slicing through a Controller&).
  Controller(const Controller&) = default;
  Controller& operator=(const Controller&) = default;
  Controller(Controller&&) = default;
  Controller& operator=(Controller&&) = default;

  /// Throws std::invalid_argument for bad parameters (dt not in (0, kMaxDt], a gain
  /// negative or not finite, an enum value out of range: "unknown pose_error 7") or limits
  /// (kinematics::CheckLimits, naming the joint and the field).
  Controller(const TaskParameters& task, const JointLimits& limits);

  /// The controller's step, on inputs of the right size; sets output.status.
  virtual StepStatus ComputeStep(const ControllerInput& input,
                                 ControllerOutput& output) noexcept = 0;

  /// The task's Jacobian: J itself for TaskAxes::kPose; for kPosition J with its angular
  /// rows zeroed (a copy into a member sized at construction: no allocation), so that the
  /// pseudo-inverse, its nullspace and Ẍ_r see only the tracked rows.
  const Jacobian& TaskJacobian(const Jacobian& J);

  TaskParameters task_;
  JointLimits limits_;
  ControllerCounters counters_;

 private:
  Jacobian task_jacobian_;  ///< TaskJacobian()'s copy (6 × n); only its linear rows are written
};

/// Ẋ_r = Ẋ_ff + K ∘ e (docs/controllers.md, "Reference velocity"); writes e and Ẋ_r into `output`.
/// With TaskAxes::kPosition e is the split error (p_R − p_E and the rotation vector, whatever
/// `pose_error` says) and the angular rows of Ẋ_r are 0 (e stays whole, for the record).
void ComputeReferenceVelocity(const TaskParameters& task, const ControllerInput& input,
                              ControllerOutput& output);

/// Eq. (17), with q_a for the paper's "actual velocity" (docs/controllers.md, "Joint centring"):
/// (q̇_rn)ᵢ = ((q_c)ᵢ − (q_a)ᵢ) / ((q_max)ᵢ − (q_min)ᵢ), 0 for joints without a finite range.
void JointCentringVelocity(const JointLimits& limits, const Eigen::VectorXd& q,
                           Eigen::VectorXd& dq_rn);

/// True when q, q̇, J and both poses are finite.
bool IsFinite(const ControllerInput& input);

/// The command for a non-finite state: brake each joint with a finite velocity towards
/// zero as hard as the acceleration limits allow; zero for a non-finite joint velocity.
void BrakingCommand(const JointLimits& limits, double dt, const Eigen::VectorXd& dq,
                    Eigen::VectorXd& dq_command);

}  // namespace lc3sim::control
