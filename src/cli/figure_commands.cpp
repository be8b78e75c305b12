// lc3sim render / plot: offscreen figures of finished runs (docs/figures.md).
#include <array>
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/commands.h"
#include "lc3sim/batch/output_folder.h"
#include "lc3sim/batch/outputs.h"
#include "lc3sim/bench/bench.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/figures/bench_chart.h"
#include "lc3sim/figures/comparison.h"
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

// --time T0,T1: two finite times, T0 < T1.
std::array<double, 2> ParseTimeRange(const std::string& text) {
  const std::vector<double> range = ParseNumberList(text, "--time", "a time [s]");
  if (range.size() != 2 || !(range[0] < range[1])) {
    throw InputError("command line", 0, "--time",
                     "expected T0,T1 [s] with T0 < T1, such as 0,0.6, got '" + text + "'");
  }
  return {range[0], range[1]};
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

  CLI::App* p = app.add_subcommand(
      "plot",
      "Plot joint positions and commanded velocities (or errors, acceleration / limit) of "
      "finished runs to a PNG (paper Figs. 4 and 6), or compare a metric across a batch");
  p->add_option("input", plot.inputs,
                "run folders of one batch (one column per run chain), a figure file "
                "(render/fig4.yaml), or with --compare a batch folder")
      ->required();
  p->add_option("--runs", plot.runs_dir, "folder of `lc3sim run -o` whose runs a figure file names")
      ->capture_default_str();
  p->add_option("-o,--output", plot.output, "the PNG to write")->required();
  p->add_option("--rows", plot.rows,
                "rows, comma-separated, 1-4 of q, dq, dq_cmd, ddq_cmd_ratio (commanded "
                "acceleration / limit), ddq_change_ratio (the command's change per step / "
                "limit, what the actuator sees; the one to read for a replay), jerk_cmd (the "
                "command's jerk, rad/s³, with the jerk limits), effort_ratio (each motor's "
                "effort / its URDF effort: at ±1 it cannot follow), pos_err, ori_err (default: "
                "q,dq_cmd)");
  p->add_flag("--overlay", plot.overlay, "every run chain in one panel per row, one colour each");
  p->add_option("--time", plot.time, "the time range to draw [s], T0,T1 (default: the whole runs)");
  p->add_option("--compare", plot.compare,
                "a metric (e.g. path.max_deviation_m): box plot of it per controller variant "
                "across the batch's sweep");
}

int RunRender(const RenderOptions& options) {
  batch::RequireWritableFile(options.output, "-o", batch::OutputKind::kPng);  // before any work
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

// The comparison figure of one batch folder.
int RunCompare(const PlotOptions& options) {
  if (options.inputs.size() != 1) {
    throw InputError("command line", 0, "--compare",
                     "expects one batch folder (of `lc3sim run -o`) as input, got " +
                         std::to_string(options.inputs.size()));
  }
  const std::string& folder = options.inputs[0];
  std::error_code error;
  if (!fs::exists(folder, error))
    throw InputError(folder, 0, "", "no such batch folder (run `lc3sim run … -o DIR` first)");
  if (!batch::IsBatchFolder(folder)) {
    throw InputError(folder, 0, "--compare",
                     "not a batch folder of `lc3sim run -o` (it has no batch.json); "
                     "--compare expects one as input");
  }
  const std::vector<metrics::RunMetrics> runs = batch::ReadBatchMetrics(folder);
  const render::Image image = figures::RenderComparison(runs, options.compare);
  // what the boxes leave out or pool, as the figure's note says
  for (const std::string& note : figures::ComparisonNotes(runs))
    std::fprintf(stderr, "lc3sim: note: --compare: %s\n", note.c_str());
  render::WritePng(options.output, image);
  std::printf("wrote %s (%d × %d px)\n", options.output.c_str(), image.width, image.height);
  return kExitOk;
}

// --rows, or none (empty) to keep the figure's.
std::vector<figures::JointQuantity> ParseRows(const PlotOptions& options) {
  std::vector<figures::JointQuantity> rows;
  if (options.rows.empty()) return rows;
  for (const std::string& name : SplitList(options.rows)) {
    const std::optional<figures::JointQuantity> row = figures::ParseJointQuantity(name);
    if (!row)
      throw InputError("command line", 0, "--rows",
                       "expected " + figures::JointQuantityNames() + ", got '" + name + "'");
    rows.push_back(*row);
  }
  if (rows.empty() || rows.size() > 4)
    throw InputError("command line", 0, "--rows", "expected 1-4 rows, got '" + options.rows + "'");
  return rows;
}

// The joint plot of run folders with `rows`: one column per chain of each (or one panel
// per row).
figures::FigureSpec PlotFigureForRuns(const std::vector<std::string>& run_dirs,
                                      const std::vector<figures::JointQuantity>& rows) {
  figures::FigureSpec figure = figures::PlotFigureForRun(run_dirs[0], rows);
  for (size_t i = 1; i < run_dirs.size(); ++i) {
    const figures::FigureSpec more = figures::PlotFigureForRun(run_dirs[i], rows);
    if (fs::weakly_canonical(more.batch) != fs::weakly_canonical(figure.batch))
      throw InputError(run_dirs[i], 0, "",
                       "the run folders of one plot must be in one batch folder");
    figure.plot.columns.insert(figure.plot.columns.end(), more.plot.columns.begin(),
                               more.plot.columns.end());
  }
  if (run_dirs.size() > 1) figure.title = "";
  return figure;
}

// --rows (parsed: ParseRows()) and --overlay applied to a figure.
void ApplyPlotOptions(const PlotOptions& options, const std::vector<figures::JointQuantity>& rows,
                      figures::FigureSpec& figure) {
  figures::JointPlotOptions& plot = figure.plot.options;
  plot.overlay = plot.overlay || options.overlay;
  if (!options.time.empty()) {
    plot.time_range = ParseTimeRange(options.time);
    figure.plot.time_origin = figures::Origin{"command line", 0, "--time"};
  }
  if (!rows.empty()) plot.rows = rows;
  if (rows.empty() && !options.overlay) return;  // the figure's own layout
  const int columns = plot.overlay ? 1 : static_cast<int>(figure.plot.columns.size());
  plot.width = std::max(1280, std::min(4000, 800 * columns));
  plot.height = 320 + 300 * static_cast<int>(plot.rows.size());
}

int RunPlot(const PlotOptions& options) {
  batch::RequireWritableFile(options.output, "-o", batch::OutputKind::kPng);  // before any work
  if (!options.compare.empty()) return RunCompare(options);
  const std::vector<figures::JointQuantity> rows = ParseRows(options);
  figures::FigureSpec figure;
  if (IsRunDir(options.inputs[0])) {
    figure =
        PlotFigureForRuns(options.inputs, rows.empty() ? figures::JointPlotOptions{}.rows : rows);
  } else {
    if (options.inputs.size() > 1)
      throw InputError(options.inputs[1], 0, "", "a figure file is plotted alone");
    figure = figures::LoadFigure(options.inputs[0]);
    RequireKind(figure, figures::FigureSpec::Kind::kPlot);
  }
  ApplyPlotOptions(options, rows, figure);
  const figures::RenderedFigure rendered = figures::RenderFigure(figure, options.runs_dir);
  render::WritePng(options.output, rendered.image);
  std::printf("wrote %s (%d × %d px)\n", options.output.c_str(), rendered.image.width,
              rendered.image.height);
  return kExitOk;
}

}  // namespace lc3sim::cli
