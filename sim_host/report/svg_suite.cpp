#include "report/svg_suite.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/svg_common.hpp"

namespace sextant::report {

std::string suite_svg(const std::string& problem, const std::vector<SuiteBar>& bars, const std::string& subtitle) {
  // The value axis covers every interval and 0, so a bar always starts at 0.
  double lo = 0.0, hi = 0.0;
  for (const SuiteBar& b : bars) {
    lo = std::min(lo, b.mean - b.ci95);
    hi = std::max(hi, b.mean + b.ci95);
  }
  if (!(hi > lo)) hi = lo + 1.0;
  const double pad = 0.08 * (hi - lo);
  Frame f;
  f.x0 = 0.0;
  f.x1 = static_cast<double>(std::max<std::size_t>(bars.size(), 1));
  f.y0 = lo - pad;
  f.y1 = hi + pad;
  f.height = 400;
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='660' height='520' font-family='sans-serif'>\n";
  s << "<rect width='100%' height='100%' fill='white'/>\n";
  s << "<text x='330' y='18' font-size='14' text-anchor='middle'>" << escape(problem)
    << ": mean discounted return, 95% interval</text>\n";
  s << "<text x='330' y='505' font-size='11' text-anchor='middle'>" << escape(subtitle) << "</text>\n";
  // A value axis only: the bars are categories, labelled below (axes() would tick x).
  s << "<rect x='" << f.left << "' y='" << f.top << "' width='" << f.width << "' height='" << f.height
    << "' fill='none' stroke='#444'/>\n";
  for (const double t : ticks(f.y0, f.y1, 8)) {
    s << "<line x1='" << f.left - 5 << "' y1='" << f.py(t) << "' x2='" << f.left << "' y2='" << f.py(t)
      << "' stroke='#444'/><text x='" << f.left - 8 << "' y='" << f.py(t) + 4 << "' font-size='11' text-anchor='end'>"
      << t << "</text>\n";
  }
  s << "<text x='16' y='" << f.top + f.height / 2 << "' font-size='13' text-anchor='middle' transform='rotate(-90 16 "
    << f.top + f.height / 2 << ")'>discounted return</text>\n";
  const int n = static_cast<int>(bars.size());
  for (int i = 0; i < n; ++i) {
    const SuiteBar& b = bars[static_cast<std::size_t>(i)];
    const double x0 = f.px(i + 0.15), x1 = f.px(i + 0.85), xm = f.px(i + 0.5);
    const double top = f.py(std::max(b.mean, 0.0)), bottom = f.py(std::min(b.mean, 0.0));
    s << "<rect x='" << x0 << "' y='" << top << "' width='" << x1 - x0 << "' height='" << std::max(bottom - top, 0.5)
      << "' fill='" << colour(i, n) << "' fill-opacity='0.75'/>\n";
    const double ylo = f.py(b.mean - b.ci95), yhi = f.py(b.mean + b.ci95);
    s << "<line x1='" << xm << "' y1='" << ylo << "' x2='" << xm << "' y2='" << yhi << "' stroke='black'/>";
    s << "<line x1='" << xm - 8 << "' y1='" << ylo << "' x2='" << xm + 8 << "' y2='" << ylo << "' stroke='black'/>";
    s << "<line x1='" << xm - 8 << "' y1='" << yhi << "' x2='" << xm + 8 << "' y2='" << yhi << "' stroke='black'/>\n";
    s << "<text x='" << xm << "' y='" << f.top + f.height + 20 << "' font-size='12' text-anchor='middle'>"
      << escape(b.planner) << "</text>\n";
  }
  s << "<line x1='" << f.left << "' y1='" << f.py(0.0) << "' x2='" << f.left + f.width << "' y2='" << f.py(0.0)
    << "' stroke='grey' stroke-dasharray='4 3'/>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace sextant::report
