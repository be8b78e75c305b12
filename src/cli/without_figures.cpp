// lc3sim render / plot / report in a build without figures (-DLC3SIM_WITH_FIGURES=OFF: no
// OSMesa, cairo, assimp, libpng). The commands stay in --help, marked, so that a user sees
// what this build lacks, and exit 2 saying so; `bench` writes bench.json but no bench.png.
// The report is refused rather than written without its figures: it is the paper's
// reproduction, Figs. 3-8 included (README "Using lc3sim as a library").
#include <CLI/CLI.hpp>
#include <cstdio>

#include "cli/commands.h"

namespace lc3sim::cli {
namespace {

constexpr const char* kNotBuilt = " [not in this build: lc3sim was built without figures]";

// Accepts any arguments, so that the command can say why it does not run.
void AddUnavailableCommand(CLI::App& app, const std::string& name, const std::string& description) {
  CLI::App* command = app.add_subcommand(name, description + kNotBuilt);
  command->allow_extras();
}

int Unavailable(const char* command) {
  std::fprintf(
      stderr,
      "lc3sim %s: this lc3sim was built without figures (configure with -DLC3SIM_WITH_FIGURES=ON; "
      "needs OSMesa, cairo, assimp and libpng)\n",
      command);
  return kExitBadInput;
}

}  // namespace

void AddFigureCommands(CLI::App& app, RenderOptions& render, PlotOptions& plot) {
  (void)render;
  (void)plot;
  AddUnavailableCommand(app, "render",
                        "Render robot snapshots of finished runs to a PNG (paper Figs. 5 and 7)");
  AddUnavailableCommand(app, "plot",
                        "Plot joint positions and commanded velocities of finished runs to a PNG");
}

int RunRender(const RenderOptions&) { return Unavailable("render"); }
int RunPlot(const PlotOptions&) { return Unavailable("plot"); }

void AddReportCommand(CLI::App& app, ReportOptions& options) {
  (void)options;
  AddUnavailableCommand(app, "report",
                        "Reproduce the paper: runs, Figs. 3-8, report.md and claims.json");
}

int RunReport(const ReportOptions&) { return Unavailable("report"); }

void WriteBenchChart(const std::string& png, const bench::BenchResult&) {
  std::printf("not written: %s (this lc3sim was built without figures)\n", png.c_str());
}

}  // namespace lc3sim::cli
