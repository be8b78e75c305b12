// Controller fuzz (issue "Robustness"): hostile states straight into robust LC³ — random,
// rank-deficient and badly scaled Jacobians, zero-width joint ranges, huge velocities,
// states far beyond the limits, far and twisted references, NaN/Inf — and every command
// must be finite and within the acceleration limits, with and without the jerk limit, on pose
// and position tasks. The count can be raised without recompiling:
// LC3SIM_CONTROLLER_FUZZ_COUNT=1000000 ./control_test --gtest_filter='*Fuzz*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <random>

#include "lc3sim/common/heap.h"
#include "lc3sim/control/lc3.h"
#include "support/reference_controllers.h"

namespace lc3sim::control {
namespace {

long FuzzCount() {
  const char* text = std::getenv("LC3SIM_CONTROLLER_FUZZ_COUNT");
  return text != nullptr ? std::atol(text) : 20000;
}

struct FuzzCase {
  int dof;
  LpBackend backend;
  Lc3Parameters parameters;
};

TEST(Lc3FuzzTest, RobustCommandIsFiniteAndWithinAccelerationLimitsForHostileStates) {
  KeepHeapTop();
  const long count = FuzzCount();
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  std::normal_distribution<double> normal;
  auto log_uniform = [&](double lo_exp, double hi_exp) {
    return std::pow(10.0, lo_exp + (hi_exp - lo_exp) * fraction(rng));
  };
  long checked = 0, invalid = 0, recovered = 0, solver_failed = 0;
  int case_index = 0;
  const VelocitySource kSources[] = {VelocitySource::kCommanded, VelocitySource::kMeasured,
                                     VelocitySource::kFiltered};
  for (int dof : {6, 7}) {
    for (LpBackend backend : {LpBackend::kLpSolve, LpBackend::kSimplex}) {
      for (Lc3Objective objective : {Lc3Objective::kAligned, Lc3Objective::kDirection,
                                     Lc3Objective::kBox, Lc3Objective::kLinearFirst}) {
        // Limits: some joints with a zero-width range, others wide or tight.
        JointLimits limits;
        limits.q_min.resize(dof);
        limits.q_max.resize(dof);
        limits.dq_max.resize(dof);
        limits.ddq_max.resize(dof);
        for (int i = 0; i < dof; ++i) {
          const double centre = 2.0 * unit(rng);
          const double half = i == 1 ? 0.0 : log_uniform(-3, 1);
          limits.q_min[i] = centre - half;
          limits.q_max[i] = centre + half;
          limits.dq_max[i] = log_uniform(-1, 1);
          limits.ddq_max[i] = log_uniform(-1, 2);
        }
        limits.dq_min = -limits.dq_max;
        limits.ddq_min = -limits.ddq_max;
        limits.effort = Eigen::VectorXd::Constant(dof, 100.0);
        // Every other case jerk-limited (docs/controllers.md, "Jerk limit"), some joints
        // unbound: the jerk bound gives way, the acceleration bound never does.
        const bool jerk_limited = case_index % 2 == 1;
        limits.jerk_max = Eigen::VectorXd::Constant(dof, std::numeric_limits<double>::infinity());
        if (jerk_limited) {
          for (int i = 0; i < dof; ++i) {
            if (i != 2) limits.jerk_max[i] = log_uniform(-1, 4);
          }
        }
        Lc3Parameters parameters = Lc3Parameters::Robust();
        parameters.jerk_limit = jerk_limited;
        parameters.objective = objective;
        parameters.lp_backend = backend;
        parameters.task.pseudo_inverse =
            (checked / 7) % 2 ? PseudoInverseMethod::kSvd : PseudoInverseMethod::kLu;
        // half of the cases a position task (task.axes: position): the angular rows of J
        // zeroed inside the controller, on top of the zero rows drawn below
        parameters.task.axes = case_index % 4 >= 2 ? TaskAxes::kPosition : TaskAxes::kPose;
        parameters.velocity_source = kSources[case_index++ % 3];
        Lc3Controller lc3(parameters, limits);
        ControllerInput input(dof);
        ControllerOutput output(dof);
        Eigen::VectorXd previous_command(dof);
        const long per_case = count / 8;
        long failed_here = 0, invalid_here = 0;
        for (long k = 0; k < per_case; ++k) {
          // Jacobian: random, scaled over many decades, often rank-deficient.
          const double scale = log_uniform(-8, 3);
          for (int r = 0; r < 6; ++r)
            for (int c = 0; c < dof; ++c) input.J(r, c) = scale * normal(rng);
          if (fraction(rng) < 0.3) input.J.col(static_cast<int>(fraction(rng) * dof)).setZero();
          if (fraction(rng) < 0.2) input.J.row(static_cast<int>(fraction(rng) * 6)).setZero();
          if (fraction(rng) < 0.1) input.J.setZero();
          // State: inside, at, or far beyond the limits; velocities up to 1e3× the limit.
          for (int i = 0; i < dof; ++i) {
            const double beyond =
                fraction(rng) < 0.3 ? log_uniform(-3, 2) * (fraction(rng) < 0.5 ? -1 : 1) : 0.0;
            input.q[i] =
                limits.q_min[i] + (limits.q_max[i] - limits.q_min[i]) * fraction(rng) + beyond;
            input.dq[i] =
                limits.dq_max[i] * unit(rng) * (fraction(rng) < 0.3 ? log_uniform(0, 3) : 1.0);
            // half the time near the last command, as a joint that follows it is
            if (k > 0 && fraction(rng) < 0.5) input.dq[i] = previous_command[i] + 1e-3 * unit(rng);
          }
          // Poses: random orientation, positions up to 100 m apart.
          input.X_BE.setIdentity();
          input.X_BR.setIdentity();
          input.X_BE.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
          input.X_BR.linear() =
              Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
                  .normalized()
                  .toRotationMatrix();
          input.X_BR.translation() =
              log_uniform(-6, 2) * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
          input.V_BR_feedforward.setZero();
          bool poisoned = false;
          if (fraction(rng) < 0.02) {
            const double bad =
                fraction(rng) < 0.5 ? std::nan("") : std::numeric_limits<double>::infinity();
            input.dq[static_cast<int>(fraction(rng) * dof)] = bad;
            poisoned = true;
          }
          const Eigen::VectorXd v =
              test::ExpectedStepVelocity(parameters, input.dq, k > 0 ? &previous_command : nullptr);
          const StepStatus status = lc3.Step(input, output);
          previous_command = output.dq_command;
          invalid += status == StepStatus::kInvalidInput;
          recovered += status == StepStatus::kRecovered;
          solver_failed += status == StepStatus::kSolverFailed;
          failed_here += status == StepStatus::kSolverFailed;
          invalid_here += status == StepStatus::kInvalidInput;
          ASSERT_TRUE(output.dq_command.allFinite()) << "case " << k << " dof " << dof;
          for (int i = 0; i < dof; ++i) {
            if (!std::isfinite(input.dq[i])) continue;  // braking command: zero for that joint
            // relative to v; a braking command for invalid input brakes the measurement
            const double base = poisoned ? input.dq[i] : v[i];
            const double change = output.dq_command[i] - base;
            const double tolerance = 1e-9 * std::max(1.0, std::abs(base));
            ASSERT_GE(change, limits.ddq_min[i] * parameters.task.dt - tolerance)
                << "case " << k << " joint " << i;
            ASSERT_LE(change, limits.ddq_max[i] * parameters.task.dt + tolerance)
                << "case " << k << " joint " << i;
          }
          ASSERT_EQ(status == StepStatus::kInvalidInput, poisoned);
          ++checked;
        }
        // every LP failure and every invalid input is counted by the controller
        EXPECT_EQ(lc3.counters().solver_failed, failed_here);
        EXPECT_EQ(lc3.counters().invalid_input, invalid_here);
        EXPECT_EQ(lc3.counters().steps, per_case);
      }
    }
  }
  RecordProperty("states", static_cast<int>(checked));
  RecordProperty("solver_failed", static_cast<int>(solver_failed));
  std::printf(
      "controller fuzz: %ld states, %ld invalid input, %ld recovered, %ld LP failures (safe "
      "fallback)\n",
      checked, invalid, recovered, solver_failed);
  EXPECT_GE(checked, count - 8);
}

}  // namespace
}  // namespace lc3sim::control
