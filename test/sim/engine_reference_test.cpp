// The Bullet engine held, open loop, to states recorded from the engine it replaced (one
// btMultiBody per robot in a btMultiBodyDynamicsWorld, Bullet's own two-sided motors):
// UR10 and Baxter, every joint driven by a seeded command sequence that for a while
// saturates the motors, every 100th step's q and q̇ (test/sim/data/engine_open_loop_states.txt).
// Unlike shipped_batch_trace_test.cpp this does not depend on any controller. On the
// machine it was recorded on the engines agree bit for bit; elsewhere rounding may differ.
// LC3SIM_RECORD_ENGINE_REFERENCE=<file> writes the states there instead of comparing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lc3sim/sim/physics_engine.h"
#include "sim/sim_test_models.h"

namespace lc3sim::sim {
namespace {

constexpr int kSteps = 4000;
constexpr int kStride = 100;
constexpr double kTolerance = 1e-12;  // on q [rad] and q̇ [rad/s]

std::string ReferencePath() {
  return std::string(LC3SIM_SOURCE_DIR) + "/test/sim/data/engine_open_loop_states.txt";
}

// "<robot> <step> <q…> <q̇…>" for every kStride-th step and the last one.
std::vector<std::string> OpenLoopStates(const char* name, unsigned seed) {
  const kinematics::RobotModel model = test::LoadBuiltin(name);
  EngineOptions options;
  auto engine = MakePhysicsEngine(options);
  const int robot = engine->AddRobot(model, Eigen::Isometry3d::Identity());
  const test::CommandSequence commands(model, seed);
  const size_t n = model.joints().size();
  std::vector<double> command(n), q(n), dq(n);
  std::vector<std::string> lines;
  for (int step = 0; step < kSteps; ++step) {
    commands.Fill(step, options.dt, command);
    if (step >= 1000 && step < 1200) {
      for (double& value : command) value *= 20.0;  // beyond what the efforts can follow
    }
    engine->SetVelocityCommand(robot, command);
    engine->Step();
    if (step % kStride != 0 && step != kSteps - 1) continue;
    engine->GetState(robot, q, dq);
    std::string line = std::string(name) + " " + std::to_string(step);
    for (double value : q) line += " " + test::Number(value);
    for (double value : dq) line += " " + test::Number(value);
    lines.push_back(line);
  }
  EXPECT_EQ(engine->solver_fallbacks(), 0);
  return lines;
}

std::vector<double> Numbers(const std::string& line, std::string* head) {
  std::istringstream fields(line);
  std::string robot, step;
  fields >> robot >> step;
  *head = robot + " " + step;
  std::vector<double> values;
  for (double value = 0.0; fields >> value;) values.push_back(value);
  return values;
}

TEST(EngineReferenceTest, BulletStepsThroughTheRecordedOpenLoopStatesWithin1e12) {
  std::vector<std::string> lines = OpenLoopStates("ur10", 51);
  for (std::string& line : OpenLoopStates("baxter", 53)) lines.push_back(std::move(line));
  if (const char* record = std::getenv("LC3SIM_RECORD_ENGINE_REFERENCE");
      record != nullptr && *record) {
    std::ofstream out(record);
    out << "# q [rad] then dq [rad/s] of every joint; read by engine_reference_test.cpp\n";
    for (const std::string& line : lines) out << line << "\n";
    GTEST_SKIP() << "recorded the reference to " << record;
  }
  std::ifstream in(ReferencePath());
  std::vector<std::string> expected;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') expected.push_back(line);
  }
  ASSERT_EQ(lines.size(), expected.size()) << ReferencePath();
  double worst = 0.0;
  for (size_t s = 0; s < lines.size(); ++s) {
    std::string head, expected_head;
    const std::vector<double> values = Numbers(lines[s], &head);
    const std::vector<double> reference = Numbers(expected[s], &expected_head);
    ASSERT_EQ(head, expected_head);
    ASSERT_EQ(values.size(), reference.size()) << head;
    for (size_t i = 0; i < values.size(); ++i)
      worst = std::max(worst, std::abs(values[i] - reference[i]));
  }
  std::printf("open loop: %zu samples, largest difference %.3g\n", lines.size(), worst);
  EXPECT_LE(worst, kTolerance);
}

}  // namespace
}  // namespace lc3sim::sim
