#include "cairo_canvas.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace lc3sim::render {
namespace {

struct TextRun {
  std::string text;
  int level = 0;  // −1 subscript, 0 normal, +1 superscript
};

std::vector<TextRun> ParseMarkup(const std::string& markup) {
  std::vector<TextRun> runs(1);
  for (size_t i = 0; i < markup.size(); ++i) {
    const char c = markup[i];
    if ((c == '_' || c == '^') && i + 1 < markup.size() && markup[i + 1] == '{') {
      const size_t close = markup.find('}', i + 2);
      if (close != std::string::npos) {
        runs.push_back({markup.substr(i + 2, close - i - 2), c == '_' ? -1 : 1});
        runs.push_back({});
        i = close;
        continue;
      }
    }
    runs.back().text += c;
  }
  return runs;
}

constexpr double kScriptScale = 0.72;
constexpr double kSubscriptDrop = 0.22;  // of the font size
constexpr double kSuperscriptRise = 0.38;

void SelectFont(cairo_t* cr, const TextStyle& style, int level) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         style.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, level == 0 ? style.size_px : style.size_px * kScriptScale);
}

double RunAdvance(cairo_t* cr, const TextRun& run, const TextStyle& style) {
  if (run.text.empty()) return 0.0;
  SelectFont(cr, style, run.level);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, run.text.c_str(), &extents);
  return extents.x_advance;
}

}  // namespace

CairoCanvas::CairoCanvas(int width, int height, const Colour& background)
    : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("canvas size must be positive, got " + std::to_string(width) +
                                " × " + std::to_string(height));
  }
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  context_ = cairo_create(surface_);
  if (cairo_status(context_) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") +
                             cairo_status_to_string(cairo_status(context_)));
  }
  SetColour(context_, background);
  cairo_set_operator(context_, CAIRO_OPERATOR_SOURCE);
  cairo_paint(context_);
  cairo_set_operator(context_, CAIRO_OPERATOR_OVER);
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(context_);
  cairo_surface_destroy(surface_);
}

void CairoCanvas::DrawImage(const Image& image, double x, double y) {
  if (image.width <= 0 || image.height <= 0) return;
  cairo_surface_t* source =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height);
  cairo_surface_flush(source);
  unsigned char* data = cairo_image_surface_get_data(source);
  const int stride = cairo_image_surface_get_stride(source);
  for (int row = 0; row < image.height; ++row) {
    auto* out = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(row) * stride);
    for (int col = 0; col < image.width; ++col) {
      const uint8_t* p = image.pixel(col, row);
      const uint32_t a = p[3];
      // cairo wants premultiplied native-endian ARGB
      const uint32_t r = (p[0] * a + 127) / 255, g = (p[1] * a + 127) / 255,
                     b = (p[2] * a + 127) / 255;
      out[col] = (a << 24) | (r << 16) | (g << 8) | b;
    }
  }
  cairo_surface_mark_dirty(source);
  cairo_save(context_);
  cairo_set_source_surface(context_, source, x, y);
  cairo_paint(context_);
  cairo_restore(context_);
  cairo_surface_destroy(source);
}

Image CairoCanvas::ToImage() {
  cairo_surface_flush(surface_);
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  Image image(width_, height_);
  for (int row = 0; row < height_; ++row) {
    const auto* in = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(row) * stride);
    for (int col = 0; col < width_; ++col) {
      const uint32_t argb = in[col];
      const uint32_t a = argb >> 24;
      uint8_t* p = image.pixel(col, row);
      p[3] = static_cast<uint8_t>(a);
      for (int c = 0; c < 3; ++c) {
        const uint32_t premultiplied = (argb >> (16 - 8 * c)) & 0xFF;
        p[c] =
            a == 0
                ? 0
                : static_cast<uint8_t>(std::min<uint32_t>(255, (premultiplied * 255 + a / 2) / a));
      }
    }
  }
  return image;
}

void SetColour(cairo_t* cr, const Colour& colour) {
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, colour.a);
}

double TextWidth(cairo_t* cr, const std::string& markup, const TextStyle& style) {
  double width = 0.0;
  for (const TextRun& run : ParseMarkup(markup)) width += RunAdvance(cr, run, style);
  return width;
}

void DrawText(cairo_t* cr, const std::string& markup, double x, double y, const TextStyle& style,
              TextAlign align, double rotation_rad) {
  const std::vector<TextRun> runs = ParseMarkup(markup);
  double width = 0.0;
  for (const TextRun& run : runs) width += RunAdvance(cr, run, style);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, rotation_rad);
  double pen = align == TextAlign::kLeft     ? 0.0
               : align == TextAlign::kCentre ? -0.5 * width
                                             : -width;
  SetColour(cr, style.colour);
  for (const TextRun& run : runs) {
    if (run.text.empty()) continue;
    SelectFont(cr, style, run.level);
    const double shift = run.level < 0   ? kSubscriptDrop * style.size_px
                         : run.level > 0 ? -kSuperscriptRise * style.size_px
                                         : 0.0;
    cairo_move_to(cr, pen, shift);
    cairo_show_text(cr, run.text.c_str());
    pen += RunAdvance(cr, run, style);
  }
  cairo_restore(cr);
}

}  // namespace lc3sim::render
