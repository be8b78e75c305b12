// Seeded random-state property tests of LC³ (issue: Core, "Done when").
#include <gtest/gtest.h>

#include "lc3sim/common/heap.h"
#include "lc3sim/control/lc3.h"
#include "lc3sim/scenario/robot_library.h"
#include "support/random_states.h"
#include "support/reference_controllers.h"

namespace lc3sim::control {
namespace {

constexpr int kStatesPerRobot = 10000;

// lp_solve's per-solve malloc/free would otherwise page-fault the heap top every step.
const bool kHeapKept = (KeepHeapTop(), true);
constexpr double kDt = 1e-3;

struct RobotCase {
  const char* robot;
  const char* base;
  const char* tip;
  std::vector<int> singular_joints;  // set near zero for near-singular states
};
const RobotCase kRobots[] = {{"ur10", "base_link", "tool0", {2, 4}},
                             {"baxter", "base", "right_hand", {3, 5}},
                             {"baxter", "base", "left_hand", {3, 5}}};

// Bounds on Δq̇ recomputed here from the limits, independently of the controller.
struct Bounds {
  double acceleration_lo, acceleration_hi;  // Eq. (6)
  double velocity_lo, velocity_hi;          // Eq. (7)
  double position_lo, position_hi;          // Eq. (9), tightened by viability when asked
};

Bounds JointBounds(const kinematics::JointLimits& L, int i, double q, double dq, bool viability) {
  Bounds b;
  b.acceleration_lo = L.ddq_min[i] * kDt;
  b.acceleration_hi = L.ddq_max[i] * kDt;
  b.velocity_lo = L.dq_min[i] - dq;
  b.velocity_hi = L.dq_max[i] - dq;
  b.position_lo = (L.q_min[i] - q) / kDt - 0.5 * L.ddq_max[i] * kDt - dq;
  b.position_hi = (L.q_max[i] - q) / kDt - 0.5 * L.ddq_min[i] * kDt - dq;
  if (viability) {
    // The next velocity v must satisfy q + vΔt + v²/(2a) ≤ q_max (and the mirror image).
    const double a_up = -L.ddq_min[i], a_down = L.ddq_max[i];
    const double room_up = L.q_max[i] - q, room_down = q - L.q_min[i];
    if (room_up >= 0) {
      b.position_hi =
          std::min(b.position_hi,
                   -a_up * kDt + std::sqrt(a_up * a_up * kDt * kDt + 2 * a_up * room_up) - dq);
    }
    if (room_down >= 0) {
      b.position_lo = std::max(
          b.position_lo,
          a_down * kDt - std::sqrt(a_down * a_down * kDt * kDt + 2 * a_down * room_down) - dq);
    }
  }
  return b;
}

bool Within(double x, double lo, double hi, double scale) {
  const double tolerance = 1e-9 * std::max(1.0, scale);
  return x >= lo - tolerance && x <= hi + tolerance;
}
bool Overlap(double lo1, double hi1, double lo2, double hi2) {
  return std::max(lo1, lo2) <= std::min(hi1, hi2);
}

TEST(Lc3PropertyTest, RobustCommandIsFiniteAndWithinLimitsWheneverReachable) {
  for (const RobotCase& c : kRobots) {
    const scenario::LoadedChain loaded = scenario::LoadChain(c.robot, c.base, c.tip);
    const auto& L = loaded.limits;
    const int n = loaded.chain.dof();
    for (PseudoInverseMethod method : {PseudoInverseMethod::kLu, PseudoInverseMethod::kSvd}) {
      Lc3Parameters parameters = Lc3Parameters::Robust();
      parameters.task.pseudo_inverse = method;
      Lc3Controller lc3(parameters, L);
      test::RandomStateGenerator states(loaded, c.singular_joints, 41);
      ControllerInput input(n);
      ControllerOutput output(n);
      Eigen::VectorXd previous_command(n);
      int velocity_checked = 0, position_checked = 0, recovered = 0;
      for (int k = 0; k < kStatesPerRobot; ++k) {
        const test::StateKind kind = states.NextKind();
        states.Fill(kind, input);
        // every other state close to the last command, so the tolerance is not always hit
        if (k % 2) input.dq = previous_command + 0.05 * (input.dq - previous_command);
        // the bounds hold relative to v, the velocity the step builds on
        const Eigen::VectorXd v =
            test::ExpectedStepVelocity(parameters, input.dq, k > 0 ? &previous_command : nullptr);
        const StepStatus status = lc3.Step(input, output);
        ASSERT_TRUE(status == StepStatus::kOk || status == StepStatus::kRecovered)
            << c.robot << " state " << k << ": " << ToString(status);
        ASSERT_TRUE(output.dq_command.allFinite()) << c.robot << " state " << k;
        previous_command = output.dq_command;
        recovered += status == StepStatus::kRecovered;
        for (int i = 0; i < n; ++i) {
          const double change = output.dq_command[i] - v[i];
          const Bounds b = JointBounds(L, i, input.q[i], v[i], true);
          ASSERT_TRUE(Within(change, b.acceleration_lo, b.acceleration_hi, 0))
              << c.robot << " state " << k << " joint " << i << ": commanded acceleration "
              << change / kDt << " outside [" << L.ddq_min[i] << ", " << L.ddq_max[i] << "]";
          if (Overlap(b.velocity_lo, b.velocity_hi, b.acceleration_lo, b.acceleration_hi)) {
            ++velocity_checked;
            ASSERT_TRUE(Within(change, b.velocity_lo, b.velocity_hi, std::abs(v[i])))
                << c.robot << " state " << k << " joint " << i << ": velocity reachable, not met";
            const double lo = std::max({b.velocity_lo, b.acceleration_lo, b.position_lo});
            const double hi = std::min({b.velocity_hi, b.acceleration_hi, b.position_hi});
            if (lo <= hi) {
              ++position_checked;
              ASSERT_TRUE(Within(change, b.position_lo, b.position_hi, std::abs(v[i])))
                  << c.robot << " state " << k << " joint " << i
                  << ": viable position bound reachable, not met";
            }
          }
        }
      }
      EXPECT_GT(recovered, kStatesPerRobot / 10) << "the corpus must exercise recovery";
      EXPECT_GT(position_checked, kStatesPerRobot) << "the corpus must exercise the bounds";
      RecordProperty(std::string(c.robot) + "_recovered", recovered);
      (void)velocity_checked;
    }
  }
}

TEST(Lc3PropertyTest, PaperModeMeetsEquations6To9WhenFeasibleAndReportsInfeasibility) {
  for (const RobotCase& c : kRobots) {
    const scenario::LoadedChain loaded = scenario::LoadChain(c.robot, c.base, c.tip);
    const auto& L = loaded.limits;
    const int n = loaded.chain.dof();
    Lc3Controller lc3(Lc3Parameters::Paper(), L);
    std::unique_ptr<LpSolver> reference = MakeLpSolver(LpBackend::kSimplex, n, 7);
    Eigen::VectorXd x(7);
    test::RandomStateGenerator states(loaded, c.singular_joints, 43);
    ControllerInput input(n);
    ControllerOutput output(n);
    int feasible = 0, infeasible = 0;
    for (int k = 0; k < kStatesPerRobot; ++k) {
      states.Fill(states.NextKind(), input);
      const StepStatus status = lc3.Step(input, output);
      ASSERT_TRUE(output.dq_command.allFinite());
      if (status == StepStatus::kOk) {
        ++feasible;
        for (int i = 0; i < n; ++i) {
          const double change = output.dq_command[i] - input.dq[i];
          const Bounds b = JointBounds(L, i, input.q[i], input.dq[i], false);
          const double scale = std::abs(input.dq[i]) + std::abs(b.position_hi);
          ASSERT_TRUE(Within(change, b.acceleration_lo, b.acceleration_hi, 0))
              << "Eq. (6), state " << k;
          ASSERT_TRUE(Within(change, b.velocity_lo, b.velocity_hi, scale))
              << "Eq. (7), state " << k;
          ASSERT_TRUE(Within(change, b.position_lo, b.position_hi, scale))
              << "Eq. (9), state " << k;
        }
      } else {
        ASSERT_EQ(status, StepStatus::kInfeasible) << "state " << k;
        ASSERT_EQ(output.dq_command, Eigen::VectorXd::Zero(n));
        ++infeasible;
        // An independent solver agrees that this LP has no solution.
        EXPECT_EQ(
            reference->Solve(lc3.last_lp_matrix(), lc3.last_lp_objective(), lc3.last_lp_row_lower(),
                             lc3.last_lp_row_upper(), lc3.last_lp_x_upper(), x, nullptr),
            LpStatus::kInfeasible)
            << "state " << k;
      }
    }
    EXPECT_EQ(lc3.counters().infeasible, infeasible);
    EXPECT_GT(infeasible, 100) << "the corpus must contain states outside the envelope";
    EXPECT_GT(feasible, 1000);
  }
}

// lp_solve's optimum against the project's own simplex on the same LPs.
TEST(Lc3PropertyTest, LpSolveOptimumEqualsAnIndependentSolver) {
  for (const RobotCase& c : kRobots) {
    const scenario::LoadedChain loaded = scenario::LoadChain(c.robot, c.base, c.tip);
    const int n = loaded.chain.dof();
    for (Lc3Parameters parameters : {Lc3Parameters::Paper(), Lc3Parameters::Robust()}) {
      Lc3Controller lc3(parameters, loaded.limits);
      const int columns = static_cast<int>(lc3.last_lp_objective().size());
      std::unique_ptr<LpSolver> reference = MakeLpSolver(LpBackend::kSimplex, n, columns);
      Eigen::VectorXd x(columns);
      test::RandomStateGenerator states(loaded, c.singular_joints, 47);
      ControllerInput input(n);
      ControllerOutput output(n);
      int compared = 0;
      for (int k = 0; k < 3000; ++k) {
        states.Fill(states.NextKind(), input);
        const StepStatus status = lc3.Step(input, output);
        double optimum = 0.0;
        const LpStatus verdict =
            reference->Solve(lc3.last_lp_matrix(), lc3.last_lp_objective(), lc3.last_lp_row_lower(),
                             lc3.last_lp_row_upper(), lc3.last_lp_x_upper(), x, &optimum);
        if (status == StepStatus::kInfeasible) {
          EXPECT_EQ(verdict, LpStatus::kInfeasible);
          continue;
        }
        ASSERT_EQ(verdict, LpStatus::kOptimal) << "state " << k;
        const double a = lc3.last_lp_optimum();
        EXPECT_LE(std::abs(a - optimum), 1e-9 * std::max({1.0, std::abs(a), std::abs(optimum)}))
            << c.robot << " " << lc3.mode() << " state " << k;
        ++compared;
      }
      EXPECT_GE(compared, 1000);
    }
  }
}

// Kinematic rollouts from fast, still-viable start states that head for a limit: robust
// LC³ never crosses a position limit and never exceeds an acceleration limit; paper LC³
// cannot brake in time and either violates the limit or commands a jump to zero.
TEST(Lc3PropertyTest, RobustModeStopsBeforeThePositionLimitFromFastStarts) {
  const scenario::LoadedChain loaded = scenario::LoadChain("ur10", "base_link", "tool0");
  const auto& L = loaded.limits;
  const int n = loaded.chain.dof();
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  kinematics::ChainData data(loaded.chain);
  int robust_violations = 0, paper_violations = 0;
  for (int start = 0; start < 36; ++start) {
    const int joint = start % n;
    ControllerInput initial(n);
    initial.q << 0.2, -1.2, 1.4, -1.5, -1.4, 0.3;
    const double speed = L.dq_max[joint] * (0.6 + 0.4 * unit(rng));
    const double braking = speed * speed / (2 * -L.ddq_min[joint]) + speed * kDt;
    initial.q[joint] = L.q_max[joint] - braking * (1.0 + 0.5 * unit(rng));
    initial.dq[joint] = speed;
    Eigen::VectorXd q_reference = initial.q;
    q_reference[joint] += 1.0;  // the target lies beyond the limit
    kinematics::ForwardKinematics(loaded.chain, q_reference, data);
    const Eigen::Isometry3d X_WR = data.X_BT;
    for (Lc3Parameters parameters : {Lc3Parameters::Robust(), Lc3Parameters::Paper()}) {
      Lc3Controller lc3(parameters, L);
      ControllerInput input = initial;
      ControllerOutput output(n);
      input.X_BR = X_WR;
      int violations = 0;
      for (int step = 0; step < 1500; ++step) {
        kinematics::ForwardKinematics(loaded.chain, input.q, data);
        kinematics::ComputeJacobian(loaded.chain, data);
        input.X_BE = data.X_BT;
        input.J = data.J_BT_B;
        lc3.Step(input, output);
        for (int i = 0; i < n; ++i) {
          const double acceleration = (output.dq_command[i] - input.dq[i]) / kDt;
          if (acceleration > L.ddq_max[i] * (1 + 1e-9) || acceleration < L.ddq_min[i] * (1 + 1e-9))
            ++violations;
        }
        input.q += output.dq_command * kDt;  // the kinematic engine
        input.dq = output.dq_command;
        for (int i = 0; i < n; ++i) {
          if (input.q[i] > L.q_max[i] + 1e-12 || input.q[i] < L.q_min[i] - 1e-12) ++violations;
        }
      }
      (parameters.recovery ? robust_violations : paper_violations) += violations;
    }
  }
  EXPECT_EQ(robust_violations, 0);
  EXPECT_GT(paper_violations, 0) << "the paper's one-step position bound cannot brake in time";
}

}  // namespace
}  // namespace lc3sim::control
