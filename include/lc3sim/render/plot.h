#pragma once
/// \file
/// Line plots and bar charts with real text, drawn with cairo (paper Figs. 3, 4, 6, 8):
/// axes with 'nice' ticks, axis labels, a title, a legend and dashed limit lines. Labels
/// use the markup of compose.h: "q_{a} [rad]", "q̇_{u} [rad/s]".

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lc3sim/render/image.h"

namespace lc3sim::render {

/// The i-th colour of the default palette (ten distinct colours, then repeating).
Colour PaletteColour(int index);

/// One line of a plot.
struct PlotSeries {
  std::string name;        ///< legend entry; empty keeps it out of the legend
  std::vector<double> xs;  ///< same length as ys; non-finite points break the line
  std::vector<double> ys;
  std::optional<Colour> colour;  ///< default: PaletteColour(index in the plot)
  double width_px = 2.0;         ///< [px]
  bool dashed = false;
};

/// A horizontal dashed line across the plot, e.g. a joint limit.
struct HorizontalLine {
  double y = 0.0;
  std::string label;  ///< written at the right end, above the line; empty for none
  Colour colour{0.35, 0.35, 0.35, 1.0};
  /// Two or more: the dashes take these colours in turn (a limit several joints share,
  /// each joint's colour); empty or one: `colour`.
  std::vector<Colour> dash_colours = {};
};

/// Where the legend goes.
enum class LegendPlacement {
  kBest,  ///< the inside corner that covers the fewest data points
  kUpperRight,
  kUpperLeft,
  kLowerRight,
  kLowerLeft,
  kNone,
};

/// One line-plot panel.
struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  std::vector<HorizontalLine> limits;
  std::optional<std::array<double, 2>> x_range;  ///< default: the data's x extent
  std::optional<std::array<double, 2>> y_range;  ///< default: data and limits, 5 % margin
  LegendPlacement legend = LegendPlacement::kBest;
  /// Categories along x: a tick with its text at each x (e.g. controller names at 0, 1, …),
  /// instead of numeric ticks; no vertical grid.
  std::vector<std::pair<double, std::string>> x_categories;
};

/// Sizes shared by the plot functions. Fonts are ≥ 12 px so a 1600 × 1000 figure is
/// readable at 100 % zoom.
struct PlotStyle {
  double tick_font_px = 14.0;          ///< [px]
  double label_font_px = 16.0;         ///< [px]
  double title_font_px = 18.0;         ///< [px]
  double legend_font_px = 14.0;        ///< [px]
  double figure_title_font_px = 22.0;  ///< RenderPlotGrid's title [px]
  Colour background{1.0, 1.0, 1.0, 1.0};
};

/// Nice tick positions covering [low, high]: about `target_count` ticks spaced 1, 2, 2.5
/// or 5 × 10^k, all within the range.
std::vector<double> NiceTicks(double low, double high, int target_count = 6);

/// One panel as a width × height image. Throws std::invalid_argument naming the series
/// whose xs and ys differ in length, or for a size below 64 px.
Image RenderLinePlot(const LinePlot& plot, int width, int height, const PlotStyle& style = {});

/// `rows` × `cols` panels, row by row (Figs. 4/6: q_a on top, q̇_u below; DLS left, LC³
/// right), with an optional figure title. With `shared_legend`, one legend row under the
/// title lists the series of the first panel (one entry per joint) and the panels draw
/// none. Needs panels.size() ≤ rows × cols.
Image RenderPlotGrid(int rows, int cols, const std::vector<LinePlot>& panels, int width, int height,
                     const std::string& title = "", bool shared_legend = true,
                     const PlotStyle& style = {});

/// One group of bars per category: a bar per series, e.g. one bar per method
/// (DLS-LU, DLS-SVD, LC³-LU, LC³-SVD) in each robot's group.
struct BarSeries {
  std::string name;                       ///< legend entry
  std::vector<double> values;             ///< one per category; NaN leaves the bar out
  std::optional<Colour> colour;           ///< default: PaletteColour(index)
  std::vector<std::string> value_labels;  ///< per category, above each bar; default: the
                                          ///< value with BarChart::value_format
};

/// A grouped bar chart (Fig. 3: time per step normalised to DLS-LU).
struct BarChart {
  std::string title;
  std::string y_label;
  std::vector<std::string> categories;  ///< group names along x, e.g. "UR10", "Baxter arm"
  std::vector<BarSeries> series;
  std::optional<double> reference_line;  ///< dashed line at this value (1 for ratios)
  std::string reference_label;           ///< e.g. "DLS-LU = 1"
  std::string value_format = "%.1f";     ///< printf format of a default value label
};

/// The chart as a width × height image; y axis from 0. Throws std::invalid_argument
/// naming the series whose number of values differs from the number of categories.
Image RenderBarChart(const BarChart& chart, int width = 1200, int height = 700,
                     const PlotStyle& style = {});

/// Shorthand for RenderBarChart(BarChart{title, y_label, categories, series}).
Image RenderBarChart(const std::string& title, const std::vector<std::string>& categories,
                     const std::vector<BarSeries>& series, const std::string& y_label,
                     int width = 1200, int height = 700);

}  // namespace lc3sim::render
