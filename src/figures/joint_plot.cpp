#include "lc3sim/figures/joint_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "lc3sim/common/input_error.h"
#include "lc3sim/json/reader.h"
#include "lc3sim/render/plot.h"

namespace lc3sim::figures {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRatioAxis = 3.0;  // the acceleration ratio row's axis ends at ±3 [-]
constexpr double kJerkAxis = 4.0;   // the jerk row's at ±4 × the largest jerk limit

std::string AxisSymbolAndUnit(JointQuantity quantity);

// The unit of a per-joint row's values for a revolute and for a prismatic joint (README,
// "Outputs": trace values are m and m/s for a prismatic joint); none for the rows that are
// ratios or the chain's errors.
struct JointUnits {
  const char* revolute;
  const char* prismatic;
};

std::optional<JointUnits> UnitsOf(JointQuantity quantity) {
  switch (quantity) {
    case JointQuantity::kPosition:
      return JointUnits{"rad", "m"};
    case JointQuantity::kVelocity:
    case JointQuantity::kCommandedVelocity:
      return JointUnits{"rad/s", "m/s"};
    case JointQuantity::kCommandedJerk:
      return JointUnits{"rad/s\u00b3", "m/s\u00b3"};
    default:
      return std::nullopt;
  }
}

bool IsPrismatic(const kinematics::ChainJoint& joint) {
  return joint.type == kinematics::JointType::kPrismatic;
}

// Which kinds of joint the chains have: where both share an axis, its unit says both and
// the legend marks the prismatic joints.
struct JointKinds {
  bool revolute = false, prismatic = false;
  bool mixed() const { return revolute && prismatic; }
};

JointKinds KindsOf(const std::vector<const RunChain*>& chains) {
  JointKinds kinds;
  for (const RunChain* chain : chains) {
    for (const kinematics::ChainJoint& joint : chain->model.joints())
      (IsPrismatic(joint) ? kinds.prismatic : kinds.revolute) = true;
  }
  return kinds;
}

// A row's axis symbol, with its unit for the rows that are not per-joint lengths or angles.
std::string AxisSymbolAndUnit(JointQuantity quantity) {
  switch (quantity) {
    case JointQuantity::kPosition:
      return "q_{a}";
    case JointQuantity::kVelocity:
      return "q\u0307_{a}";
    case JointQuantity::kCommandedVelocity:
      return "q\u0307_{u}";
    case JointQuantity::kCommandedAccelerationRatio:
      return "q\u0308_{u} / q\u0308_{max} [-]";
    case JointQuantity::kCommandChangeRatio:
      return "\u0394q\u0307_{u} / (q\u0308_{max} \u0394t) [-]";
    case JointQuantity::kCommandedJerk:
      return "\u0394\u00b2q\u0307_{u} / \u0394t\u00b2";
    case JointQuantity::kEffortRatio:
      return "\u03c4 / \u03c4_{max} [-]";
    case JointQuantity::kPositionError:
      return "\u2016p_{R} \u2212 p_{E}\u2016 [mm]";
    case JointQuantity::kOrientationError:
      return "orientation error [rad]";
  }
  return "";
}

// A row's quantity in words ("joint positions", for figure titles) and its symbol
// ("q_{a}", markup; "" where the words say it all).
struct QuantityText {
  const char* words;
  const char* symbol;
};

QuantityText TextOf(JointQuantity quantity) {
  switch (quantity) {
    case JointQuantity::kPosition:
      return {"joint positions", "q_{a}"};
    case JointQuantity::kVelocity:
      return {"joint velocities", "q\u0307_{a}"};
    case JointQuantity::kCommandedVelocity:
      return {"commanded velocities", "q\u0307_{u}"};
    case JointQuantity::kCommandedAccelerationRatio:
      return {"commanded acceleration / limit", ""};
    case JointQuantity::kCommandChangeRatio:
      return {"command change / acceleration limit", ""};
    case JointQuantity::kCommandedJerk:
      return {"commanded jerk", ""};
    case JointQuantity::kEffortRatio:
      return {"motor effort / limit", ""};
    case JointQuantity::kPositionError:
      return {"position error", ""};
    case JointQuantity::kOrientationError:
      return {"orientation error", ""};
  }
  return {"", ""};
}

// The panel title's quantity: its words and symbol, "joint positions q_{a}".
std::string Symbol(JointQuantity quantity) {
  const QuantityText text = TextOf(quantity);
  return *text.symbol ? std::string(text.words) + " " + text.symbol : text.words;
}

render::Colour Lighter(render::Colour c, double amount) {
  c.r += (1.0 - c.r) * amount;
  c.g += (1.0 - c.g) * amount;
  c.b += (1.0 - c.b) * amount;
  return c;
}

// The rows drawn as a fraction of a limit (axis ±kRatioAxis, limits ±1): the acceleration
// ratios, and the motors' effort over their URDF effort.
bool IsRatio(JointQuantity quantity) {
  return quantity == JointQuantity::kCommandedAccelerationRatio ||
         quantity == JointQuantity::kCommandChangeRatio || quantity == JointQuantity::kEffortRatio;
}

struct Limit {
  double value;
  std::vector<int> joints;  // whose limit it is
};

// The limits of a chain for a quantity, equal values merged.
std::vector<Limit> LimitsOf(const metrics::ChainMetrics& chain, JointQuantity quantity) {
  std::vector<Limit> limits;
  auto add = [&](double value, int joint) {
    if (!std::isfinite(value)) return;
    for (Limit& limit : limits) {
      if (std::abs(limit.value - value) <= 1e-9 * std::max(1.0, std::abs(value))) {
        limit.joints.push_back(joint);
        return;
      }
    }
    limits.push_back({value, {joint}});
  };
  for (size_t i = 0; i < chain.joints.size(); ++i) {
    const int joint = static_cast<int>(i);
    if (quantity == JointQuantity::kPositionError || quantity == JointQuantity::kOrientationError) {
      continue;  // no limit
    } else if (IsRatio(quantity)) {
      add(-1.0, joint);
      add(1.0, joint);
    } else if (quantity == JointQuantity::kCommandedJerk) {
      if (i < chain.jerk_max.size()) {
        add(-chain.jerk_max[i], joint);
        add(chain.jerk_max[i], joint);
      }
    } else if (quantity == JointQuantity::kPosition) {
      add(chain.q_min.at(i), joint);
      add(chain.q_max.at(i), joint);
    } else {  // the velocity rows: each side's own limit (asymmetric in a limits file)
      add(chain.dq_min.at(i), joint);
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
    case JointQuantity::kCommandedAccelerationRatio:
      return "ddq_cmd_ratio";
    case JointQuantity::kCommandChangeRatio:
      return "ddq_change_ratio";
    case JointQuantity::kCommandedJerk:
      return "jerk_cmd";
    case JointQuantity::kEffortRatio:
      return "effort_ratio";
    case JointQuantity::kPositionError:
      return "pos_err";
    case JointQuantity::kOrientationError:
      return "ori_err";
  }
  return "";
}

std::string DescribeRows(const std::vector<JointQuantity>& rows) {
  std::string text;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) text += i + 1 == rows.size() ? " and " : ", ";
    text += TextOf(rows[i]).words;
  }
  return text;
}

constexpr JointQuantity kQuantities[] = {
    JointQuantity::kPosition,           JointQuantity::kVelocity,
    JointQuantity::kCommandedVelocity,  JointQuantity::kCommandedAccelerationRatio,
    JointQuantity::kCommandChangeRatio, JointQuantity::kCommandedJerk,
    JointQuantity::kEffortRatio,        JointQuantity::kPositionError,
    JointQuantity::kOrientationError};

std::optional<JointQuantity> ParseJointQuantity(const std::string& field) {
  for (JointQuantity q : kQuantities) {
    if (field == ToString(q)) return q;
  }
  return std::nullopt;
}

std::string JointQuantityNames() {
  std::string names;
  constexpr size_t kCount = std::size(kQuantities);
  for (size_t i = 0; i < kCount; ++i) {
    if (i > 0) names += i + 1 == kCount ? " or " : ", ";
    names += ToString(kQuantities[i]);
  }
  return names;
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

// The lines of one panel before windowing: per joint, or one for the chain's errors.
struct RowData {
  std::vector<std::string> names;
  std::vector<std::vector<double>> ys;  // each the trace's length
};

// τ / effort of one joint from the trace's effort column; NaN (no line) without a finite
// effort. A trace without the column (a replay, which steps no engine, or an lc3sim
// before the effort metrics), and a run on the kinematic engine, are errors that say so.
std::vector<double> EffortRatio(const RunData& run, const std::string& column, double effort) {
  const Trace& trace = run.trace;
  if (!trace.has_column(column)) {
    throw InputError(trace.file(), 1, column,
                     "no motor effort in this trace: replays step no engine, and traces of "
                     "lc3sim before the effort metrics have none (run the scenario again)");
  }
  // the kinematic engine sets the joints' velocities with no motors: its trace's effort is
  // 0 throughout, which a plot would show as an arm that needs no torque
  if (run.engine == "kinematic") {
    throw InputError(run.metrics_file, json::FieldLine(run.metrics_file, "engine"), "engine",
                     "run " + run.id +
                         " ran on the kinematic engine, which has no motors, so it has no "
                         "motor effort to plot (effort_ratio needs a run on engine: bullet)");
  }
  std::vector<double> ratio = trace.Column(column);
  const bool limited = std::isfinite(effort) && effort > 0.0;
  for (double& value : ratio) value = limited ? value / effort : std::nan("");
  return ratio;
}

// metrics::SignedLimitRatio(), and NaN (no point) where the value's side has no finite
// limit (metrics.json's null): a ratio to an absent limit is not 0.
double SideRatio(double value, double lo, double hi) {
  const double limit = value >= 0.0 ? hi : lo;
  return std::isfinite(limit) ? metrics::SignedLimitRatio(value, lo, hi) : std::nan("");
}

RowData ValuesOf(const RunData& run, const RunChain& chain, JointQuantity quantity) {
  const std::string prefix = chain.spec->name + ".";
  RowData row;
  if (quantity == JointQuantity::kPositionError || quantity == JointQuantity::kOrientationError) {
    const bool position = quantity == JointQuantity::kPositionError;
    row.names.push_back(position ? "position error" : "orientation error");
    row.ys.push_back(run.trace.Column(prefix + (position ? "pos_err" : "ori_err")));
    if (position) {
      for (double& y : row.ys.back()) y *= 1e3;  // [mm]
    }
    return row;
  }
  const metrics::ChainMetrics& m = chain.metrics;
  // where revolute and prismatic joints share a chain, the legend marks the latter's
  // entries "[m]": the axis says "[rad, m]" and cannot say which line is which
  const std::vector<kinematics::ChainJoint>& joints = chain.model.joints();
  const bool mixed = KindsOf({&chain}).mixed();
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const std::string& joint = m.joints[j];
    row.names.push_back(joint + (mixed && IsPrismatic(joints.at(j)) ? " [m]" : ""));
    if (quantity == JointQuantity::kCommandedJerk) {
      row.ys.push_back(run.trace.CommandJerk(chain.spec->name, joint, m.dt));
      continue;
    }
    if (quantity == JointQuantity::kEffortRatio) {
      row.ys.push_back(
          EffortRatio(run, prefix + "effort." + joint, chain.model.joints().at(j).effort));
      continue;
    }
    if (!IsRatio(quantity)) {
      row.ys.push_back(run.trace.Column(prefix + ToString(quantity) + "." + joint));
      continue;
    }
    // Eq. (5)'s commanded acceleration against the measured velocity, as the metrics
    // count it (README, "Metrics": commanded), or the command's change from the one before
    // (command_change, Trace::CommandChange)
    std::vector<double> ratio;
    if (quantity == JointQuantity::kCommandChangeRatio) {
      ratio = run.trace.CommandChange(chain.spec->name, joint, m.dt);
    } else {
      const std::vector<double>& dq_cmd = run.trace.Column(prefix + "dq_cmd." + joint);
      const std::vector<double>& dq = run.trace.Column(prefix + "dq." + joint);
      for (size_t k = 0; k < dq.size(); ++k) ratio.push_back((dq_cmd[k] - dq[k]) / m.dt);
    }
    // over the limit on the value's side, as the metrics count it: a joint braking at an
    // asymmetric ddq_min is at −1, not at ddq_min / ddq_max
    for (double& value : ratio) value = SideRatio(value, m.ddq_min.at(j), m.ddq_max.at(j));
    row.ys.push_back(std::move(ratio));
  }
  return row;
}

// Where a row's axis ends at most (its panels' titles say when data go beyond): a spike of
// hundreds would flatten the ±1 that a ratio row is about, and a bang-bang command's jerk
// the jerk limits. None for the other rows, and for jerk where no chain has a jerk limit.
std::optional<double> AxisCut(JointQuantity quantity, const std::vector<const RunChain*>& chains) {
  if (IsRatio(quantity)) return kRatioAxis;
  if (quantity != JointQuantity::kCommandedJerk) return std::nullopt;
  double largest = 0.0;
  for (const RunChain* chain : chains) {
    for (double limit : chain->metrics.jerk_max) {
      if (std::isfinite(limit)) largest = std::max(largest, limit);
    }
  }
  if (largest > 0.0) return kJerkAxis * largest;
  return std::nullopt;
}

// One y range per row: the data of every column, widened to the limits from the nearest
// outwards while the axis stays within 2.2× the data's span (so limits far away do not
// squash the data), plus a 6 % margin.
std::array<double, 2> RowRange(const std::vector<RowData>& data,
                               const std::vector<const RunChain*>& chains,
                               const std::vector<Window>& windows, JointQuantity quantity) {
  double low = kInf, high = -kInf;
  for (size_t c = 0; c < data.size(); ++c) {
    for (const std::vector<double>& y : data[c].ys) {
      for (size_t k = windows[c].first; k < windows[c].second; ++k) {
        if (!std::isfinite(y[k])) continue;
        low = std::min(low, y[k]);
        high = std::max(high, y[k]);
      }
    }
  }
  if (!(high >= low)) low = -1.0, high = 1.0;
  if (quantity == JointQuantity::kPositionError || quantity == JointQuantity::kOrientationError)
    low = 0.0;  // errors are norms: from zero
  if (const std::optional<double> cut = AxisCut(quantity, chains)) {
    low = std::max(low, -*cut);
    high = std::min(high, *cut);
  }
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

const render::Colour kGrey{0.45, 0.45, 0.45, 1.0};

// True when some value of the columns' windows lies beyond ±limit.
bool Exceeds(const std::vector<RowData>& data, const std::vector<Window>& windows, double limit) {
  for (size_t c = 0; c < data.size(); ++c) {
    for (const std::vector<double>& y : data[c].ys) {
      for (size_t k = windows[c].first; k < windows[c].second; ++k) {
        if (std::abs(y[k]) > limit) return true;
      }
    }
  }
  return false;
}

// The dashed limit lines within the panel's range, each in its joint's colour (alternating
// when joints share it; grey in an overlay); the title says when some are off-scale.
void AddLimitLines(const RunChain& chain, JointQuantity quantity, bool overlay,
                   render::LinePlot& plot) {
  int shown = 0, off_scale = 0;
  for (const Limit& limit : LimitsOf(chain.metrics, quantity)) {
    if (limit.value < (*plot.y_range)[0] || limit.value > (*plot.y_range)[1]) {
      ++off_scale;
      continue;
    }
    ++shown;
    render::HorizontalLine line;
    line.y = limit.value;
    line.colour = overlay ? kGrey : Lighter(render::PaletteColour(limit.joints.front()), 0.25);
    if (!overlay && limit.joints.size() > 1) {
      for (int joint : limit.joints)
        line.dash_colours.push_back(Lighter(render::PaletteColour(joint), 0.25));
    }
    plot.limits.push_back(line);
  }
  if (off_scale > 0) plot.title += shown > 0 ? " (some limits off-scale)" : " (limits off-scale)";
  if (shown == 0) return;
  // a legend entry for the dashed limit lines drawn
  render::PlotSeries limits;
  limits.name = overlay ? "limits" : "limits (joint colours)";
  limits.colour = kGrey;
  limits.dashed = true;
  limits.width_px = 1.5;
  plot.series.push_back(limits);
}

// The lines of one column's row over its window: joint j in palette colour j, or (in an
// overlay) every line in the column's colour, named once by the column's label.
void AddSeries(const RunData& run, const RowData& row, Window window,
               std::optional<int> overlay_colour, const std::string& overlay_name,
               render::LinePlot& plot) {
  const std::vector<double>& t = run.trace.times();
  const auto [first, last] = window;
  for (size_t j = 0; j < row.ys.size(); ++j) {
    render::PlotSeries series;
    series.name = overlay_colour ? (j == 0 ? overlay_name : "") : row.names[j];
    series.colour = render::PaletteColour(overlay_colour ? *overlay_colour : static_cast<int>(j));
    if (row.ys.size() == 1 && !overlay_colour) series.colour = render::Colour{0.1, 0.1, 0.1, 1.0};
    series.xs.assign(t.begin() + first, t.begin() + last);
    series.ys.assign(row.ys[j].begin() + first, row.ys[j].begin() + last);
    plot.series.push_back(std::move(series));
  }
}

render::LinePlot EmptyPanel(JointQuantity quantity, const std::vector<const RunChain*>& chains,
                            const JointPlotOptions& options) {
  render::LinePlot plot;
  plot.x_label = "t [s]";
  plot.y_label = JointRowAxisLabel(quantity, chains);
  if (options.time_range) plot.x_range = *options.time_range;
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

std::vector<std::vector<double>> JointRowValues(const RunData& run, const std::string& chain,
                                                JointQuantity quantity) {
  return ValuesOf(run, run.chain(chain), quantity).ys;
}

std::vector<std::string> JointRowNames(const RunData& run, const std::string& chain,
                                       JointQuantity quantity) {
  return ValuesOf(run, run.chain(chain), quantity).names;
}

std::string JointRowAxisLabel(JointQuantity quantity, const std::vector<const RunChain*>& chains) {
  const std::optional<JointUnits> units = UnitsOf(quantity);
  if (!units) return AxisSymbolAndUnit(quantity);
  const JointKinds kinds = KindsOf(chains);
  std::string unit = kinds.prismatic && !kinds.revolute ? units->prismatic : units->revolute;
  if (kinds.mixed()) unit += std::string(", ") + units->prismatic;
  return AxisSymbolAndUnit(quantity) + " [" + unit + "]";
}

std::vector<std::string> JointPlotColumnLabels(const std::vector<JointPlotColumn>& columns) {
  bool same_chain_names = true;
  for (const JointPlotColumn& column : columns)
    same_chain_names = same_chain_names && column.chain == columns[0].chain;
  std::vector<std::string> names;
  for (const JointPlotColumn& column : columns)
    names.push_back(ColumnLabel(column, column.run->chain(column.chain), same_chain_names));
  // counted on the names before any is prefixed, so that every one of a shared name is
  std::vector<std::string> labels = names;
  for (size_t c = 0; c < columns.size(); ++c) {
    if (std::count(names.begin(), names.end(), names[c]) > 1 && columns[c].label.empty())
      labels[c] = columns[c].run->id + " (" + names[c] + ")";
  }
  // a failed run's column says so in its titles and legend entry: its curves stop early
  for (size_t c = 0; c < columns.size(); ++c) labels[c] += FailedNote(*columns[c].run);
  return labels;
}

render::Image RenderJointPlot(const std::vector<JointPlotColumn>& columns,
                              const JointPlotOptions& options) {
  if (columns.empty()) throw std::invalid_argument("RenderJointPlot: no columns");
  if (options.rows.empty()) throw std::invalid_argument("RenderJointPlot: no rows");
  std::vector<const RunChain*> chains;
  for (const JointPlotColumn& column : columns) chains.push_back(&column.run->chain(column.chain));
  const std::vector<Window> windows = TimeWindows(columns, options);
  const std::vector<std::string> labels = JointPlotColumnLabels(columns);

  const size_t panel_columns = options.overlay ? 1 : columns.size();

  std::vector<render::LinePlot> panels;
  for (size_t r = 0; r < options.rows.size(); ++r) {
    const JointQuantity quantity = options.rows[r];
    std::vector<RowData> data;
    for (size_t c = 0; c < columns.size(); ++c)
      data.push_back(ValuesOf(*columns[c].run, *chains[c], quantity));
    const std::array<double, 2> y_range = RowRange(data, chains, windows, quantity);
    const std::optional<double> cut = AxisCut(quantity, chains);
    for (size_t c = 0; c < columns.size(); ++c) {
      if (!options.overlay || c == 0) {
        // one column's joints, or in an overlay every column's
        const std::vector<const RunChain*> shown =
            options.overlay ? chains : std::vector<const RunChain*>{chains[c]};
        panels.push_back(EmptyPanel(quantity, shown, options));
        panels.back().title = Letter(r * panel_columns + c) + " " +
                              (options.overlay ? "" : labels[c] + ": ") + Symbol(quantity);
        panels.back().y_range = y_range;
      }
      // the panel's title says when its data go beyond the axis' cut
      if (cut && Exceeds({data[c]}, {windows[c]}, *cut) &&
          panels.back().title.find("clipped") == std::string::npos) {
        char text[48];
        std::snprintf(text, sizeof text, " (clipped at \u00b1%g)", *cut);
        panels.back().title += text;
      }
      const std::optional<int> colour =
          options.overlay ? std::optional<int>(static_cast<int>(c)) : std::nullopt;
      AddSeries(*columns[c].run, data[c], windows[c], colour, labels[c], panels.back());
      if (!options.overlay) AddLimitLines(*chains[c], quantity, false, panels.back());
    }
    if (options.overlay) AddLimitLines(*chains[0], quantity, true, panels.back());
  }
  return render::RenderPlotGrid(static_cast<int>(options.rows.size()),
                                static_cast<int>(panel_columns), panels, options.width,
                                options.height, options.title,
                                // one legend under the title, also for columns of different
                                // joints (a Baxter's two arms): a legend inside each panel
                                // covered its curves
                                /*shared_legend=*/true);
}

}  // namespace lc3sim::figures
