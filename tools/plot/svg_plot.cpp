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

// Data to pixels: the ranges the series span (error bars included), with y on a log
// scale when asked, in the plot area inside the margins.
class Axes {
 public:
  explicit Axes(const Figure& f) : log_y_(f.log_y) {
    for (const Series& s : f.series)
      for (size_t i = 0; i < s.y.size(); ++i) {
        const double e = i < s.error.size() ? s.error[i] : 0;
        xmin_ = std::min(xmin_, s.x[i]);
        xmax_ = std::max(xmax_, s.x[i]);
        ymin_ = std::min(ymin_, s.y[i] - e);
        ymax_ = std::max(ymax_, s.y[i] + e);
      }
    if (!std::isfinite(xmin_)) xmin_ = 0, xmax_ = 1, ymin_ = 0, ymax_ = 1;
    if (log_y_) ymin_ = std::max(ymin_, 1e-3);
    if (xmax_ == xmin_) xmax_ = xmin_ + 1;
    if (ymax_ <= ymin_) ymax_ = ymin_ + 1;
    ylo_ = ty(ymin_), yhi_ = ty(ymax_);
    if (log_y_) {
      ylo_ = std::floor(ylo_), yhi_ = std::ceil(yhi_);
    } else {
      const double pad = (yhi_ - ylo_) * 0.05;
      ylo_ = ymin_ >= 0 && ylo_ - pad < 0 ? 0 : ylo_ - pad;
      yhi_ += pad;
    }
  }
  static constexpr double kPlotWidth = kWidth - kLeft - kRight, kPlotHeight = kHeight - kTop - kBottom;
  double px(double x) const { return kLeft + (x - xmin_) / (xmax_ - xmin_) * kPlotWidth; }
  double py(double y) const { return kTop + kPlotHeight - (ty(y) - ylo_) / (yhi_ - ylo_) * kPlotHeight; }
  // Powers of ten on a log scale, else about five round values.
  std::vector<double> y_ticks() const {
    if (!log_y_) return linear_ticks(ylo_, yhi_);
    std::vector<double> ticks;
    for (double e = ylo_; e <= yhi_ + 1e-9; ++e) ticks.push_back(std::pow(10, e));
    return ticks;
  }
  std::vector<double> x_ticks() const { return linear_ticks(xmin_, xmax_); }

 private:
  double ty(double v) const { return log_y_ ? std::log10(std::max(v, 1e-3)) : v; }

  bool log_y_;
  double xmin_ = std::numeric_limits<double>::infinity(), xmax_ = -xmin_, ymin_ = xmin_, ymax_ = -xmin_;
  double ylo_ = 0, yhi_ = 1;  // the y axis's ends, on its scale
};

void write_frame(std::ostringstream& s, const Figure& f) {
  const double pw = Axes::kPlotWidth, ph = Axes::kPlotHeight;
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
}

// The y ticks with their grid lines; the x ticks, or the categories' labels.
void write_ticks(std::ostringstream& s, const Figure& f, const Axes& a) {
  const double pw = Axes::kPlotWidth, ph = Axes::kPlotHeight;
  for (double v : a.y_ticks()) {
    const double y = a.py(v);
    s << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + pw << "\" y1=\"" << y << "\" y2=\"" << y
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << kLeft - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
      << number(v) << "</text>\n";
  }
  if (!f.x_categories.empty()) {
    for (size_t i = 0; i < f.x_categories.size(); ++i)
      s << "<text x=\"" << a.px(static_cast<double>(i)) << "\" y=\"" << kTop + ph + 18
        << "\" text-anchor=\"middle\">" << escape(f.x_categories[i]) << "</text>\n";
  } else {
    for (double v : a.x_ticks())
      s << "<text x=\"" << a.px(v) << "\" y=\"" << kTop + ph + 18 << "\" text-anchor=\"middle\">" << number(v)
        << "</text>\n";
  }
}

// Series k: its line, error bars, markers (up to 60 points), and its legend entry.
void write_series(std::ostringstream& s, const Series& se, size_t k, const Axes& a) {
  const char* colour = kColours[k % (sizeof kColours / sizeof *kColours)];
  s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
  for (size_t i = 0; i < se.y.size(); ++i) s << a.px(se.x[i]) << ',' << a.py(se.y[i]) << ' ';
  s << "\"/>\n";
  const bool markers = se.y.size() <= 60;
  for (size_t i = 0; i < se.y.size(); ++i) {
    if (i < se.error.size() && se.error[i] > 0)
      s << "<line x1=\"" << a.px(se.x[i]) << "\" x2=\"" << a.px(se.x[i]) << "\" y1=\"" << a.py(se.y[i] - se.error[i])
        << "\" y2=\"" << a.py(se.y[i] + se.error[i]) << "\" stroke=\"" << colour << "\"/>\n";
    if (markers)
      s << "<circle cx=\"" << a.px(se.x[i]) << "\" cy=\"" << a.py(se.y[i]) << "\" r=\"3\" fill=\"" << colour
        << "\"/>\n";
  }
  const double ly = kTop + 10 + 20 * static_cast<double>(k);
  s << "<line x1=\"" << kWidth - kRight + 15 << "\" x2=\"" << kWidth - kRight + 40 << "\" y1=\"" << ly
    << "\" y2=\"" << ly << "\" stroke=\"" << colour << "\" stroke-width=\"3\"/>\n<text x=\""
    << kWidth - kRight + 46 << "\" y=\"" << ly + 4 << "\">" << escape(se.label) << "</text>\n";
}

}  // namespace

std::string render_svg(const Figure& f) {
  const Axes axes(f);
  std::ostringstream s;
  write_frame(s, f);
  write_ticks(s, f, axes);
  for (size_t k = 0; k < f.series.size(); ++k) write_series(s, f.series[k], k, axes);
  s << "</svg>\n";
  return s.str();
}

void write_svg(const std::string& path, const Figure& figure) { write_file_atomic(path, render_svg(figure)); }

}  // namespace gs::plot
