// PNG through libpng's simplified API (libpng ≥ 1.6.29 writes to memory), so encoding
// never touches the disk and the file itself goes through WriteFileAtomically.
#include "lc3sim/render/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/input_error.h"

namespace lc3sim::render {
namespace {

uint8_t ToByte(double channel) {
  return static_cast<uint8_t>(std::lround(std::clamp(channel, 0.0, 1.0) * 255.0));
}

void CheckShape(const Image& image) {
  if (image.width <= 0 || image.height <= 0) {
    throw std::invalid_argument("image is empty (" + std::to_string(image.width) + " × " +
                                std::to_string(image.height) + " px)");
  }
  if (image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4) {
    throw std::invalid_argument(
        "image buffer holds " + std::to_string(image.rgba.size()) +
        " bytes, expected width × height × 4 = " +
        std::to_string(static_cast<size_t>(image.width) * image.height * 4));
  }
}

}  // namespace

Image::Image(int width_px, int height_px, Colour fill)
    : width(width_px),
      height(height_px),
      rgba(static_cast<size_t>(std::max(0, width_px)) * std::max(0, height_px) * 4) {
  const uint8_t value[4] = {ToByte(fill.r), ToByte(fill.g), ToByte(fill.b), ToByte(fill.a)};
  for (size_t i = 0; i < rgba.size(); i += 4) std::memcpy(&rgba[i], value, 4);
}

std::string EncodePng(const Image& image) {
  CheckShape(image);
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  // First call sizes the buffer, second fills it.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgba.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("PNG encoding failed: ") + png.message);
  }
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgba.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("PNG encoding failed: ") + png.message);
  }
  bytes.resize(size);
  return bytes;
}

void WritePng(const std::string& path, const Image& image) {
  WriteFileAtomically(path, EncodePng(image));
}

Image DecodePng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw InputError(path, 0, "", std::string("cannot read PNG: ") + png.message);
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    png_image_free(&png);
    throw InputError(path, 0, "", std::string("cannot decode PNG: ") + png.message);
  }
  return image;
}

double ImageDifference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size()) {
    throw std::invalid_argument("ImageDifference: sizes differ (" + std::to_string(a.width) +
                                " × " + std::to_string(a.height) + " against " +
                                std::to_string(b.width) + " × " + std::to_string(b.height) +
                                " px)");
  }
  if (a.rgba.empty()) return 0.0;
  uint64_t sum = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    sum += static_cast<uint64_t>(std::abs(int(a.rgba[i]) - int(b.rgba[i])));
  }
  return static_cast<double>(sum) / static_cast<double>(a.rgba.size());
}

double FractionOfPixelsDifferentFrom(const Image& image, Colour colour, int tolerance) {
  const size_t pixels = static_cast<size_t>(image.width) * image.height;
  if (pixels == 0) return 0.0;
  const int reference[3] = {ToByte(colour.r), ToByte(colour.g), ToByte(colour.b)};
  size_t different = 0;
  for (size_t i = 0; i < pixels; ++i) {
    const uint8_t* p = &image.rgba[i * 4];
    for (int c = 0; c < 3; ++c) {
      if (std::abs(int(p[c]) - reference[c]) > tolerance) {
        ++different;
        break;
      }
    }
  }
  return static_cast<double>(different) / static_cast<double>(pixels);
}

}  // namespace lc3sim::render
