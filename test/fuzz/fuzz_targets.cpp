#include "fuzz/fuzz_targets.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lc3sim/batch/outputs.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/gate/gate.h"
#include "lc3sim/metrics/metrics_json.h"
#include "lc3sim/kinematics/chain.h"
#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/scenario/scenario.h"
#include "lc3sim/sim/body_tree.h"
#include "lc3sim/urdf/urdf.h"

namespace lc3sim::fuzz {

int FuzzScenario(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    scenario::ParseRuns(text, LC3SIM_SOURCE_DIR "/scenarios/fuzz.yaml");
  } catch (const InputError&) {
  }
  return 0;
}

int FuzzUrdf(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const kinematics::RobotModel robot = urdf::ParseUrdf(text, "fuzz.urdf");
    std::vector<double> q(robot.joints().size(), 0.3);
    kinematics::ComputeLinkPoses(robot, q);
    if (robot.root_link() >= 0) {
      const std::string& root = robot.links()[robot.root_link()].name;
      for (const kinematics::Link& link : robot.links()) {
        try {
          const kinematics::ChainModel chain = kinematics::MakeChain(robot, root, link.name);
          kinematics::ChainData chain_data(chain);
          kinematics::ForwardKinematics(chain, Eigen::VectorXd::Constant(chain.dof(), 0.2),
                                        chain_data);
          kinematics::ComputeJacobian(chain, chain_data);
        } catch (const InputError&) {
        }
      }
    }
    try {
      sim::ValidateForDynamics(robot, sim::BuildBodyTree(robot));
    } catch (const std::invalid_argument&) {
    }
  } catch (const InputError&) {
  }
  return 0;
}

namespace {

// The readers of batch.json and the baseline take paths: the input goes into a file of a
// folder of this process's own.
std::string WriteInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("lc3sim_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace

int FuzzMetricsJson(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    metrics::ParseMetricsJson(text, "fuzz/metrics.json");
  } catch (const InputError&) {
  }
  return 0;
}

// What `merge` reads first: batch.json and the metrics.json of every run it lists.
int FuzzBatchJson(const std::uint8_t* data, std::size_t size) {
  const std::string path = WriteInput(data, size, "batch.json");
  try {
    batch::ReadBatchMetrics(std::filesystem::path(path).parent_path().string());
  } catch (const InputError&) {
  }
  return 0;
}

// What `check` reads: the baseline.
int FuzzBaselineJson(const std::uint8_t* data, std::size_t size) {
  const std::string path = WriteInput(data, size, "baseline.json");
  try {
    gate::ReadBaseline(path);
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace lc3sim::fuzz
