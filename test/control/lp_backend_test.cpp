// The LP backend registry of lc3sim::control in a program that does not link lc3sim::lpsolve:
// the simplex is built in and the default; asking for lp_solve fails at once, saying what
// is missing, in the controller and in the scenario loader (file, line, field).
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "lc3sim/common/input_error.h"
#include "lc3sim/control/lc3.h"
#include "lc3sim/control/lp.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::control {
namespace {

constexpr const char* kMissingLpSolve = "lp_backend lpsolve: this build has no lp_solve backend";

JointLimits SixJointLimits() {
  JointLimits limits;
  limits.q_min = Eigen::VectorXd::Constant(6, -3.0);
  limits.q_max = Eigen::VectorXd::Constant(6, 3.0);
  limits.dq_min = Eigen::VectorXd::Constant(6, -2.0);
  limits.dq_max = Eigen::VectorXd::Constant(6, 2.0);
  limits.ddq_min = Eigen::VectorXd::Constant(6, -5.0);
  limits.ddq_max = Eigen::VectorXd::Constant(6, 5.0);
  limits.effort = Eigen::VectorXd::Constant(6, 100.0);
  return limits;
}

TEST(LpBackendTest, OnlyTheBuiltInSimplexIsAvailableWithoutRegistration) {
  EXPECT_TRUE(HasLpBackend(LpBackend::kSimplex));
  EXPECT_FALSE(HasLpBackend(LpBackend::kLpSolve));
  EXPECT_EQ(MakeLpSolver(LpBackend::kSimplex, 6, 7)->backend(), LpBackend::kSimplex);
}

TEST(LpBackendTest, MakingAnUnregisteredLpSolveSolverThrowsNamingTheLibrary) {
  try {
    MakeLpSolver(LpBackend::kLpSolve, 6, 7);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(kMissingLpSolve), std::string::npos) << message;
    EXPECT_NE(message.find("lc3sim::lpsolve::RegisterLpSolveBackend()"), std::string::npos)
        << message;
  }
}

TEST(LpBackendTest, PaperAndRobustLc3DefaultToTheSimplex) {
  EXPECT_EQ(Lc3Parameters::Paper().lp_backend, LpBackend::kSimplex);
  EXPECT_EQ(Lc3Parameters::Robust().lp_backend, LpBackend::kSimplex);
  EXPECT_EQ(Lc3Parameters{}.lp_backend, LpBackend::kSimplex);
  const Lc3Controller paper(Lc3Parameters::Paper(), SixJointLimits());
  EXPECT_EQ(paper.parameters().lp_backend, LpBackend::kSimplex);
}

TEST(LpBackendTest, Lc3OnUnregisteredLpSolveFailsAtConstruction) {
  Lc3Parameters parameters = Lc3Parameters::Paper();
  parameters.lp_backend = LpBackend::kLpSolve;
  EXPECT_THROW(Lc3Controller(parameters, SixJointLimits()), std::invalid_argument);
}

TEST(LpBackendTest, TheSimplexCannotBeReplacedNorANullFactoryRegistered) {
  EXPECT_THROW(RegisterLpBackend(LpBackend::kSimplex,
                                 [](int rows, int cols) {
                                   return MakeLpSolver(LpBackend::kSimplex, rows, cols);
                                 }),
               std::invalid_argument);
  EXPECT_THROW(RegisterLpBackend(LpBackend::kLpSolve, nullptr), std::invalid_argument);
  EXPECT_FALSE(HasLpBackend(LpBackend::kLpSolve));
}

// In a child process, so that the registration does not leak into the other tests.
TEST(LpBackendTest, ARegisteredFactoryMakesTheSolversOfItsBackend) {
  EXPECT_EXIT(
      {
        RegisterLpBackend(LpBackend::kLpSolve, [](int rows, int cols) {
          return MakeLpSolver(LpBackend::kSimplex, rows, cols);
        });
        const auto solver = MakeLpSolver(LpBackend::kLpSolve, 4, 3);
        std::exit(HasLpBackend(LpBackend::kLpSolve) && solver->rows() == 4 && solver->cols() == 3
                      ? 0
                      : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(LpBackendTest, ScenarioAskingForLpSolveFailsAtLoadNamingFileLineAndField) {
  const std::string text =
      "name: t\n"
      "robots: [{name: ur10, model: ur10}]\n"
      "controllers:\n"
      "  - {name: paper, type: lc3, mode: paper}\n"
      "  - {name: paper_lp_solve, type: lc3, mode: paper, lp_backend: lpsolve}\n"
      "chains: [{name: arm, base_link: base_link, tip_link: tool0, targets: [{position: [0.1, 0, "
      "0]}]}]\n";
  try {
    scenario::ParseRuns(text, "lp.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "lp.yaml:5: controllers[1].lp_backend: this build has no lp_solve backend "
                 "(lc3sim::lpsolve), "
                 "got 'lpsolve'");
  }
}

}  // namespace
}  // namespace lc3sim::control
