#include "mato/report/figure.hpp"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "mato/core/error.hpp"

namespace mato::report {
namespace {

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

}  // namespace

std::string write_gnuplot(const Figure& figure, const std::string& dir) {
  ensure(!figure.name.empty() && figure.name.find('/') == std::string::npos,
         "figure: name '{}' must be a plain file stem", figure.name);
  ensure(!figure.series.empty(), "figure '{}': no series", figure.name);
  const std::string data_path = dir + "/" + figure.name + ".dat";
  std::ofstream data(data_path);
  ensure(data.good(), "figure '{}': cannot write '{}'", figure.name, data_path);
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    const Series& series = figure.series[s];
    ensure(series.x.size() == series.y.size(),
           "figure '{}' series '{}': {} x values but {} y values", figure.name, series.title,
           series.x.size(), series.y.size());
    data << "# " << series.title << "\n";
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      ensure(std::isfinite(series.x[i]) && std::isfinite(series.y[i]),
             "figure '{}' series '{}': point {} is not finite", figure.name, series.title, i);
      data << fmt::format("{:.9g} {:.9g}\n", series.x[i], series.y[i]);
    }
    data << "\n\n";  // two blank lines end a gnuplot data block (index s)
  }
  const std::string script_path = dir + "/" + figure.name + ".gp";
  std::ofstream gp(script_path);
  ensure(gp.good(), "figure '{}': cannot write '{}'", figure.name, script_path);
  gp << "# Draws " << figure.name << ".png and " << figure.name << ".svg: gnuplot " << figure.name
     << ".gp\n"
     << "set title " << quoted(figure.title) << " noenhanced\n"
     << "set xlabel " << quoted(figure.xlabel) << " noenhanced\n"
     << "set ylabel " << quoted(figure.ylabel) << " noenhanced\n"
     << "set key outside right top noenhanced\nset grid\n";
  if (std::isfinite(figure.ymin) && std::isfinite(figure.ymax)) {
    ensure(figure.ymin < figure.ymax, "figure '{}': y range [{}, {}] is empty", figure.name,
           figure.ymin, figure.ymax);
    gp << fmt::format("set yrange [{:.9g}:{:.9g}]\n", figure.ymin, figure.ymax);
  }
  for (std::size_t b = 0; b < figure.bands.size(); ++b) {
    const auto& band = figure.bands[b];
    gp << fmt::format(
        "set object {} rect from {:.9g}, graph 0 to {:.9g}, graph 1 behind fc rgb '#e6e6e6' fs solid noborder\n",
        b + 1, band.from, band.to);
    if (!band.label.empty()) {
      gp << fmt::format("set label {} {} at {:.9g}, graph 0.95 center noenhanced\n", b + 1,
                        quoted(band.label), 0.5 * (band.from + band.to));
    }
  }
  std::string plot = "plot ";
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    if (s > 0) plot += ", \\\n     ";
    plot += fmt::format("{} index {} using 1:2 with {} title {}", quoted(figure.name + ".dat"), s,
                        figure.series[s].style, quoted(figure.series[s].title));
  }
  for (const char* terminal :
       {"pngcairo size 1000,560 font 'sans,11'", "svg size 1000,560 dynamic font 'sans,11'"}) {
    const std::string extension = std::string(terminal).rfind("png", 0) == 0 ? "png" : "svg";
    gp << "set terminal " << terminal << "\nset output " << quoted(figure.name + "." + extension)
       << "\n"
       << plot << "\nunset output\n";
  }
  return script_path;
}

}  // namespace mato::report
