// ComputeMetrics on small synthetic run records (a few steps, one or two joints), against
// values computed by hand from README's metrics table.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lc3sim/metrics/metrics.h"

namespace lc3sim::metrics {
namespace {

Eigen::VectorXd V(std::initializer_list<double> values) {
  Eigen::VectorXd v(values.size());
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

// Two joints, Δt = 0.1 s, four steps: q ∈ [−1, 1] × [−2, 2], |q̇| ≤ 1, |q̈| ≤ 10.
// Joint 0 speeds up and ends beyond its position limit (measured) and its velocity limit;
// the command brakes it at once (−15 rad/s², Eq. 5). Joint 1 rests at 0.5.
runner::RunRecord TwoJointRecord() {
  runner::RunRecord record;
  record.dt = 0.1;
  record.t = {0.0, 0.1, 0.2, 0.3};
  runner::ChainRecord c;
  c.name = "arm";
  c.controller = "lc3";
  c.mode = "robust";
  c.variant = "lc3_robust";
  c.joint_names = {"j0", "j1"};
  c.dof = 2;
  c.limits.q_min = V({-1, -2});
  c.limits.q_max = V({1, 2});
  c.limits.dq_min = V({-1, -1});
  c.limits.dq_max = V({1, 1});
  c.limits.ddq_min = V({-10, -10});
  c.limits.ddq_max = V({10, 10});
  c.position_tolerance = 0.01;
  c.orientation_tolerance = 0.1;
  c.q = {0.0, 0.5, 0.05, 0.5, 0.15, 0.5, 1.2, 0.5};
  c.dq = {0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 1.5, 0.0};
  c.dq_cmd = {0.5, 0.0, 1.0, 0.0, 1.2, 0.0, 0.0, 0.0};
  c.true_q = {0.0, 0.5, 0.05, 0.5, 0.15, 0.5, 0.9, 0.5};  // the measurement overshoots
  c.true_dq = c.dq;
  c.position_error = {0.3, 0.2, 0.005, 0.004};
  c.orientation_error = {0.5, 0.2, 0.05, 0.01};
  c.ee_position = {{0, 0, 0}, {0.1, 0.02, 0}, {0.19, 0, 0}, {0.205, 0, 0}};
  c.segment = {0, 0, 0, 0};
  c.segment_start = {{0, 0, 0}};
  c.segment_end = {{0.3, 0, 0}};
  c.controller_time_us = {3.0, 1.0, 10.0, 2.0};
  c.counters.lp_solves = 4;
  c.counters.infeasible = 1;
  c.counters.recovered = 2;
  c.counters.direction_blocked = 4;
  c.counters.task_priority = 3;
  c.counters.velocity_fallbacks = 1;
  record.chains.push_back(c);
  return record;
}

TEST(ComputeMetricsTest, CountsStepsBeyondEachLimitPerSignalGroup) {
  const runner::RunRecord record = TwoJointRecord();
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  // commanded: q + q̇_u Δt is 1.2 at the last step; q̇_u 1.2 at step 2; (q̇_u − q̇_a)/Δt is
  // 5, 5, 2, −15.
  EXPECT_EQ(m.commanded.violations.position, 1);
  EXPECT_NEAR(m.commanded.max_violation.position, 0.2, 1e-12);
  EXPECT_EQ(m.commanded.violations.velocity, 1);
  EXPECT_NEAR(m.commanded.max_violation.velocity, 0.2, 1e-12);
  EXPECT_NEAR(m.commanded.peak_ratio.velocity, 1.2, 1e-12);
  EXPECT_EQ(m.commanded.violations.acceleration, 1);
  EXPECT_NEAR(m.commanded.max_violation.acceleration, 5.0, 1e-9);
  EXPECT_NEAR(m.commanded.peak_ratio.acceleration, 1.5, 1e-12);
  // actual (measured): q 1.2 and q̇ 1.5 at the last step; q̈ 5 from step to step.
  EXPECT_EQ(m.actual.violations.position, 1);
  EXPECT_NEAR(m.actual.max_violation.position, 0.2, 1e-12);
  EXPECT_EQ(m.actual.violations.velocity, 1);
  EXPECT_NEAR(m.actual.peak_ratio.velocity, 1.5, 1e-12);
  EXPECT_EQ(m.actual.violations.acceleration, 0);
  EXPECT_NEAR(m.actual.peak_ratio.acceleration, 0.5, 1e-12);
  // true (simulated): q ends at 0.9, inside; the same velocities.
  EXPECT_EQ(m.true_state.violations.position, 0);
  EXPECT_EQ(m.true_state.violations.velocity, 1);
  // command_change: from the simulated start velocity 0: 5, 5, 2, then (0 − 1.2)/0.1 = −12.
  EXPECT_EQ(m.command_change.violations.acceleration, 1);
  EXPECT_NEAR(m.command_change.max_violation.acceleration, 2.0, 1e-9);
  EXPECT_NEAR(m.command_change.peak_ratio.acceleration, 1.2, 1e-12);
}

// The jerk block: joint 0's second differences −30 (step 2) and −140 (step 3) rad/s³
// against its limit on the `ok` steps only; joint 1 has none.
TEST(ComputeMetricsTest, JerkUsageCountsOkStepsAgainstTheJerkLimit) {
  runner::RunRecord record = TwoJointRecord();
  runner::ChainRecord& c = record.chains[0];
  c.status = {control::StepStatus::kOk, control::StepStatus::kOk, control::StepStatus::kOk,
              control::StepStatus::kRecovered};
  c.counters.jerk_relaxed = 1;
  c.limits.jerk_max = V({100.0, std::numeric_limits<double>::infinity()});
  ChainMetrics m = ComputeMetrics(record, c);
  EXPECT_EQ(m.jerk.violations, 0);
  EXPECT_NEAR(m.jerk.peak_ratio, 0.3, 1e-9);  // step 3 (−140) is a recovery step
  EXPECT_EQ(m.jerk.relaxed, 1);
  c.limits.jerk_max[0] = 20.0;
  m = ComputeMetrics(record, c);
  EXPECT_EQ(m.jerk.violations, 1);
  EXPECT_NEAR(m.jerk.peak_ratio, 1.5, 1e-9);
  c.status.back() = control::StepStatus::kOk;
  EXPECT_EQ(ComputeMetrics(record, c).jerk.violations, 2);
  c.limits.jerk_max.resize(0);  // no jerk limit
  EXPECT_EQ(ComputeMetrics(record, c).jerk.violations, 0);
  EXPECT_EQ(ComputeMetrics(record, c).jerk.peak_ratio, 0.0);
}

// The effort block: joint 0 (effort 10 N·m) at −4, 10 (its cap), 9.99999999995 (within
// the 1e-9 tolerance of it) and 2; joint 1 unlimited (not counted) though its motor
// pushes 1e3.
TEST(ComputeMetricsTest, EffortUsageCountsStepsWithAMotorAtItsCap) {
  runner::RunRecord record = TwoJointRecord();
  runner::ChainRecord& c = record.chains[0];
  c.limits.effort = V({10.0, std::numeric_limits<double>::infinity()});
  c.effort = {-4.0, 1e3, 10.0, 0.0, 9.99999999995, -1e3, 2.0, 0.0};
  ChainMetrics m = ComputeMetrics(record, c);
  EXPECT_EQ(m.effort.saturated_steps, 2);
  EXPECT_DOUBLE_EQ(m.effort.peak_ratio, 1.0);
  EXPECT_EQ(m.joint_peak_ratio.effort, std::vector<double>({1.0, 0.0}));
  c.effort[2] = -10.0;  // the cap on the other side
  c.effort[4] = 9.99;   // below it
  m = ComputeMetrics(record, c);
  EXPECT_EQ(m.effort.saturated_steps, 1);
  // a replay has no effort samples, the kinematic engine only zeros
  c.effort.clear();
  m = ComputeMetrics(record, c);
  EXPECT_EQ(m.effort.saturated_steps, 0);
  EXPECT_EQ(m.effort.peak_ratio, 0.0);
  EXPECT_EQ(m.joint_peak_ratio.effort, std::vector<double>({0.0, 0.0}));
}

TEST(ComputeMetricsTest, ConvergenceSettlingAndFinalErrors) {
  const runner::RunRecord record = TwoJointRecord();
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  // Within 1 cm and 0.1 rad from step 2 to the end.
  EXPECT_TRUE(m.converged);
  EXPECT_DOUBLE_EQ(m.convergence_time_s, 0.2);
  // Within 1 cm of where the tip ends (0.205, 0, 0) only at the last step (step 2 is 15 mm off).
  EXPECT_DOUBLE_EQ(m.settling_time_s, 0.3);
  EXPECT_DOUBLE_EQ(m.final_position_error_m, 0.004);
  EXPECT_DOUBLE_EQ(m.final_orientation_error_rad, 0.01);
}

// A position task leaves the orientation free: convergence is the position tolerance's
// alone. With the orientation 0.5 rad off throughout, a pose task never converges and a
// position task converges from step 2 (within 1 cm from there on), as before.
TEST(ComputeMetricsTest, APositionTaskConvergesOnThePositionAlone) {
  runner::RunRecord record = TwoJointRecord();
  record.chains[0].orientation_error = {0.5, 0.5, 0.5, 0.5};
  EXPECT_FALSE(ComputeMetrics(record, record.chains[0]).converged);
  record.chains[0].task_axes = control::TaskAxes::kPosition;
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  EXPECT_TRUE(m.converged);
  EXPECT_DOUBLE_EQ(m.convergence_time_s, 0.2);
  EXPECT_DOUBLE_EQ(m.final_orientation_error_rad, 0.5);  // still reported
}

TEST(ComputeMetricsTest, PathJerkCentringCountersAndTiming) {
  const runner::RunRecord record = TwoJointRecord();
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  EXPECT_NEAR(m.path.length_m, std::sqrt(0.0104) + std::sqrt(0.0085) + 0.015, 1e-12);
  EXPECT_NEAR(m.path.max_deviation_m, 0.02, 1e-12);  // step 1, off the x axis
  // Second differences of q̇_u, joint 0: (1.2 − 2 + 0.5)/0.01 = −30, (0 − 2.4 + 1)/0.01 = −140;
  // joint 1: 0, 0. RMS over the four.
  EXPECT_NEAR(m.jerk_rms, std::sqrt((30.0 * 30.0 + 140.0 * 140.0) / 4.0), 1e-9);
  // Mean of |q − q_c| / half range (simulated q): (0/1 + 0.5/2)/2 and (0.9/1 + 0.5/2)/2.
  EXPECT_DOUBLE_EQ(m.joint_centring.at_start, 0.125);
  EXPECT_DOUBLE_EQ(m.joint_centring.at_end, 0.575);
  {
    // A continuous joint (no range, no centre) is left out of the mean, not made NaN of it:
    // joint 1 alone, 0.5/2 at both ends; with no ranged joint at all, NaN (null).
    runner::RunRecord unlimited = TwoJointRecord();
    unlimited.chains[0].limits.q_min[0] = -std::numeric_limits<double>::infinity();
    unlimited.chains[0].limits.q_max[0] = std::numeric_limits<double>::infinity();
    const ChainMetrics one = ComputeMetrics(unlimited, unlimited.chains[0]);
    EXPECT_DOUBLE_EQ(one.joint_centring.at_start, 0.25);
    EXPECT_DOUBLE_EQ(one.joint_centring.at_end, 0.25);
    unlimited.chains[0].limits.q_min[1] = -std::numeric_limits<double>::infinity();
    unlimited.chains[0].limits.q_max[1] = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(std::isnan(ComputeMetrics(unlimited, unlimited.chains[0]).joint_centring.at_end));
  }
  ASSERT_EQ(m.final_q.size(), 2u);
  EXPECT_DOUBLE_EQ(m.final_q[0], 0.9);
  EXPECT_EQ(m.lp.solves, 4);
  EXPECT_EQ(m.lp.infeasible, 1);
  EXPECT_EQ(m.lp.recovered, 2);
  EXPECT_EQ(m.lp.direction_blocked, 4);
  EXPECT_EQ(m.lp.task_priority, 3);
  EXPECT_EQ(m.velocity_fallback_steps, 1);
  EXPECT_DOUBLE_EQ(m.controller_time_us.mean, 4.0);
  EXPECT_DOUBLE_EQ(m.controller_time_us.p50, 3.0);  // sorted 1, 2, 3, 10
  EXPECT_DOUBLE_EQ(m.controller_time_us.max, 10.0);
  EXPECT_EQ(m.joints, (std::vector<std::string>{"j0", "j1"}));
  EXPECT_DOUBLE_EQ(m.dt, 0.1);
}

// One joint, two targets: segment 0 to (1, 0, 0), then segment 1 to (1, 1, 0).
runner::RunRecord TwoTargetRecord() {
  runner::RunRecord record = TwoJointRecord();
  runner::ChainRecord& c = record.chains[0];
  c.dof = 1;
  c.joint_names = {"j0"};
  for (Eigen::VectorXd* limit : {&c.limits.q_min, &c.limits.q_max, &c.limits.dq_min,
                                 &c.limits.dq_max, &c.limits.ddq_min, &c.limits.ddq_max})
    limit->conservativeResize(1);
  c.q = {0.0, 0.0, 0.0, 0.0};
  c.dq = c.dq_cmd = c.true_dq = {0.0, 0.0, 0.0, 0.0};
  c.true_q = c.q;
  c.position_error = {0.001, 0.001, 0.001, 0.001};
  c.orientation_error = {0.0, 0.0, 0.0, 0.0};
  c.segment = {0, 0, 1, 1};
  c.segment_start = {{0, 0, 0}, {1, 0, 0}};
  c.segment_end = {{1, 0, 0}, {1, 1, 0}};
  const double nan = std::nan("");
  c.ee_position = {{0, 0.1, 0}, {nan, nan, nan}, {1.2, 0.5, 0}, {1, 1, 0}};
  return record;
}

TEST(ComputeMetricsTest, ConvergenceCountsOnlyTheFinalTarget) {
  const runner::RunRecord record = TwoTargetRecord();
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  // Within tolerance throughout, but the final target is active from step 2.
  EXPECT_TRUE(m.converged);
  EXPECT_DOUBLE_EQ(m.convergence_time_s, 0.2);
  EXPECT_EQ(m.actual.violations.position + m.commanded.violations.velocity, 0);
  EXPECT_DOUBLE_EQ(m.jerk_rms, 0.0);
}

TEST(ComputeMetricsTest, PathDeviationIsFromTheActiveSegmentAndSkipsNonFiniteSamples) {
  const runner::RunRecord record = TwoTargetRecord();
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  // Step 0 is 0.1 off segment 0; step 2 is 0.2 off segment 1 (x = 1); step 1 is NaN.
  EXPECT_NEAR(m.path.max_deviation_m, 0.2, 1e-12);
  // Only the step from 2 to 3 is finite: ‖(−0.2, 0.5, 0)‖.
  EXPECT_NEAR(m.path.length_m, std::sqrt(0.29), 1e-12);
}

TEST(ComputeMetricsTest, AChainThatDoesNotEndOnItsLastTargetNeverConverges) {
  runner::RunRecord record = TwoJointRecord();
  record.chains[0].final_target_is_last_segment = false;
  ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  EXPECT_FALSE(m.converged);
  EXPECT_TRUE(std::isnan(m.convergence_time_s));
  record = TwoJointRecord();
  record.chains[0].position_error.back() = 0.02;  // off at the end
  m = ComputeMetrics(record, record.chains[0]);
  EXPECT_FALSE(m.converged);
  EXPECT_TRUE(std::isnan(m.convergence_time_s));
}

TEST(ComputeMetricsTest, ACircleReferenceDeviatesByItsPositionError) {
  runner::RunRecord record = TwoJointRecord();
  record.chains[0].segment_start.clear();
  record.chains[0].segment_end.clear();
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  EXPECT_DOUBLE_EQ(m.path.max_deviation_m, 0.3);  // the largest position error
}

TEST(ComputeMetricsTest, RoundingBeyondALimitIsNotAViolation) {
  runner::RunRecord record = TwoTargetRecord();
  record.chains[0].dq_cmd = {1.0 + 1e-12, 0.0, 0.0, 0.0};
  record.chains[0].dq = record.chains[0].true_dq = {1.0 + 1e-12, 0.0, 0.0, 0.0};
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  EXPECT_EQ(m.commanded.violations.velocity, 0);
  EXPECT_EQ(m.actual.violations.velocity, 0);
  EXPECT_DOUBLE_EQ(m.commanded.max_violation.velocity, 0.0);
  EXPECT_GT(m.commanded.peak_ratio.velocity, 1.0);  // the ratio is as measured
}

TEST(ComputeMetricsTest, AnEmptyRecordGivesOnlyTheChainsIdentityAndCounters) {
  runner::RunRecord record = TwoJointRecord();
  runner::ChainRecord& c = record.chains[0];
  c.position_error.clear();
  const ChainMetrics m = ComputeMetrics(record, c);
  EXPECT_EQ(m.chain, "arm");
  EXPECT_EQ(m.variant, "lc3_robust");
  EXPECT_EQ(m.lp.solves, 4);
  EXPECT_EQ(m.commanded.violations.position, 0);
  EXPECT_TRUE(m.final_q.empty());
  ASSERT_EQ(m.q_max.size(), 2u);
  EXPECT_DOUBLE_EQ(m.q_max[1], 2.0);
}

TEST(ComputeMetricsTest, PeakRatiosPerJointAreTheJointWiseMaxima) {
  const runner::RunRecord record = TwoJointRecord();
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  const JointPeakRatios& p = m.joint_peak_ratio;
  using Values = std::vector<double>;
  // joint 0: q̇_u 0.5, 1, 1.2, 0; (q̇_u − q̇_a)/Δt 5, 5, 2, −15 against 10; joint 1 rests.
  EXPECT_EQ(p.commanded_velocity, (Values{1.2, 0.0}));
  EXPECT_EQ(p.commanded_acceleration, (Values{1.5, 0.0}));
  // measured q̇ up to 1.5, its differences 5 per step; the same simulated
  EXPECT_EQ(p.actual_velocity, (Values{1.5, 0.0}));
  EXPECT_NEAR(p.actual_acceleration[0], 0.5, 1e-12);
  EXPECT_EQ(p.true_velocity, p.actual_velocity);
  EXPECT_EQ(p.true_acceleration, p.actual_acceleration);
  // command to command: 5, 5, 2, −12
  EXPECT_NEAR(p.command_change_acceleration[0], 1.2, 1e-12);
  EXPECT_EQ(p.command_change_acceleration[1], 0.0);
  // the chain's peak is the largest joint's
  EXPECT_DOUBLE_EQ(m.commanded.peak_ratio.acceleration, p.commanded_acceleration[0]);
}

// The tip trails a reference moving along x at 1 m/s by 5 cm (50 ms) after a 0.1 s ramp.
runner::RunRecord MovingReferenceRecord() {
  runner::RunRecord record = TwoJointRecord();
  runner::ChainRecord& c = record.chains[0];
  c.segment_start.clear();
  c.segment_end.clear();
  c.moving_reference = true;
  c.tracking_start_s = 0.1;
  c.reference_position = {{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}, {0.3, 0, 0}};
  c.ee_position = {{0, 0, 0}, {0.05, 0, 0}, {0.15, 0, 0}, {0.25, 0, 0}};
  c.position_error = {0.0, 0.05, 0.05, 0.05};
  c.orientation_error = {0.0, 0.01, 0.02, 0.03};
  return record;
}

TEST(ComputeMetricsTest, TrackingAMovingReferenceFromTheEndOfItsRamp) {
  const runner::RunRecord record = MovingReferenceRecord();
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  // steps 1–3 are tracked
  EXPECT_NEAR(m.tracking.position_rms_m, 0.05, 1e-12);
  EXPECT_NEAR(m.tracking.position_max_m, 0.05, 1e-12);
  EXPECT_NEAR(m.tracking.orientation_rms_rad, std::sqrt((1.0 + 4.0 + 9.0) * 1e-4 / 3.0), 1e-12);
  EXPECT_NEAR(m.tracking.orientation_max_rad, 0.03, 1e-12);
  // steps 1 and 2 have both neighbours: v_R = 1 m/s, (p_R − p_E)·v_R/|v_R|² = 0.05 s
  EXPECT_NEAR(m.tracking.mean_lag_s, 0.05, 1e-12);
  EXPECT_FALSE(m.converged);  // 5 cm off, the tolerance is 1 cm
}

TEST(ComputeMetricsTest, AMovingReferenceConvergesWhenTrackedWithinTheTolerances) {
  runner::RunRecord record = MovingReferenceRecord();
  record.chains[0].position_error = {0.05, 0.02, 0.005, 0.004};
  record.chains[0].orientation_error = {0.0, 0.0, 0.05, 0.05};
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  EXPECT_TRUE(m.converged);
  EXPECT_DOUBLE_EQ(m.convergence_time_s, 0.2);
}

TEST(ComputeMetricsTest, TrackingATargetSequenceFromWhenEachTargetIsReached) {
  runner::RunRecord record = TwoTargetRecord();
  runner::ChainRecord& c = record.chains[0];
  c.position_error = {0.3, 0.005, 0.2, 0.004};  // target 0 reached at 0.1 s, 1 at 0.3 s
  c.orientation_error = {0.5, 0.02, 0.3, 0.01};
  const ChainMetrics m = ComputeMetrics(record, c);
  // tracked: steps 1 and 3
  EXPECT_NEAR(m.tracking.position_rms_m, std::sqrt((25.0 + 16.0) * 1e-6 / 2.0), 1e-12);
  EXPECT_NEAR(m.tracking.position_max_m, 0.005, 1e-12);
  EXPECT_NEAR(m.tracking.orientation_rms_rad, std::sqrt((4.0 + 1.0) * 1e-4 / 2.0), 1e-12);
  EXPECT_NEAR(m.tracking.orientation_max_rad, 0.02, 1e-12);
  // target 0: active from 0 s, reached at 0.1 s; target 1: from 0.2 s, reached at 0.3 s
  EXPECT_NEAR(m.tracking.mean_lag_s, 0.1, 1e-12);
  EXPECT_EQ(m.tracking.targets_missed, 0);
}

// A target never reached is left out of the tracking values, and counted: missing it had
// given a better RMS than reaching it, and nothing said so.
TEST(ComputeMetricsTest, ATargetNeverReachedIsCountedAsMissed) {
  runner::RunRecord record = TwoTargetRecord();
  runner::ChainRecord& c = record.chains[0];
  c.position_error = {0.3, 0.02, 0.2, 0.004};  // target 0 never within 0.01 m, 1 at 0.3 s
  c.orientation_error = {0.5, 0.02, 0.3, 0.01};
  const ChainMetrics m = ComputeMetrics(record, c);
  EXPECT_EQ(m.tracking.targets_missed, 1);
  EXPECT_NEAR(m.tracking.position_rms_m, 0.004, 1e-12);  // step 3 alone
  EXPECT_NEAR(m.tracking.mean_lag_s, 0.1, 1e-12);        // target 1's lag alone
  c.position_error = {0.3, 0.02, 0.2, 0.04};
  EXPECT_EQ(ComputeMetrics(record, c).tracking.targets_missed, 2);
}

TEST(ComputeMetricsTest, OneFixedTargetHasNoTrackingMetrics) {
  const runner::RunRecord record = TwoJointRecord();
  const ChainMetrics m = ComputeMetrics(record, record.chains[0]);
  EXPECT_TRUE(std::isnan(m.tracking.position_rms_m));
  EXPECT_TRUE(std::isnan(m.tracking.mean_lag_s));
}

}  // namespace
}  // namespace lc3sim::metrics
