#pragma once
// Line plots as standalone SVG files: learning curves, mean steps against p,
// sweep rankings. Small on purpose: axes, ticks, lines with markers, optional
// error bars, a legend.
#include <string>
#include <vector>

namespace gs::plot {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> error;  // optional half-widths (e.g. 95% CIs), same length as y
};

struct Figure {
  std::string title, x_label, y_label;
  bool log_y = false;
  // When set, x values are positions 0, 1, 2 ... labelled by these (e.g. the p list).
  std::vector<std::string> x_categories;
  std::vector<Series> series;
};

std::string render_svg(const Figure& figure);
// Writes atomically (temporary file, then rename); throws std::runtime_error.
void write_svg(const std::string& path, const Figure& figure);

}  // namespace gs::plot
