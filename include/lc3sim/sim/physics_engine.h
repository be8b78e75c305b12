#pragma once
/// \file
/// The simulation engines (README "Scenarios", sim.engine): a world of fixed-base robots driven by
/// joint velocity commands, one step of Δt per control period.
///
///   - kBullet: Bullet multibodies (double precision), gravity on, one velocity motor per
///     moving joint whose impulse per step is capped at effort × Δt, so a joint reaches
///     its commanded velocity within one step when its effort suffices and lags (gravity
///     wins) when it does not. A robot's root body is fixed, so each subtree hanging off
///     it through a moving joint is its own fixed-base btMultiBody (Baxter: one per arm),
///     and the multibodies are stepped directly (articulated-body pass, motor solve,
///     integration), without a btMultiBodyDynamicsWorld's collision detection and
///     islands. A robot's motors form one box-bounded LCP per step, solved exactly
///     (Dantzig pivoting) rather than by Gauss–Seidel. Joint limits are not enforced (the
///     metrics measure violations); no collisions, no damping, no joint friction.
///     Semi-implicit Euler: q̇ is updated first, then q ← q + q̇ Δt. Bit-for-bit
///     deterministic, and a robot's motion does not depend on the other robots in its
///     world. (The results equal, bit for bit on the shipped batch, those of the earlier
///     engine built on btMultiBodyDynamicsWorld with one multibody per robot:
///     test/sim/shipped_batch_trace_test.cpp.)
///   - kKinematic: exact integration of the command, q ← q + q̇_u Δt, q̇ ← q̇_u; gravity
///     and masses are ignored (the paper's own kinematic simulations).
///
/// Model and data: AddRobot() builds and sizes everything; Step() only
/// writes motor targets and advances the world, and never allocates.
///
/// Vectors of joint values are indexed like RobotModel::joints(); entries of fixed joints
/// are ignored on input and written as 0 on output.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "lc3sim/kinematics/robot_model.h"

namespace lc3sim::sim {

/// Which engine integrates the world.
enum class EngineKind { kBullet, kKinematic };

/// "bullet" / "kinematic".
const char* ToString(EngineKind kind);

/// How a world is simulated. Validated by MakePhysicsEngine().
struct EngineOptions {
  EngineKind kind = EngineKind::kBullet;
  double dt = 1e-3;                      ///< physics step = control period Δt [s], > 0
  Eigen::Vector3d gravity{0, 0, -9.81};  ///< gravity in the world frame W [m/s²]
  /// Gauss–Seidel iterations of Bullet's fallback solver, used only in a step where the
  /// exact (Dantzig) motor solve fails, ≥ 1 [-]
  int solver_iterations = 50;
};

/// Effort that stands in for an unlimited URDF effort (+inf: the loader reads an absent
/// or zero effort as +inf): the motor impulse is capped at this × Δt. To switch a motor
/// off, give the joint a tiny effort (e.g. 1e-9 N·m) instead. [N·m]
inline constexpr double kUnlimitedEffort = 1e6;

/// A world of fixed-base robots driven by joint velocity commands.
class PhysicsEngine {
 public:
  virtual ~PhysicsEngine() = default;

  /// Adds a robot whose root link sits at X_W_root (root link frame in the world frame W);
  /// returns its index (0, 1, ...). The robot starts at q = 0, q̇ = 0, command 0. The
  /// engine keeps what it needs; `model` may go away afterwards. kBullet sizes its
  /// solver by running one throw-away step and restoring every robot's state exactly,
  /// so no state changes. Throws std::invalid_argument
  /// naming the robot, its source file and the offending link or joint for a model the
  /// engine cannot take: a floating or planar joint (any engine), a moving body whose
  /// total mass is 0 or whose combined inertia is not positive definite, a negative or
  /// non-finite mass or inertia (kBullet).
  virtual int AddRobot(const kinematics::RobotModel& model, const Eigen::Isometry3d& X_W_root) = 0;

  /// Sets joint positions q [rad] ([m] for prismatic) and velocities dq [rad/s] ([m/s]).
  /// Does not touch the velocity command. Throws std::invalid_argument for a wrong size
  /// and std::out_of_range for an unknown robot.
  virtual void SetState(int robot, const std::vector<double>& q, const std::vector<double>& dq) = 0;

  /// Commanded joint velocity q̇_u for the following Step()s [rad/s]. Joints never
  /// commanded hold velocity 0 (their motors lock them). Throws like SetState().
  virtual void SetVelocityCommand(int robot, const std::vector<double>& dq_command) = 0;

  /// Advances the world by Δt. Never allocates (kBullet: except, on first use, Bullet's
  /// Gauss–Seidel fallback, see solver_fallbacks()).
  virtual void Step() = 0;

  /// Reads back joint positions q [rad] and velocities dq [rad/s] into caller-sized
  /// vectors (size joints().size()). Throws like SetState().
  virtual void GetState(int robot, std::vector<double>& q, std::vector<double>& dq) const = 0;

  /// Reads back the generalised force each joint's motor applied over the last Step()
  /// [N·m] ([N] for prismatic), signed like q̇, into a caller-sized vector (size
  /// joints().size()): kBullet the motor's impulse / Δt, whose magnitude is at most the
  /// joint's effort (its cap); 0 for fixed joints, before the first Step() and on
  /// kKinematic (no dynamics, no motors). A motor at its cap cannot hold its commanded
  /// velocity: gravity or inertia wins (metrics: effort.*). Never allocates. Throws like
  /// SetState().
  virtual void GetJointEffort(int robot, std::vector<double>& effort) const = 0;

  /// World pose X_WL of URDF link `link` (index into RobotModel::links()) in the current
  /// state. For kBullet it is read back from Bullet's own link transforms (links on the
  /// fixed root body: from the root's placement), so it checks the multibodies against
  /// kinematics::ComputeLinkPoses(). Not for the hot loop (it may allocate for kKinematic).
  virtual Eigen::Isometry3d LinkWorldPose(int robot, int link) const = 0;

  /// kBullet: how many times (robot × step) the exact motor solve failed and Bullet's
  /// Gauss–Seidel fallback was used instead; a metric worth reporting. 0 for kKinematic.
  virtual long long solver_fallbacks() const = 0;

  /// Number of robots added so far.
  virtual int robot_count() const = 0;
  /// The options the engine was made with.
  virtual const EngineOptions& options() const = 0;
  virtual EngineKind kind() const = 0;
};

/// Makes an empty world. Throws std::invalid_argument for dt ≤ 0 or non-finite, a
/// non-finite gravity, or solver_iterations < 1.
std::unique_ptr<PhysicsEngine> MakePhysicsEngine(const EngineOptions& options);

}  // namespace lc3sim::sim
