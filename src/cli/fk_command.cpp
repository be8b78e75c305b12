// lc3sim fk ROBOT --tip LINK [--base LINK] --q v1,v2,...  (README, "Using it")
#include <CLI/CLI.hpp>
#include <cstdio>
#include <sstream>

#include "cli/commands.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/scenario/robot_library.h"

namespace lc3sim::cli {

void AddFkCommand(CLI::App& app, FkOptions& options) {
  CLI::App* fk = app.add_subcommand(
      "fk", "Print the 4×4 pose of a tip link in a base link's frame (%.17g, 4 lines)");
  fk->add_option("robot", options.robot,
                 "built-in robot (" + scenario::BuiltinRobotNames() + ") or a URDF path")
      ->required();
  fk->add_option("--tip", options.tip, "tip link, e.g. tool0, right_hand or panda_link8")
      ->required();
  fk->add_option("--base", options.base, "base link (default: the URDF's root link)");
  fk->add_option("--q", options.q, "joint values [rad], comma-separated, base → tip")->required();
}

int RunFk(const FkOptions& options) {
  const scenario::LoadedChain loaded =
      scenario::LoadChain(options.robot, options.base, options.tip);
  const int n = loaded.chain.dof();

  const std::vector<double> values = ParseNumberList(options.q, "--q", "a finite number");
  if (static_cast<int>(values.size()) != n) {
    std::string names;
    for (const auto& joint : loaded.chain.joints())
      names += (names.empty() ? "" : ", ") + joint.name;
    throw InputError("command line", 0, "--q",
                     "expected " + std::to_string(n) + " numbers (" + names + "), got " +
                         std::to_string(values.size()));
  }

  kinematics::ChainData data(loaded.chain);
  kinematics::ForwardKinematics(loaded.chain, Eigen::Map<const Eigen::VectorXd>(values.data(), n),
                                data);
  const Eigen::Matrix4d T = data.X_BT.matrix();
  for (int r = 0; r < 4; ++r) {
    std::printf("%.17g %.17g %.17g %.17g\n", T(r, 0), T(r, 1), T(r, 2), T(r, 3));
  }
  return kExitOk;
}

}  // namespace lc3sim::cli
