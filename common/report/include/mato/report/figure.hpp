#pragma once
// A line figure as data, and the gnuplot script that draws it as PNG and SVG. Reports describe
// what to plot; gnuplot (a Debian package) does the plotting.
#include <limits>
#include <string>
#include <vector>

namespace mato::report {

struct Series {
  std::string title;
  std::vector<double> x, y;          // same length
  std::string style = "lines lw 2";  // gnuplot 'with' clause, e.g. "lines dt 2 lw 2"
};

struct Figure {
  std::string name;  // file stem: <name>.png, <name>.svg
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  // Shaded x-intervals drawn behind the lines (e.g. stance phases, the terrain's gaps).
  struct Band {
    double from = 0.0, to = 0.0;
    std::string label;
  };
  std::vector<Band> bands;
  // The y axis' range; both NaN (the default) lets gnuplot choose.
  double ymin = std::numeric_limits<double>::quiet_NaN();
  double ymax = std::numeric_limits<double>::quiet_NaN();
};

// Writes <dir>/<name>.dat (one gnuplot data block per series) and <dir>/<name>.gp, which, run
// as `gnuplot <name>.gp` from <dir>, writes <name>.png (pngcairo) and <name>.svg. Returns the
// script's path. Throws mato::Error for a series whose x and y differ in length, a non-finite
// value, or a directory it cannot write.
std::string write_gnuplot(const Figure& figure, const std::string& dir);

}  // namespace mato::report
