#include "lc3sim/report/report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <set>

#include "lc3sim/batch/output_folder.h"
#include "lc3sim/bench/bench.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/figures/bench_chart.h"
#include "lc3sim/figures/figure.h"
#include "lc3sim/figures/trace.h"
#include "lc3sim/render/image.h"
#include "lc3sim/render/plot.h"
#include "report/format.h"
#include "report/lookup.h"

namespace lc3sim::report {
namespace {

namespace fs = std::filesystem;
using metrics::ChainMetrics;
using metrics::RunMetrics;

// The reproduction batch: the shipped scenarios and the report's own; the claims evaluated on
// it (docs/claims.md).
const std::vector<std::string> kScenarioFolders = {"scenarios", "scenarios/report"};
const char* const kClaimsFile = "report/claims.yaml";

struct FigureFile {
  const char* name;  ///< output name and render/<name>.yaml
  const char* caption;
};
// The Fig. 8 analogue's runs: baxter_noisy at σ_q̇ = 0.002 rad/s.
const std::string kFig8Prefix = "baxter_noisy-g001-";

const FigureFile kFigures[] = {
    {"fig4",
     "Fig. 4: UR10 to a point from the zero configuration; q_a (top) and q̇_u (bottom), DLS left, "
     "robust LC³ right."},
    {"fig5",
     "Fig. 5: UR10, robust LC³ left and DLS right, (a) at DLS's start spike, (b) converged."},
    {"fig6",
     "Fig. 6: Baxter right arm to a mirrored point from the untucked pose; DLS left, robust LC³ "
     "right."},
    {"fig7",
     "Fig. 7: Baxter, right arm robust LC³ and left arm DLS, (a) at the start, (b) at 5 s."},
    {"fig8",
     "Fig. 8 analogue: Baxter with measurement noise and a one-step delay; q_a, q̇_a, q̇_u; DLS, "
     "paper LC³, robust LC³."},
};

// The jerk figure (docs/controllers.md, "Jerk limit"): scenarios/report/ur10_jerk.yaml's
// runs, the elbow's commanded velocity, acceleration and jerk.
const char* const kJerkVariants[] = {"dls", "lc3_paper", "lc3_robust", "robust_jerk"};
const std::string kJerkPrefix = "ur10_jerk-";
const char* const kJerkJoint = "elbow_joint";

// 0.731, 12.5, 839, 1403: three significant digits, no exponent.
std::string Number(double v) {
  return std::abs(v) >= 1000.0 ? Format("%.0f", v) : Format("%.3g", v);
}

std::string Seconds(double t) { return std::isfinite(t) ? Format("%.2f s", t) : "—"; }

std::string Percent(size_t part, size_t whole) {
  return whole == 0
             ? "—"
             : Format("%.0f%%", 100.0 * static_cast<double>(part) / static_cast<double>(whole));
}

// NaN when the chain did not converge.
double ConvergenceTime(const ChainMetrics& c) {
  return c.converged ? c.convergence_time_s : std::nan("");
}

// Key numbers beside Figs. 4–8: one row per run chain. The commanded acceleration is Eq. (5)'s,
// against the measured velocity; the command change is from one command to the next.
std::string KeyNumbers(const std::map<std::string, RunMetrics>& runs,
                       const std::vector<std::pair<std::string, std::string>>& rows) {
  std::string md =
      "| run | chain | peak commanded acceleration / limit | peak command change / limit | peak "
      "q̇_u / limit | "
      "converged at | final position error |\n|---|---|---|---|---|---|---|\n";
  for (const auto& [run, chain] : rows) {
    const ChainMetrics& c = FindChain(runs, run, chain);
    md += Format("| `%s` | %s | %s | %s | %.2f | %s | %s mm |\n", run.c_str(), chain.c_str(),
                 Number(c.commanded.peak_ratio.acceleration).c_str(),
                 Number(c.command_change.peak_ratio.acceleration).c_str(),
                 c.commanded.peak_ratio.velocity, Seconds(ConvergenceTime(c)).c_str(),
                 Number(1e3 * c.final_position_error_m).c_str());
  }
  return md;
}

std::string StatisticsTables(const std::vector<GroupStatistics>& groups,
                             const std::string& scenario) {
  std::string md =
      "| controller | chains | commanded pos / vel / acc violations: chains (steps) | actual pos / "
      "vel / acc "
      "violations: chains (steps) | worst overshoot | LP infeasible: chains (steps) | recovered "
      "steps |\n"
      "|---|---|---|---|---|---|---|\n";
  std::string task =
      "| controller | converged | convergence time median (p90) | path deviation median (p90, max) "
      "| peak "
      "commanded acceleration / limit median (max) |\n|---|---|---|---|---|\n";
  for (const GroupStatistics& g : groups) {
    if (g.scenario != scenario) continue;
    auto cell = [](size_t chains, long long steps) { return Format("%zu (%lld)", chains, steps); };
    md += Format(
        "| %s | %zu | %s / %s / %s | %s / %s / %s | %s | %s | %lld |\n", g.variant.c_str(),
        g.chains, cell(g.commanded_position_chains, g.commanded_position_steps).c_str(),
        cell(g.commanded_velocity_chains, g.commanded_velocity_steps).c_str(),
        cell(g.commanded_acceleration_chains, g.commanded_acceleration_steps).c_str(),
        cell(g.actual_position_chains, g.actual_position_steps).c_str(),
        cell(g.actual_velocity_chains, g.actual_velocity_steps).c_str(),
        cell(g.actual_acceleration_chains, g.actual_acceleration_steps).c_str(),
        g.max_actual_position_violation_rad.count
            ? Format("%s mrad", Number(1e3 * g.max_actual_position_violation_rad.max).c_str())
                  .c_str()
            : "—",
        g.mode == "baseline" ? "—" : cell(g.infeasible_chains, g.infeasible_steps).c_str(),
        g.recovered_steps);
    task += Format("| %s | %s | %s (%s) | %.1f (%.1f, %.1f) mm | %s (%s) |\n", g.variant.c_str(),
                   Percent(g.converged_chains, g.chains).c_str(),
                   g.convergence_time_s.count ? Seconds(g.convergence_time_s.median).c_str() : "—",
                   g.convergence_time_s.count ? Seconds(g.convergence_time_s.p90).c_str() : "—",
                   1e3 * g.path_max_deviation_m.median, 1e3 * g.path_max_deviation_m.p90,
                   1e3 * g.path_max_deviation_m.max,
                   Number(g.peak_commanded_acceleration_ratio.median).c_str(),
                   Number(g.peak_commanded_acceleration_ratio.max).c_str());
  }
  return md + "\n" + task;
}

// baxter_noisy's noise sweep: its controllers, and per grid point σ_q̇ [rad/s] and run prefix.
const char* const kNoiseVariants[] = {"dls",        "dls_exact",       "lc3_paper",
                                      "lc3_robust", "robust_measured", "robust_filtered"};
struct NoisePoint {
  double sigma;
  std::string prefix;  // "baxter_noisy-g003-"
};
std::vector<NoisePoint> NoisePoints(const std::map<std::string, RunMetrics>& runs) {
  std::vector<NoisePoint> points;
  for (int g = 0;; ++g) {
    const std::string prefix = Format("baxter_noisy-g%03d-", g);
    const auto found = runs.find(prefix + "dls");
    if (found == runs.end()) break;
    const auto& sweep = found->second.sweep;
    const auto sigma = std::find_if(sweep.begin(), sweep.end(), [](const auto& value) {
      return value.first == "sim.noise.dq";
    });
    if (sigma == sweep.end())
      throw std::out_of_range("report: run '" + found->first + "' sweeps no sim.noise.dq");
    points.push_back({sigma->second, prefix});
  }
  return points;
}

// One quantity of the right arm per σ_q̇ (rows) and controller (columns).
std::string NoiseTable(const std::map<std::string, RunMetrics>& runs, const std::string& title,
                       const std::function<std::string(const ChainMetrics&)>& cell) {
  std::string md = "| " + title + " |";
  std::string rule = "|---|";
  for (const char* variant : kNoiseVariants) {
    md += Format(" %s |", variant);
    rule += "---|";
  }
  md += "\n" + rule + "\n";
  for (const NoisePoint& point : NoisePoints(runs)) {
    md += Format("| %g |", point.sigma);
    for (const char* variant : kNoiseVariants)
      md += " " + cell(FindChain(runs, point.prefix + variant, "right")) + " |";
    md += "\n";
  }
  return md + "\n";
}

std::string NoiseSweepTables(const std::map<std::string, RunMetrics>& runs) {
  auto steps = [](std::int64_t count) { return Format("%lld", static_cast<long long>(count)); };
  return NoiseTable(runs, "σ_q̇ [rad/s] \\ final error [mm]",
                    [](const ChainMetrics& c) { return Number(1e3 * c.final_position_error_m); }) +
         NoiseTable(runs, "σ_q̇ [rad/s] \\ converged at",
                    [](const ChainMetrics& c) { return Seconds(ConvergenceTime(c)); }) +
         NoiseTable(
             runs, "σ_q̇ [rad/s] \\ steps beyond the true acceleration limit",
             [&](const ChainMetrics& c) { return steps(c.true_state.violations.acceleration); }) +
         NoiseTable(runs, "σ_q̇ [rad/s] \\ steps beyond a true position limit",
                    [&](const ChainMetrics& c) { return steps(c.true_state.violations.position); });
}

// The same four quantities against log σ_q̇, one line per controller.
render::Image RenderNoiseSweep(const std::map<std::string, RunMetrics>& runs) {
  const std::vector<NoisePoint> points = NoisePoints(runs);
  struct Panel {
    const char* title;
    const char* y_label;
    std::function<double(const ChainMetrics&)> value;
  };
  const Panel panels[] = {
      {"final position error", "log_{10} error [m]",
       [](const ChainMetrics& c) { return std::log10(std::max(1e-9, c.final_position_error_m)); }},
      {"convergence time (1 mm; no point: not converged)", "t [s]",
       [](const ChainMetrics& c) { return ConvergenceTime(c); }},
      {"steps beyond the true acceleration limit", "steps",
       [](const ChainMetrics& c) {
         return static_cast<double>(c.true_state.violations.acceleration);
       }},
      {"steps beyond a true position limit", "steps",
       [](const ChainMetrics& c) { return static_cast<double>(c.true_state.violations.position); }},
  };
  std::vector<render::LinePlot> plots;
  for (const Panel& panel : panels) {
    render::LinePlot plot;
    plot.title = panel.title;
    plot.x_label = "log_{10} σ_{q̇} [rad/s]   (σ_{q̇} = 0 drawn at −3)";
    plot.y_label = panel.y_label;
    for (const char* variant : kNoiseVariants) {
      render::PlotSeries series;
      series.name = variant;
      for (const NoisePoint& point : points) {
        series.xs.push_back(point.sigma > 0.0 ? std::log10(point.sigma) : -3.0);
        series.ys.push_back(panel.value(FindChain(runs, point.prefix + variant, "right")));
      }
      plot.series.push_back(series);
    }
    plots.push_back(plot);
  }
  return render::RenderPlotGrid(2, 2, plots, 1600, 1100,
                                "Baxter right arm with 0.5 mrad position noise and a one-step "
                                "delay, against the velocity noise");
}

// jerk.png: q̇_u, its first and second differences over time, one line per controller; the
// acceleration and jerk panels are cut at a few times the limits (DLS's and paper LC³'s
// spikes go far beyond), with the limits drawn.
render::Image RenderJerkFigure(const fs::path& runs_dir, double acceleration_limit,
                               double jerk_limit) {
  const std::string column = std::string("arm.dq_cmd.") + kJerkJoint;
  std::vector<render::LinePlot> plots(3);
  const double cuts[] = {0.0, 3.0 * acceleration_limit, 4.0 * jerk_limit};
  const std::string titles[] = {
      "commanded velocity q̇_u",
      "acceleration (q̇_u[k] − q̇_u[k−1])/Δt, q̇_u[−1] the start velocity; cut at ±" +
          Number(cuts[1]) + " rad/s²",
      "jerk (second difference of q̇_u)/Δt²; cut at ±" + Number(cuts[2]) + " rad/s³"};
  const char* units[] = {"rad/s", "rad/s²", "rad/s³"};
  const double limits[] = {0.0, acceleration_limit, jerk_limit};
  for (int p = 0; p < 3; ++p) {
    plots[p].title = titles[p];
    plots[p].x_label = "t [s]";
    plots[p].y_label = units[p];
    if (p > 0) {
      plots[p].y_range = std::array<double, 2>{-cuts[p], cuts[p]};
      plots[p].limits = {{limits[p], "limit"}, {-limits[p], ""}};
    }
  }
  for (const char* variant : kJerkVariants) {
    const figures::Trace trace =
        figures::Trace::Load((runs_dir / (kJerkPrefix + variant) / "trace.csv").string());
    const std::vector<double>& t = trace.times();
    const std::vector<double>& dq = trace.Column(column);
    const double dt = trace.step();
    // the first against the start velocity, as the metrics take it: DLS's start spike is
    // the first point
    const std::vector<double> change = trace.CommandChange("arm", kJerkJoint, dt);
    const std::vector<double> jerk = trace.CommandJerk("arm", kJerkJoint, dt);  // NaN k < 2
    render::PlotSeries series[3];
    for (size_t k = 0; k < dq.size(); ++k) {
      series[0].xs.push_back(t[k]);
      series[0].ys.push_back(dq[k]);
      series[1].xs.push_back(t[k]);
      series[1].ys.push_back(std::clamp(change[k], -cuts[1], cuts[1]));
      series[2].xs.push_back(t[k]);
      series[2].ys.push_back(std::clamp(jerk[k], -cuts[2], cuts[2]));  // NaN stays NaN
    }
    for (int p = 0; p < 3; ++p) {
      series[p].name = variant;
      series[p].width_px = 1.5;
      plots[p].series.push_back(series[p]);
      // a little room before t = 0: the first command's spike is drawn there, not on the
      // axis line
      plots[p].x_range = std::array<double, 2>{-0.02 * trace.end_time(), trace.end_time()};
    }
  }
  return render::RenderPlotGrid(3, 1, plots, 1600, 1500,
                                std::string("UR10 from a fast start, ") + kJerkJoint +
                                    ": DLS, paper LC³, robust LC³, robust LC³ with a jerk limit",
                                true);
}

std::string EscapeCell(std::string text) {
  for (size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
    text.replace(at, 1, "\\|");
  return text;
}

// The reproduction batch and the figure definitions, loaded and validated before anything
// runs.
struct ReportInputs {
  std::vector<std::string> files;
  std::vector<scenario::RunSpec> runs;
  std::vector<figures::FigureSpec> figure_specs;
  std::set<std::string> traced;  // runs a figure draws: only they need a trace.csv
  std::vector<ClaimDefinition> claims;
};

ReportInputs LoadInputs() {
  ReportInputs inputs;
  inputs.files = scenario::CollectScenarioFiles(kScenarioFolders);
  inputs.runs = batch::ExpandScenarioFiles(inputs.files);
  inputs.claims = LoadClaimDefinitions(kClaimsFile);
  for (const FigureFile& f : kFigures) {
    inputs.figure_specs.push_back(figures::LoadFigure(std::string("render/") + f.name + ".yaml"));
    for (const auto& column : inputs.figure_specs.back().plot.columns)
      inputs.traced.insert(column.run);
    for (const auto& robot : inputs.figure_specs.back().snapshots.robots) {
      inputs.traced.insert(robot.run);
      for (const auto& chain : robot.chains) inputs.traced.insert(chain.run);
    }
  }
  for (const char* variant : kJerkVariants) inputs.traced.insert(kJerkPrefix + variant);
  // the figures draw robust LC³: the paper mode's runs keep their traces, for a reader to
  // draw the paper's controller the same way (report.md says so)
  for (const char* run : {"ur10_point-lc3_paper", "baxter_mirror-lc3_paper"})
    inputs.traced.insert(run);
  return inputs;
}

// The jerk section of report.md: the figure and each run's smoothness and convergence.
std::string JerkSection(const std::map<std::string, RunMetrics>& runs) {
  std::string md =
      "## Jerk limit\n\n`scenarios/report/ur10_jerk.yaml`: the UR10 from a fast start; robust "
      "LC³ with `jerk_limit: true` bounds the second difference of its command by the chain's "
      "`jerk_max` on every step it does not recover (docs/controllers.md, \"Jerk limit\"). The "
      "acceleration and jerk panels are cut at a few times the limits.\n\n![jerk](jerk.png)\n\n"
      "| run | jerk_rms [rad/s³] | peak \\|jerk\\| / limit (ok steps) | jerk bound gave way "
      "[steps] | convergence time |\n| --- | --- | --- | --- | --- |\n";
  for (const char* variant : kJerkVariants) {
    const ChainMetrics& c = FindChain(runs, kJerkPrefix + variant, "arm");
    md += "| " + kJerkPrefix + variant + " | " + Number(c.jerk_rms) + " | " +
          Number(c.jerk.peak_ratio) + " | " + std::to_string(c.jerk.relaxed) + " | " +
          Seconds(c.convergence_time_s) + " |\n";
  }
  return md + "\n";
}

// jerk.png, with the limits of the jerk-limited run's scenario.
void WriteJerkFigure(const ReportInputs& inputs, const std::map<std::string, RunMetrics>& runs,
                     const fs::path& out) {
  const std::string run = kJerkPrefix + "robust_jerk";
  const ChainMetrics& chain = FindChain(runs, run, "arm");
  const size_t joint = static_cast<size_t>(
      std::find(chain.joints.begin(), chain.joints.end(), kJerkJoint) - chain.joints.begin());
  const auto spec = std::find_if(inputs.runs.begin(), inputs.runs.end(),
                                 [&](const scenario::RunSpec& r) { return r.id == run; });
  if (spec == inputs.runs.end() || joint >= chain.joints.size() ||
      spec->scenario.chains.front().limits.jerk_max.empty())
    throw std::runtime_error("report: " + run + " needs the arm's jerk_max and " + kJerkJoint);
  const std::vector<double>& jerk_max = spec->scenario.chains.front().limits.jerk_max;
  const double limit = jerk_max.size() == 1 ? jerk_max[0] : jerk_max.at(joint);
  render::WritePng((out / "jerk.png").string(),
                   RenderJerkFigure(out / "runs", chain.ddq_max.at(joint), limit));
}

// The report's own entries in its output folder.
std::vector<std::string> ReportEntries() {
  std::vector<std::string> entries = {"runs",       "report.md", "claims.json", "statistics.csv",
                                      "bench.json", "fig3.png",  "noise.png",   "jerk.png"};
  for (const FigureFile& f : kFigures) entries.push_back(std::string(f.name) + ".png");
  return entries;
}

// A report is built in <out>/.staging and replaces the earlier one only once complete, so
// an interrupted or failed generation leaves the earlier report as it was. The earlier
// entries move aside first and are removed after the new ones are in place.
void ReplaceReport(const fs::path& out, const fs::path& stage) {
  const fs::path aside = out / ".replaced";
  fs::remove_all(aside);
  fs::create_directory(aside);
  for (const std::string& entry : ReportEntries()) {
    if (fs::exists(fs::symlink_status(out / entry))) fs::rename(out / entry, aside / entry);
  }
  for (const std::string& entry : ReportEntries()) {
    if (fs::exists(stage / entry)) fs::rename(stage / entry, out / entry);
  }
  fs::remove_all(aside);
  fs::remove_all(stage);
}

// Fig. 3: bench.json and fig3.png.
bench::BenchResult TimeControllers(const ReportOptions& options, const fs::path& out) {
  bench::BenchOptions bench_options;
  bench_options.iterations = options.bench_iterations;
  bench_options.growth = false;
  const bench::BenchResult result = bench::RunBench(bench_options);
  if (result.interrupted) return result;
  WriteFileAtomically((out / "bench.json").string(), bench::BenchJson(result));
  render::WritePng((out / "fig3.png").string(), figures::RenderBenchChart(result.methods));
  return result;
}

batch::BatchResult RunReportBatch(const ReportInputs& inputs, const ReportOptions& options,
                                  const fs::path& out) {
  batch::BatchOptions batch_options;
  batch_options.output_dir = (out / "runs").string();
  // ReplaceReport moves .staging/runs to <output_dir>/runs
  batch_options.final_output_dir = (fs::path(options.output_dir) / "runs").string();
  batch_options.jobs = options.jobs;
  batch_options.write_trace = [&inputs](const scenario::RunSpec& run) {
    return inputs.traced.count(run.id) > 0;
  };
  if (options.progress) {
    batch_options.progress = [&options, &inputs](size_t done, size_t failed) {
      options.progress(done, failed, inputs.runs.size());
    };
  }
  batch::BatchInfo info;
  batch::SetInputs(info, inputs.files);
  batch::SetModelFiles(info, inputs.runs);
  return batch::ExecuteBatch(inputs.runs, batch_options, info);
}

// The title, the introduction and the claims table.
std::string ClaimsSection(const ReportOptions& options, size_t runs, size_t failed, double minutes,
                          const std::vector<Claim>& claims, size_t reproduced) {
  std::string md;
  md += "# LC³ reproduced: paper LC³, robust LC³ and DLS\n\n";
  md += Format(
      "Generated by `lc3sim report -o %s` from %zu runs of the scenario files in `scenarios/` and "
      "`scenarios/report/` (%zu failed), in %.1f minutes. Every number below comes from this "
      "batch: the run "
      "folders, their `metrics.json` and `summary.md` are in `runs/`, the statistics in "
      "`statistics.csv`, "
      "the claims (defined in `report/claims.yaml`) in `claims.json` (gated by `lc3sim check`). "
      "Runs are deterministic; the timings "
      "of Fig. 3 "
      "are not.\n\n",
      options.output_dir.c_str(), runs, failed, minutes);
  md +=
      "Controllers: **DLS**, the damped least-squares baseline; **LC³ paper**, the paper's LP "
      "(docs/controllers.md, errata "
      "fixed); **LC³ robust**, with the recovery, viability bound, direction objective, exact "
      "nullspace and commanded velocity of docs/controllers.md. "
      "Both solve "
      "their LP on lc3sim's simplex (Fig. 3 also times the paper's on lp_solve). Ablations in the "
      "random batches: "
      "`robust_no_recovery`, `robust_no_viability`, `robust_box` (robust with the paper's box "
      "objective), `robust_aligned` (robust with the aligned objective: the box in a task frame "
      "along the reference velocity) and "
      "in `ur10_line` `paper_direction` (paper LC³ with the direction "
      "objective).\n\n";

  md += Format(
      "## Claims\n\n%zu of %zu claims reproduced.\n\n| # | claim | source | numbers | verdict "
      "|\n|---|---|---|---|---|\n",
      reproduced, claims.size());
  for (size_t i = 0; i < claims.size(); ++i) {
    const Claim& c = claims[i];
    md += Format("| %zu | %s | %s | %s | **%s** |\n", i + 1, EscapeCell(c.statement).c_str(),
                 c.source.c_str(), EscapeCell(c.evidence).c_str(),
                 c.reproduced ? "reproduced" : "not reproduced");
  }
  md +=
      "\nEach claim's number (`claims.json`: `value`, with `metric` saying what it is) is gated in "
      "`results/baseline.json` under `claims`; `lc3sim check " +
      options.output_dir +
      " --baseline results/baseline.json` fails when a value leaves its tolerance or a verdict "
      "flips.\n\n";
  return md;
}

std::string Fig3Section(const bench::BenchResult& bench) {
  std::string md;
  md +=
      "## Fig. 3: controller step time\n\nMedian wall time of one controller step over seeded "
      "random servo states, "
      "normalised to DLS-LU (the paper's Fig. 3; paper: DLS-SVD 3.2×, LC³-LU 18.9×, LC³-SVD 21.5× "
      "on an i7-4790).\n\n"
      "![Fig. 3](fig3.png)\n\n| robot | method | median | p99 | / DLS-LU "
      "|\n|---|---|---|---|---|\n";
  for (const bench::MethodTiming& m : bench.methods) {
    md += Format("| %s (%d DOF) | %s | %.2f µs | %.2f µs | %.2f× |\n", m.robot.c_str(), m.dof,
                 m.label.c_str(), m.timing.median_us, m.timing.p99_us, m.ratio_to_dls_lu);
  }
  md +=
      "\nLC3-LU and LC3-SVD solve the paper's LP on lp_solve, as the paper did; the `-simplex` "
      "rows solve the same LP "
      "on lc3sim's bounded simplex; the robust rows are robust LC³ (direction objective, two LP "
      "columns).\n\n";
  return md;
}

// Figs. 4–8 with their key numbers, and the velocity noise sweep.
std::string FigureSections(const std::map<std::string, RunMetrics>& runs) {
  std::string md;
  md +=
      "## Figs. 4 and 5: UR10 to a point\n\n"
      "The figures draw robust LC³ (lc3sim's default); the paper's own controller is the "
      "`lc3_paper` row of each table, and its runs keep their traces in `runs/` "
      "(`lc3sim plot runs/ur10_point-lc3_paper`) to draw it the same way.\n\n"
      "![Fig. 4](fig4.png)\n\n![Fig. 5](fig5.png)\n\n";
  md += KeyNumbers(runs, {{"ur10_point-dls", "arm"},
                          {"ur10_point-lc3_paper", "arm"},
                          {"ur10_point-lc3_robust", "arm"}});
  md +=
      "\n## Figs. 6 and 7: Baxter, both arms to mirrored points\n\n![Fig. 6](fig6.png)\n\n![Fig. "
      "7](fig7.png)\n\n";
  md += KeyNumbers(runs, {{"baxter_mirror-dls", "right"},
                          {"baxter_mirror-dls", "left"},
                          {"baxter_mirror-lc3_paper", "right"},
                          {"baxter_mirror-lc3_paper", "left"},
                          {"baxter_mirror-lc3_robust", "right"},
                          {"baxter_mirror-lc3_robust", "left"}});
  md +=
      "\n## Fig. 8 analogue: Baxter with measurement noise and delay\n\n"
      "The paper's Fig. 8 is the physical Baxter. `scenarios/report/baxter_noisy.yaml` adds what a "
      "real arm adds to "
      "the mirror experiment: Gaussian noise on the measured joint positions (0.5 mrad) and "
      "velocities, and a "
      "one-step delay. The figure is its g001, σ_q̇ = 0.002 rad/s, twice the velocity change q̈_max "
      "Δt = "
      "0.001 rad/s the acceleration limit allows per step. Paper LC³ feeds the measured velocity "
      "back "
      "(q̇_u = q̇_a + Δq̇), so its command carries the noise, as the paper notes; robust LC³ builds "
      "on its previous "
      "command and its command is smooth. Errors and violations are of the simulated (true) "
      "state.\n\n"
      "![Fig. 8](fig8.png)\n\n";
  md += KeyNumbers(runs, {{kFig8Prefix + "dls", "right"},
                          {kFig8Prefix + "lc3_paper", "right"},
                          {kFig8Prefix + "lc3_robust", "right"}});
  md +=
      "\n### Velocity noise sweep\n\nThe same experiment from σ_q̇ = 0 to 0.05 rad/s, right arm: "
      "DLS "
      "(`dls_exact` with the exact nullspace projector), paper LC³, and robust LC³ with each "
      "velocity source "
      "(`lc3_robust` builds on its previous command, `robust_measured` on the measurement, "
      "`robust_filtered` on an "
      "alpha filter with α = 0.1). Fed back, noise larger than one step's correction random-walks "
      "the arm into its "
      "limits; the filter passes a tenth of it into the command, whose change then exceeds the "
      "limit whenever the "
      "controller accelerates at it; the previous command carries none. DLS is feed-forward: its "
      "position-noise "
      "driven command changes violate the acceleration limit throughout, at every noise level.\n\n"
      "![noise sweep](noise.png)\n\n" +
      NoiseSweepTables(runs);
  return md;
}

std::string BreaksSection(const std::vector<GroupStatistics>& groups) {
  std::string md;
  md += "## Where paper LC³ breaks, and robust LC³ beside it\n\n";
  {
    const GroupStatistics& paper = FindGroup(groups, "ur10_fast_start", "lc3_paper");
    const GroupStatistics& robust = FindGroup(groups, "ur10_fast_start", "lc3_robust");
    md += Format(
        "- **Infeasible LP** (`scenarios/ur10_fast_start.yaml`, %zu fast starts in a confining "
        "workcell): "
        "paper LC³'s LP is infeasible in %zu runs (%lld steps); it then commands q̇ = 0, %zu runs "
        "exceed the "
        "acceleration limit (%lld steps). Robust LC³: %lld recovery steps, %zu runs beyond an "
        "acceleration "
        "limit.\n",
        paper.chains, paper.infeasible_chains, paper.infeasible_steps,
        paper.commanded_acceleration_chains, paper.commanded_acceleration_steps,
        robust.recovered_steps, robust.commanded_acceleration_chains);
    const GroupStatistics& baxter_paper = FindGroup(groups, "baxter_random", "lc3_paper");
    const GroupStatistics& baxter_no_viability =
        FindGroup(groups, "baxter_random", "robust_no_viability");
    const GroupStatistics& baxter_robust = FindGroup(groups, "baxter_random", "lc3_robust");
    md += Format(
        "- **Position overshoot from speed** (same batch, and `baxter_random`; every start can "
        "brake in time): "
        "paper LC³ ends up beyond a position limit in %zu of %zu fast starts (%lld steps) and in "
        "%zu of %zu "
        "Baxter chains, but by at most %s mrad: when Eq. (9)'s one-step bound can no longer be met "
        "its LP is "
        "infeasible and it commands q̇ = 0, which stops the joint at once with an acceleration far "
        "beyond the "
        "limit (peak %s× on Baxter). (In the kinematic engine it stays ½ q̈_max Δt² beyond the "
        "limit: Eq. (9) "
        "as printed allows that.) A controller that does respect the acceleration limits needs the "
        "braking "
        "distance: robust LC³ without the viability bound overshoots in %zu Baxter chains, by up "
        "to %s mrad; "
        "with it, in %zu.\n",
        paper.actual_position_chains, paper.chains, paper.actual_position_steps,
        baxter_paper.actual_position_chains, baxter_paper.chains,
        Number(1e3 * std::max(paper.max_actual_position_violation_rad.max,
                              baxter_paper.max_actual_position_violation_rad.max))
            .c_str(),
        Number(baxter_paper.peak_commanded_acceleration_ratio.max).c_str(),
        baxter_no_viability.actual_position_chains,
        Number(1e3 * baxter_no_viability.max_actual_position_violation_rad.max).c_str(),
        baxter_robust.actual_position_chains);
    const GroupStatistics& line_box = FindGroup(groups, "ur10_line", "lc3_paper");
    const GroupStatistics& line_direction = FindGroup(groups, "ur10_line", "lc3_robust");
    const GroupStatistics& line_aligned = FindGroup(groups, "ur10_line", "robust_aligned");
    md += Format(
        "- **Path distortion** (`scenarios/report/ur10_line.yaml`, %zu straight lines from rest): "
        "paper LC³'s box objective strays a median %.1f mm (p90 %.1f mm) from the line; robust "
        "LC³'s direction objective %.2f mm (p90 %.1f mm), the aligned objective %.2f mm (p90 "
        "%.1f mm). From fast starts the direction objective strays more than the box, the "
        "aligned one less (claim `spec.direction_preserving_from_fast_starts`).\n\n",
        line_box.chains, 1e3 * line_box.path_max_deviation_m.median,
        1e3 * line_box.path_max_deviation_m.p90, 1e3 * line_direction.path_max_deviation_m.median,
        1e3 * line_direction.path_max_deviation_m.p90,
        1e3 * line_aligned.path_max_deviation_m.median,
        1e3 * line_aligned.path_max_deviation_m.p90);
  }
  return md;
}

std::string StatisticsSection(const std::vector<GroupStatistics>& groups) {
  std::string md;
  md +=
      "## Statistics over random start states and targets\n\n"
      "`scenarios/report/{ur10,baxter}_random{,_kinematic}.yaml`: 200 seeded random start states "
      "(positions and "
      "velocities) and targets per robot (Baxter: both arms, 400 chains), on Bullet dynamics and "
      "on the kinematic "
      "engine (q ← q + q̇_u Δt). A chain counts in a violation column when at least one step was "
      "beyond that "
      "limit; steps are summed over chains. Worst overshoot: the largest measured distance beyond "
      "a position "
      "limit.\n\n";
  for (const char* scenario :
       {"ur10_random", "ur10_random_kinematic", "baxter_random", "baxter_random_kinematic"}) {
    md += std::string("### ") + scenario + "\n\n" + StatisticsTables(groups, scenario) + "\n";
  }
  return md;
}

}  // namespace

ReportResult GenerateReport(const ReportOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  // each phase announced with the time so far (README, "The report")
  auto log = [&](const std::string& line) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (options.log) options.log(line + Format(" [%.0f s elapsed]", elapsed));
  };
  // Everything is loaded and validated before anything runs.
  const ReportInputs inputs = LoadInputs();
  const batch::OutputFolder folder(options.output_dir);            // checked, locked, cleaned
  const fs::path out = fs::path(options.output_dir) / ".staging";  // see ReplaceReport
  fs::remove_all(out);  // what an earlier, interrupted generation left
  fs::create_directories(out);

  // Fig. 3 first, on an otherwise idle process.
  log("report: phase 1/4: timing the controllers (Fig. 3)");
  const bench::BenchResult bench = TimeControllers(options, out);
  if (bench.interrupted) {
    ReportResult result;
    result.interrupted = true;
    return result;
  }

  log(Format("report: phase 2/4: running %zu runs of %zu scenario files", inputs.runs.size(),
             inputs.files.size()));
  const batch::BatchResult batch = RunReportBatch(inputs, options, out);
  ReportResult result;
  result.runs = inputs.runs.size();
  result.failures = batch.failures;
  result.interrupted = batch.interrupted;
  if (batch.interrupted) return result;

  log("report: phase 3/4: rendering Figs. 4-8");
  for (size_t i = 0; i < inputs.figure_specs.size(); ++i) {
    log(Format("report: figure %zu/%zu: %s.png", i + 1, inputs.figure_specs.size(),
               kFigures[i].name));
    const figures::RenderedFigure figure =
        figures::RenderFigure(inputs.figure_specs[i], (out / "runs").string());
    render::WritePng((out / (std::string(kFigures[i].name) + ".png")).string(), figure.image);
  }

  log("report: phase 4/4: statistics, claims, the noise sweep figure and report.md");
  Evidence evidence;
  for (const RunMetrics& run : batch.runs) evidence.runs.emplace(run.run, run);
  evidence.groups = ComputeStatistics(batch.runs);
  evidence.bench = bench;
  for (const scenario::RunSpec& run : inputs.runs)
    evidence.settings.emplace(run.id, ScenarioSettings(run));
  result.claims = EvaluateClaims(inputs.claims, evidence);
  gate::WriteClaimsFile((out / "claims.json").string(), result.claims);
  WriteFileAtomically((out / "statistics.csv").string(), StatisticsCsv(evidence.groups));

  // report.md
  const double minutes =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60.0;
  size_t reproduced = 0;
  for (const Claim& c : result.claims) reproduced += c.reproduced ? 1 : 0;
  std::string md = ClaimsSection(options, inputs.runs.size(), batch.failures.size(), minutes,
                                 result.claims, reproduced) +
                   Fig3Section(bench) + FigureSections(evidence.runs);
  render::WritePng((out / "noise.png").string(), RenderNoiseSweep(evidence.runs));
  WriteJerkFigure(inputs, evidence.runs, out);
  md += JerkSection(evidence.runs);
  md += BreaksSection(evidence.groups) + StatisticsSection(evidence.groups);
  md += "## Reproduce\n\n```\n./scripts/build.sh\n./build/lc3sim report -o " + options.output_dir +
        "\n./build/lc3sim check " + options.output_dir + " --baseline results/baseline.json\n```\n";
  WriteFileAtomically((out / "report.md").string(), md);
  ReplaceReport(options.output_dir, out);
  result.report_path = (fs::path(options.output_dir) / "report.md").string();
  log(Format("report: wrote %s (%zu of %zu claims reproduced)", result.report_path.c_str(),
             reproduced, result.claims.size()));
  return result;
}

}  // namespace lc3sim::report
