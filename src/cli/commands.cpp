#include "cli/commands.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <sstream>
#include <string>

#include "lc3sim/common/decimal.h"
#include "lc3sim/common/heap.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/common/split.h"

namespace lc3sim::cli {
void ReportInputError(const InputError& error) {
  std::fprintf(stderr, "lc3sim: %s\n", error.what());
}

void PrintAll(const char* kind, const std::vector<std::string>& lines) {
  for (const std::string& line : lines)
    std::fprintf(stderr, "lc3sim: %s: %s\n", kind, line.c_str());
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

std::vector<double> ParseNumberList(const std::string& text, const std::string& option,
                                    const std::string& noun) {
  std::vector<double> values;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    const std::optional<double> value = ParseDecimal(TrimSpaces(item));  // "0, 0.1 ,0" too
    if (!value) {
      throw InputError(
          "command line", 0, option,
          "entry " + std::to_string(values.size()) + " is not " + noun + ", got '" + item + "'");
    }
    values.push_back(*value);
  }
  return values;
}

namespace {

// CLI11 reports an unknown first word only as "A subcommand is required": name it.
bool IsCommand(CLI::App& app, const std::string& word) {
  const std::function<bool(CLI::App*)> all = [](CLI::App*) { return true; };
  std::string names;
  for (const CLI::App* command : app.get_subcommands(all)) {
    if (command->get_name() == word) return true;
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  std::fprintf(stderr, "lc3sim: unknown command '%s' (commands: %s; see --help)\n", word.c_str(),
               names.c_str());
  return false;
}

}  // namespace

int Main(int argc, char** argv) {
  CLI::App app{
      "lc3sim: LC³ and DLS workspace controllers on any URDF arm (UR10, Baxter, Panda built in), "
      "in simulation or on a recorded log"};
  app.require_subcommand(1);
  bool default_heap = false;
  app.add_flag("--default-heap", default_heap,
               "keep glibc's heap trimming (for measuring its effect on timing)");

  FkOptions fk;
  AddFkCommand(app, fk);
  BenchOptions bench;
  AddBenchCommand(app, bench);
  RunOptions run;
  CheckOptions check;
  MergeOptions merge;
  ValidateOptions validate;
  AddRunCommands(app, run, check, merge, validate);
  RenderOptions render;
  PlotOptions plot;
  AddFigureCommands(app, render, plot);
  ReportOptions report;
  AddReportCommand(app, report);
  ReplayOptions replay;
  AddReplayCommand(app, replay);

  if (argc > 1 && argv[1][0] != '-' && !IsCommand(app, argv[1])) return kExitBadInput;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0)
      return app.exit(error) == 0 ? kExitOk : kExitBadInput;  // --help
    // a bad command line, said like every other error of lc3sim
    std::fprintf(stderr, "lc3sim: %s (see lc3sim %s--help)\n", error.what(),
                 argc > 1 && argv[1][0] != '-' ? (std::string(argv[1]) + " ").c_str() : "");
    return kExitBadInput;
  }
  if (!default_heap) KeepHeapTop();

  try {
    if (app.got_subcommand("fk")) return RunFk(fk);
    if (app.got_subcommand("bench")) return RunBench(bench);
    if (app.got_subcommand("run")) return RunBatch(run);
    if (app.got_subcommand("check")) return RunCheck(check);
    if (app.got_subcommand("merge")) return RunMerge(merge);
    if (app.got_subcommand("validate")) return RunValidate(validate);
    if (app.got_subcommand("render")) return RunRender(render);
    if (app.got_subcommand("plot")) return RunPlot(plot);
    if (app.got_subcommand("report")) return RunReport(report);
    if (app.got_subcommand("replay")) return RunReplay(replay);
  } catch (const InputError& error) {
    ReportInputError(error);
    return kExitBadInput;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "lc3sim: error: %s\n", error.what());
    return kExitRunFailed;
  }
  return kExitBadInput;
}

}  // namespace lc3sim::cli
