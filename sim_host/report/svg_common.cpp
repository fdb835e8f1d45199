#include "report/svg_common.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace sextant::report {

std::vector<double> ticks(double lo, double hi, int count) {
  std::vector<double> out;
  if (!(hi > lo) || count < 1) return out;
  const double raw = (hi - lo) / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    out.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  return out;
}

std::string colour(int i, int n) {
  const double h = n > 0 ? 300.0 * i / (n > 1 ? n - 1 : 1) : 0.0;  // red .. magenta
  char buf[32];
  std::snprintf(buf, sizeof buf, "hsl(%.0f,75%%,45%%)", h);
  return buf;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string axes(const Frame& f, const std::string& x_label, const std::string& y_label) {
  std::ostringstream s;
  s << "<rect x='" << f.left << "' y='" << f.top << "' width='" << f.width << "' height='" << f.height
    << "' fill='none' stroke='#444'/>\n";
  for (double t : ticks(f.x0, f.x1, 8)) {
    s << "<line x1='" << f.px(t) << "' y1='" << f.top + f.height << "' x2='" << f.px(t) << "' y2='"
      << f.top + f.height + 5 << "' stroke='#444'/>";
    s << "<text x='" << f.px(t) << "' y='" << f.top + f.height + 18 << "' font-size='11' text-anchor='middle'>" << t
      << "</text>\n";
  }
  for (double t : ticks(f.y0, f.y1, 8)) {
    s << "<line x1='" << f.left - 5 << "' y1='" << f.py(t) << "' x2='" << f.left << "' y2='" << f.py(t)
      << "' stroke='#444'/>";
    s << "<text x='" << f.left - 8 << "' y='" << f.py(t) + 4 << "' font-size='11' text-anchor='end'>" << t
      << "</text>\n";
  }
  s << "<text x='" << f.left + f.width / 2 << "' y='" << f.top + f.height + 36
    << "' font-size='13' text-anchor='middle'>" << escape(x_label) << "</text>\n";
  s << "<text x='16' y='" << f.top + f.height / 2 << "' font-size='13' text-anchor='middle' transform='rotate(-90 16 "
    << f.top + f.height / 2 << ")'>" << escape(y_label) << "</text>\n";
  return s.str();
}

}  // namespace sextant::report
