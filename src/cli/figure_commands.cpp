// lc3sim render / plot: offscreen figures of finished runs (docs/figures.md).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/commands.h"
#include "lc3sim/batch/output_folder.h"
#include "lc3sim/bench/bench.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/figures/bench_chart.h"
#include "lc3sim/figures/figure.h"
#include "lc3sim/render/image.h"

namespace lc3sim::cli {
namespace {

namespace fs = std::filesystem;

// "0.15,5" → {0.15, 5}; InputError naming --at otherwise.
std::vector<double> ParseTimes(const std::string& text) {
  const std::vector<double> times = ParseNumberList(text, "--at", "a time [s]");
  if (times.empty())
    throw InputError("command line", 0, "--at", "expected times [s] such as 0.15,5, got ''");
  constexpr size_t kMaxPanels = 12;  // one panel per time; the composition must stay drawable
  if (times.size() > kMaxPanels) {
    throw InputError("command line", 0, "--at",
                     "at most " + std::to_string(kMaxPanels) + " times (one panel each), got " +
                         std::to_string(times.size()));
  }
  return times;
}

bool IsRunDir(const std::string& input) {
  std::error_code error;
  if (fs::is_directory(input, error)) return true;
  if (!fs::exists(input, error)) {
    throw InputError(input, 0, "", "no such figure file or run folder");
  }
  return false;
}

void RequireKind(const figures::FigureSpec& figure, figures::FigureSpec::Kind kind) {
  if (figure.kind == kind) return;
  throw InputError(figure.file, 0, "figure",
                   kind == figures::FigureSpec::Kind::kPlot
                       ? "is a snapshot figure; make it with `lc3sim render`"
                       : "is a plot figure; make it with `lc3sim plot`");
}

}  // namespace

void AddFigureCommands(CLI::App& app, RenderOptions& render, PlotOptions& plot) {
  CLI::App* r = app.add_subcommand(
      "render",
      "Render robot snapshots of finished runs to a PNG (paper Figs. 5 and 7), offscreen");
  r->add_option("input", render.input,
                "a figure file (render/fig5.yaml) or a run folder (results/run/ur10_point-dls)")
      ->required();
  r->add_option(
      "--at", render.at,
      "times [s], comma-separated, one panel each (default: the figure's times, or a run's "
      "start, middle and end)");
  r->add_option("--runs", render.runs_dir,
                "folder of `lc3sim run -o` whose runs a figure file names")
      ->capture_default_str();
  r->add_option("-o,--output", render.output, "the PNG to write")->required();

  CLI::App* p = app.add_subcommand("plot",
                                   "Plot joint positions and commanded velocities of finished runs "
                                   "to a PNG (paper Figs. 4 and 6)");
  p->add_option("input", plot.input,
                "a run folder (one column per chain) or a figure file (render/fig4.yaml)")
      ->required();
  p->add_option("--runs", plot.runs_dir, "folder of `lc3sim run -o` whose runs a figure file names")
      ->capture_default_str();
  p->add_option("-o,--output", plot.output, "the PNG to write")->required();
}

int RunRender(const RenderOptions& options) {
  batch::RequireWritableFile(options.output, "-o");  // before any work
  const figures::Origin at_origin{"command line", 0, "--at"};
  const std::vector<double> times =
      options.at.empty() ? std::vector<double>{} : ParseTimes(options.at);
  figures::FigureSpec figure;
  if (IsRunDir(options.input)) {
    figure = figures::SnapshotFigureForRun(options.input, times, at_origin);
  } else {
    figure = figures::LoadFigure(options.input);
    RequireKind(figure, figures::FigureSpec::Kind::kSnapshots);
    if (!times.empty()) {
      figure.snapshots.times.clear();
      for (double t : times)
        figure.snapshots.times.push_back(figures::FigureTime{t, "", at_origin});
    }
  }
  const figures::RenderedFigure rendered = figures::RenderFigure(figure, options.runs_dir);
  render::WritePng(options.output, rendered.image);
  std::printf("wrote %s (%d × %d px: %d panel%s of %d × %d, %.0f ms each)\n",
              options.output.c_str(), rendered.image.width, rendered.image.height, rendered.panels,
              rendered.panels == 1 ? "" : "s", rendered.panel_width, rendered.panel_height,
              rendered.mean_panel_render_ms);
  return kExitOk;
}

void WriteBenchChart(const std::string& png, const bench::BenchResult& result) {
  render::WritePng(png, figures::RenderBenchChart(result.methods));
  std::printf("wrote %s\n", png.c_str());
}

int RunPlot(const PlotOptions& options) {
  batch::RequireWritableFile(options.output, "-o");  // before any work
  figures::FigureSpec figure;
  if (IsRunDir(options.input)) {
    figure = figures::PlotFigureForRun(options.input);
  } else {
    figure = figures::LoadFigure(options.input);
    RequireKind(figure, figures::FigureSpec::Kind::kPlot);
  }
  const figures::RenderedFigure rendered = figures::RenderFigure(figure, options.runs_dir);
  render::WritePng(options.output, rendered.image);
  std::printf("wrote %s (%d × %d px)\n", options.output.c_str(), rendered.image.width,
              rendered.image.height);
  return kExitOk;
}

}  // namespace lc3sim::cli
