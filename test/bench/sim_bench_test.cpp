// lc3sim bench --sim: every engine and robot timed, in the table and the JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "lc3sim/bench/sim_bench.h"

namespace lc3sim::bench {
namespace {

TEST(SimBenchTest, TimesEveryEngineOnUr10AndBaxterWithBothArms) {
  SimBenchOptions options;
  options.duration = 0.05;
  options.repetitions = 1;
  const SimBenchResult result = RunSimBench(options);
  ASSERT_EQ(result.timings.size(), 4u);
  for (const SimTiming& t : result.timings) {
    // wall times: only that they were taken (a 50-step run's loop estimate is noise)
    EXPECT_GT(t.physics_step.median_us, 0.0) << t.engine << " " << t.robot;
    EXPECT_GE(t.physics_step.p99_us, t.physics_step.median_us);
    EXPECT_TRUE(std::isfinite(t.loop_step_us));
    // the controllers' share is what they timed of themselves in that loop
    EXPECT_GT(t.controller_step_us, 0.0) << t.engine << " " << t.robot;
    EXPECT_DOUBLE_EQ(t.overhead_us, t.loop_step_us - t.physics_step.mean_us - t.controller_step_us);
    EXPECT_DOUBLE_EQ(t.OverheadOverPhysics(), t.overhead_us / t.physics_step.mean_us);
    EXPECT_DOUBLE_EQ(t.LoopOverPhysics(), t.loop_step_us / t.physics_step.median_us);
    EXPECT_DOUBLE_EQ(t.dt, 1e-3);
    EXPECT_EQ(t.joints, t.robot == "ur10" ? 6 : 14) << t.robot;
    EXPECT_EQ(t.chains, t.robot == "ur10" ? 1 : 2) << t.robot;
  }
  const nlohmann::json json = nlohmann::json::parse(SimBenchJson(result));
  for (const char* engine : {"bullet", "kinematic"}) {
    for (const char* robot : {"ur10", "baxter"}) {
      const auto& entry = json["sim"]["engines"][engine][robot];
      EXPECT_GT(entry["physics_step_us"]["median_us"].get<double>(), 0.0) << engine << " " << robot;
      EXPECT_TRUE(entry.contains("loop_step_us")) << engine << " " << robot;
      EXPECT_GT(entry["controller_step_us"].get<double>(), 0.0) << engine << " " << robot;
      EXPECT_TRUE(entry.contains("overhead_over_physics")) << engine << " " << robot;
      EXPECT_TRUE(entry.contains("loop_over_physics")) << engine << " " << robot;
    }
  }
  const std::string table = SimBenchTable(result);
  EXPECT_NE(table.find("bullet     baxter"), std::string::npos) << table;
  EXPECT_NE(table.find("kinematic  ur10"), std::string::npos) << table;
  EXPECT_NE(table.find("over/phys"), std::string::npos) << table;
  EXPECT_NE(table.find("ctrl_us"), std::string::npos) << table;
}

TEST(SimBenchTest, RejectsTooShortRunsAndNoRepetitions) {
  SimBenchOptions options;
  options.duration = 0.001;
  EXPECT_THROW(RunSimBench(options), std::invalid_argument);
  options.duration = 1.0;
  options.repetitions = 0;
  EXPECT_THROW(RunSimBench(options), std::invalid_argument);
}

}  // namespace
}  // namespace lc3sim::bench
