// Plots drawn straight with cairo: a small matplotlib-like layout (title, axes with nice
// ticks, labels, legend in the emptiest corner) sized in pixels, not in points.
#include "lc3sim/render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "cairo_canvas.h"
#include "lc3sim/common/utf8.h"

namespace lc3sim::render {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Colour kAxisColour{0.25, 0.25, 0.25, 1.0};
const Colour kGridColour{0.90, 0.90, 0.90, 1.0};
const Colour kTextColour{0.10, 0.10, 0.10, 1.0};
// px from the plot area's right edge to its cell's, that the last x tick label may use
constexpr double kRightRoom = 18.0;

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
  bool Contains(double px, double py) const {
    return px >= x && px <= x + w && py >= y && py <= y + h;
  }
};

struct Range {
  double low = kInf, high = -kInf;
  void Extend(double v) {
    if (!std::isfinite(v)) return;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  bool Valid() const { return low <= high; }
};

// A degenerate range is widened so it still gets ticks.
Range Widened(Range r, double margin_fraction) {
  if (!r.Valid()) return Range{0.0, 1.0};
  if (r.high - r.low < 1e-12 * std::max(1.0, std::abs(r.high))) {
    const double half = std::max(1e-3, 0.1 * std::abs(r.high));
    return Range{r.low - half, r.high + half};
  }
  const double margin = margin_fraction * (r.high - r.low);
  return Range{r.low - margin, r.high + margin};
}

// Decimals that show every tick at `spacing` exactly.
std::string FormatNumber(double value, double spacing) {
  int decimals = 0;
  while (decimals < 6 && std::abs(spacing * std::pow(10.0, decimals) -
                                  std::round(spacing * std::pow(10.0, decimals))) >
                             1e-6 * spacing * std::pow(10.0, decimals)) {
    ++decimals;
  }
  if (std::abs(value) < 1e-9 * spacing) value = 0.0;  // no "−0"
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  std::string out = text;
  if (!out.empty() && out[0] == '-') out = "\u2212" + out.substr(1);  // a real minus sign
  return out;
}

std::string Format(const std::string& format, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), format.c_str(), value);
  return text;
}

void StrokeLine(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

// Crisp 1-px lines sit on half pixels.
double Snap(double v) { return std::floor(v) + 0.5; }

struct LegendEntry {
  std::string name;
  Colour colour;
  double width_px;
  bool dashed;
  bool bar;  // a filled square instead of a line sample
};

// The dash of a dashed series (PlotSeries::dashed), and of its legend sample.
void SetSeriesDash(cairo_t* cr, bool dashed) {
  const double dash[2] = {6.0, 4.0};
  cairo_set_dash(cr, dash, dashed ? 2 : 0, 0.0);
}

// A legend entry's line sample from x0 to x1 at y, drawn as its series is (colour, dash),
// `extra_px` wider.
void StrokeLegendSample(cairo_t* cr, const LegendEntry& e, double x0, double x1, double y,
                        double extra_px) {
  SetColour(cr, e.colour);
  cairo_set_line_width(cr, e.width_px + extra_px);
  SetSeriesDash(cr, e.dashed);
  StrokeLine(cr, x0, y, x1, y);
  SetSeriesDash(cr, false);
}

struct Axes {
  Rect area;
  Range x, y;
  double X(double v) const { return area.x + (v - x.low) / (x.high - x.low) * area.w; }
  double Y(double v) const { return area.y + area.h - (v - y.low) / (y.high - y.low) * area.h; }
};

// `text` drawn in `room` px from `left`: centred where it fits; else set smaller, down to
// kMinTitleScale of its size, and where that is not enough, left-aligned and cut at its end
// with "…". The start of a title names the run ("ur10_point-dls: …"), so the start is what
// must survive; centred text wider than its room lost both ends.
constexpr double kMinTitleScale = 0.8;

void DrawFittedTitle(cairo_t* cr, std::string text, TextStyle style, double left, double room,
                     double baseline) {
  const double width = TextWidth(cr, text, style);
  if (width > room) style.size_px *= std::max(kMinTitleScale, room / width);
  if (TextWidth(cr, text, style) <= room) {
    DrawText(cr, text, left + 0.5 * room, baseline, style, TextAlign::kCentre);
    return;
  }
  const std::string ellipsis = "\u2026";
  size_t chars = Utf8Length(text);
  while (chars > 1 && TextWidth(cr, Utf8Prefix(text, chars) + ellipsis, style) > room) --chars;
  DrawText(cr, Utf8Prefix(text, chars) + ellipsis, left, baseline, style, TextAlign::kLeft);
}

// Title, axis labels and tick labels around a plot area; returns the area left for data.
Rect LayOutFrame(cairo_t* cr, const Rect& cell, const std::string& title, bool has_x_label,
                 const std::string& y_label, const std::vector<std::string>& y_tick_labels,
                 const PlotStyle& style) {
  const double pad = 10.0;
  double top = cell.y + pad, bottom = cell.y + cell.h - pad;
  double left = cell.x + pad;
  const double right = cell.x + cell.w - pad - (kRightRoom - pad);  // the last x tick label
  if (!title.empty()) {
    const TextStyle title_style{style.title_font_px, true, kTextColour};
    DrawFittedTitle(cr, title, title_style, cell.x + pad, cell.w - 2.0 * pad,
                    top + style.title_font_px);
    top += 1.7 * style.title_font_px;
  } else {
    top += 0.6 * style.tick_font_px;  // half a tick label sticks out above the frame
  }
  if (has_x_label) bottom -= 1.45 * style.label_font_px;
  bottom -= 1.6 * style.tick_font_px;  // x tick labels
  if (!y_label.empty()) left += 1.5 * style.label_font_px;
  double widest = 0.0;
  const TextStyle tick_style{style.tick_font_px, false, kTextColour};
  for (const std::string& label : y_tick_labels)
    widest = std::max(widest, TextWidth(cr, label, tick_style));
  left += widest + 9.0;
  return Rect{left, top, std::max(10.0, right - left), std::max(10.0, bottom - top)};
}

// Draws axis labels that depend on the final plot area (the x label is centred on it).
void DrawAxisLabels(cairo_t* cr, const Rect& cell, const Rect& area, const std::string& x_label,
                    const std::string& y_label, const PlotStyle& style) {
  const TextStyle label_style{style.label_font_px, false, kTextColour};
  if (!x_label.empty()) {
    DrawText(cr, x_label, area.x + 0.5 * area.w,
             cell.y + cell.h - 10.0 - 0.25 * style.label_font_px, label_style, TextAlign::kCentre);
  }
  if (!y_label.empty()) {
    DrawText(cr, y_label, cell.x + 10.0 + 1.05 * style.label_font_px, area.y + 0.5 * area.h,
             label_style, TextAlign::kCentre, -M_PI / 2);
  }
}

void DrawGridAndTicks(cairo_t* cr, const Axes& axes, const std::vector<double>& x_ticks,
                      const std::vector<double>& y_ticks, const PlotStyle& style,
                      bool vertical_grid, const std::vector<std::string>& x_labels = {}) {
  const Rect& a = axes.area;
  const TextStyle tick_style{style.tick_font_px, false, kTextColour};
  cairo_set_line_width(cr, 1.0);
  SetColour(cr, kGridColour);
  for (double t : y_ticks) StrokeLine(cr, a.x, Snap(axes.Y(t)), a.x + a.w, Snap(axes.Y(t)));
  if (vertical_grid) {
    for (double t : x_ticks) StrokeLine(cr, Snap(axes.X(t)), a.y, Snap(axes.X(t)), a.y + a.h);
  }
  SetColour(cr, kAxisColour);
  const double y_spacing = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
  for (double t : y_ticks) {
    const double y = Snap(axes.Y(t));
    StrokeLine(cr, a.x - 5.0, y, a.x, y);
    DrawText(cr, FormatNumber(t, y_spacing), a.x - 8.0, y + 0.36 * style.tick_font_px, tick_style,
             TextAlign::kRight);
  }
  const double x_spacing = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  // a label centred on a tick at the right end would stick out of the cell (LayOutFrame
  // leaves kRightRoom px): it is right-aligned at the cell's edge instead
  const double right_edge = a.x + a.w + kRightRoom - 2.0;
  for (size_t i = 0; i < x_ticks.size(); ++i) {
    const double x = Snap(axes.X(x_ticks[i]));
    StrokeLine(cr, x, a.y + a.h, x, a.y + a.h + 5.0);
    const std::string label =
        i < x_labels.size() ? x_labels[i] : FormatNumber(x_ticks[i], x_spacing);
    const double baseline = a.y + a.h + 6.0 + style.tick_font_px;
    if (x + 0.5 * TextWidth(cr, label, tick_style) > right_edge)
      DrawText(cr, label, right_edge, baseline, tick_style, TextAlign::kRight);
    else
      DrawText(cr, label, x, baseline, tick_style, TextAlign::kCentre);
  }
}

void DrawFrame(cairo_t* cr, const Rect& a) {
  SetColour(cr, kAxisColour);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, Snap(a.x), Snap(a.y), std::round(a.w), std::round(a.h));
  cairo_stroke(cr);
}

// Right-aligned text on a translucent white plate, readable over lines and bars.
void DrawLabelOnPlate(cairo_t* cr, const std::string& text, double right_x, double baseline,
                      const TextStyle& style) {
  const double width = TextWidth(cr, text, style);
  cairo_rectangle(cr, right_x - width - 3.0, baseline - 0.95 * style.size_px, width + 6.0,
                  1.25 * style.size_px);
  SetColour(cr, Colour{1.0, 1.0, 1.0, 0.8});
  cairo_fill(cr);
  DrawText(cr, text, right_x, baseline, style, TextAlign::kRight);
}

// The legend box in a corner of `area`, width × height.
Rect LegendBox(const Rect& area, LegendPlacement corner, double width, double height) {
  const double inset = 8.0;
  const bool right =
      corner == LegendPlacement::kUpperRight || corner == LegendPlacement::kLowerRight;
  const bool upper =
      corner == LegendPlacement::kUpperRight || corner == LegendPlacement::kUpperLeft;
  return Rect{right ? area.x + area.w - inset - width : area.x + inset,
              upper ? area.y + inset : area.y + area.h - inset - height, width, height};
}

void DrawLegend(cairo_t* cr, const Rect& area, const std::vector<LegendEntry>& entries,
                LegendPlacement placement, const std::vector<std::array<double, 2>>& data_px,
                const PlotStyle& style) {
  if (entries.empty() || placement == LegendPlacement::kNone) return;
  const TextStyle text_style{style.legend_font_px, false, kTextColour};
  const double sample = 2.0 * style.legend_font_px, gap = 0.5 * style.legend_font_px;
  const double row = 1.45 * style.legend_font_px, pad = 0.55 * style.legend_font_px;
  double text_width = 0.0;
  for (const LegendEntry& e : entries)
    text_width = std::max(text_width, TextWidth(cr, e.name, text_style));
  const double width = 2 * pad + sample + gap + text_width;
  const double height = 2 * pad + row * entries.size() - 0.3 * style.legend_font_px;

  LegendPlacement corner = placement;
  if (placement == LegendPlacement::kBest) {
    // the corner covering the fewest data points; ties go to the first in this order
    size_t fewest = std::numeric_limits<size_t>::max();
    for (LegendPlacement candidate : {LegendPlacement::kUpperRight, LegendPlacement::kUpperLeft,
                                      LegendPlacement::kLowerRight, LegendPlacement::kLowerLeft}) {
      const Rect box = LegendBox(area, candidate, width, height);
      const size_t covered = std::count_if(data_px.begin(), data_px.end(),
                                           [&](const auto& p) { return box.Contains(p[0], p[1]); });
      if (covered < fewest) {
        fewest = covered;
        corner = candidate;
      }
    }
  }
  const Rect box = LegendBox(area, corner, width, height);
  cairo_rectangle(cr, Snap(box.x), Snap(box.y), std::round(box.w), std::round(box.h));
  SetColour(cr, Colour{1.0, 1.0, 1.0, 0.88});
  cairo_fill_preserve(cr);
  SetColour(cr, Colour{0.75, 0.75, 0.75, 1.0});
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double baseline = box.y + pad + i * row + 0.8 * style.legend_font_px;
    const double middle = baseline - 0.33 * style.legend_font_px;
    SetColour(cr, e.colour);
    if (e.bar) {
      cairo_rectangle(cr, box.x + pad + 0.25 * sample, middle - 0.35 * style.legend_font_px,
                      0.5 * sample, 0.7 * style.legend_font_px);
      cairo_fill(cr);
    } else {
      StrokeLegendSample(cr, e, box.x + pad, box.x + pad + sample, middle, 0.0);
    }
    DrawText(cr, e.name, box.x + pad + sample + gap, baseline, text_style);
  }
}

struct PlotTicks {
  Axes axes;  // ranges only; the area comes with the layout
  std::vector<double> x_ticks, y_ticks;
  std::vector<std::string> y_tick_labels;
};

// The labels DrawGridAndTicks writes at `ticks`, for laying out the room they need.
std::vector<std::string> TickLabels(const std::vector<double>& ticks) {
  const double spacing = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  std::vector<std::string> labels;
  for (double t : ticks) labels.push_back(FormatNumber(t, spacing));
  return labels;
}

// The legend must not hide a label drawn inside the plot: it counts as many data points
// at (x, y) [px].
void KeepLegendOffLabel(std::vector<std::array<double, 2>>& data_px, double x, double y) {
  data_px.insert(data_px.end(), 1000, {x, y});
}

PlotTicks ComputeTicks(const LinePlot& plot) {
  for (size_t i = 0; i < plot.series.size(); ++i) {
    if (plot.series[i].xs.size() != plot.series[i].ys.size()) {
      throw std::invalid_argument("plot '" + plot.title + "': series[" + std::to_string(i) +
                                  "] ('" + plot.series[i].name + "') has " +
                                  std::to_string(plot.series[i].xs.size()) + " xs but " +
                                  std::to_string(plot.series[i].ys.size()) + " ys");
    }
  }
  // ranges: x exactly the data, y the data and limits with a margin
  Range x_data, y_data;
  for (const PlotSeries& s : plot.series) {
    for (size_t k = 0; k < s.xs.size(); ++k) {
      if (!std::isfinite(s.xs[k]) || !std::isfinite(s.ys[k])) continue;
      x_data.Extend(s.xs[k]);
      y_data.Extend(s.ys[k]);
    }
  }
  for (const HorizontalLine& limit : plot.limits) y_data.Extend(limit.y);
  PlotTicks ticks;
  Axes& axes = ticks.axes;
  axes.x = plot.x_range ? Range{(*plot.x_range)[0], (*plot.x_range)[1]} : Widened(x_data, 0.0);
  axes.y = plot.y_range ? Range{(*plot.y_range)[0], (*plot.y_range)[1]} : Widened(y_data, 0.05);
  if (!(axes.x.high > axes.x.low)) axes.x = Widened(axes.x, 0.0);
  if (!(axes.y.high > axes.y.low)) axes.y = Widened(axes.y, 0.0);
  ticks.x_ticks = NiceTicks(axes.x.low, axes.x.high, 7);
  if (!plot.x_categories.empty()) {
    ticks.x_ticks.clear();
    for (const auto& category : plot.x_categories) ticks.x_ticks.push_back(category.first);
  }
  ticks.y_ticks = NiceTicks(axes.y.low, axes.y.high, 6);
  ticks.y_tick_labels = TickLabels(ticks.y_ticks);
  return ticks;
}

// A series' line through its finite points, broken at non-finite ones. A finite point with
// no finite neighbour would be a line of no length, so it gets a dot instead (e.g. the one
// sweep value where a controller converged, between two where it did not; or a run of one
// step): every finite value is seen. Its pixels are added to `data_px` for the legend.
void DrawSeries(cairo_t* cr, const Axes& axes, const PlotSeries& s, const Colour& colour,
                std::vector<std::array<double, 2>>& data_px) {
  const auto finite = [&](size_t k) {
    return k < s.xs.size() && std::isfinite(s.xs[k]) && std::isfinite(s.ys[k]);
  };
  std::vector<std::array<double, 2>> isolated;
  for (size_t k = 0; k < s.xs.size(); ++k) {
    if (!finite(k)) continue;
    const double px = axes.X(s.xs[k]), py = axes.Y(s.ys[k]);
    const bool after_gap = k == 0 || !finite(k - 1);
    if (after_gap)
      cairo_move_to(cr, px, py);
    else
      cairo_line_to(cr, px, py);
    if (after_gap && !finite(k + 1)) isolated.push_back({px, py});
    data_px.push_back({px, py});
  }
  SetColour(cr, colour);
  cairo_set_line_width(cr, s.width_px);
  SetSeriesDash(cr, s.dashed);
  cairo_stroke(cr);
  SetSeriesDash(cr, false);
  const double radius = std::max(3.5, 1.75 * s.width_px);
  for (const auto& [px, py] : isolated) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, px, py, radius, 0.0, 2.0 * M_PI);
    cairo_fill(cr);
  }
}

// `aligned_labels`: extra y tick labels to leave room for, so panels of one grid column
// share their left edge.
void DrawLinePlotIn(cairo_t* cr, const LinePlot& plot, const Rect& cell, const PlotStyle& style,
                    const std::vector<std::string>& aligned_labels = {}) {
  const PlotTicks ticks = ComputeTicks(plot);
  Axes axes = ticks.axes;
  const std::vector<double>& x_ticks = ticks.x_ticks;
  const std::vector<double>& y_ticks = ticks.y_ticks;
  std::vector<std::string> room = ticks.y_tick_labels;
  room.insert(room.end(), aligned_labels.begin(), aligned_labels.end());
  axes.area = LayOutFrame(cr, cell, plot.title, !plot.x_label.empty(), plot.y_label, room, style);
  DrawAxisLabels(cr, cell, axes.area, plot.x_label, plot.y_label, style);
  std::vector<std::string> x_labels;
  for (const auto& category : plot.x_categories) x_labels.push_back(category.second);
  DrawGridAndTicks(cr, axes, x_ticks, y_ticks, style, x_labels.empty(), x_labels);

  const Rect& a = axes.area;
  cairo_save(cr);
  cairo_rectangle(cr, a.x, a.y, a.w, a.h);
  cairo_clip(cr);
  // limits first, so data lines run over them
  for (const HorizontalLine& limit : plot.limits) {
    const double y = axes.Y(limit.y);
    cairo_set_line_width(cr, 1.5);
    // one dash pattern per colour, shifted so the colours alternate along the line
    const std::vector<Colour> colours =
        limit.dash_colours.size() > 1 ? limit.dash_colours : std::vector<Colour>{limit.colour};
    const double period = 12.0 * static_cast<double>(colours.size());
    for (size_t i = 0; i < colours.size(); ++i) {
      SetColour(cr, colours[i]);
      const double dash[2] = {7.0, period - 7.0};
      cairo_set_dash(cr, dash, 2, -12.0 * static_cast<double>(i));
      StrokeLine(cr, a.x, y, a.x + a.w, y);
    }
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  std::vector<std::array<double, 2>> data_px;
  std::vector<LegendEntry> legend;
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (size_t i = 0; i < plot.series.size(); ++i) {
    const PlotSeries& s = plot.series[i];
    const Colour colour = s.colour ? *s.colour : PaletteColour(static_cast<int>(i));
    DrawSeries(cr, axes, s, colour, data_px);
    if (!s.name.empty()) legend.push_back({s.name, colour, s.width_px, s.dashed, false});
  }
  const TextStyle limit_style{style.tick_font_px, false, kTextColour};
  for (const HorizontalLine& limit : plot.limits) {
    if (limit.label.empty()) continue;
    const double y = axes.Y(limit.y);
    const bool below = y - 1.3 * style.tick_font_px < a.y;  // no room above the line
    TextStyle s = limit_style;
    s.colour = limit.colour;
    const double baseline = below ? y + 1.1 * style.tick_font_px : y - 0.35 * style.tick_font_px;
    DrawLabelOnPlate(cr, limit.label, a.x + a.w - 6.0, baseline, s);
    KeepLegendOffLabel(data_px, a.x + a.w - 10.0, baseline - 0.3 * style.tick_font_px);
  }
  cairo_restore(cr);
  DrawFrame(cr, a);
  DrawLegend(cr, a, legend, plot.legend, data_px, style);
}

// Every series needs one value, and one value label or none, per category.
void CheckBarChart(const BarChart& chart) {
  const size_t categories = chart.categories.size();
  for (size_t i = 0; i < chart.series.size(); ++i) {
    if (chart.series[i].values.size() != categories) {
      throw std::invalid_argument("bar chart '" + chart.title + "': series[" + std::to_string(i) +
                                  "] ('" + chart.series[i].name + "') has " +
                                  std::to_string(chart.series[i].values.size()) + " values for " +
                                  std::to_string(categories) + " categories");
    }
    if (!chart.series[i].value_labels.empty() &&
        chart.series[i].value_labels.size() != categories) {
      throw std::invalid_argument("bar chart '" + chart.title + "': series[" + std::to_string(i) +
                                  "].value_labels has " +
                                  std::to_string(chart.series[i].value_labels.size()) +
                                  " labels for " + std::to_string(categories) + " categories");
    }
  }
}

// x: one unit per category; y: from 0 (or the lowest bar) to the tallest bar and the
// reference line, with head room for the value labels above the tallest bar.
PlotTicks ComputeTicks(const BarChart& chart) {
  Range values{0.0, 0.0};
  for (const BarSeries& s : chart.series) {
    for (double v : s.values) values.Extend(v);
  }
  if (chart.reference_line) values.Extend(*chart.reference_line);
  PlotTicks ticks;
  Axes& axes = ticks.axes;
  axes.x = Range{0.0, static_cast<double>(std::max<size_t>(1, chart.categories.size()))};
  axes.y = Range{std::min(0.0, values.low), values.high > 0 ? 1.12 * values.high : 1.0};
  ticks.y_ticks = NiceTicks(axes.y.low, axes.y.high, 6);
  ticks.y_tick_labels = TickLabels(ticks.y_ticks);
  return ticks;
}

Colour BarColour(const BarChart& chart, size_t series) {
  return chart.series[series].colour ? *chart.series[series].colour
                                     : PaletteColour(static_cast<int>(series));
}

// The category names under the axis and each group's bars with their value labels.
// Every bar and its label add points to `data_px`, so the legend avoids them.
void DrawBars(cairo_t* cr, const BarChart& chart, const Axes& axes, const PlotStyle& style,
              std::vector<std::array<double, 2>>& data_px) {
  const Rect& a = axes.area;
  const size_t categories = chart.categories.size();
  const size_t n_series = std::max<size_t>(1, chart.series.size());
  const double group_width = a.w / std::max<size_t>(1, categories);
  const double bar_width = 0.8 * group_width / n_series;
  const TextStyle value_style{style.tick_font_px, false, kTextColour};
  const TextStyle category_style{style.label_font_px, false, kTextColour};
  for (size_t c = 0; c < categories; ++c) {
    const double group_x = a.x + c * group_width + 0.1 * group_width;
    DrawText(cr, chart.categories[c], a.x + (c + 0.5) * group_width,
             a.y + a.h + 6.0 + style.label_font_px, category_style, TextAlign::kCentre);
    for (size_t s = 0; s < chart.series.size(); ++s) {
      const BarSeries& series = chart.series[s];
      const double v = series.values[c];
      if (!std::isfinite(v)) continue;
      const double x = group_x + s * bar_width;
      const double y_top = axes.Y(std::max(v, 0.0)), y_bottom = axes.Y(std::min(v, 0.0));
      SetColour(cr, BarColour(chart, s));
      cairo_rectangle(cr, x + 1.0, y_top, bar_width - 2.0, y_bottom - y_top);
      cairo_fill(cr);
      const std::string label =
          series.value_labels.empty() ? Format(chart.value_format, v) : series.value_labels[c];
      DrawText(cr, label, x + 0.5 * bar_width, y_top - 5.0, value_style, TextAlign::kCentre);
      // a grid over the bar and its label: the legend must not cover a bar's edge either
      for (double fx : {0.05, 0.275, 0.5, 0.725, 0.95}) {
        for (double f = 0.0; f <= 1.0; f += 0.1) {
          data_px.push_back({x + fx * bar_width, y_top - 5.0 + f * (y_bottom - y_top + 5.0)});
        }
      }
    }
  }
}

// The dashed reference line (e.g. ratio 1) and its label at the right end.
void DrawReferenceLine(cairo_t* cr, const BarChart& chart, const Axes& axes, const PlotStyle& style,
                       std::vector<std::array<double, 2>>& data_px) {
  if (!chart.reference_line) return;
  const Rect& a = axes.area;
  const Colour grey{0.3, 0.3, 0.3, 1.0};
  const double y = axes.Y(*chart.reference_line);
  SetColour(cr, grey);
  cairo_set_line_width(cr, 1.5);
  const double dash[2] = {7.0, 5.0};
  cairo_set_dash(cr, dash, 2, 0.0);
  StrokeLine(cr, a.x, y, a.x + a.w, y);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  if (chart.reference_label.empty()) return;
  DrawLabelOnPlate(cr, chart.reference_label, a.x + a.w - 6.0, y - 5.0,
                   TextStyle{style.tick_font_px, false, grey});
  KeepLegendOffLabel(data_px, a.x + a.w - 10.0, y - 8.0);
}

void CheckSize(const char* what, int width, int height) {
  if (width < 64 || height < 64 || width > 16384 || height > 16384) {
    throw std::invalid_argument(std::string(what) + ": size must be 64–16384 px each, got " +
                                std::to_string(width) + " × " + std::to_string(height));
  }
}

}  // namespace

Colour PaletteColour(int index) {
  // matplotlib's "tab10": distinct, and readable on white
  static const Colour kPalette[10] = {{0.122, 0.467, 0.706, 1}, {1.000, 0.498, 0.055, 1},
                                      {0.173, 0.627, 0.173, 1}, {0.839, 0.153, 0.157, 1},
                                      {0.580, 0.404, 0.741, 1}, {0.549, 0.337, 0.294, 1},
                                      {0.890, 0.467, 0.761, 1}, {0.498, 0.498, 0.498, 1},
                                      {0.737, 0.741, 0.133, 1}, {0.090, 0.745, 0.812, 1}};
  const int n = 10;
  return kPalette[((index % n) + n) % n];
}

std::vector<double> NiceTicks(double low, double high, int target_count) {
  if (!std::isfinite(low) || !std::isfinite(high)) return {};
  if (high < low) std::swap(low, high);
  if (!(high > low)) return {low};
  // the 1-2-2.5-5 step whose tick count is nearest the target; ties go to the larger step
  const double raw = (high - low) / std::max(1, target_count - 1);
  const double decade = std::floor(std::log10(raw));
  double best_step = 0.0;
  int best_miss = std::numeric_limits<int>::max();
  for (double exponent = decade - 1; exponent <= decade + 1; exponent += 1.0) {
    for (double mantissa : {1.0, 2.0, 2.5, 5.0}) {
      const double step = mantissa * std::pow(10.0, exponent);
      const double epsilon = 1e-9 * step;
      const int count = static_cast<int>(std::floor((high + epsilon) / step) -
                                         std::ceil((low - epsilon) / step)) +
                        1;
      const int miss = std::abs(count - target_count);
      if (miss < best_miss || (miss == best_miss && step > best_step)) {
        best_miss = miss;
        best_step = step;
      }
    }
  }
  std::vector<double> ticks;
  const double epsilon = 1e-9 * best_step;
  for (double k = std::ceil((low - epsilon) / best_step); k * best_step <= high + epsilon;
       k += 1.0) {
    ticks.push_back(k * best_step + 0.0);  // + 0.0 turns −0 into 0
  }
  return ticks;
}

Image RenderLinePlot(const LinePlot& plot, int width, int height, const PlotStyle& style) {
  CheckSize("RenderLinePlot", width, height);
  CairoCanvas canvas(width, height, style.background);
  DrawLinePlotIn(canvas.context(), plot, Rect{0, 0, double(width), double(height)}, style);
  return canvas.ToImage();
}

namespace {

// The shared legend's entries: every named series once, in the order the panels first show
// them, so rows of different quantities (a chain's position error above its joints) each
// add their own names.
std::vector<LegendEntry> SharedLegendEntries(const std::vector<LinePlot>& panels) {
  std::vector<LegendEntry> legend;
  for (const LinePlot& plot : panels) {
    for (size_t i = 0; i < plot.series.size(); ++i) {
      const PlotSeries& s = plot.series[i];
      if (s.name.empty()) continue;
      const bool listed = std::any_of(legend.begin(), legend.end(), [&](const LegendEntry& e) {
        return e.name == s.name && e.dashed == s.dashed;
      });
      if (listed) continue;
      legend.push_back({s.name, s.colour ? *s.colour : PaletteColour(static_cast<int>(i)),
                        s.width_px, s.dashed, false});
    }
  }
  return legend;
}

}  // namespace

Image RenderPlotGrid(int rows, int cols, const std::vector<LinePlot>& panels, int width, int height,
                     const std::string& title, bool shared_legend, const PlotStyle& style) {
  CheckSize("RenderPlotGrid", width, height);
  if (rows < 1 || cols < 1 || panels.size() > static_cast<size_t>(rows * cols)) {
    throw std::invalid_argument("RenderPlotGrid: " + std::to_string(panels.size()) +
                                " panels do not fit " + std::to_string(rows) + " × " +
                                std::to_string(cols));
  }
  CairoCanvas canvas(width, height, style.background);
  cairo_t* cr = canvas.context();
  double top = 4.0;
  if (!title.empty()) {
    DrawFittedTitle(cr, title, TextStyle{style.figure_title_font_px, true, kTextColour}, 10.0,
                    width - 20.0, 8.0 + style.figure_title_font_px);
    top = 1.8 * style.figure_title_font_px;
  }
  const std::vector<LegendEntry> legend =
      shared_legend ? SharedLegendEntries(panels) : std::vector<LegendEntry>{};
  if (!legend.empty()) {
    // entries in centred rows that wrap at the figure width
    const TextStyle text_style{style.legend_font_px, false, kTextColour};
    const double sample = 2.0 * style.legend_font_px, gap = 0.5 * style.legend_font_px;
    const double spacing = 1.6 * style.legend_font_px, row_height = 1.5 * style.legend_font_px;
    std::vector<std::vector<std::pair<const LegendEntry*, double>>> lines(1);
    std::vector<double> line_width(1, 0.0);
    for (const LegendEntry& e : legend) {
      const double w = sample + gap + TextWidth(cr, e.name, text_style);
      const double needed = line_width.back() + (lines.back().empty() ? 0.0 : spacing) + w;
      if (!lines.back().empty() && needed > width - 40.0) {
        lines.emplace_back();
        line_width.push_back(0.0);
      }
      line_width.back() += (lines.back().empty() ? 0.0 : spacing) + w;
      lines.back().emplace_back(&e, w);
    }
    for (size_t l = 0; l < lines.size(); ++l) {
      double x = 0.5 * (width - line_width[l]);
      const double baseline = top + 0.4 * style.legend_font_px + (l + 0.8) * row_height;
      for (const auto& [entry, w] : lines[l]) {
        StrokeLegendSample(cr, *entry, x, x + sample, baseline - 0.33 * style.legend_font_px, 0.5);
        DrawText(cr, entry->name, x + sample + gap, baseline, text_style);
        x += w + spacing;
      }
    }
    top += 0.6 * style.legend_font_px + lines.size() * row_height;
  }
  const double cell_w = static_cast<double>(width) / cols;
  const double cell_h = (height - top) / rows;
  std::vector<std::vector<std::string>> column_labels(cols);
  for (size_t i = 0; i < panels.size(); ++i) {
    const std::vector<std::string> labels = ComputeTicks(panels[i]).y_tick_labels;
    auto& column = column_labels[i % cols];
    column.insert(column.end(), labels.begin(), labels.end());
  }
  for (size_t i = 0; i < panels.size(); ++i) {
    const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    const Rect cell{c * cell_w, top + r * cell_h, cell_w, cell_h};
    LinePlot panel = panels[i];
    if (!legend.empty()) panel.legend = LegendPlacement::kNone;
    cairo_save(cr);
    cairo_rectangle(cr, cell.x, cell.y, cell.w, cell.h);
    cairo_clip(cr);
    DrawLinePlotIn(cr, panel, cell, style, column_labels[c]);
    cairo_restore(cr);
  }
  return canvas.ToImage();
}

Image RenderBarChart(const BarChart& chart, int width, int height, const PlotStyle& style) {
  CheckSize("RenderBarChart", width, height);
  CheckBarChart(chart);
  CairoCanvas canvas(width, height, style.background);
  cairo_t* cr = canvas.context();
  const Rect cell{0, 0, double(width), double(height)};
  const PlotTicks ticks = ComputeTicks(chart);
  Axes axes = ticks.axes;
  axes.area = LayOutFrame(cr, cell, chart.title, false, chart.y_label, ticks.y_tick_labels, style);
  // category names sit where LayOutFrame put x tick labels
  DrawAxisLabels(cr, cell, axes.area, "", chart.y_label, style);
  DrawGridAndTicks(cr, axes, {}, ticks.y_ticks, style, false);

  std::vector<std::array<double, 2>> data_px;
  DrawBars(cr, chart, axes, style, data_px);
  DrawReferenceLine(cr, chart, axes, style, data_px);
  // the x axis line at 0 over the bars' feet
  const Rect& a = axes.area;
  SetColour(cr, kAxisColour);
  cairo_set_line_width(cr, 1.0);
  StrokeLine(cr, a.x, Snap(axes.Y(0.0)), a.x + a.w, Snap(axes.Y(0.0)));
  DrawFrame(cr, a);
  std::vector<LegendEntry> legend;
  for (size_t s = 0; s < chart.series.size(); ++s) {
    legend.push_back({chart.series[s].name, BarColour(chart, s), 0.0, false, true});
  }
  DrawLegend(cr, a, legend, LegendPlacement::kBest, data_px, style);
  return canvas.ToImage();
}

Image RenderBarChart(const std::string& title, const std::vector<std::string>& categories,
                     const std::vector<BarSeries>& series, const std::string& y_label, int width,
                     int height) {
  BarChart chart;
  chart.title = title;
  chart.categories = categories;
  chart.series = series;
  chart.y_label = y_label;
  return RenderBarChart(chart, width, height);
}

}  // namespace lc3sim::render
