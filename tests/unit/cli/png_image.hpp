#pragma once
// A PNG read as 8-bit RGB (libpng), and how much two images differ.
#include <cstdint>
#include <string>
#include <vector>

namespace mato::test {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes a pixel
};

// Throws std::runtime_error naming the file when libpng cannot read it.
RgbImage read_png(const std::string& path);

// Fraction of the pixels of rows [0, rows) where some channel differs by more than `tolerance`.
double differing_fraction(const RgbImage& a, const RgbImage& b, int rows, int tolerance = 24);

}  // namespace mato::test
