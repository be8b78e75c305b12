#pragma once
/// \file
/// LC³, the linearly-constrained Cartesian controller (the paper's §II; the errata and the
/// robust extensions are derived in docs/controllers.md).
///
/// Each step, with J⁺ the damped pseudo-inverse, N the nullspace projector and v the
/// velocity the step builds on (q̇_a in the paper, see VelocitySource):
///
///     Ẍ_r   = (Ẋ_r − J v) / Δt                         (§II-A, sign corrected)
///     Δq̇_rn = q̇_rn − v                                 (§II-B, q̇_rn of Eq. 17)
///     M     = diag(sign(Ẍ_r)), sign(0) = +1             (§II-C)
///     X̃_r = M Ẍ_r,  J̃⁺ = J⁺ M                          (§II-C)
///
///     maximise   X̃_r · X̃_u + C_u k                       (Eq. 13)
///     subject to c_min ≤ J̃⁺Δt X̃_u + (N Δq̇_rn) k ≤ c_max (Eqs. 10–12, 14)
///                0 ≤ X̃_u ≤ X̃_r,  0 ≤ k ≤ k_max          (§II-D)
///
///     q̇_u = v + J⁺ Δt Ẍ_u + k N Δq̇_rn,  Ẍ_u = M X̃_u    (Eqs. 3, 4, 15)
///
/// c_min/c_max take the tightest of the acceleration (6), velocity (7) and one-step
/// position (9) bounds on Δq̇_u per joint. Mode kPaper is exactly that, with v = q̇_a and
/// N = I − J⁺J; when the LP is infeasible it commands q̇_u = 0, as the original does.
///
/// Mode kRobust switches on five extensions, each also settable alone:
///  - recovery: when a joint's bounds cannot contain Δq̇ = 0 (the state is outside its
///    velocity or position envelope), that joint's Δq̇ is fixed to the acceleration
///    limit that moves it back fastest, d₀; the LP then optimises over the rest, with
///    rows c_min − d₀ ≤ A x ≤ c_max − d₀, so x = 0 is always feasible.
///  - viability: the next velocity v + Δq̇ must let the joint stop before its limit
///    under the acceleration limit a (discrete form of Del Prete, RA-L 2018):
///    q_a + vΔt + v²/(2a) ≤ q_max, i.e. v ≤ −aΔt + √(a²Δt² + 2a(q_max − q_a)),
///    and the mirror image at q_min; beyond a limit, v ≤ −√(2a(q_a − q_max)).
///  - direction objective: Ẍ_u = s Ẍ_r with 0 ≤ s ≤ 1, maximise s‖Ẍ_r‖² + C_u k, so the
///    commanded workspace acceleration keeps the direction of the desired one. (Also
///    selectable: the paper's `box`; `aligned`, the box in a task frame along the
///    reference velocity; and `linear_first`, one scale each for Ẍ_r's linear part along
///    the reference velocity, its linear part across it and its angular part, the linear
///    ones rewarded first (SplitForLinearFirst()): straighter paths from fast starts,
///    at a larger LP; docs/controllers.md.)
///  - exact nullspace: N = I − J⁺_ε J (NullspaceProjector::kExact), so that the
///    joint-centring column cannot move the task and the loop settles on its target.
///  - commanded velocity source: v is the previous command (VelocitySource::kCommanded),
///    so measurement noise is not fed back and a one-step delay does not halve the
///    acceleration.
///
/// An optional jerk limit (`jerk_limit`, needs recovery) bounds the command's second
/// difference by JointLimits::jerk_max: |δ[k] − δ[k−1]| ≤ j_max Δt² per joint, with
/// δ[k] = q̇_u[k] − q̇_u[k−1]. The step then builds on the zero-jerk prediction
/// v + d₀ + h (d₀: the admissible change nearest zero; h: the velocity the joint gains while
/// its acceleration ramps down), the task's velocity error is removed over the ramp time
/// T = max(Δt, max_i q̈_max,i / j_max,i) instead of one step, velocity and position bounds
/// are approached with the lag a jerk-limited joint needs, and where the jerk window and
/// the other bounds do not meet, the jerk bound yields (counted in
/// ControllerCounters::jerk_relaxed; docs/controllers.md, "Jerk limit").

#include <memory>

#include "lc3sim/control/controller.h"
#include "lc3sim/control/lp.h"

namespace lc3sim::control {

/// kPaper: the paper as written (errata fixed). kRobust: every extension on.
enum class Lc3Mode { kPaper, kRobust };
/// kBox: per-axis box 0 ≤ X̃_u ≤ X̃_r in world axes (paper). kDirection: Ẍ_u = s Ẍ_r.
/// kAligned: the per-axis box in the task frame of AlignedTaskFrame(): one axis along the
/// reference velocity, two lateral axes at ±45° to the lateral demand, the three angular
/// axes (docs/controllers.md, "Aligned objective"). kLinearFirst: one scale each for the parts
/// of SplitForLinearFirst(), linear first (docs/controllers.md, "Linear-first objective").
enum class Lc3Objective { kBox, kDirection, kAligned, kLinearFirst };

/// The joint velocity v a step builds on: Ẍ_r = (Ẋ_r − J v)/Δt, the bounds of Eqs. (6),
/// (7), (9) and viability are on q̇_u − v, and q̇_u = v + Δq̇_u (docs/controllers.md,
/// "Velocity source").
enum class VelocitySource {
  /// v = q̇_a, the measurement (the paper's Eq. 4): measurement noise is fed back.
  kMeasured,
  /// v = the previous command, kept within `velocity_tolerance` of the measurement:
  /// vᵢ = q̇_aᵢ + clamp(q̇_uᵢ[k−1] − q̇_aᵢ, −tol, tol). The acceleration bound then holds
  /// for the command sequence the actuator sees (as ros2_control's joint limiters do);
  /// the clamp is the guard for a joint that does not follow (blocked, saturated), and
  /// every step where it acts is counted.
  kCommanded,
  /// An alpha filter whose prediction is the actuator model (a joint reaches its command
  /// within a step): v = q̇_u[k−1] + α (q̇_a − q̇_u[k−1]), α = `velocity_filter_gain`.
  /// α = 1 is kMeasured; smaller α passes α of the noise and corrects a joint that does
  /// not follow geometrically, by the factor (1 − α) per step.
  kFiltered,
};

const char* ToString(Lc3Mode mode);
const char* ToString(Lc3Objective objective);
/// "measured", "commanded" or "filtered".
const char* ToString(VelocitySource source);

/// LC³ parameters. Use Paper() or Robust() and adjust.
struct Lc3Parameters {
  TaskParameters task;
  double nullspace_weight = 1.0;                ///< C_u ≥ 0, objective weight of k [-]
  double k_max = 1.0;                           ///< upper bound of the nullspace gain k [-]
  bool recovery = false;                        ///< always feasible
  bool viability = false;                       ///< viable position limits
  Lc3Objective objective = Lc3Objective::kBox;  ///< direction preserving objective
  /// N of the nullspace column: kDamped (paper) or kExact (robust).
  NullspaceProjector nullspace = NullspaceProjector::kDamped;
  VelocitySource velocity_source = VelocitySource::kMeasured;
  /// kCommanded: largest trusted |previous command − measurement| per joint [rad/s]; set
  /// it above the velocity noise (≥ 5σ; the default covers σ up to 0.05 rad/s). > 0.
  double velocity_tolerance = 0.25;
  /// kFiltered: α in (0, 1] [-].
  double velocity_filter_gain = 0.1;
  /// The LP solver; kLpSolve needs lc3sim::lpsolve registered (lc3sim/lpsolve/lpsolve.h).
  LpBackend lp_backend = LpBackend::kSimplex;
  /// Bound the command's jerk by JointLimits::jerk_max (joints at +inf are not bound);
  /// needs `recovery`. Off in both modes; like the LP backend it does not change the mode.
  bool jerk_limit = false;

  /// The paper's controller: no extensions; solved with the project's simplex like every
  /// mode (the original used lp_solve: set lp_backend = LpBackend::kLpSolve for it).
  static Lc3Parameters Paper();
  /// Every extension on, solved with the project's simplex (lp_solve on request).
  static Lc3Parameters Robust();
  /// kPaper or kRobust when the switches match one of them.
  bool Is(Lc3Mode mode) const;
};

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// The task frame R of the aligned objective, orthonormal (6 × 6, columns = axes): column 0
/// the direction of the reference velocity's linear part, columns 1–2 the lateral plane at
/// ±45° to the lateral part of `acceleration_reference` (any orthonormal pair when that is
/// zero), columns 3–5 the world's angular axes. The identity (the paper's box) when the
/// reference velocity has no linear part (docs/controllers.md, "Aligned objective").
Matrix6d AlignedTaskFrame(const Vector6d& reference_velocity,
                          const Vector6d& acceleration_reference);

/// The three parts of Ẍ_r the linear-first objective scales on their own; they sum to Ẍ_r.
struct LinearFirstDemand {
  Vector6d along;    ///< linear part along the reference velocity's linear part [m/s²]
  Vector6d lateral;  ///< linear part across it [m/s²]
  Vector6d angular;  ///< angular part [rad/s²]
};

/// Splits `acceleration_reference` (Ẍ_r) by the direction of `reference_velocity`'s
/// linear part; with no linear reference velocity the whole linear part counts as along.
LinearFirstDemand SplitForLinearFirst(const Vector6d& reference_velocity,
                                      const Vector6d& acceleration_reference);

/// The LC³ controller. The LP is built once here; Step() only updates it. Movable (its LP
/// solvers live on the heap, behind unique_ptrs, and nothing points into the controller),
/// not copyable; a moved-from controller may only be destroyed or assigned to.
class Lc3Controller final : public Controller {
 public:
  /// Throws std::invalid_argument for bad parameters or limits (CheckLimits()).
  Lc3Controller(const Lc3Parameters& parameters, const JointLimits& limits);
  ~Lc3Controller() override;
  Lc3Controller(Lc3Controller&&) = default;
  Lc3Controller& operator=(Lc3Controller&&) = default;

  std::string_view name() const override { return "lc3"; }
  std::string_view mode() const override;
  const Lc3Parameters& parameters() const { return parameters_; }

  /// The per-joint bounds on Δq̇_u of the last step: c_min/c_max of Eqs. (10)–(11)
  /// (with the viability bound when enabled), before recovery. (n) [rad/s]
  const Eigen::VectorXd& last_lower_bound() const { return c_min_; }
  const Eigen::VectorXd& last_upper_bound() const { return c_max_; }
  /// Recovery offset d₀ of the last step (zero when no joint needed recovery; with the
  /// jerk limit, the zero-jerk change clamped into the bounds). (n) [rad/s]
  const Eigen::VectorXd& last_recovery_offset() const { return recovery_offset_; }
  /// True when the jerk limit binds at least one joint of this controller.
  bool jerk_limited() const { return jerk_limited_; }
  /// The LP of the last step, for independent checks: A (n × cols), c, row bounds, x bounds.
  /// On a step the direction objective found blocked (counters().direction_blocked), the
  /// linear-first LP was solved instead and these hold the direction LP, built but unsolved.
  const Eigen::MatrixXd& last_lp_matrix() const { return lp_matrix_; }
  const Eigen::VectorXd& last_lp_objective() const { return lp_objective_; }
  const Eigen::VectorXd& last_lp_row_lower() const { return lp_row_lower_; }
  const Eigen::VectorXd& last_lp_row_upper() const { return lp_row_upper_; }
  const Eigen::VectorXd& last_lp_x_upper() const { return lp_x_upper_; }
  const Eigen::VectorXd& last_lp_solution() const { return lp_solution_; }
  double last_lp_optimum() const { return lp_optimum_; }
  /// The velocity v the last step built on (see VelocitySource). (n) [rad/s]
  const Eigen::VectorXd& last_velocity() const { return velocity_; }

  /// The first step builds on `dq_command` instead of the measurement (n) [rad/s].
  void SetCurrentCommand(const Eigen::VectorXd& dq_command) override;

  /// Forgets the previous command (the next step starts from the measurement, as the
  /// first one does unless SetCurrentCommand() is called), the LP solvers' warm start
  /// (LpSolver::Reset()), the counters and the last_*() values (zero, as before a first
  /// step): the steps that follow give, bit for bit, the
  /// commands of a controller constructed afresh with the same parameters and limits.
  /// Never allocates with the simplex backend (lp_solve's model is made anew).
  void Reset();

 private:
  StepStatus ComputeStep(const ControllerInput& input, ControllerOutput& output) noexcept override;
  StepStatus ComputeCommand(const ControllerInput& input, ControllerOutput& output);
  /// Sizes the blocked-step fallback's LP and the task-priority buffers (direction
  /// objective with recovery).
  void SizeFallbackLp(LpBackend backend, int n);
  void ComputeVelocity(const ControllerInput& input);
  void ComputeJointBounds(const ControllerInput& input);
  /// Narrows the position bounds [lo, hi] on Δq̇ of `joint` at q [rad] to viability.
  void ApplyViability(int joint, double q, double& lo, double& hi) const;
  struct VelocityRange {
    double lo, hi;  ///< [rad/s]
  };
  /// The next commands of `joint` within its jerk limit [rad/s].
  VelocityRange JerkWindow(int joint) const;
  /// Narrows [lo, hi] to the jerk window, or gives the window up when they do not meet;
  /// narrows the joint's free bounds (the acceleration box) to the window likewise.
  void ApplyJerkLimit(int joint, double& lo, double& hi);
  bool JerkBinds(int joint) const;
  const Eigen::VectorXd& BaseVelocity();
  void BuildLp(const Vector6d& reference_velocity);
  /// Eq. (13)'s box on the columns of `pinv` (J⁺ in some frame) for `reference` (Ẍ_r in it).
  void BuildBoxColumns(const Eigen::MatrixXd& pinv, const Vector6d& reference);
  /// The linear-first objective's columns [s_a; s_l; s_w; k], rewards and bounds
  /// (docs/controllers.md, "Linear-first objective").
  /// `linear_map` and `angular_map` (n × 3 each) take the linear and the angular parts to
  /// Δq̇: J⁺'s left and right columns, or the maps of PriorityPseudoInverse.
  using PartMap = Eigen::Ref<const Eigen::MatrixXd>;
  void BuildLinearFirstColumns(const PartMap& linear_map, const PartMap& angular_map,
                               const Vector6d& reference_velocity, Eigen::MatrixXd& matrix,
                               Eigen::VectorXd& objective, Eigen::VectorXd& x_upper) const;
  /// Builds and solves the fallback LP of a blocked direction step: linear-first on J⁺; on
  /// the task-priority maps instead where the joints that are not blocked are fewer than
  /// the task's rows, or where J⁺'s LP holds every part (FallbackHeldInEveryPart()).
  /// False where the solver failed.
  bool SolveBlockedStepLp(const Jacobian& J, const Vector6d& reference_velocity);
  bool SolveFallbackLp();
  /// Each part with a demand held below kBlockedFraction of its scale's bound.
  bool FallbackHeldInEveryPart() const;
  /// Outside recovery, the direction objective's scale is held below kBlockedFraction of
  /// what the acceleration limits (and the jerk window) alone would allow: a joint has no
  /// room the way the task needs it. On a blocked step, marks those joints in blocked_.
  bool DirectionBlocked();
  /// The LP a step solved: the objective's own, or the linear-first one of a blocked
  /// direction step; Δq̇_u = d₀ + matrix · solution.
  struct SolvedLp {
    Lc3Objective objective = Lc3Objective::kDirection;
    const Eigen::MatrixXd* matrix = nullptr;
    const Eigen::VectorXd* solution = nullptr;
  };
  /// Solves this step's LP: the objective's own or, on a blocked direction step, the
  /// linear-first LP on the same rows instead (the objective's own where that one fails).
  /// Counts every LP handed to a solver.
  LpStatus SolveStepLp(const Jacobian& J, const Vector6d& reference_velocity, SolvedLp* solved);
  /// ControllerOutput::task_scale and nullspace_gain from the solution of the LP solved.
  void ReportLpSolution(const SolvedLp& solved, ControllerOutput& output) const;

  Lc3Parameters parameters_;
  DampedPseudoInverse pseudo_inverse_;
  std::unique_ptr<LpSolver> solver_;
  // Per-step scratch, sized once.
  Vector6d acceleration_reference_;   // Ẍ_r
  Vector6d sign_;                     // diagonal of M
  Eigen::MatrixXd pinv_in_frame_;     // J⁺R (n × 6)
  Eigen::VectorXd velocity_;          // v
  Eigen::VectorXd previous_command_;  // q̇_u of the last step
  Eigen::VectorXd previous_change_;   // q̇_u[k−1] − q̇_u[k−2] (0 before a second command)
  bool has_previous_command_ = false;
  bool jerk_limited_ = false;      // jerk_limit on and some jerk_max finite
  double horizon_ratio_ = 1.0;     // Δt / task_horizon_: the share of an error removed per step
  double task_horizon_ = 0.0;      // [s] Ẍ_r's horizon: Δt, or JerkHorizon() when jerk-limited
  double nullspace_reward_ = 0.0;  // C_u (Δt/T)², the objective weight of k
  double linear_first_scale_max_ = 1.0;  // min(1, T/T_s): the linear-first bound on each scale
  bool state_recovery_ = false;          // this step: a joint's bounds excluded Δq̇ = 0
  bool jerk_relaxed_ = false;            // this step: a joint's jerk window was given up
  Eigen::VectorXd base_velocity_;        // v + d₀ + h (jerk limit)
  Eigen::VectorXd dq_rn_;                // Eq. (17)
  Eigen::VectorXd nullspace_step_;       // N Δq̇_rn
  Eigen::VectorXd c_min_, c_max_;        // Eqs. (10)–(11)
  Eigen::VectorXd free_min_, free_max_;  // Δq̇ the acceleration box (∩ jerk window) allows
  Eigen::VectorXd recovery_offset_;      // d₀
  Eigen::VectorXd delta_dq_;             // Δq̇_u
  Eigen::MatrixXd lp_matrix_;
  Eigen::VectorXd lp_objective_, lp_row_lower_, lp_row_upper_, lp_x_upper_, lp_solution_;
  double lp_optimum_ = 0.0;
  // ApplyViability()'s shortcut: from these rooms to q_max / q_min on, the viability bound
  // cannot bind before the velocity limit (ViabilityFreeRoom(); constants of the limits)
  Eigen::VectorXd viability_free_room_hi_, viability_free_room_lo_;
  // The linear-first LP a blocked direction step falls back on (direction objective with
  // recovery only; docs/controllers.md, "Direction objective").
  std::unique_ptr<LpSolver> fallback_solver_;
  Eigen::MatrixXd fallback_matrix_;
  Eigen::VectorXd fallback_objective_, fallback_x_upper_, fallback_solution_;
  Eigen::Array<bool, Eigen::Dynamic, 1> blocked_;  // the joints each holding s < 5 % s_free
  // the fallback's maps on the joints that are not blocked (SolveBlockedStepLp())
  std::unique_ptr<PriorityPseudoInverse> priority_pseudo_inverse_;
};

}  // namespace lc3sim::control
