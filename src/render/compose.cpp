#include "lc3sim/render/compose.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cairo_canvas.h"

namespace lc3sim::render {

Image ComposePanels(const std::vector<Panel>& panels, const CompositionLayout& layout) {
  if (panels.empty()) throw std::invalid_argument("ComposePanels: no panels");
  for (size_t i = 0; i < panels.size(); ++i) {
    if (panels[i].image.width <= 0 || panels[i].image.height <= 0) {
      throw std::invalid_argument("ComposePanels: panels[" + std::to_string(i) +
                                  "].image is empty");
    }
  }
  const int count = static_cast<int>(panels.size());
  const int columns = layout.columns > 0 ? std::min(layout.columns, count) : count;
  const int rows = (count + columns - 1) / columns;
  std::vector<int> column_width(columns, 0), row_height(rows, 0);
  for (int i = 0; i < count; ++i) {
    column_width[i % columns] = std::max(column_width[i % columns], panels[i].image.width);
    row_height[i / columns] = std::max(row_height[i / columns], panels[i].image.height);
  }
  const bool any_label =
      std::any_of(panels.begin(), panels.end(), [](const Panel& p) { return !p.label.empty(); });
  const int label_strip = any_label && layout.label_placement == LabelPlacement::kAbove
                              ? static_cast<int>(std::ceil(1.5 * layout.label_size_px))
                              : 0;
  const int title_strip =
      layout.title.empty() ? 0 : static_cast<int>(std::ceil(1.7 * layout.title_size_px));

  int width = 2 * layout.margin_px + (columns - 1) * layout.gap_px;
  for (int w : column_width) width += w;
  int height = 2 * layout.margin_px + title_strip + (rows - 1) * layout.gap_px + rows * label_strip;
  for (int h : row_height) height += h;

  CairoCanvas canvas(width, height, layout.background);
  cairo_t* cr = canvas.context();
  const TextStyle title_style{layout.title_size_px, true, layout.text_colour};
  const TextStyle label_style{layout.label_size_px, false, layout.text_colour};
  if (!layout.title.empty()) {
    DrawText(cr, layout.title, 0.5 * width, layout.margin_px + 1.15 * layout.title_size_px,
             title_style, TextAlign::kCentre);
  }
  int y = layout.margin_px + title_strip;
  for (int row = 0; row < rows; ++row) {
    int x = layout.margin_px;
    for (int column = 0; column < columns; ++column) {
      const int i = row * columns + column;
      if (i >= count) break;
      const Panel& panel = panels[i];
      const double image_x = x + 0.5 * (column_width[column] - panel.image.width);
      const double image_y = y + label_strip + 0.5 * (row_height[row] - panel.image.height);
      canvas.DrawImage(panel.image, std::round(image_x), std::round(image_y));
      if (!panel.label.empty()) {
        if (layout.label_placement == LabelPlacement::kAbove) {
          DrawText(cr, panel.label, x + 0.5 * column_width[column], y + 1.1 * layout.label_size_px,
                   label_style, TextAlign::kCentre);
        } else {
          const double pad = 0.4 * layout.label_size_px;
          const double text_width = TextWidth(cr, panel.label, label_style);
          cairo_rectangle(cr, std::round(image_x) + pad, std::round(image_y) + pad,
                          text_width + 2 * pad, 1.5 * layout.label_size_px);
          SetColour(cr, Colour{1.0, 1.0, 1.0, 0.78});
          cairo_fill(cr);
          DrawText(cr, panel.label, std::round(image_x) + 2 * pad,
                   std::round(image_y) + pad + 1.1 * layout.label_size_px, label_style);
        }
      }
      x += column_width[column] + layout.gap_px;
    }
    y += label_strip + row_height[row] + layout.gap_px;
  }
  return canvas.ToImage();
}

}  // namespace lc3sim::render
