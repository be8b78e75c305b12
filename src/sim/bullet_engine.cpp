// The Bullet engine: fixed-base btMultiBodys stepped directly, without a
// btMultiBodyDynamicsWorld: the robots never touch anything, so the world's broadphase,
// collision detection and simulation islands would only cost time. Each robot's root body
// is fixed, so every subtree hanging off it through a moving joint is its own fixed-base
// btMultiBody (Baxter: one per arm); one Bullet link per moving joint (fixed links merged,
// see body_tree.h), one velocity motor per moving joint with impulse ≤ effort × Δt.
//
// Solver: the motors of a multibody form one box-bounded LCP per step (Bullet builds
// A = J M⁻¹ Jᵀ over the motor rows). Bullet's default projected Gauss–Seidel solves it
// only approximately: on a UR10 holding itself against gravity, 50 iterations leave
// ~1e-4 rad/s of joint drift, because the heavy shoulder and the light wrist are strongly
// coupled. btMultiBodyMLCPConstraintSolver with Dantzig's pivoting method solves it
// exactly, and is faster too; Gauss–Seidel (solver_iterations) remains Bullet's fallback
// should the pivoting ever fail. Each robot's motors (all its subtrees') form one LCP,
// solved on its own, so a robot's motion does not depend, not even in the last bit, on the
// other robots in the world.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>
#include <BulletDynamics/MLCPSolvers/btDantzigLCP.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolverInterface.h>

#include <cmath>
#include <vector>

#include "lc3sim/sim/body_tree.h"
#include "sim/engines.h"

namespace lc3sim::sim::internal {
namespace {

using kinematics::JointType;

btVector3 ToBullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

// The quaternion of rotation matrix R (quatRotate(q, v) = R v).
btQuaternion ToBulletQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

btTransform ToBullet(const Eigen::Isometry3d& X) {
  return btTransform(ToBulletQuaternion(X.linear()), ToBullet(X.translation()));
}

Eigen::Vector3d FromBullet(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

Eigen::Matrix3d FromBullet(const btMatrix3x3& m) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = m[r][c];
  }
  return R;
}

// Dantzig's pivoting method (Bullet's btSolveDantzigLCP) behind Bullet's MLCP interface,
// keeping every buffer between calls so that a step never allocates once the problem
// size has been seen. (Bullet's own btDantzigSolver allocates a buffer per call, and
// rejects any impulse ≥ 1000 N·s as a failure.) Returns false, so that Bullet falls back
// to Gauss–Seidel, if pivoting fails or yields a non-finite impulse.
class DantzigMlcpSolver final : public btMLCPSolverInterface {
 public:
  bool solveMLCP(const btMatrixXu& A, const btVectorXu& b, btVectorXu& x, const btVectorXu& lo,
                 const btVectorXu& hi, const btAlignedObjectArray<int>& limit_dependency,
                 int /*iterations*/, bool /*use_sparsity*/) override {
    const int n = b.rows();
    if (n == 0) return true;
    // btSolveDantzigLCP works in place, so it gets copies
    A_.resize(n * n);
    const btScalar* A_in = A.getBufferPointer();
    for (int i = 0; i < n * n; ++i) A_[i] = A_in[i];
    b_.resize(n);
    x_.resize(n);
    w_.resize(n);
    lo_.resize(n);
    hi_.resize(n);
    friction_index_.resize(n);
    // pivoting grows this buffer lazily (to 2 nskip + n, nskip ≤ n + 3 with padding) the
    // first time a motor saturates; size it now so that it never grows mid-run
    const int pivot_scratch = 3 * (n + 4);
    if (scratch_.m_scratch.capacity() < pivot_scratch) scratch_.m_scratch.reserve(pivot_scratch);
    for (int i = 0; i < n; ++i) {
      b_[i] = b[i];
      x_[i] = x[i];
      lo_[i] = lo[i];
      hi_[i] = hi[i];
      friction_index_[i] = limit_dependency[i];
    }
    if (!btSolveDantzigLCP(n, &A_[0], &x_[0], &b_[0], &w_[0], /*nub=*/0, &lo_[0], &hi_[0],
                           &friction_index_[0], scratch_)) {
      return false;
    }
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(x_[i])) return false;
    }
    for (int i = 0; i < n; ++i) x[i] = x_[i];
    return true;
  }

 private:
  btAlignedObjectArray<btScalar> A_, b_, x_, w_, lo_, hi_;
  btAlignedObjectArray<int> friction_index_;
  btDantzigScratchMemory scratch_;
};

// Bullet's btMultiBodyJointMotor in velocity mode (kp = 0, kd = 1), but one-sided.
// Bullet's motor names its multibody twice, as body A (Jacobian: 1 at the joint) and as
// body B (Jacobian: all zeros), and spends an articulated-body pass per motor row on each,
// although B's response is exactly zero; rows build about half of a step. This motor
// leaves B to the solver's fixed body, whose terms are exactly zero too, so the LCP, its
// solution and the step are the same to the last bit (test/sim/bullet_engine_test.cpp,
// test/sim/shipped_batch_trace_test.cpp), at half the cost of building the rows.
class JointVelocityMotor final : public btMultiBodyConstraint {
 public:
  JointVelocityMotor(btMultiBody* body, int link, btScalar max_impulse)
      : btMultiBodyConstraint(body, nullptr, link, -1, /*numRows=*/1, /*isUnilateral=*/true,
                              MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
    m_maxAppliedImpulse = max_impulse;
    finalizeMultiDof();
  }

  void setVelocityTarget(btScalar velocity) { desired_velocity_ = velocity; }

  void finalizeMultiDof() override {
    allocateJacobiansMultiDof();  // zero-filled
    jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1;
    m_numDofsFinalized = m_jacSizeBoth;
  }

  int getIslandIdA() const override { return -1; }  // no islands: the engine has no world
  int getIslandIdB() const override { return -1; }
  void debugDraw(btIDebugDraw*) override {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (m_maxAppliedImpulse == 0) return;
    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    row.m_solverBodyIdA = data.m_fixedBodyId;  // unused: A is the multibody
    row.m_solverBodyIdB = data.m_fixedBodyId;
    // the target velocity as btMultiBodyJointMotor computes it: q̇ + kd (q̇_target − q̇)
    const btScalar velocity = m_bodyA->getJointVelMultiDof(m_linkA)[0];
    const btScalar target = velocity + (desired_velocity_ - velocity);
    const btVector3 zero(0, 0, 0);
    fillMultiBodyConstraint(row, data, jacobianA(0), nullptr, zero, zero, zero, zero,
                            /*posError=*/0, info, -m_maxAppliedImpulse, m_maxAppliedImpulse,
                            /*angConstraint=*/false, /*relaxation=*/1, /*isFriction=*/false,
                            target);
    row.m_orgConstraint = this;
    row.m_orgDofIndex = 0;
    // no joint force feedback is read, so the reaction's world axis is left out
    row.m_contactNormal1.setZero();
    row.m_contactNormal2.setZero();
    row.m_relpos1CrossNormal.setZero();
    row.m_relpos2CrossNormal.setZero();
  }

 private:
  btScalar desired_velocity_ = 0;  // [rad/s] or [m/s]
};

// Where a moving body of a robot lives in Bullet: link `link` of multibody `subtree`.
struct BulletLink {
  int subtree = -1;  // -1: the root body (or a fixed joint)
  int link = -1;
};

// One fixed-base btMultiBody: the bodies of a robot that hang, through moving joints, off
// one moving child of the robot's root body, with that child's motors.
struct Subtree {
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<JointVelocityMotor>> motors;  // per Bullet link
};

class BulletEngine final : public PhysicsEngine {
 public:
  explicit BulletEngine(const EngineOptions& options)
      : options_(options), gravity_(ToBullet(options.gravity)), solver_(&dantzig_) {
    solver_info_.m_numIterations = options.solver_iterations;  // Gauss–Seidel fallback only
    solver_info_.m_timeStep = options.dt;
  }

  BulletEngine(const BulletEngine&) = delete;
  BulletEngine& operator=(const BulletEngine&) = delete;

  int AddRobot(const kinematics::RobotModel& model, const Eigen::Isometry3d& X_W_root) override;

  void SetState(int index, const std::vector<double>& q, const std::vector<double>& dq) override {
    Robot& robot = At(index);
    RequireJointVectorSize("q", q.size(), robot.link_of_joint.size());
    RequireJointVectorSize("dq", dq.size(), robot.link_of_joint.size());
    for (size_t j = 0; j < q.size(); ++j) {
      const BulletLink& link = robot.link_of_joint[j];
      if (link.subtree < 0) continue;
      btMultiBody& body = *robot.subtrees[link.subtree].body;
      body.setJointPos(link.link, q[j]);  // also updates the link's cached transform
      body.setJointVel(link.link, dq[j]);
    }
  }

  void SetVelocityCommand(int index, const std::vector<double>& dq_command) override {
    Robot& robot = At(index);
    RequireJointVectorSize("dq_command", dq_command.size(), robot.link_of_joint.size());
    for (size_t j = 0; j < dq_command.size(); ++j) {
      const BulletLink& link = robot.link_of_joint[j];
      if (link.subtree >= 0)
        robot.subtrees[link.subtree].motors[link.link]->setVelocityTarget(dq_command[j]);
    }
  }

  void Step() override {
    for (Robot& robot : robots_) StepRobot(robot);
  }

  void GetState(int index, std::vector<double>& q, std::vector<double>& dq) const override {
    const Robot& robot = At(index);
    RequireJointVectorSize("q", q.size(), robot.link_of_joint.size());
    RequireJointVectorSize("dq", dq.size(), robot.link_of_joint.size());
    for (size_t j = 0; j < q.size(); ++j) {
      const BulletLink& link = robot.link_of_joint[j];
      if (link.subtree < 0) {
        q[j] = dq[j] = 0.0;
        continue;
      }
      const btMultiBody& body = *robot.subtrees[link.subtree].body;
      q[j] = body.getJointPos(link.link);
      dq[j] = body.getJointVel(link.link);
    }
  }

  void GetJointEffort(int index, std::vector<double>& effort) const override {
    const Robot& robot = At(index);
    RequireJointVectorSize("effort", effort.size(), robot.link_of_joint.size());
    for (size_t j = 0; j < effort.size(); ++j) {
      const BulletLink& link = robot.link_of_joint[j];
      effort[j] =
          link.subtree < 0
              ? 0.0
              : robot.subtrees[link.subtree].motors[link.link]->getAppliedImpulse(0) / options_.dt;
    }
  }

  Eigen::Isometry3d LinkWorldPose(int index, int link) const override {
    const Robot& robot = At(index);
    RequireLinkIndex(link, robot.tree.body_of_link.size());
    const BulletLink& where = robot.link_of_body[robot.tree.body_of_link[link]];
    if (where.subtree < 0) return robot.X_W_base * robot.tree.X_BL[link];  // on the fixed root body
    // X_WB of the body from Bullet (its COM principal frame), then the link in it
    const btMultiBody& body = *robot.subtrees[where.subtree].body;
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = FromBullet(body.localFrameToWorld(where.link, btMatrix3x3::getIdentity()));
    X_WB.translation() = FromBullet(body.localPosToWorld(where.link, btVector3(0, 0, 0)));
    return X_WB * robot.tree.X_BL[link];
  }

  long long solver_fallbacks() const override {
    return solver_.getNumFallbacks() - priming_fallbacks_;
  }
  int robot_count() const override { return static_cast<int>(robots_.size()); }
  const EngineOptions& options() const override { return options_; }
  EngineKind kind() const override { return EngineKind::kBullet; }

 private:
  struct Robot {
    BodyTree tree;
    Eigen::Isometry3d X_W_base = Eigen::Isometry3d::Identity();  // root body frame B in W
    std::vector<Subtree> subtrees;
    std::vector<BulletLink> link_of_body;        // per body of `tree` (the root: subtree −1)
    std::vector<BulletLink> link_of_joint;       // per URDF joint (fixed joints: subtree −1)
    std::vector<btMultiBodyConstraint*> motors;  // every subtree's, in the solver's order
  };

  // What btMultiBodyDynamicsWorld::stepSimulation does to multibodies without contacts,
  // in its order, and nothing else: gravity, the articulated-body pass (q̇ += q̈ Δt), the
  // motors' LCP (Dantzig), their impulses, then q += q̇ Δt (semi-implicit Euler).
  void StepRobot(Robot& robot) {
    for (Subtree& subtree : robot.subtrees) {
      btMultiBody& body = *subtree.body;
      body.clearConstraintForces();
      body.addBaseForce(gravity_ * body.getBaseMass());
      for (int i = 0; i < body.getNumLinks(); ++i)
        body.addLinkForce(i, gravity_ * body.getLinkMass(i));
      body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(
          options_.dt, scratch_r_, scratch_v_, scratch_m_,
          /*isConstraintPass=*/false,
          /*jointFeedbackInWorldSpace=*/false,
          /*jointFeedbackInJointFrame=*/false);
      body.clearForcesAndTorques();
    }
    if (!robot.motors.empty()) {
      // the fixed collision object gives the solver its fixed body, the motors' side B
      btCollisionObject* fixed = &fixed_body_;
      solver_.solveMultiBodyGroup(&fixed, 1, nullptr, 0, nullptr, 0, robot.motors.data(),
                                  static_cast<int>(robot.motors.size()), solver_info_, nullptr,
                                  nullptr);
    }
    for (Subtree& subtree : robot.subtrees) {
      subtree.body->processDeltaVeeMultiDof2();
      subtree.body->stepPositionsMultiDof(options_.dt);
    }
  }

  // One throw-away step, then every robot's state put back exactly: Bullet sizes the
  // solver's and the scratch buffers on the first step of a new problem size, so this
  // keeps Step() allocation-free. (The joint positions and velocities are Bullet's whole
  // state: no solver warm start is carried between steps.)
  void PrimeSolverBuffers() {
    std::vector<std::vector<double>> q(robots_.size()), dq(robots_.size());
    for (size_t r = 0; r < robots_.size(); ++r) {
      q[r].resize(robots_[r].link_of_joint.size());
      dq[r].resize(q[r].size());
      GetState(static_cast<int>(r), q[r], dq[r]);
    }
    const int fallbacks_before = solver_.getNumFallbacks();
    Step();
    priming_fallbacks_ += solver_.getNumFallbacks() - fallbacks_before;
    for (size_t r = 0; r < robots_.size(); ++r) {
      SetState(static_cast<int>(r), q[r], dq[r]);
      for (btMultiBodyConstraint* motor : robots_[r].motors) motor->internalSetAppliedImpulse(0, 0);
    }
  }

  void AddSubtrees(const kinematics::RobotModel& model, Robot& robot);

  Robot& At(int index) {
    RequireRobotIndex(index, robot_count());
    return robots_[index];
  }
  const Robot& At(int index) const {
    RequireRobotIndex(index, robot_count());
    return robots_[index];
  }

  EngineOptions options_;
  btVector3 gravity_;
  btContactSolverInfo solver_info_;
  DantzigMlcpSolver dantzig_;
  // shared by every robot: Step() solves one robot's motors at a time
  btMultiBodyMLCPConstraintSolver solver_;
  btCollisionObject fixed_body_;              // static: becomes the solver's fixed body
  btAlignedObjectArray<btScalar> scratch_r_;  // articulated-body pass scratch, sized once
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
  std::vector<Robot> robots_;
  int priming_fallbacks_ = 0;  // not the user's steps
};

// The root body is fixed, so the subtrees hanging off it through moving joints move
// independently of each other: each becomes its own fixed-base btMultiBody (Baxter: one
// per arm), which makes the articulated-body passes and the motor LCP per subtree smaller.
void BulletEngine::AddSubtrees(const kinematics::RobotModel& model, Robot& robot) {
  const BodyTree& tree = robot.tree;
  const auto& joints = model.joints();
  const int body_count = static_cast<int>(tree.bodies.size());
  const MergedBody& base = tree.bodies[0];

  // subtree and link index of every body (bodies come after their parents)
  robot.link_of_body.assign(body_count, BulletLink{});
  std::vector<int> links_per_subtree;
  for (int b = 1; b < body_count; ++b) {
    const int parent = tree.bodies[b].parent_body;
    int subtree = robot.link_of_body[parent].subtree;
    if (parent == 0) {
      subtree = static_cast<int>(links_per_subtree.size());
      links_per_subtree.push_back(0);
    }
    robot.link_of_body[b] = BulletLink{subtree, links_per_subtree[subtree]++};
  }
  robot.subtrees.resize(links_per_subtree.size());
  for (size_t s = 0; s < links_per_subtree.size(); ++s) {
    robot.subtrees[s].body = std::make_unique<btMultiBody>(links_per_subtree[s], base.mass,
                                                           ToBullet(base.principal_inertia),
                                                           /*fixedBase=*/true, /*canSleep=*/false);
    robot.subtrees[s].body->setBaseWorldTransform(ToBullet(robot.X_W_base));
  }

  // A Bullet link in the body's COM principal frame C, with P the parent body's frame
  // and J the joint frame:
  //   X_PJ = X_PL · X_LJ (L the joint's URDF parent link), X_JC = X_AB of the child
  //   (its anchor link frame is J at q = 0), and then, as setupRevolute() wants them:
  //   rotParentToThis = R_CP = (R_PJ R_JC)ᵀ, jointAxis = R_JCᵀ a_J (in C),
  //   parentComToThisPivotOffset = p_PJ (in P), thisPivotToThisComOffset = R_JCᵀ p_JC (in C).
  for (int b = 1; b < body_count; ++b) {
    const MergedBody& child = tree.bodies[b];
    const auto& joint = joints[child.joint];
    const BulletLink& where = robot.link_of_body[b];
    btMultiBody& body = *robot.subtrees[where.subtree].body;
    const Eigen::Isometry3d X_PJ = tree.X_BL[joint.parent_link] * joint.X_PJ;
    const Eigen::Isometry3d& X_JC = child.X_AB;
    const Eigen::Matrix3d R_CJ = X_JC.linear().transpose();
    const btQuaternion rotation_parent_to_child =
        ToBulletQuaternion((X_PJ.linear() * X_JC.linear()).transpose());
    const btVector3 axis_in_child = ToBullet(R_CJ * joint.axis);
    const btVector3 parent_com_to_pivot = ToBullet(X_PJ.translation());
    const btVector3 pivot_to_child_com = ToBullet(R_CJ * X_JC.translation());
    const int parent = robot.link_of_body[child.parent_body].link;  // −1: the fixed base
    if (joint.type == JointType::kPrismatic) {
      body.setupPrismatic(where.link, child.mass, ToBullet(child.principal_inertia), parent,
                          rotation_parent_to_child, axis_in_child, parent_com_to_pivot,
                          pivot_to_child_com, /*disableParentCollision=*/true);
    } else {
      body.setupRevolute(where.link, child.mass, ToBullet(child.principal_inertia), parent,
                         rotation_parent_to_child, axis_in_child, parent_com_to_pivot,
                         pivot_to_child_com, /*disableParentCollision=*/true);
    }
  }
  for (Subtree& subtree : robot.subtrees) {
    btMultiBody& body = *subtree.body;
    body.finalizeMultiDof();
    body.setHasSelfCollision(false);
    body.setLinearDamping(0.0);  // Bullet's default is 0.04
    body.setAngularDamping(0.0);
    body.setUseGyroTerm(true);
    subtree.motors.resize(body.getNumLinks());
  }
}

int BulletEngine::AddRobot(const kinematics::RobotModel& model, const Eigen::Isometry3d& X_W_root) {
  Robot robot;
  robot.tree = BuildBodyTree(model);
  ValidateForDynamics(model, robot.tree);
  robot.X_W_base = X_W_root * robot.tree.bodies[0].X_AB;
  AddSubtrees(model, robot);

  // one velocity motor per moving joint: impulse per step ≤ effort × dt
  const auto& joints = model.joints();
  robot.link_of_joint.assign(joints.size(), BulletLink{});
  for (size_t j = 0; j < joints.size(); ++j) {
    const int b = robot.tree.body_of_joint[j];
    if (b < 0) continue;
    const BulletLink where = robot.link_of_body[b];
    robot.link_of_joint[j] = where;
    Subtree& subtree = robot.subtrees[where.subtree];
    const double effort = std::isfinite(joints[j].effort) ? joints[j].effort : kUnlimitedEffort;
    subtree.motors[where.link] =
        std::make_unique<JointVelocityMotor>(subtree.body.get(), where.link, effort * options_.dt);
  }
  // The solver's row order is the order btMultiBodyDynamicsWorld handed a one-robot
  // island's motors over in: joint order after its (unstable) sort by island. Pivoting
  // rounds differently in another order; this one keeps the results bit-identical to the
  // world-based engine this one replaced (test/sim/shipped_batch_trace_test.cpp).
  btAlignedObjectArray<btMultiBodyConstraint*> order;
  for (size_t j = 0; j < joints.size(); ++j) {
    const BulletLink& where = robot.link_of_joint[j];
    if (where.subtree >= 0) order.push_back(robot.subtrees[where.subtree].motors[where.link].get());
  }
  order.quickSort([](const btMultiBodyConstraint*, const btMultiBodyConstraint*) { return false; });
  for (int i = 0; i < order.size(); ++i) robot.motors.push_back(order[i]);
  robots_.push_back(std::move(robot));
  PrimeSolverBuffers();
  return static_cast<int>(robots_.size()) - 1;
}

}  // namespace

std::unique_ptr<PhysicsEngine> MakeBulletEngine(const EngineOptions& options) {
  return std::make_unique<BulletEngine>(options);
}

}  // namespace lc3sim::sim::internal
