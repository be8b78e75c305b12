#include "lc3sim/control/lc3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "lc3sim/common/decimal.h"
#include "parameter_checks.h"

namespace lc3sim::control {
namespace {

constexpr int kBoxColumns = 7;          // [X̃_u (6); k]
constexpr int kDirectionColumns = 2;    // [s; k]
constexpr int kLinearFirstColumns = 4;  // [s_a; s_l; s_w; k]
// Linear-first objective (docs/controllers.md, "Linear-first objective"): the linear scales'
// rewards are ‖Ẍ‖² times this, so the LP never gives up linear progress for angular progress …
constexpr double kLinearFirstWeight = 1e4;
// … and no part of the velocity error is removed in less than this [s]: each scale is at
// most min(1, T/T_s), T the demand's own horizon (Δt, or the jerk horizon).
constexpr double kLinearFirstHorizon = 0.01;
// The direction objective counts as blocked when the rows hold its scale s below this
// fraction of what the acceleration limits alone allow (Lc3Controller::DirectionBlocked()).
constexpr double kBlockedFraction = 0.05;
constexpr double kHalfSqrt2 = 0.70710678118654752440;  // cos 45°
// A lateral demand below this fraction of the whole is rounding noise (AlignedTaskFrame).
constexpr double kLateralNoise = 1e-12;
// Halvings of the jerk window in JerkViableVelocity(): 2⁻²⁴ of a window 2 j_max Δt² wide.
constexpr int kViabilityBisections = 24;
// K T of a jerk-limited task loop: ζ = 1/(2√(K T)) = 1/√2 (Lc3Controller's constructor).
constexpr double kJerkGainHorizonProduct = 0.5;

// Largest next velocity v from which a joint at distance `room` ≥ 0 below its limit can
// still stop before it braking at `decel` > 0 after one step Δt (discrete viability:
// room ≥ v·Δt + v²/(2a)); past the limit (room < 0), the return velocity −√(2a|room|) of
// the same braking curve.
double ViableVelocity(double room, double decel, double dt) {
  if (room >= 0.0) {
    const double a_delay = decel * dt;
    return -a_delay + std::sqrt(a_delay * a_delay + 2.0 * decel * room);
  }
  return -std::sqrt(2.0 * decel * -room);
}

// The room from which ViableVelocity(room, decel, dt) is certainly ≥ speed_limit (> 0): from
// there on the joint is far enough from its limit that viability cannot bind before the
// velocity limit does. √(a²Δt² + 2a·room) ≥ W ⇔ room ≥ (W² − a²Δt²) / (2a), with
// W = speed_limit + aΔt, and a 1 % margin on W² so that rounding cannot tip the comparison
// (within the margin viability does not bind either, so both sides of it give the same
// bounds). +∞ (never certain) without a positive deceleration and reach. A constant of the
// joint's limits and Δt, computed once (Lc3Controller's constructor).
double ViabilityFreeRoom(double decel, double dt, double speed_limit) {
  constexpr double kMargin = 1.01;
  const double a_delay = decel * dt;
  const double reach = speed_limit + a_delay;
  if (!(decel > 0.0 && reach > 0.0 && std::isfinite(reach))) {
    return std::numeric_limits<double>::infinity();
  }
  return std::max(0.0, (kMargin * reach * reach - a_delay * a_delay) / (2.0 * decel));
}

// A joint's motion under constant jerk: position x [rad], velocity v, acceleration a.
struct JerkState {
  double x, v, a;
  JerkState After(double jerk, double t) const {
    return {x + t * (v + t * (0.5 * a + t * jerk / 6.0)), v + t * (a + 0.5 * jerk * t),
            a + jerk * t};
  }
};

// How far [rad] a joint moving towards its limit at v [rad/s] with acceleration a [rad/s²]
// still travels when it brakes to rest at once within jerk j and deceleration A: jerk −j
// until its deceleration peaks at a_p = min(A, √(jv + a²/2)), −a_p for as long as needed,
// then jerk +j back to zero acceleration as the velocity reaches zero (the time-optimal
// stop; a joint that stopped with −A still to ramp out would gain A²/(2j) of velocity away
// from the limit and swing back and forth between its limits). A joint already braking
// harder than that (a < −a_p) only eases off: jerk +j until it stops. 0 when it never
// moves towards the limit (docs/controllers.md, "Jerk limit").
double JerkLimitedStoppingDistance(double v, double a, double decel, double jerk) {
  const double peak_squared = jerk * v + 0.5 * a * a;
  if (v + std::max(a, 0.0) * a / (2.0 * jerk) <= 0.0 || peak_squared <= 0.0) return 0.0;
  const double peak = std::min(decel, std::sqrt(peak_squared));
  JerkState state{0.0, v, a};
  if (a < -peak) {  // ease off: v + at + jt²/2 = 0 at its first root
    const double stop = (-a - std::sqrt(std::max(0.0, a * a - 2.0 * jerk * v))) / jerk;
    return std::max(0.0, state.After(jerk, stop).x);
  }
  state = state.After(-jerk, (a + peak) / jerk);
  const double ramp_out = peak / jerk;  // −a_p → 0 loses a_p²/(2j) of velocity
  const double hold = std::max(0.0, (state.v - 0.5 * peak * ramp_out) / peak);
  state = state.After(0.0, hold);
  return std::max(0.0, state.After(jerk, ramp_out).x);
}

// Viability of a jerk-limited joint, room [rad] ≥ 0 below its limit: the largest next
// velocity v' in its jerk window [lo, hi] from which it can still stop with its jerk and
// acceleration limits, with a' = (v' − v_prev)/Δt and two steps of travel before the
// braking starts (this one, and one for the discretisation). Where even the window's
// hardest braking lo cannot (a fast start, or rounding on the braking curve), lo: the
// joint brakes at its jerk limit, unless `fallback` (the acceleration-only viability) is
// lower still and the jerk bound gives way (ApplyJerkLimit()). Bisection: the excursion
// grows with v'.
double JerkViableVelocity(double room, double previous, double lo, double hi, double decel,
                          double jerk, double dt, double fallback) {
  const auto excess = [&](double next) {
    const double travel = next * dt + std::max(next, 0.0) * dt;
    return JerkLimitedStoppingDistance(next, (next - previous) / dt, decel, jerk) - (room - travel);
  };
  if (excess(hi) <= 0.0) return std::max(hi, fallback);
  if (excess(lo) > 0.0) return std::min(lo, fallback);  // brake as hard as the jerk allows
  for (int iteration = 0; iteration < kViabilityBisections; ++iteration) {
    const double middle = 0.5 * (lo + hi);
    (excess(middle) <= 0.0 ? lo : hi) = middle;
  }
  return lo;
}

// A bound b on the next velocity v' = v_prev + x of a jerk-limited joint: v' must leave
// room to ramp its acceleration a' = x/Δt down to zero before b, which gains a'²/(2j)
// (plus a'Δt for the ramp's discrete steps): v_prev + 2x + x²/(2jΔt²) ≤ b, so
// x ≤ jΔt² (√(4 + 2(b − v_prev)/(jΔt²)) − 2). It binds only a joint accelerating towards b
// (braking away from it is never held back); a joint already beyond b keeps b (recovery
// moves it back). `jerk_step` = jΔt² [rad/s].
double JerkLimitedUpperBound(double bound, double previous, double jerk_step) {
  if (!(bound > previous)) return bound;
  const double x = jerk_step * (std::sqrt(4.0 + 2.0 * (bound - previous) / jerk_step) - 2.0);
  return std::min(bound, previous + x);
}
double JerkLimitedLowerBound(double bound, double previous, double jerk_step) {
  return -JerkLimitedUpperBound(-bound, -previous, jerk_step);
}

// The horizon T [s] over which a jerk-limited controller aims to remove the task's velocity
// error: the longest acceleration ramp time a_max/j_max of its jerk-limited joints (at
// least Δt). Removing it in one step, as Ẍ_r = (Ẋ_r − J v)/Δt asks, would make the jerk
// window bind in alternating directions on most steps (docs/controllers.md, "Jerk limit").
double JerkHorizon(const JointLimits& limits, double dt) {
  double horizon = dt;
  for (int i = 0; i < limits.jerk_max.size(); ++i) {
    if (std::isfinite(limits.jerk_max[i])) {
      horizon = std::max(horizon, limits.ddq_max[i] / limits.jerk_max[i]);
    }
  }
  return horizon;
}

// The unit direction of the reference velocity's linear part, the way to the target (the
// straight line's direction when the tool is on it); false when it has no linear part.
bool WayToTarget(const Vector6d& reference_velocity, Eigen::Vector3d* way) {
  const Eigen::Vector3d velocity = reference_velocity.head<3>();
  const double speed = velocity.norm();
  if (!(speed > 0.0)) return false;
  *way = velocity / speed;
  return true;
}

}  // namespace

const char* ToString(Lc3Mode mode) { return mode == Lc3Mode::kPaper ? "paper" : "robust"; }

const char* ToString(Lc3Objective objective) {
  switch (objective) {
    case Lc3Objective::kBox:
      return "box";
    case Lc3Objective::kDirection:
      return "direction";
    case Lc3Objective::kAligned:
      return "aligned";
    case Lc3Objective::kLinearFirst:
      return "linear_first";
  }
  return "unknown";
}

const char* ToString(VelocitySource source) {
  switch (source) {
    case VelocitySource::kMeasured:
      return "measured";
    case VelocitySource::kCommanded:
      return "commanded";
    case VelocitySource::kFiltered:
      return "filtered";
  }
  return "unknown";
}

// Both modes default to the project's simplex: as exact as vertex enumeration where
// lp_solve is off by up to 1e-8 or fails, 5× faster, and allocation-free
// (test/control/lp_test.cpp); and it needs no library beyond Eigen.
Lc3Parameters Lc3Parameters::Paper() { return Lc3Parameters{}; }

Lc3Parameters Lc3Parameters::Robust() {
  Lc3Parameters parameters;
  parameters.recovery = true;
  parameters.viability = true;
  parameters.objective = Lc3Objective::kDirection;
  parameters.nullspace = NullspaceProjector::kExact;
  parameters.velocity_source = VelocitySource::kCommanded;
  return parameters;
}

bool Lc3Parameters::Is(Lc3Mode mode) const {
  const Lc3Parameters reference = mode == Lc3Mode::kPaper ? Paper() : Robust();
  // The LP backend and the tuning of a velocity source do not change the mode.
  return recovery == reference.recovery && viability == reference.viability &&
         objective == reference.objective && nullspace == reference.nullspace &&
         velocity_source == reference.velocity_source;
}

Lc3Controller::Lc3Controller(const Lc3Parameters& parameters, const JointLimits& limits)
    : Controller(parameters.task, limits),
      parameters_(parameters),
      pseudo_inverse_(limits.size(), parameters.task.pseudo_inverse, parameters.task.damping,
                      parameters.task.singular_threshold, parameters.nullspace) {
  const int n = limits.size();
  if (!(parameters.k_max >= 0.0) || !std::isfinite(parameters.k_max)) {
    throw std::invalid_argument("lc3: k_max must be finite and ≥ 0, got " +
                                ShortestDecimal(parameters.k_max));
  }
  // C_u rewards the centring gain k (Eq. 13): a negative one penalised it, and ±1e300 drove
  // the task scale to 0 with status ok.
  if (!(parameters.nullspace_weight >= 0.0) || !std::isfinite(parameters.nullspace_weight)) {
    throw std::invalid_argument("lc3: nullspace_weight C_u must be finite and ≥ 0, got " +
                                ShortestDecimal(parameters.nullspace_weight));
  }
  internal::RequireKnown("lc3", "objective", parameters.objective, Lc3Objective::kLinearFirst);
  internal::RequireKnown("lc3", "velocity_source", parameters.velocity_source,
                         VelocitySource::kFiltered);
  if (!(parameters.velocity_tolerance > 0.0)) {
    throw std::invalid_argument("lc3: velocity_tolerance must be > 0 [rad/s], got " +
                                ShortestDecimal(parameters.velocity_tolerance));
  }
  if (!(parameters.velocity_filter_gain > 0.0 && parameters.velocity_filter_gain <= 1.0)) {
    throw std::invalid_argument("lc3: velocity_filter_gain α must be in (0, 1], got " +
                                ShortestDecimal(parameters.velocity_filter_gain));
  }
  if (parameters.jerk_limit && !parameters.recovery) {
    throw std::invalid_argument(
        "lc3: jerk_limit needs recovery (the jerk bound gives way through it)");
  }
  const Eigen::VectorXd& jerk_max = limits.jerk_max;
  jerk_limited_ = parameters.jerk_limit && jerk_max.size() == n &&
                  (jerk_max.array() < std::numeric_limits<double>::infinity()).any();
  task_horizon_ = jerk_limited_ ? JerkHorizon(limits, parameters.task.dt) : parameters.task.dt;
  // The task's reward scales as ‖Ẍ_r‖², and a horizon T > Δt divides Ẍ_r by T/Δt: C_u is
  // scaled alike, so that the horizon does not hand the joints to the centring term.
  horizon_ratio_ = parameters.task.dt / task_horizon_;
  nullspace_reward_ = parameters.nullspace_weight * horizon_ratio_ * horizon_ratio_;
  // With the velocity loop lagging by T, the position loop Ẋ_r = K e is damped only for
  // K ≤ 1/(2T) (docs/controllers.md, "Jerk limit"): the gain is capped there.
  if (jerk_limited_) task_.gains = task_.gains.cwiseMin(kJerkGainHorizonProduct / task_horizon_);
  linear_first_scale_max_ = std::min(1.0, task_horizon_ / kLinearFirstHorizon);
  const int columns = parameters.objective == Lc3Objective::kDirection     ? kDirectionColumns
                      : parameters.objective == Lc3Objective::kLinearFirst ? kLinearFirstColumns
                                                                           : kBoxColumns;
  solver_ = MakeLpSolver(parameters.lp_backend, n, columns);
  acceleration_reference_.setZero();
  sign_.setOnes();
  velocity_ = Eigen::VectorXd::Zero(n);
  previous_command_ = Eigen::VectorXd::Zero(n);
  previous_change_ = Eigen::VectorXd::Zero(n);
  base_velocity_ = Eigen::VectorXd::Zero(n);
  dq_rn_ = Eigen::VectorXd::Zero(n);
  nullspace_step_ = Eigen::VectorXd::Zero(n);
  c_min_ = Eigen::VectorXd::Zero(n);
  c_max_ = Eigen::VectorXd::Zero(n);
  free_min_ = Eigen::VectorXd::Zero(n);
  free_max_ = Eigen::VectorXd::Zero(n);
  recovery_offset_ = Eigen::VectorXd::Zero(n);
  delta_dq_ = Eigen::VectorXd::Zero(n);
  viability_free_room_hi_ = Eigen::VectorXd(n);
  viability_free_room_lo_ = Eigen::VectorXd(n);
  for (int i = 0; i < n; ++i) {
    viability_free_room_hi_[i] = ViabilityFreeRoom(-limits.ddq_min[i], task_.dt, limits.dq_max[i]);
    viability_free_room_lo_[i] = ViabilityFreeRoom(limits.ddq_max[i], task_.dt, -limits.dq_min[i]);
  }
  pinv_in_frame_ = Eigen::MatrixXd::Zero(n, 6);
  lp_matrix_ = Eigen::MatrixXd::Zero(n, columns);
  lp_objective_ = Eigen::VectorXd::Zero(columns);
  lp_row_lower_ = Eigen::VectorXd::Zero(n);
  lp_row_upper_ = Eigen::VectorXd::Zero(n);
  lp_x_upper_ = Eigen::VectorXd::Zero(columns);
  lp_solution_ = Eigen::VectorXd::Zero(columns);
  if (parameters.objective == Lc3Objective::kDirection && parameters.recovery) {
    SizeFallbackLp(parameters.lp_backend, n);
  }
}

void Lc3Controller::SizeFallbackLp(LpBackend backend, int n) {
  fallback_solver_ = MakeLpSolver(backend, n, kLinearFirstColumns);
  fallback_matrix_ = Eigen::MatrixXd::Zero(n, kLinearFirstColumns);
  fallback_objective_ = Eigen::VectorXd::Zero(kLinearFirstColumns);
  fallback_x_upper_ = Eigen::VectorXd::Zero(kLinearFirstColumns);
  fallback_solution_ = Eigen::VectorXd::Zero(kLinearFirstColumns);
  blocked_ = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(n, false);
  priority_pseudo_inverse_ = std::make_unique<PriorityPseudoInverse>(
      n, parameters_.task.damping, parameters_.task.singular_threshold);
}

Lc3Controller::~Lc3Controller() = default;

void Lc3Controller::SetCurrentCommand(const Eigen::VectorXd& dq_command) {
  if (dq_command.size() != dof() || !dq_command.allFinite()) {
    throw std::invalid_argument("lc3: the current command needs " + std::to_string(dof()) +
                                " finite joint velocities");
  }
  previous_command_ = dq_command;
  previous_change_.setZero();  // the actuators hold it: no acceleration yet
  has_previous_command_ = true;
}

void Lc3Controller::Reset() {
  // Everything a step carries to the next, as the constructor leaves it: the previous
  // command and change (velocity source, jerk window) and the simplex's warm-start basis,
  // whose vertex and last bits the next solves depend on. The rest of the scratch is
  // written by each step before it is read; what last_*() report is zeroed as in a fresh
  // controller, so that they do not show a step of the run before the reset.
  has_previous_command_ = false;
  previous_command_.setZero();
  previous_change_.setZero();
  for (Eigen::VectorXd* reported : {&velocity_, &c_min_, &c_max_, &recovery_offset_, &lp_objective_,
                                    &lp_row_lower_, &lp_row_upper_, &lp_x_upper_, &lp_solution_})
    reported->setZero();
  lp_matrix_.setZero();
  lp_optimum_ = 0.0;
  solver_->Reset();
  if (fallback_solver_) fallback_solver_->Reset();
  ResetCounters();
}

std::string_view Lc3Controller::mode() const {
  if (parameters_.Is(Lc3Mode::kPaper)) return "paper";
  if (parameters_.Is(Lc3Mode::kRobust)) return "robust";
  return "custom";
}

bool Lc3Controller::JerkBinds(int joint) const {
  return jerk_limited_ && has_previous_command_ && std::isfinite(limits_.jerk_max[joint]);
}

void Lc3Controller::ComputeJointBounds(const ControllerInput& input) {
  const double dt = task_.dt;
  const JointLimits& L = limits_;
  state_recovery_ = jerk_relaxed_ = false;
  for (int i = 0; i < dof(); ++i) {
    const double q = input.q[i];
    const double dq = velocity_[i];
    const bool jerk = JerkBinds(i);
    // Eq. (6): acceleration; Eq. (7): velocity; Eq. (9): one-step position; all relative
    // to v, the velocity this step builds on (q̇_a in the paper).
    const double acceleration_lo = L.ddq_min[i] * dt;
    const double acceleration_hi = L.ddq_max[i] * dt;
    free_min_[i] = acceleration_lo;
    free_max_[i] = acceleration_hi;
    double velocity_lo = L.dq_min[i] - dq;
    double velocity_hi = L.dq_max[i] - dq;
    double position_lo = (L.q_min[i] - q) / dt - 0.5 * L.ddq_max[i] * dt - dq;
    double position_hi = (L.q_max[i] - q) / dt - 0.5 * L.ddq_min[i] * dt - dq;
    if (jerk) {
      // A jerk-limited joint must ramp its acceleration down before a velocity bound; so
      // before the one-step position bound, unless viability replaces it with the braking
      // curve.
      const double previous = previous_command_[i];
      const double step = L.jerk_max[i] * dt * dt;
      velocity_hi = JerkLimitedUpperBound(velocity_hi + dq, previous, step) - dq;
      velocity_lo = JerkLimitedLowerBound(velocity_lo + dq, previous, step) - dq;
      if (!parameters_.viability) {
        position_hi = JerkLimitedUpperBound(position_hi + dq, previous, step) - dq;
        position_lo = JerkLimitedLowerBound(position_lo + dq, previous, step) - dq;
      }
    }
    if (parameters_.viability) ApplyViability(i, q, position_lo, position_hi);
    if (!parameters_.recovery) {
      // Eqs. (10)–(11): the tightest of the three.
      c_min_[i] = std::max({position_lo, velocity_lo, acceleration_lo});
      c_max_[i] = std::min({position_hi, velocity_hi, acceleration_hi});
      recovery_offset_[i] = 0.0;
      continue;
    }
    // Recovery: velocity limits outrank position bounds (a motor cannot exceed them), and
    // acceleration limits outrank both (they are what the command must respect).
    double lo = std::max(velocity_lo, std::min(position_lo, velocity_hi));
    double hi = std::min(velocity_hi, std::max(position_hi, velocity_lo));
    if (lo > hi) lo = hi = 0.5 * (lo + hi);
    if (hi < acceleration_lo) {
      lo = hi = acceleration_lo;  // out of the envelope above: brake as hard as allowed
    } else if (lo > acceleration_hi) {
      lo = hi = acceleration_hi;  // out of the envelope below
    } else {
      lo = std::max(lo, acceleration_lo);
      hi = std::min(hi, acceleration_hi);
    }
    state_recovery_ |= lo > 0.0 || hi < 0.0;
    if (jerk) ApplyJerkLimit(i, lo, hi);
    c_min_[i] = lo;
    c_max_[i] = hi;
    // d₀: the point of [lo, hi] closest to Δq̇ = 0, so that x = 0 is LP-feasible. With the
    // jerk limit that ramps each joint's acceleration down as fast as allowed unless the
    // task asks for more (keeping it instead lets a joint the task does not need run on).
    recovery_offset_[i] = std::clamp(0.0, lo, hi);
  }
}

void Lc3Controller::ApplyViability(int joint, double q, double& lo, double& hi) const {
  // The next velocity v + Δq̇ must be able to brake before the limit: at once with the
  // acceleration limit, or for a jerk-limited joint along its jerk-limited braking curve.
  const double dt = task_.dt;
  const JointLimits& L = limits_;
  const double v = velocity_[joint];
  const double room_hi = L.q_max[joint] - q;
  const double room_lo = q - L.q_min[joint];
  const bool jerk_binds = JerkBinds(joint);
  // Far from both limits the velocity limits bind first (every bound is then the same
  // bits as with the viability bound applied): most joints of most steps.
  if (!jerk_binds && room_hi >= viability_free_room_hi_[joint] &&
      room_lo >= viability_free_room_lo_[joint]) {
    return;
  }
  double viable_hi = ViableVelocity(room_hi, -L.ddq_min[joint], dt);
  double viable_lo = -ViableVelocity(room_lo, L.ddq_max[joint], dt);
  if (jerk_binds) {
    const double j = L.jerk_max[joint];
    const double previous = previous_command_[joint];
    const VelocityRange window = JerkWindow(joint);
    if (room_hi >= 0.0) {
      viable_hi = JerkViableVelocity(room_hi, previous, window.lo, window.hi, -L.ddq_min[joint], j,
                                     dt, viable_hi);
    }
    if (room_lo >= 0.0) {  // the mirror image: velocities towards q_min are positive
      viable_lo = -JerkViableVelocity(room_lo, -previous, -window.hi, -window.lo, L.ddq_max[joint],
                                      j, dt, -viable_lo);
    }
  }
  hi = std::min(hi, viable_hi - v);
  lo = std::max(lo, viable_lo - v);
}

Lc3Controller::VelocityRange Lc3Controller::JerkWindow(int joint) const {
  // |δ[k] − δ[k−1]| ≤ j_max Δt² with δ[k] = q̇_u[k] − q̇_u[k−1]: the next command within
  // j_max Δt² of the zero-jerk one, q̇_u[k−1] + δ[k−1].
  const double zero_jerk = previous_command_[joint] + previous_change_[joint];
  const double half_width = limits_.jerk_max[joint] * task_.dt * task_.dt;
  return {zero_jerk - half_width, zero_jerk + half_width};
}

void Lc3Controller::ApplyJerkLimit(int joint, double& lo, double& hi) {
  // The window on Δq̇ = q̇_u − v, computed as ApplyViability() computes its edges (the
  // same bits: viability braking at the jerk limit meets the window exactly).
  const VelocityRange window = JerkWindow(joint);
  const double window_lo = window.lo - velocity_[joint];
  const double window_hi = window.hi - velocity_[joint];
  if (window_lo > hi) {
    lo = hi;  // the other bounds demand a smaller change: the jerk bound gives way
    jerk_relaxed_ = true;
  } else if (window_hi < lo) {
    hi = lo;
    jerk_relaxed_ = true;
  } else {
    lo = std::max(lo, window_lo);
    hi = std::min(hi, window_hi);
  }
  // what the acceleration box (free_min_/free_max_ on entry) and the window alone allow,
  // for DirectionBlocked()
  const double free_lo = std::max(free_min_[joint], window_lo);
  const double free_hi = std::min(free_max_[joint], window_hi);
  if (free_lo <= free_hi) {
    free_min_[joint] = free_lo;
    free_max_[joint] = free_hi;
  }
}

const Eigen::VectorXd& Lc3Controller::BaseVelocity() {
  // Where each joint's velocity is headed: v + d₀ after this step, then h = a|a|/(2 j_max)
  // more while a jerk-limited joint ramps its acceleration a = d₀/Δt down to zero. Aiming
  // the task at the velocity error of that prediction starts the ramp-down in time.
  const double dt = task_.dt;
  for (int i = 0; i < dof(); ++i) {
    const double d0 = recovery_offset_[i];
    const double h = JerkBinds(i) ? d0 * std::abs(d0) / (2.0 * limits_.jerk_max[i] * dt * dt) : 0.0;
    base_velocity_[i] = velocity_[i] + d0 + h;
  }
  return base_velocity_;
}

Matrix6d AlignedTaskFrame(const Vector6d& reference_velocity,
                          const Vector6d& acceleration_reference) {
  Matrix6d frame = Matrix6d::Identity();
  Eigen::Vector3d along;
  if (!WayToTarget(reference_velocity, &along)) return frame;  // the paper's world axes
  const Eigen::Vector3d demand = acceleration_reference.head<3>();
  Eigen::Vector3d lateral = demand - demand.dot(along) * along;
  const double lateral_norm = lateral.norm();
  if (lateral_norm > kLateralNoise * demand.norm()) {
    lateral /= lateral_norm;
    lateral = (lateral - lateral.dot(along) * along).normalized();  // second Gram–Schmidt pass
  } else {
    lateral = along.unitOrthogonal();  // no lateral demand above rounding: any pair will do
  }
  const Eigen::Vector3d normal = along.cross(lateral);
  // The lateral demand in equal shares on two axes: the LP may turn the lateral
  // acceleration by up to 45° towards either when that brakes more, never further.
  frame.block<3, 1>(0, 0) = along;
  frame.block<3, 1>(0, 1) = kHalfSqrt2 * (lateral + normal);
  frame.block<3, 1>(0, 2) = kHalfSqrt2 * (lateral - normal);
  return frame;
}

LinearFirstDemand SplitForLinearFirst(const Vector6d& reference_velocity,
                                      const Vector6d& acceleration_reference) {
  LinearFirstDemand demand;
  demand.along.setZero();
  demand.lateral.setZero();
  demand.angular.setZero();
  demand.angular.tail<3>() = acceleration_reference.tail<3>();
  const Eigen::Vector3d linear = acceleration_reference.head<3>();
  Eigen::Vector3d direction;
  if (!WayToTarget(reference_velocity, &direction)) {
    demand.along.head<3>() = linear;  // no way to the target to keep: one linear scale
    return demand;
  }
  demand.along.head<3>() = linear.dot(direction) * direction;
  demand.lateral.head<3>() = linear - demand.along.head<3>();
  return demand;
}

void Lc3Controller::BuildLinearFirstColumns(const PartMap& linear_map, const PartMap& angular_map,
                                            const Vector6d& reference_velocity,
                                            Eigen::MatrixXd& matrix, Eigen::VectorXd& objective,
                                            Eigen::VectorXd& x_upper) const {
  const LinearFirstDemand demand = SplitForLinearFirst(reference_velocity, acceleration_reference_);
  const double dt = task_.dt;
  // J⁺Δt times each part; the parts live in three (linear) or three (angular) components
  matrix.col(0).noalias() = dt * (linear_map * demand.along.head<3>());
  matrix.col(1).noalias() = dt * (linear_map * demand.lateral.head<3>());
  matrix.col(2).noalias() = dt * (angular_map * demand.angular.tail<3>());
  matrix.col(3) = nullspace_step_;
  objective[0] = kLinearFirstWeight * demand.along.squaredNorm();
  objective[1] = kLinearFirstWeight * demand.lateral.squaredNorm();
  objective[2] = demand.angular.squaredNorm();
  objective[3] = nullspace_reward_;
  x_upper.head<3>().setConstant(linear_first_scale_max_);
  x_upper[3] = parameters_.k_max;
}

bool Lc3Controller::DirectionBlocked() {
  // Not on recovery steps: a recovering joint's row has one side at 0 by construction, a
  // block that lasts only until the joint is back in its envelope (3 in 10 random Baxter
  // states of `lc3sim bench` would pay for a second LP, for no gain on the report batches).
  if (!fallback_solver_ || state_recovery_) return false;
  // s_rows: the largest s the rows allow with k = 0 (they contain 0: recovery is on);
  // s_free: the largest the acceleration bounds alone would allow, with a jerk limit
  // within the jerk window (which holds every s small: it is no block). Both are measured
  // from d₀, as the rows are (d₀ = 0 without the jerk limit, outside recovery).
  double s_rows = 1.0;
  double s_free = 1.0;
  for (int i = 0; i < dof(); ++i) {
    const double a = lp_matrix_(i, 0);
    if (a > 0.0) {
      s_rows = std::min(s_rows, lp_row_upper_[i] / a);
      s_free = std::min(s_free, (free_max_[i] - recovery_offset_[i]) / a);
    } else if (a < 0.0) {
      s_rows = std::min(s_rows, lp_row_lower_[i] / a);
      s_free = std::min(s_free, (free_min_[i] - recovery_offset_[i]) / a);
    }
  }
  if (!(s_rows < kBlockedFraction * s_free)) return false;
  // The joints that hold s there: where the fallback on J⁺ cannot do without them, its task
  // goes to the others (SolveBlockedStepLp()).
  for (int i = 0; i < dof(); ++i) {
    const double a = lp_matrix_(i, 0);
    const double s = a > 0.0 ? lp_row_upper_[i] / a : a < 0.0 ? lp_row_lower_[i] / a : 1.0;
    blocked_[i] = s < kBlockedFraction * s_free;
  }
  return true;
}

bool Lc3Controller::SolveFallbackLp() {
  ++counters_.lp_solves;
  return fallback_solver_->Solve(fallback_matrix_, fallback_objective_, lp_row_lower_,
                                 lp_row_upper_, fallback_x_upper_, fallback_solution_,
                                 nullptr) == LpStatus::kOptimal;
}

bool Lc3Controller::FallbackHeldInEveryPart() const {
  for (int part = 0; part < 3; ++part) {
    if (fallback_objective_[part] > 0.0 &&
        !(fallback_solution_[part] < kBlockedFraction * fallback_x_upper_[part])) {
      return false;
    }
  }
  return true;
}

bool Lc3Controller::SolveBlockedStepLp(const Jacobian& J, const Vector6d& reference_velocity) {
  const int task_rows = TaskRows(task_.axes);
  if (dof() - blocked_.count() >= task_rows) {
    // Joints enough to carry the whole task without the blocked ones: J⁺'s columns, which
    // the LP combines around the blocked joints' rows where it can.
    const Eigen::MatrixXd& pinv = pseudo_inverse_.pinv();
    BuildLinearFirstColumns(pinv.leftCols<3>(), pinv.rightCols<3>(), reference_velocity,
                            fallback_matrix_, fallback_objective_, fallback_x_upper_);
    if (SolveFallbackLp() && !FallbackHeldInEveryPart()) return true;
  }
  // Too few joints, or J⁺'s every column needs a blocked joint (the LP then leaves Δq̇ at 0
  // and the other joints coast): the task on the joints left, the position first
  // (docs/controllers.md, "Where the joints left cannot carry the task").
  ++counters_.task_priority;
  priority_pseudo_inverse_->Compute(J, blocked_);
  BuildLinearFirstColumns(priority_pseudo_inverse_->linear(), priority_pseudo_inverse_->angular(),
                          reference_velocity, fallback_matrix_, fallback_objective_,
                          fallback_x_upper_);
  return SolveFallbackLp();
}

LpStatus Lc3Controller::SolveStepLp(const Jacobian& J, const Vector6d& reference_velocity,
                                    SolvedLp* solved) {
  if (DirectionBlocked() && SolveBlockedStepLp(J, reference_velocity)) {
    ++counters_.direction_blocked;
    *solved = {Lc3Objective::kLinearFirst, &fallback_matrix_, &fallback_solution_};
    return LpStatus::kOptimal;
  }
  // the objective's own LP (also where the linear-first one failed)
  ++counters_.lp_solves;
  *solved = {parameters_.objective, &lp_matrix_, &lp_solution_};
  return solver_->Solve(lp_matrix_, lp_objective_, lp_row_lower_, lp_row_upper_, lp_x_upper_,
                        lp_solution_, &lp_optimum_);
}

void Lc3Controller::BuildBoxColumns(const Eigen::MatrixXd& pinv, const Vector6d& reference) {
  // §II-C: M = diag(sign Ẍ_r) with sign(0) = +1; J̃⁺ = J⁺M, X̃_r = MẌ_r = |Ẍ_r|.
  const double dt = task_.dt;
  const int n = dof();
  for (int j = 0; j < 6; ++j) {
    sign_[j] = reference[j] >= 0.0 ? 1.0 : -1.0;
    // J̃⁺Δt, as a plain loop over the n joints: for columns this short, Eigen's
    // column-wise assignment spent more on its set-up per column than on the products
    const double scale = sign_[j] * dt;
    const double* from = pinv.col(j).data();
    double* to = lp_matrix_.col(j).data();
    for (int i = 0; i < n; ++i) to[i] = scale * from[i];
    lp_objective_[j] = std::abs(reference[j]);
    lp_x_upper_[j] = lp_objective_[j];  // X̃_u ≤ X̃_r
  }
  lp_matrix_.col(6) = nullspace_step_;  // N Δq̇_rn
  lp_objective_[6] = nullspace_reward_;
  lp_x_upper_[6] = parameters_.k_max;
}

void Lc3Controller::BuildLp(const Vector6d& reference_velocity) {
  const Eigen::MatrixXd& pinv = pseudo_inverse_.pinv();
  lp_row_lower_ = c_min_ - recovery_offset_;
  lp_row_upper_ = c_max_ - recovery_offset_;
  switch (parameters_.objective) {
    case Lc3Objective::kBox:
      BuildBoxColumns(pinv, acceleration_reference_);
      break;
    case Lc3Objective::kAligned: {
      // The box in the task frame R: Ẍ_u = R M X̃_u with X̃_r = M Rᵀ Ẍ_r, so J̃⁺ = J⁺ R M.
      const Matrix6d frame = AlignedTaskFrame(reference_velocity, acceleration_reference_);
      pinv_in_frame_.noalias() = pinv * frame;
      const Vector6d reference_in_frame = frame.transpose() * acceleration_reference_;
      BuildBoxColumns(pinv_in_frame_, reference_in_frame);
      break;
    }
    case Lc3Objective::kLinearFirst:
      BuildLinearFirstColumns(pinv.leftCols<3>(), pinv.rightCols<3>(), reference_velocity,
                              lp_matrix_, lp_objective_, lp_x_upper_);
      break;
    case Lc3Objective::kDirection:
      // Ẍ_u = s Ẍ_r, so the column of s is J⁺ Δt Ẍ_r and its reward ‖Ẍ_r‖².
      lp_matrix_.col(0).noalias() = task_.dt * pinv * acceleration_reference_;
      lp_matrix_.col(1) = nullspace_step_;
      lp_objective_[0] = acceleration_reference_.squaredNorm();
      lp_objective_[1] = nullspace_reward_;
      lp_x_upper_[0] = 1.0;
      lp_x_upper_[1] = parameters_.k_max;
      break;
  }
}

void Lc3Controller::ComputeVelocity(const ControllerInput& input) {
  const VelocitySource source = parameters_.velocity_source;
  if (source == VelocitySource::kMeasured || !has_previous_command_) {
    velocity_ = input.dq;  // the first step has no command to build on
    return;
  }
  if (source == VelocitySource::kFiltered) {
    const double alpha = parameters_.velocity_filter_gain;
    velocity_ = previous_command_ + alpha * (input.dq - previous_command_);
    return;
  }
  // kCommanded: the previous command, but never further than the tolerance from the
  // measurement (a joint that does not follow its command is seen as it is).
  const double tolerance = parameters_.velocity_tolerance;
  bool guarded = false;
  for (int i = 0; i < dof(); ++i) {
    const double departure = previous_command_[i] - input.dq[i];
    guarded |= std::abs(departure) > tolerance;
    velocity_[i] = input.dq[i] + std::clamp(departure, -tolerance, tolerance);
  }
  if (guarded) ++counters_.velocity_fallbacks;
}

StepStatus Lc3Controller::ComputeStep(const ControllerInput& input,
                                      ControllerOutput& output) noexcept {
  const StepStatus status = ComputeCommand(input, output);
  const bool finite = output.dq_command.allFinite();
  if (has_previous_command_ && finite) {
    previous_change_ = output.dq_command - previous_command_;
  } else {
    previous_change_.setZero();
  }
  previous_command_ = output.dq_command;
  has_previous_command_ = finite;
  return status;
}

void Lc3Controller::ReportLpSolution(const SolvedLp& solved, ControllerOutput& output) const {
  const Eigen::VectorXd& x = *solved.solution;
  switch (solved.objective) {
    case Lc3Objective::kBox:
      output.task_scale = 1.0;
      output.nullspace_gain = x[6];
      break;
    case Lc3Objective::kAligned:
      // The share of the demand along the reference velocity that is commanded.
      output.task_scale = lp_x_upper_[0] > 0.0 ? x[0] / lp_x_upper_[0] : 1.0;
      output.nullspace_gain = x[6];
      break;
    case Lc3Objective::kDirection:
      output.task_scale = x[0];
      output.nullspace_gain = x[1];
      break;
    case Lc3Objective::kLinearFirst:
      // The share of the along demand commanded, of what the horizon allows.
      output.task_scale = x[0] / linear_first_scale_max_;
      output.nullspace_gain = x[3];
      break;
  }
}

StepStatus Lc3Controller::ComputeCommand(const ControllerInput& input, ControllerOutput& output) {
  ++counters_.steps;
  output.task_scale = 0.0;
  output.nullspace_gain = 0.0;
  if (!IsFinite(input)) {
    ++counters_.invalid_input;
    BrakingCommand(limits_, task_.dt, input.dq, output.dq_command);
    return output.status = StepStatus::kInvalidInput;
  }
  ComputeReferenceVelocity(task_, input, output);
  const Jacobian& J = TaskJacobian(input.J);
  pseudo_inverse_.Compute(J);
  ComputeVelocity(input);
  ComputeJointBounds(input);

  // The velocity the LP's task and nullspace terms build on: v, or with the jerk limit the
  // prediction v + d₀ + h (BaseVelocity()).
  const Eigen::VectorXd& base = jerk_limited_ ? BaseVelocity() : velocity_;
  // §II-A with the sign erratum fixed: Ẍ_r = (Ẋ_r − J v)/Δt; with the jerk limit the
  // error is removed over JerkHorizon() instead of one step (task_horizon_).
  acceleration_reference_.noalias() = J * base;
  acceleration_reference_ = (output.V_reference - acceleration_reference_) / task_horizon_;
  // §II-B: Δq̇_rn = q̇_rn − v, projected: N Δq̇_rn. Like the task's, its error is removed
  // over the horizon, Δt/T of it per step at k = 1 (exactly all of it without a jerk limit,
  // where T = Δt): removed in one step under the jerk limit, k swung between its bounds and
  // the nullspace joints' jerk between ±j (docs/controllers.md).
  JointCentringVelocity(limits_, input.q, dq_rn_);
  delta_dq_ = (dq_rn_ - base) * horizon_ratio_;
  pseudo_inverse_.ProjectOntoNullspace(delta_dq_, nullspace_step_);

  const bool recovering = parameters_.recovery && (state_recovery_ || jerk_relaxed_);
  if (parameters_.recovery && state_recovery_) ++counters_.recovered;
  if (jerk_relaxed_) ++counters_.jerk_relaxed;
  BuildLp(output.V_reference);

  SolvedLp solved;
  const LpStatus lp_status = SolveStepLp(J, output.V_reference, &solved);
  if (lp_status != LpStatus::kOptimal) {
    // With recovery x = 0 is feasible by construction, so an "infeasible" verdict there is
    // the solver failing numerically: it is counted, and reported, as a solver failure.
    if (lp_status == LpStatus::kInfeasible && !parameters_.recovery) {
      ++counters_.infeasible;
    } else {
      ++counters_.solver_failed;
    }
    if (parameters_.recovery) {
      // The recovery offset alone satisfies every bound: a safe command.
      output.dq_command = velocity_ + recovery_offset_;
      return output.status = StepStatus::kSolverFailed;
    }
    output.dq_command.setZero();  // what the original implementation commands
    return output.status = lp_status == LpStatus::kInfeasible ? StepStatus::kInfeasible
                                                              : StepStatus::kSolverFailed;
  }

  // Eqs. (3)–(4), (14)–(15): Δq̇_u = d₀ + J̃⁺Δt X̃_u + k N Δq̇_rn; q̇_u = v + Δq̇_u.
  delta_dq_ = recovery_offset_;
  delta_dq_.noalias() += *solved.matrix * *solved.solution;
  // Remove the solver's feasibility tolerance (≤ 1e-9): the command meets its bounds exactly.
  delta_dq_ = delta_dq_.cwiseMax(c_min_).cwiseMin(c_max_);
  output.dq_command = velocity_ + delta_dq_;
  ReportLpSolution(solved, output);
  return output.status = recovering ? StepStatus::kRecovered : StepStatus::kOk;
}

}  // namespace lc3sim::control
