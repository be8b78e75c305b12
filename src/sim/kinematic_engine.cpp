// The kinematic engine (docs/scenarios.md, `sim.engine`): q ← q + q̇_u Δt, q̇ ← q̇_u, exactly; no
// dynamics.
#include <algorithm>
#include <vector>

#include "sim/engines.h"

namespace lc3sim::sim::internal {
namespace {

using kinematics::JointType;

class KinematicEngine final : public PhysicsEngine {
 public:
  explicit KinematicEngine(const EngineOptions& options) : options_(options) {}

  int AddRobot(const kinematics::RobotModel& model, const Eigen::Isometry3d& X_W_root) override {
    RequireSupportedJointTypes(model);
    Robot robot{model, X_W_root, {}, {}, {}, {}};
    const size_t n = model.joints().size();
    robot.moving.resize(n);
    for (size_t j = 0; j < n; ++j) robot.moving[j] = model.joints()[j].type != JointType::kFixed;
    robot.q.assign(n, 0.0);
    robot.dq.assign(n, 0.0);
    robot.dq_command.assign(n, 0.0);
    robots_.push_back(std::move(robot));
    return static_cast<int>(robots_.size()) - 1;
  }

  void SetState(int index, const std::vector<double>& q, const std::vector<double>& dq) override {
    Robot& robot = At(index);
    RequireJointVectorSize("q", q.size(), robot.q.size());
    RequireJointVectorSize("dq", dq.size(), robot.q.size());
    for (size_t j = 0; j < q.size(); ++j) {
      robot.q[j] = robot.moving[j] ? q[j] : 0.0;
      robot.dq[j] = robot.moving[j] ? dq[j] : 0.0;
    }
  }

  void SetVelocityCommand(int index, const std::vector<double>& dq_command) override {
    Robot& robot = At(index);
    RequireJointVectorSize("dq_command", dq_command.size(), robot.q.size());
    for (size_t j = 0; j < dq_command.size(); ++j) {
      robot.dq_command[j] = robot.moving[j] ? dq_command[j] : 0.0;
    }
  }

  void Step() override {
    const double dt = options_.dt;
    for (Robot& robot : robots_) {
      for (size_t j = 0; j < robot.q.size(); ++j) {
        robot.q[j] += robot.dq_command[j] * dt;
        robot.dq[j] = robot.dq_command[j];
      }
    }
  }

  void GetState(int index, std::vector<double>& q, std::vector<double>& dq) const override {
    const Robot& robot = At(index);
    RequireJointVectorSize("q", q.size(), robot.q.size());
    RequireJointVectorSize("dq", dq.size(), robot.q.size());
    q = robot.q;
    dq = robot.dq;
  }

  void GetJointEffort(int index, std::vector<double>& effort) const override {
    const Robot& robot = At(index);
    RequireJointVectorSize("effort", effort.size(), robot.q.size());
    std::fill(effort.begin(), effort.end(), 0.0);  // exact integration: no motor forces
  }

  Eigen::Isometry3d LinkWorldPose(int index, int link) const override {
    const Robot& robot = At(index);
    RequireLinkIndex(link, robot.model.links().size());
    return robot.X_W_root * kinematics::ComputeLinkPoses(robot.model, robot.q)[link];
  }

  long long solver_fallbacks() const override { return 0; }
  int robot_count() const override { return static_cast<int>(robots_.size()); }
  const EngineOptions& options() const override { return options_; }
  EngineKind kind() const override { return EngineKind::kKinematic; }

 private:
  struct Robot {
    kinematics::RobotModel model;
    Eigen::Isometry3d X_W_root;
    std::vector<bool> moving;        // per joint: not kFixed
    std::vector<double> q;           // [rad]
    std::vector<double> dq;          // [rad/s]
    std::vector<double> dq_command;  // [rad/s]
  };

  Robot& At(int index) {
    RequireRobotIndex(index, robot_count());
    return robots_[index];
  }
  const Robot& At(int index) const {
    RequireRobotIndex(index, robot_count());
    return robots_[index];
  }

  EngineOptions options_;
  std::vector<Robot> robots_;
};

}  // namespace

std::unique_ptr<PhysicsEngine> MakeKinematicEngine(const EngineOptions& options) {
  return std::make_unique<KinematicEngine>(options);
}

}  // namespace lc3sim::sim::internal
