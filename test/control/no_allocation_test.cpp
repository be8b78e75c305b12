// A controller step allocates no heap memory (docs/architecture.md): every malloc is counted while
// steps run over varied states, including recovery, infeasible and invalid-input steps.
#include <gtest/gtest.h>

#include "lc3sim/control/dls.h"
#include "lc3sim/control/lc3.h"
#include "lc3sim/scenario/robot_library.h"
#include "support/allocation_counter.h"
#include "support/blocked_start.h"
#include "support/kinematic_servo.h"
#include "support/random_states.h"

namespace lc3sim::control {
namespace {

long long AllocationsDuringSteps(Controller& controller, const scenario::LoadedChain& loaded) {
  const int n = loaded.chain.dof();
  test::RandomStateGenerator states(loaded, {3, 4}, 61);
  std::vector<ControllerInput> inputs;
  for (int k = 0; k < 200; ++k) {
    inputs.emplace_back(n);
    states.Fill(states.NextKind(), inputs.back());
  }
  inputs[7].q[1] = std::nan("");  // an invalid-input step too
  ControllerOutput output(n);
  controller.Step(inputs[0], output);  // first touch of lazily initialised statics
  test::ArmAllocationCounter();
  for (const ControllerInput& input : inputs) controller.Step(input, output);
  return test::DisarmAllocationCounter();
}

class NoAllocationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::kAllocationCounterAvailable) GTEST_SKIP() << "malloc is owned by AddressSanitizer";
  }
};

TEST_F(NoAllocationTest, DlsStepAllocatesNothing) {
  for (const auto& loaded : {scenario::LoadChain("ur10", "base_link", "tool0"),
                             scenario::LoadChain("baxter", "base", "right_hand")}) {
    for (PseudoInverseMethod method : {PseudoInverseMethod::kLu, PseudoInverseMethod::kSvd}) {
      for (NullspaceProjector projector :
           {NullspaceProjector::kDamped, NullspaceProjector::kExact}) {
        DlsParameters parameters;
        parameters.task.pseudo_inverse = method;
        parameters.nullspace = projector;
        DlsController dls(parameters, loaded.limits);
        EXPECT_EQ(AllocationsDuringSteps(dls, loaded), 0)
            << ToString(method) << " " << ToString(projector);
      }
    }
  }
}

// Every velocity source, and the exact projector on both of its routes (the near-singular
// states take the eigen-decomposition).
TEST_F(NoAllocationTest, RobustLc3StepAllocatesNothingWithEveryVelocitySource) {
  const auto loaded = scenario::LoadChain("baxter", "base", "right_hand");
  for (VelocitySource source :
       {VelocitySource::kMeasured, VelocitySource::kCommanded, VelocitySource::kFiltered}) {
    Lc3Parameters parameters = Lc3Parameters::Robust();
    parameters.velocity_source = source;
    Lc3Controller lc3(parameters, loaded.limits);
    EXPECT_EQ(AllocationsDuringSteps(lc3, loaded), 0) << ToString(source);
  }
}

TEST_F(NoAllocationTest, Lc3StepWithTheSimplexBackendAllocatesNothing) {
  for (const auto& loaded : {scenario::LoadChain("ur10", "base_link", "tool0"),
                             scenario::LoadChain("baxter", "base", "right_hand")}) {
    for (Lc3Parameters parameters : {Lc3Parameters::Paper(), Lc3Parameters::Robust()}) {
      for (PseudoInverseMethod method : {PseudoInverseMethod::kLu, PseudoInverseMethod::kSvd}) {
        parameters.task.pseudo_inverse = method;
        parameters.lp_backend = LpBackend::kSimplex;
        Lc3Controller lc3(parameters, loaded.limits);
        EXPECT_EQ(AllocationsDuringSteps(lc3, loaded), 0) << lc3.mode() << " " << ToString(method);
      }
    }
  }
}

// A position task (TaskAxes::kPosition): the task Jacobian is a copy into the controller's
// member, and the exact projector lifts the zero rows' eigenpairs.
TEST_F(NoAllocationTest, EveryControllerOnAPositionTaskAllocatesNothing) {
  for (const auto& loaded : {scenario::LoadChain("ur10", "base_link", "tool0"),
                             scenario::LoadChain("baxter", "base", "right_hand")}) {
    DlsParameters dls_parameters;
    dls_parameters.task.axes = TaskAxes::kPosition;
    DlsController dls(dls_parameters, loaded.limits);
    EXPECT_EQ(AllocationsDuringSteps(dls, loaded), 0);
    for (Lc3Parameters parameters : {Lc3Parameters::Paper(), Lc3Parameters::Robust()}) {
      parameters.task.axes = TaskAxes::kPosition;
      Lc3Controller lc3(parameters, loaded.limits);
      EXPECT_EQ(AllocationsDuringSteps(lc3, loaded), 0) << lc3.mode();
    }
  }
}

// An arm of fewer than 6 joints (the UR10 cut at its first wrist link: 4 joints) takes
// the n × n test of the exact projector, and the LP solvers' general sizes.
TEST_F(NoAllocationTest, EveryControllerOnAFourJointChainAllocatesNothing) {
  const auto loaded = scenario::LoadChain("ur10", "base_link", "wrist_1_link");
  ASSERT_EQ(loaded.chain.dof(), 4);
  for (PseudoInverseMethod method : {PseudoInverseMethod::kLu, PseudoInverseMethod::kSvd}) {
    for (Lc3Parameters parameters : {Lc3Parameters::Paper(), Lc3Parameters::Robust()}) {
      parameters.task.pseudo_inverse = method;
      Lc3Controller lc3(parameters, loaded.limits);
      EXPECT_EQ(AllocationsDuringSteps(lc3, loaded), 0) << lc3.mode() << " " << ToString(method);
    }
    DlsParameters dls_parameters;
    dls_parameters.task.pseudo_inverse = method;
    dls_parameters.nullspace = NullspaceProjector::kExact;
    DlsController dls(dls_parameters, loaded.limits);
    EXPECT_EQ(AllocationsDuringSteps(dls, loaded), 0) << "dls " << ToString(method);
  }
}

// The jerk limit's path (windows, ramp-aware bounds, the viability bisection, the prediction,
// relaxation) on every objective; the random states make it bind and give way, which the
// counters confirm.
TEST_F(NoAllocationTest, RobustLc3StepWithAJerkLimitAllocatesNothing) {
  for (const auto& name : {"ur10", "baxter"}) {
    scenario::LoadedChain loaded = std::string(name) == "ur10"
                                       ? scenario::LoadChain("ur10", "base_link", "tool0")
                                       : scenario::LoadChain("baxter", "base", "right_hand");
    loaded.limits.jerk_max = Eigen::VectorXd::Constant(loaded.chain.dof(), 200.0);
    for (Lc3Objective objective : {Lc3Objective::kAligned, Lc3Objective::kDirection,
                                   Lc3Objective::kBox, Lc3Objective::kLinearFirst}) {
      Lc3Parameters parameters = Lc3Parameters::Robust();
      parameters.jerk_limit = true;
      parameters.objective = objective;
      Lc3Controller lc3(parameters, loaded.limits);
      ASSERT_TRUE(lc3.jerk_limited());
      EXPECT_EQ(AllocationsDuringSteps(lc3, loaded), 0) << name << " " << ToString(objective);
      EXPECT_GT(lc3.counters().jerk_relaxed, 0) << name;
      EXPECT_LT(lc3.counters().jerk_relaxed, lc3.counters().steps) << name;
    }
  }
}

// The blocked direction steps' linear-first LP, with and without the jerk limit: the inputs
// of a servo rollout from a start that blocks (recorded with one controller), stepped
// again by a fresh one under the counter; its blocked steps are the same ones.
TEST_F(NoAllocationTest, BlockedDirectionStepsAllocateNothing) {
  for (bool jerk_limit : {false, true}) {
    test::BlockedStart start = test::Ur10BlockedStart();
    if (jerk_limit) start.loaded.limits.jerk_max = Eigen::VectorXd::Constant(6, 20.0);
    Lc3Parameters parameters = Lc3Parameters::Robust();
    parameters.jerk_limit = jerk_limit;
    Lc3Controller recorder(parameters, start.loaded.limits);
    kinematics::ChainData data(start.loaded.chain);
    ControllerOutput output(6);
    std::vector<ControllerInput> inputs;
    for (int k = 0; k < 3000; ++k) {
      test::KinematicServoStep(start.loaded.chain, data, recorder, start.input, output, 1e-3);
      inputs.push_back(start.input);
    }
    Lc3Controller lc3(parameters, start.loaded.limits);
    lc3.Step(inputs[0], output);  // first touch of lazily initialised statics
    test::ArmAllocationCounter();
    for (size_t k = 1; k < inputs.size(); ++k) lc3.Step(inputs[k], output);
    EXPECT_EQ(test::DisarmAllocationCounter(), 0) << "jerk limit " << jerk_limit;
    EXPECT_GT(lc3.counters().direction_blocked, 0) << "jerk limit " << jerk_limit;
  }
}

// Documents why the simplex backend exists: lp_solve mallocs its work arrays in every
// solve(), so the lp_solve-backed step is not allocation-free (all inside lp_solve).
TEST_F(NoAllocationTest, Lc3StepWithLpSolveAllocatesInsideLpSolve) {
  const auto loaded = scenario::LoadChain("ur10", "base_link", "tool0");
  Lc3Parameters parameters = Lc3Parameters::Paper();
  parameters.lp_backend = LpBackend::kLpSolve;
  Lc3Controller lc3(parameters, loaded.limits);
  EXPECT_GT(AllocationsDuringSteps(lc3, loaded), 0);
}

}  // namespace
}  // namespace lc3sim::control
