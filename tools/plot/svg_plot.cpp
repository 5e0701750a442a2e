#include "svg_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "gs/base/atomic_file.h"

namespace gs::plot {

namespace {

constexpr double kWidth = 760, kHeight = 460;
constexpr double kLeft = 70, kRight = 190, kTop = 40, kBottom = 60;
const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// About five round tick values covering [lo, hi].
std::vector<double> linear_ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5;
  const double magnitude = std::pow(10, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) ticks.push_back(t);
  return ticks;
}

}  // namespace

std::string render_svg(const Figure& f) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const Series& s : f.series)
    for (size_t i = 0; i < s.y.size(); ++i) {
      const double e = i < s.error.size() ? s.error[i] : 0;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i] - e);
      ymax = std::max(ymax, s.y[i] + e);
    }
  if (!std::isfinite(xmin)) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  if (f.log_y) ymin = std::max(ymin, 1e-3);
  if (xmax == xmin) xmax = xmin + 1;
  if (ymax <= ymin) ymax = ymin + 1;
  auto ty = [&](double v) { return f.log_y ? std::log10(std::max(v, 1e-3)) : v; };
  double ylo = ty(ymin), yhi = ty(ymax);
  if (f.log_y) {
    ylo = std::floor(ylo), yhi = std::ceil(yhi);
  } else {
    const double pad = (yhi - ylo) * 0.05;
    ylo = ymin >= 0 && ylo - pad < 0 ? 0 : ylo - pad;
    yhi += pad;
  }
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  auto px = [&](double x) { return kLeft + (x - xmin) / (xmax - xmin) * pw; };
  auto py = [&](double y) { return kTop + ph - (ty(y) - ylo) / (yhi - ylo) * ph; };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << kLeft + pw / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << escape(f.title)
    << "</text>\n"
    << "<text x=\"" << kLeft + pw / 2 << "\" y=\"" << kHeight - 15 << "\" text-anchor=\"middle\">"
    << escape(f.x_label) << "</text>\n"
    << "<text transform=\"translate(18," << kTop + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << escape(f.y_label) << "</text>\n"
    << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"#333\"/>\n";
  // y ticks and grid
  std::vector<double> yt;
  if (f.log_y) {
    for (double e = ylo; e <= yhi + 1e-9; ++e) yt.push_back(std::pow(10, e));
  } else {
    yt = linear_ticks(ylo, yhi);
  }
  for (double v : yt) {
    const double y = py(v);
    s << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + pw << "\" y1=\"" << y << "\" y2=\"" << y
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << kLeft - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
      << number(v) << "</text>\n";
  }
  // x ticks
  if (!f.x_categories.empty()) {
    for (size_t i = 0; i < f.x_categories.size(); ++i)
      s << "<text x=\"" << px(static_cast<double>(i)) << "\" y=\"" << kTop + ph + 18
        << "\" text-anchor=\"middle\">" << escape(f.x_categories[i]) << "</text>\n";
  } else {
    for (double v : linear_ticks(xmin, xmax))
      s << "<text x=\"" << px(v) << "\" y=\"" << kTop + ph + 18 << "\" text-anchor=\"middle\">" << number(v)
        << "</text>\n";
  }
  // series
  for (size_t k = 0; k < f.series.size(); ++k) {
    const Series& se = f.series[k];
    const char* colour = kColours[k % (sizeof kColours / sizeof *kColours)];
    s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
    for (size_t i = 0; i < se.y.size(); ++i) s << px(se.x[i]) << ',' << py(se.y[i]) << ' ';
    s << "\"/>\n";
    const bool markers = se.y.size() <= 60;
    for (size_t i = 0; i < se.y.size(); ++i) {
      if (i < se.error.size() && se.error[i] > 0)
        s << "<line x1=\"" << px(se.x[i]) << "\" x2=\"" << px(se.x[i]) << "\" y1=\"" << py(se.y[i] - se.error[i])
          << "\" y2=\"" << py(se.y[i] + se.error[i]) << "\" stroke=\"" << colour << "\"/>\n";
      if (markers)
        s << "<circle cx=\"" << px(se.x[i]) << "\" cy=\"" << py(se.y[i]) << "\" r=\"3\" fill=\"" << colour
          << "\"/>\n";
    }
    const double ly = kTop + 10 + 20 * static_cast<double>(k);
    s << "<line x1=\"" << kWidth - kRight + 15 << "\" x2=\"" << kWidth - kRight + 40 << "\" y1=\"" << ly
      << "\" y2=\"" << ly << "\" stroke=\"" << colour << "\" stroke-width=\"3\"/>\n<text x=\""
      << kWidth - kRight + 46 << "\" y=\"" << ly + 4 << "\">" << escape(se.label) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

void write_svg(const std::string& path, const Figure& figure) { write_file_atomic(path, render_svg(figure)); }

}  // namespace gs::plot
