#include "sextant/beacon/host/trajectory_svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/svg_common.hpp"

namespace sextant::beacon::host {
using namespace sextant::report;  // the SVG toolkit of sim_host/report

std::string trajectory_svg(const beacon::Scenario& m, const std::vector<TrajectoryStep>& steps,
                           const beacon::Point2& final_truth, const std::string& title) {
  // Data range: everything that is drawn, with a margin, square.
  double x0 = final_truth.x, x1 = final_truth.x, y0 = final_truth.y, y1 = final_truth.y;
  const auto grow = [&](double x, double y, double r) {
    x0 = std::min(x0, x - r);
    x1 = std::max(x1, x + r);
    y0 = std::min(y0, y - r);
    y1 = std::max(y1, y + r);
  };
  for (const auto& o : m.model.obstacles) grow(o.center.x, o.center.y, o.radius);
  for (const auto& b : m.model.beacons) grow(b.x, b.y, 0.3);
  grow(m.model.goal.x, m.model.goal.y, 0.3);
  for (const auto& s : steps) {
    grow(s.truth.x, s.truth.y, 0.1);
    for (const auto& p : s.particles) grow(p.x, p.y, 0.0);
  }
  const double span = std::max(x1 - x0, y1 - y0) + 1.0;
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  Frame f;
  f.x0 = cx - span / 2;
  f.x1 = cx + span / 2;
  f.y0 = cy - span / 2;
  f.y1 = cy + span / 2;
  f.width = f.height = 540;
  const double scale = f.width / span;

  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='760' height='620' font-family='sans-serif'>\n";
  s << "<rect width='100%' height='100%' fill='white'/>\n";
  s << "<text x='330' y='20' font-size='14' text-anchor='middle'>" << escape(title) << "</text>\n";
  s << axes(f, "x", "y");
  for (const auto& o : m.model.obstacles) {
    s << "<circle cx='" << f.px(o.center.x) << "' cy='" << f.py(o.center.y) << "' r='" << o.radius * scale
      << "' fill='#bbb' fill-opacity='0.6' stroke='#888'/>\n";
  }
  const int n = static_cast<int>(steps.size());
  for (int i = 0; i < n; ++i) {
    const std::string c = colour(i, n);
    for (const auto& p : steps[static_cast<std::size_t>(i)].particles) {
      s << "<circle cx='" << f.px(p.x) << "' cy='" << f.py(p.y) << "' r='1.6' fill='" << c << "' fill-opacity='0.7'/>";
    }
    s << "\n";
  }
  for (const auto& b : m.model.beacons) {
    const double bx = f.px(b.x), by = f.py(b.y);
    s << "<polygon points='" << bx << "," << by - 9 << " " << bx - 8 << "," << by + 6 << " " << bx + 8 << "," << by + 6
      << "' fill='#2a2' stroke='black'/>\n";
  }
  {
    const double gx = f.px(m.model.goal.x), gy = f.py(m.model.goal.y);
    s << "<polygon points='";
    for (int k = 0; k < 10; ++k) {
      const double r = (k % 2 == 0) ? 12.0 : 5.0;
      const double ang = -1.5707963267948966 + k * 3.141592653589793 / 5.0;
      s << gx + r * std::cos(ang) << "," << gy + r * std::sin(ang) << " ";
    }
    s << "' fill='gold' stroke='black'/>\n";
    s << "<circle cx='" << gx << "' cy='" << gy << "' r='" << m.goal_radius * scale
      << "' fill='none' stroke='goldenrod' stroke-dasharray='4 3'/>\n";
  }
  s << "<polyline fill='none' stroke='#1f4fd0' stroke-width='2' points='";
  for (const auto& st : steps) s << f.px(st.truth.x) << "," << f.py(st.truth.y) << " ";
  s << f.px(final_truth.x) << "," << f.py(final_truth.y) << "'/>\n";
  for (const auto& st : steps) {
    s << "<circle cx='" << f.px(st.truth.x) << "' cy='" << f.py(st.truth.y) << "' r='3.5' fill='#1f4fd0'/>";
  }
  s << "<circle cx='" << f.px(final_truth.x) << "' cy='" << f.py(final_truth.y) << "' r='3.5' fill='#1f4fd0'/>\n";
  // Legend.
  const double lx = 620;
  s << "<polygon points='" << lx << ",52 " << lx - 7 << ",64 " << lx + 7 << ",64' fill='#2a2' stroke='black'/>"
    << "<text x='" << lx + 14 << "' y='63' font-size='12'>beacon</text>\n";
  s << "<circle cx='" << lx << "' cy='82' r='7' fill='#bbb' stroke='#888'/><text x='" << lx + 14
    << "' y='86' font-size='12'>obstacle</text>\n";
  s << "<circle cx='" << lx << "' cy='104' r='5' fill='gold' stroke='black'/><text x='" << lx + 14
    << "' y='108' font-size='12'>goal</text>\n";
  s << "<circle cx='" << lx << "' cy='126' r='3.5' fill='#1f4fd0'/><text x='" << lx + 14
    << "' y='130' font-size='12'>true path</text>\n";
  s << "<text x='" << lx - 8 << "' y='156' font-size='12'>particles per step:</text>\n";
  for (int i = 0; i < n; ++i) {
    const double y = 172 + 16 * i;
    s << "<circle cx='" << lx << "' cy='" << y << "' r='4' fill='" << colour(i, n) << "'/><text x='" << lx + 14
      << "' y='" << y + 4 << "' font-size='11'>step " << i << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace sextant::beacon::host
