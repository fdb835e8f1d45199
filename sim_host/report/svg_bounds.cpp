#include "report/svg_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "report/svg_common.hpp"

namespace sextant::report {

std::string bounds_svg(const BoundsSeries& b, const std::string& title) {
  const std::size_t iterations = b.ub.size();
  const std::size_t actions = iterations > 0 ? b.ub[0].size() : b.reference_q.size();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const auto see = [&](double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  for (std::size_t i = 0; i < iterations; ++i) {
    for (std::size_t a = 0; a < actions; ++a) {
      see(b.ub[i][a]);
      see(b.lb[i][a]);
    }
  }
  for (double q : b.reference_q) see(q);
  if (!(hi >= lo)) lo = 0, hi = 1;
  if (!(hi > lo)) hi = lo + 1;
  const double pad = 0.05 * (hi - lo);
  Frame f;
  f.x0 = 0;
  f.x1 = std::max<double>(1.0, static_cast<double>(iterations > 0 ? iterations - 1 : 0));
  f.y0 = lo - pad;
  f.y1 = hi + pad;
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='760' height='580' font-family='sans-serif'>\n";
  s << "<rect width='100%' height='100%' fill='white'/>\n";
  s << "<text x='330' y='20' font-size='14' text-anchor='middle'>" << escape(title) << "</text>\n";
  s << axes(f, "iteration (topology)", "root bound");
  const int n = static_cast<int>(actions);
  for (std::size_t a = 0; a < actions; ++a) {
    const std::string c = colour(static_cast<int>(a), n);
    for (int which = 0; which < 2; ++which) {
      const auto& series = which == 0 ? b.ub : b.lb;
      s << "<polyline fill='none' stroke='" << c << "' stroke-width='2'"
        << (which == 1 ? " stroke-dasharray='6 4'" : "") << " points='";
      for (std::size_t i = 0; i < iterations; ++i) {
        if (std::isfinite(series[i][a])) s << f.px(static_cast<double>(i)) << "," << f.py(series[i][a]) << " ";
      }
      s << "'/>\n";
      for (std::size_t i = 0; i < iterations; ++i) {
        if (std::isfinite(series[i][a])) {
          s << "<circle cx='" << f.px(static_cast<double>(i)) << "' cy='" << f.py(series[i][a]) << "' r='2.5' fill='"
            << c << "'/>";
        }
      }
      s << "\n";
    }
    if (a < b.reference_q.size() && std::isfinite(b.reference_q[a])) {
      s << "<line x1='" << f.left << "' x2='" << f.left + f.width << "' y1='" << f.py(b.reference_q[a]) << "' y2='"
        << f.py(b.reference_q[a]) << "' stroke='" << c << "' stroke-dasharray='1 3'/>\n";
    }
    const double y = 50 + 18 * static_cast<double>(a);
    s << "<line x1='615' x2='640' y1='" << y << "' y2='" << y << "' stroke='" << c
      << "' stroke-width='2'/><text x='646' y='" << y + 4 << "' font-size='12'>action " << a << "</text>\n";
  }
  const double y = 60 + 18 * static_cast<double>(actions);
  s << "<text x='615' y='" << y << "' font-size='11'>solid: ub, dashed: lb</text>\n";
  if (!b.reference_q.empty()) s << "<text x='615' y='" << y + 14 << "' font-size='11'>dotted: full planner</text>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace sextant::report
