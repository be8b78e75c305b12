#pragma once
/// \file
/// Multi-panel figures (paper Figs. 5 and 7): snapshots side by side or in a grid, each
/// with a label such as "LC³   t = 0.10 s", and an optional title. Text is set with cairo
/// in DejaVu Sans; `_{...}` makes a subscript and `^{...}` a superscript, so "q_{a}" reads
/// q with subscript a (a bare '_' stays literal, e.g. in joint names).

#include <string>
#include <vector>

#include "lc3sim/render/image.h"

namespace lc3sim::render {

/// One panel of a composition.
struct Panel {
  Image image;
  std::string label;  ///< drawn above (or on) the image; empty for none
};

/// Where a panel's label goes.
enum class LabelPlacement {
  kAbove,   ///< in a strip above the image, centred
  kInside,  ///< on the image, top-left, on a translucent white plate
};

/// How panels are laid out.
struct CompositionLayout {
  int columns = 0;    ///< panels per row; 0 puts them all in one row
  std::string title;  ///< figure title above everything; empty for none
  LabelPlacement label_placement = LabelPlacement::kAbove;
  double label_size_px = 26.0;  ///< [px]
  double title_size_px = 30.0;  ///< [px]
  int gap_px = 12;              ///< between panels [px]
  int margin_px = 12;           ///< around the figure [px]
  Colour background{1.0, 1.0, 1.0, 1.0};
  Colour text_colour{0.08, 0.08, 0.08, 1.0};
};

/// The panels, row by row, in one image. Cells are as large as the largest panel of their
/// column and row; a smaller panel is centred in its cell. Throws std::invalid_argument
/// when `panels` is empty or a panel image is empty.
Image ComposePanels(const std::vector<Panel>& panels, const CompositionLayout& layout = {});

}  // namespace lc3sim::render
