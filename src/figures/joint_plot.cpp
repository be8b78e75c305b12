#include "lc3sim/figures/joint_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lc3sim/render/plot.h"

namespace lc3sim::figures {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const char* AxisLabel(JointQuantity quantity) {
  switch (quantity) {
    case JointQuantity::kPosition:
      return "q_{a} [rad]";
    case JointQuantity::kVelocity:
      return "q\u0307_{a} [rad/s]";
    case JointQuantity::kCommandedVelocity:
      return "q\u0307_{u} [rad/s]";
  }
  return "";
}

const char* Symbol(JointQuantity quantity) {
  switch (quantity) {
    case JointQuantity::kPosition:
      return "joint positions q_{a}";
    case JointQuantity::kVelocity:
      return "joint velocities q\u0307_{a}";
    case JointQuantity::kCommandedVelocity:
      return "commanded velocities q\u0307_{u}";
  }
  return "";
}

render::Colour Lighter(render::Colour c, double amount) {
  c.r += (1.0 - c.r) * amount;
  c.g += (1.0 - c.g) * amount;
  c.b += (1.0 - c.b) * amount;
  return c;
}

struct Limit {
  double value;
  int joint;  // -1: shared by several joints
};

// The limits of a chain for a quantity, equal values merged.
std::vector<Limit> LimitsOf(const metrics::ChainMetrics& chain, JointQuantity quantity) {
  std::vector<Limit> limits;
  auto add = [&](double value, int joint) {
    if (!std::isfinite(value)) return;
    for (Limit& limit : limits) {
      if (std::abs(limit.value - value) <= 1e-9 * std::max(1.0, std::abs(value))) {
        if (limit.joint != joint) limit.joint = -1;
        return;
      }
    }
    limits.push_back({value, joint});
  };
  for (size_t i = 0; i < chain.joints.size(); ++i) {
    const int joint = static_cast<int>(i);
    if (quantity == JointQuantity::kPosition) {
      add(chain.q_min.at(i), joint);
      add(chain.q_max.at(i), joint);
    } else {
      add(-chain.dq_max.at(i), joint);
      add(chain.dq_max.at(i), joint);
    }
  }
  return limits;
}

std::string Letter(size_t index) {
  return "(" + std::string(1, static_cast<char>('a' + index % 26)) + ")";
}

}  // namespace

const char* ToString(JointQuantity quantity) {
  switch (quantity) {
    case JointQuantity::kPosition:
      return "q";
    case JointQuantity::kVelocity:
      return "dq";
    case JointQuantity::kCommandedVelocity:
      return "dq_cmd";
  }
  return "";
}

std::optional<JointQuantity> ParseJointQuantity(const std::string& field) {
  for (JointQuantity q :
       {JointQuantity::kPosition, JointQuantity::kVelocity, JointQuantity::kCommandedVelocity}) {
    if (field == ToString(q)) return q;
  }
  return std::nullopt;
}

std::string ControllerLabel(const metrics::ChainMetrics& chain) {
  if (chain.controller == "dls") return "DLS";
  if (chain.controller == "lc3") {
    return chain.mode.empty() || chain.mode == "custom" ? "LC³" : "LC³ (" + chain.mode + ")";
  }
  return chain.controller;
}

namespace {

using Window = std::pair<size_t, size_t>;  // the rows of a trace a column plots

// The time window of each column, as row ranges of its trace.
std::vector<Window> TimeWindows(const std::vector<JointPlotColumn>& columns,
                                const JointPlotOptions& options) {
  std::vector<Window> windows;
  for (const JointPlotColumn& column : columns) {
    const std::vector<double>& t = column.run->trace.times();
    size_t first = 0, last = t.size();
    if (options.time_range) {
      first = std::lower_bound(t.begin(), t.end(), (*options.time_range)[0] - 1e-9) - t.begin();
      last = std::upper_bound(t.begin(), t.end(), (*options.time_range)[1] + 1e-9) - t.begin();
    }
    windows.emplace_back(first, std::max(first, last));
  }
  return windows;
}

const std::vector<double>& JointColumn(const RunData& run, const RunChain& chain,
                                       JointQuantity quantity, const std::string& joint) {
  return run.trace.Column(chain.spec->name + "." + ToString(quantity) + "." + joint);
}

// One y range per row: the data of every column, widened to the limits from the nearest
// outwards while the axis stays within 2.2× the data's span (so limits far away do not
// squash the data), plus a 6 % margin.
std::array<double, 2> RowRange(const std::vector<JointPlotColumn>& columns,
                               const std::vector<const RunChain*>& chains,
                               const std::vector<Window>& windows, JointQuantity quantity) {
  double low = kInf, high = -kInf;
  for (size_t c = 0; c < columns.size(); ++c) {
    for (const std::string& joint : chains[c]->metrics.joints) {
      const std::vector<double>& y = JointColumn(*columns[c].run, *chains[c], quantity, joint);
      for (size_t k = windows[c].first; k < windows[c].second; ++k) {
        if (!std::isfinite(y[k])) continue;
        low = std::min(low, y[k]);
        high = std::max(high, y[k]);
      }
    }
  }
  if (!(high >= low)) low = -1.0, high = 1.0;
  const double data_span = std::max(high - low, 1e-3);
  std::vector<double> outside;
  for (const RunChain* chain : chains) {
    for (const Limit& limit : LimitsOf(chain->metrics, quantity)) {
      if (limit.value < low || limit.value > high) outside.push_back(limit.value);
    }
  }
  std::sort(outside.begin(), outside.end(), [&](double a, double b) {
    return std::max(low - a, a - high) < std::max(low - b, b - high);
  });
  double axis_low = low, axis_high = high;
  for (double value : outside) {
    const double new_low = std::min(axis_low, value), new_high = std::max(axis_high, value);
    if (new_high - new_low > 2.2 * data_span) break;
    axis_low = new_low;
    axis_high = new_high;
  }
  const double margin = 0.06 * (axis_high - axis_low);
  return {axis_low - margin, axis_high + margin};
}

// The dashed limit lines within the panel's range; the title says when some are not.
void AddLimitLines(const RunChain& chain, JointQuantity quantity, render::LinePlot& plot) {
  int shown = 0, off_scale = 0;
  for (const Limit& limit : LimitsOf(chain.metrics, quantity)) {
    if (limit.value < (*plot.y_range)[0] || limit.value > (*plot.y_range)[1]) {
      ++off_scale;
      continue;
    }
    ++shown;
    render::HorizontalLine line;
    line.y = limit.value;
    line.colour = limit.joint < 0 ? render::Colour{0.45, 0.45, 0.45, 1.0}
                                  : Lighter(render::PaletteColour(limit.joint), 0.25);
    plot.limits.push_back(line);
  }
  if (off_scale > 0) plot.title += shown > 0 ? " (some limits off-scale)" : " (limits off-scale)";
  // a legend entry for the dashed limit lines
  render::PlotSeries limits;
  limits.name = "limits";
  limits.colour = render::Colour{0.45, 0.45, 0.45, 1.0};
  limits.dashed = true;
  limits.width_px = 1.5;
  plot.series.push_back(limits);
}

// One panel: every joint of one column's chain over its window, one line each.
render::LinePlot JointPanel(const RunData& run, const RunChain& chain, Window window,
                            JointQuantity quantity, const JointPlotOptions& options) {
  render::LinePlot plot;
  plot.x_label = "t [s]";
  plot.y_label = AxisLabel(quantity);
  if (options.time_range) plot.x_range = *options.time_range;
  const std::vector<double>& t = run.trace.times();
  const auto [first, last] = window;
  for (size_t j = 0; j < chain.metrics.joints.size(); ++j) {
    const std::string& joint = chain.metrics.joints[j];
    const std::vector<double>& y = JointColumn(run, chain, quantity, joint);
    render::PlotSeries series;
    series.name = joint;
    series.colour = render::PaletteColour(static_cast<int>(j));
    series.xs.assign(t.begin() + first, t.begin() + last);
    series.ys.assign(y.begin() + first, y.begin() + last);
    plot.series.push_back(std::move(series));
  }
  return plot;
}

// A column's label: the figure's, or the controller (and the chain, when the columns
// plot different chains).
std::string ColumnLabel(const JointPlotColumn& column, const RunChain& chain,
                        bool same_chain_names) {
  if (!column.label.empty()) return column.label;
  const std::string label = ControllerLabel(chain.metrics);
  return same_chain_names ? label : chain.spec->name + ", " + label;
}

}  // namespace

render::Image RenderJointPlot(const std::vector<JointPlotColumn>& columns,
                              const JointPlotOptions& options) {
  if (columns.empty()) throw std::invalid_argument("RenderJointPlot: no columns");
  if (options.rows.empty()) throw std::invalid_argument("RenderJointPlot: no rows");
  std::vector<const RunChain*> chains;
  for (const JointPlotColumn& column : columns) chains.push_back(&column.run->chain(column.chain));
  const std::vector<Window> windows = TimeWindows(columns, options);

  // one legend for all panels when every column plots the same joints
  bool same_joints = true;
  for (const RunChain* chain : chains)
    same_joints = same_joints && chain->metrics.joints == chains[0]->metrics.joints;
  bool same_chain_names = true;
  for (const JointPlotColumn& column : columns)
    same_chain_names = same_chain_names && column.chain == columns[0].chain;

  std::vector<render::LinePlot> panels;
  for (size_t r = 0; r < options.rows.size(); ++r) {
    const JointQuantity quantity = options.rows[r];
    const std::array<double, 2> y_range = RowRange(columns, chains, windows, quantity);
    for (size_t c = 0; c < columns.size(); ++c) {
      render::LinePlot plot =
          JointPanel(*columns[c].run, *chains[c], windows[c], quantity, options);
      plot.title = Letter(r * columns.size() + c) + " " +
                   ColumnLabel(columns[c], *chains[c], same_chain_names) + ": " + Symbol(quantity);
      plot.y_range = y_range;
      AddLimitLines(*chains[c], quantity, plot);
      panels.push_back(std::move(plot));
    }
  }
  return render::RenderPlotGrid(static_cast<int>(options.rows.size()),
                                static_cast<int>(columns.size()), panels, options.width,
                                options.height, options.title, same_joints);
}

}  // namespace lc3sim::figures
