#include "lc3sim/figures/comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "lc3sim/common/edit_distance.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/common/quantile.h"
#include "lc3sim/common/utf8.h"
#include "lc3sim/metrics/metric_table.h"
#include "lc3sim/render/plot.h"

namespace lc3sim::figures {
namespace {

// What the user may have meant by a name that is no scalar metric: the scalar metrics of
// that group (`peak_ratio` → `peak_ratio.commanded.acceleration`, …), else the nearest
// name within a quarter of its length in edits (a typo); "" when neither.
std::string MetricSuggestion(const std::string& name) {
  std::vector<std::string> in_group, scalars;
  std::string per_joint;
  for (const metrics::MetricDefinition& metric : metrics::MetricTable()) {
    const std::string candidate = metric.name;
    if (!metrics::IsScalar(metric)) {
      if (per_joint.empty() && (candidate == name || candidate.rfind(name + ".", 0) == 0))
        per_joint = candidate;
      continue;
    }
    if (candidate.rfind(name + ".", 0) == 0) in_group.push_back(candidate);
    scalars.push_back(candidate);
  }
  const std::string nearest = NearestName(name, scalars);
  if (!in_group.empty()) {
    std::string list;
    for (size_t i = 0; i < in_group.size() && i < 6; ++i) list += (i ? ", " : "") + in_group[i];
    if (in_group.size() > 6) list += ", …";
    return "; '" + name + "' is a group, its scalar metrics are " + list;
  }
  if (!per_joint.empty()) {
    return "; " + per_joint + " holds one value per joint, and --compare draws one value per chain";
  }
  return nearest.empty() ? "" : "; did you mean '" + nearest + "'?";
}

const metrics::MetricDefinition& ScalarMetric(const std::string& name) {
  const metrics::MetricDefinition* metric = metrics::FindMetric(name);
  if (metric == nullptr || !metrics::IsScalar(*metric)) {
    throw InputError("command line", 0, "--compare",
                     "not a scalar metric of metrics.json (README, \"Metrics\"), e.g. "
                     "path.max_deviation_m or peak_ratio.commanded.acceleration, got '" +
                         name + "'" + MetricSuggestion(name));
  }
  return *metric;
}

// The one grid-sweep path of a batch of one scenario, or "" when there are none or several,
// or when the batch holds several scenarios (one scenario's sweep values would otherwise
// split the boxes, and the other scenarios' runs fill a box "not swept").
std::string SweepPath(const std::vector<metrics::RunMetrics>& runs) {
  std::vector<std::string> paths;
  for (const metrics::RunMetrics& run : runs) {
    if (run.scenario != runs.front().scenario) return "";
    for (const std::string& path : run.grid_paths) {
      if (std::find(paths.begin(), paths.end(), path) == paths.end()) paths.push_back(path);
    }
  }
  return paths.size() == 1 ? paths.front() : "";
}

// "1 failed run", "3 failed runs".
std::string Count(int n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string JoinNotes(const std::vector<std::string>& notes) {
  std::string text;
  for (const std::string& note : notes) text += (text.empty() ? "" : "; ") + note;
  return text;
}

std::string FormatValue(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace

std::vector<ComparisonBox> ComparisonBoxes(const std::vector<metrics::RunMetrics>& runs,
                                           const std::string& metric_name) {
  const metrics::MetricDefinition& metric = ScalarMetric(metric_name);
  const std::string path = SweepPath(runs);
  std::vector<std::string> variants;
  std::map<double, std::map<std::string, ComparisonBox>> cells;  // sweep value → variant
  for (const metrics::RunMetrics& run : runs) {
    if (std::find(variants.begin(), variants.end(), run.variant) == variants.end())
      variants.push_back(run.variant);
    double category = std::numeric_limits<double>::lowest();  // one category without a sweep
    for (const auto& [field, value] : run.sweep) {
      if (field == path) category = value;
    }
    ComparisonBox& cell = cells[category][run.variant];
    if (run.failed) {  // left out, counted: its metrics are those of a run stopped early
      ++cell.failed_runs;
      continue;
    }
    for (const metrics::ChainMetrics& chain : run.chains) {
      const double value = metrics::ValueOf(metric, chain).AsNumber();
      if (std::isfinite(value)) {
        cell.values.push_back(value);
      } else {
        ++cell.without_value;
      }
    }
  }
  std::vector<ComparisonBox> boxes;
  for (auto& [category, by_variant] : cells) {
    for (const std::string& variant : variants) {
      auto found = by_variant.find(variant);
      if (found == by_variant.end()) continue;
      ComparisonBox box = std::move(found->second);
      box.category = path.empty()                                        ? ""
                     : category == std::numeric_limits<double>::lowest() ? "not swept"
                                                                         : FormatValue(category);
      box.variant = variant;
      std::sort(box.values.begin(), box.values.end());
      if (!box.values.empty()) {
        box.q1 = QuantileOfSorted(box.values, 0.25);
        box.median = QuantileOfSorted(box.values, 0.5);
        box.q3 = QuantileOfSorted(box.values, 0.75);
      }
      boxes.push_back(std::move(box));
    }
  }
  return boxes;
}

namespace {

// A segment as a piece of a series (NaN breaks the line before the next piece).
void Segment(render::PlotSeries& s, double x0, double y0, double x1, double y1) {
  s.xs.insert(s.xs.end(), {x0, x1, std::nan("")});
  s.ys.insert(s.ys.end(), {y0, y1, std::nan("")});
}

// The box of one variant at x: quartile box, median, whiskers to min and max, and every
// value as a short tick beside the box, spread deterministically so equal values show.
void DrawBox(const ComparisonBox& box, double x, double half_width, render::PlotSeries& outline,
             render::PlotSeries& points) {
  const double left = x - half_width, right = x + half_width;
  Segment(outline, left, box.q1, right, box.q1);
  Segment(outline, left, box.q3, right, box.q3);
  Segment(outline, left, box.q1, left, box.q3);
  Segment(outline, right, box.q1, right, box.q3);
  Segment(outline, left, box.median, right, box.median);
  Segment(outline, x, box.q3, x, box.values.back());
  Segment(outline, x, box.q1, x, box.values.front());
  Segment(outline, x - 0.5 * half_width, box.values.back(), x + 0.5 * half_width,
          box.values.back());
  Segment(outline, x - 0.5 * half_width, box.values.front(), x + 0.5 * half_width,
          box.values.front());
  for (size_t i = 0; i < box.values.size(); ++i) {
    const double spread = 0.15 * half_width * static_cast<double>((i * 7) % 5);
    const double px = right + 0.25 * half_width + spread;
    Segment(points, px, box.values[i], px + 0.12 * half_width, box.values[i]);
  }
}

// " (no value: 20 of 20 chains; 2 failed runs left out)" for the legend when some chains
// of `variant` have no value or some of its runs failed.
std::string WithoutValueNote(const std::vector<ComparisonBox>& boxes, const std::string& variant) {
  int without = 0, chains = 0, failed = 0;
  for (const ComparisonBox& box : boxes) {
    if (box.variant != variant) continue;
    without += box.without_value;
    chains += box.without_value + static_cast<int>(box.values.size());
    failed += box.failed_runs;
  }
  std::vector<std::string> notes;
  if (without > 0)
    notes.push_back("no value: " + std::to_string(without) + " of " + std::to_string(chains) +
                    " chains");
  if (failed > 0) notes.push_back(Count(failed, "failed run") + " left out");
  return notes.empty() ? "" : " (" + JoinNotes(notes) + ")";
}

// The distinct values of `values`, in order of first appearance.
std::vector<std::string> Distinct(const std::vector<std::string>& values) {
  std::vector<std::string> distinct;
  for (const std::string& value : values) {
    if (std::find(distinct.begin(), distinct.end(), value) == distinct.end())
      distinct.push_back(value);
  }
  return distinct;
}

// "a, b, c" (the first four, then "…").
std::string ListOf(const std::vector<std::string>& names) {
  std::string list;
  for (size_t i = 0; i < names.size() && i < 4; ++i) list += (i ? ", " : "") + names[i];
  return names.size() > 4 ? list + ", \u2026" : list;
}

}  // namespace

std::vector<std::string> ComparisonNotes(const std::vector<metrics::RunMetrics>& runs) {
  std::vector<std::string> notes;
  const int failed = static_cast<int>(
      std::count_if(runs.begin(), runs.end(), [](const auto& run) { return run.failed; }));
  if (failed > 0) notes.push_back(Count(failed, "failed run") + " left out");
  std::vector<std::string> scenarios, paths;
  for (const metrics::RunMetrics& run : runs) {
    scenarios.push_back(run.scenario);
    paths.insert(paths.end(), run.grid_paths.begin(), run.grid_paths.end());
  }
  scenarios = Distinct(scenarios);
  paths = Distinct(paths);
  if (scenarios.size() > 1) {
    notes.push_back(std::to_string(scenarios.size()) + " scenarios pooled into each box (" +
                    ListOf(scenarios) + ")");
  }
  if (paths.size() > 1) {  // SweepPath(): boxes per sweep value with exactly one path only
    notes.push_back(std::to_string(paths.size()) +
                    " sweep paths pooled into one box per controller (" + ListOf(paths) + ")");
  }
  return notes;
}

namespace {

constexpr int kPaletteSize = 10;  // render::PaletteColour()'s distinct colours

// Variant v's colour: the palette's, and past its ten colours the same hues darker (their
// outlines dashed, VariantDashed()), so that no two variants look alike.
render::Colour VariantColour(size_t v) {
  render::Colour colour = render::PaletteColour(static_cast<int>(v));
  if (v >= kPaletteSize) {
    colour.r *= 0.55;
    colour.g *= 0.55;
    colour.b *= 0.55;
  }
  return colour;
}

bool VariantDashed(size_t v) { return v / kPaletteSize % 2 == 1; }

// The x labels of a figure without a sweep, one per box: its variant, or where the names
// would not fit their slot (about 7.5 px a character at the tick font), the box's number,
// which the legend entries then carry ("3: lc3_robust").
bool NumberTheBoxes(const std::vector<std::string>& variants, int width) {
  const double slot_px = 0.85 * width / static_cast<double>(variants.size() + 1);
  for (const std::string& variant : variants) {
    if (7.5 * static_cast<double>(Utf8Length(variant)) > 0.95 * slot_px) return true;
  }
  return false;
}

}  // namespace

render::Image RenderComparison(const std::vector<metrics::RunMetrics>& runs,
                               const std::string& metric_name, int width, int height) {
  const std::vector<ComparisonBox> boxes = ComparisonBoxes(runs, metric_name);
  int failed = 0;  // every failed run is counted in its box
  for (const ComparisonBox& box : boxes) failed += box.failed_runs;
  if (std::all_of(boxes.begin(), boxes.end(), [](const auto& b) { return b.values.empty(); }))
    throw InputError(
        "command line", 0, "--compare",
        failed == static_cast<int>(runs.size())
            ? "every run of the batch failed (metrics.json `failed`), so none "
              "has a value of '" +
                  metric_name + "'"
            : "no chain of the batch has a value of '" + metric_name + "'" +
                  (failed > 0 ? " (" + Count(failed, "failed run") + " left out)" : ""));
  const metrics::MetricDefinition& metric = ScalarMetric(metric_name);
  std::vector<std::string> categories, variants;
  for (const ComparisonBox& box : boxes) {
    categories.push_back(box.category);
    variants.push_back(box.variant);
  }
  categories = Distinct(categories);
  variants = Distinct(variants);
  const std::string path = SweepPath(runs);
  render::LinePlot plot;
  const std::string title = std::string(metric.name) + " per controller" +
                            (path.empty() ? "" : " across " + path) + ", " +
                            std::to_string(runs.size() - failed) + " runs";
  // what was left out or pooled, in the panel's title under the figure's
  plot.title = JoinNotes(ComparisonNotes(runs));
  plot.y_label = std::string(metric.name) + " [" + metric.unit + "]";
  plot.x_label = (path.empty() ? std::string("controller variant") : path) +
                 "   (box: quartiles and median; whiskers: min to max; ticks: each chain)";
  const bool one_category = path.empty() && categories.size() == 1 && variants.size() > 1;
  const bool numbered = one_category && NumberTheBoxes(variants, width);
  const double slot = 1.0 / static_cast<double>(variants.size() + 1);
  std::vector<render::PlotSeries> outlines(variants.size()), points(variants.size());
  for (size_t v = 0; v < variants.size(); ++v) {
    outlines[v].name = (numbered ? std::to_string(v + 1) + ": " : "") + variants[v] +
                       WithoutValueNote(boxes, variants[v]);
    outlines[v].colour = points[v].colour = VariantColour(v);
    outlines[v].dashed = VariantDashed(v);
    points[v].width_px = 1.5;
  }
  for (const ComparisonBox& box : boxes) {
    const size_t c =
        std::find(categories.begin(), categories.end(), box.category) - categories.begin();
    const size_t v = std::find(variants.begin(), variants.end(), box.variant) - variants.begin();
    const double x = static_cast<double>(c) + (static_cast<double>(v) + 1.0) * slot - 0.5;
    if (!box.values.empty()) DrawBox(box, x, 0.3 * slot, outlines[v], points[v]);
  }
  for (size_t c = 0; c < categories.size(); ++c) {
    plot.x_categories.emplace_back(static_cast<double>(c),
                                   path.empty() ? "all runs" : categories[c]);
  }
  if (one_category) {
    // no sweep: each box is its own category, named by its variant (or its number)
    plot.x_categories.clear();
    for (size_t v = 0; v < variants.size(); ++v)
      plot.x_categories.emplace_back((static_cast<double>(v) + 1.0) * slot - 0.5,
                                     numbered ? std::to_string(v + 1) : variants[v]);
  }
  plot.x_range = std::array<double, 2>{-0.5, static_cast<double>(categories.size()) - 0.5};
  for (auto& s : outlines) plot.series.push_back(std::move(s));
  for (auto& s : points) plot.series.push_back(std::move(s));
  // the legend above the panel: a corner inside it hid a box wherever every corner had data
  // (a sweep's value whose boxes all sit at 0, under the legend in the lower right)
  return render::RenderPlotGrid(1, 1, {plot}, width, height, title, /*shared_legend=*/true);
}

}  // namespace lc3sim::figures
