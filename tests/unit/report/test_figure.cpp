// write_gnuplot's script drawn by the real gnuplot gives a PNG and an SVG.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "mato/core/error.hpp"
#include "mato/report/figure.hpp"

namespace mato::report {
namespace {

namespace fs = std::filesystem;

Figure sine() {
  Figure f;
  f.name = "sine";
  f.title = "yaw of 'a' robot";
  f.xlabel = "time (s)";
  f.ylabel = "yaw (deg)";
  Series a{"executed", {}, {}}, b{"reference", {}, {}, "lines dt 2 lw 2"};
  for (int i = 0; i <= 50; ++i) {
    a.x.push_back(0.02 * i), a.y.push_back(std::sin(0.1 * i));
    b.x.push_back(0.02 * i), b.y.push_back(std::cos(0.1 * i));
  }
  f.series = {a, b};
  f.bands = {{0.3, 0.7, "flight"}};
  return f;
}

TEST(Figure, GnuplotDrawsPngAndSvg) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mato_figure_test";
  fs::create_directories(dir);
  const std::string script = write_gnuplot(sine(), dir.string());
  const std::string command =
      "cd '" + dir.string() + "' && gnuplot " + fs::path(script).filename().string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  ASSERT_TRUE(fs::exists(dir / "sine.png"));
  ASSERT_TRUE(fs::exists(dir / "sine.svg"));
  std::ifstream png(dir / "sine.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  std::ifstream svg(dir / "sine.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("reference"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Figure, BadSeriesAreNamed) {
  Figure f = sine();
  f.series[1].y.pop_back();
  try {
    write_gnuplot(f, ::testing::TempDir());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("series 'reference': 51 x values but 50 y values"),
              std::string::npos)
        << e.what();
  }
  f = sine();
  f.series[0].y[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_gnuplot(f, ::testing::TempDir()), Error);
  f = sine();
  f.name = "../escape";
  EXPECT_THROW(write_gnuplot(f, ::testing::TempDir()), Error);
}

}  // namespace
}  // namespace mato::report
