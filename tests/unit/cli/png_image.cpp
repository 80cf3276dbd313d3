#include "png_image.hpp"

#include <png.h>

#include <cstdlib>
#include <stdexcept>

namespace mato::test {

RgbImage read_png(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    throw std::runtime_error("cannot read PNG '" + path + "': " + image.message);
  }
  image.format = PNG_FORMAT_RGB;
  RgbImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
    throw std::runtime_error("cannot decode PNG '" + path + "': " + image.message);
  }
  return out;
}

double differing_fraction(const RgbImage& a, const RgbImage& b, int rows, int tolerance) {
  if (a.width != b.width || a.height != b.height)
    throw std::runtime_error("images of different sizes");
  if (rows > a.height) rows = a.height;
  long differing = 0;
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::size_t p = 3 * (static_cast<std::size_t>(y) * a.width + x);
      for (int c = 0; c < 3; ++c) {
        if (std::abs(int(a.rgb[p + c]) - int(b.rgb[p + c])) > tolerance) {
          ++differing;
          break;
        }
      }
    }
  }
  return static_cast<double>(differing) / (static_cast<double>(rows) * a.width);
}

}  // namespace mato::test
