// Registers the lp_solve backend before any test of a program that compares against it
// runs (every test process, also one that ctest starts for a single test).
#include <gtest/gtest.h>

#include "lc3sim/lpsolve/lpsolve.h"

namespace {

class LpSolveEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { lc3sim::lpsolve::RegisterLpSolveBackend(); }
};

const ::testing::Environment* const kLpSolveEnvironment =
    ::testing::AddGlobalTestEnvironment(new LpSolveEnvironment);

}  // namespace
