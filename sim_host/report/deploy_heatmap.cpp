#include "report/deploy_heatmap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sextant::report {

namespace {

struct Rgb {
  double r, g, b;
};

// A perceptually ordered ramp (dark blue -> teal -> yellow), linear between stops.
Rgb ramp(double t) {
  static constexpr std::array<Rgb, 5> kStops = {
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(kStops.size() - 1);
  const auto k = std::min<std::size_t>(static_cast<std::size_t>(t), kStops.size() - 2);
  const double f = t - static_cast<double>(k);
  const Rgb& a = kStops[k];
  const Rgb& b = kStops[k + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

std::string colour(double t) {
  const Rgb c = ramp(t);
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", static_cast<int>(std::lround(c.r)),
                static_cast<int>(std::lround(c.g)), static_cast<int>(std::lround(c.b)));
  return buffer;
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string deploy_heatmap_svg(const DeployHeatmapInput& input) {
  const int grid = input.grid;
  const double cell = std::max(6.0, std::floor(400.0 / grid));
  const double panel = cell * grid;
  const double margin = 40.0, gap = 40.0, bar_height = 14.0;
  const double width = 2.0 * panel + gap + 2.0 * margin;
  const double height = margin + 30.0 + panel + 60.0;
  const double low = std::min(input.prior_variance.minCoeff(), input.posterior_variance.minCoeff());
  const double high = std::max(input.prior_variance.maxCoeff(), input.posterior_variance.maxCoeff());
  const double span = high > low ? high - low : 1.0;

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << margin << "\" y=\"22\" font-size=\"14\">" << escape(input.title) << "</text>\n";

  const double top = margin + 30.0;
  const auto draw_panel = [&](const Eigen::VectorXd& variance, double left, const char* label) {
    svg << "<text x=\"" << left << "\" y=\"" << top - 8.0 << "\">" << label << "</text>\n";
    for (int c = 0; c < grid * grid; ++c) {
      const int row = c / grid, col = c % grid;
      svg << "<rect x=\"" << left + col * cell << "\" y=\"" << top + row * cell << "\" width=\"" << cell
          << "\" height=\"" << cell << "\" fill=\"" << colour((variance(c) - low) / span) << "\"><title>cell " << c
          << " (" << row << ", " << col << "): variance " << number(variance(c)) << "</title></rect>\n";
    }
    for (std::size_t k = 0; k < input.chosen.size(); ++k) {
      const auto c = static_cast<int>(input.chosen[k]);
      const int row = c / grid;  // integer division: the cell's row
      const double cx = left + (c % grid + 0.5) * cell, cy = top + (row + 0.5) * cell;
      svg << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << std::max(2.5, 0.42 * cell)
          << "\" fill=\"none\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
      svg << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << std::max(1.5, 0.42 * cell) - 1.2
          << "\" fill=\"none\" stroke=\"black\" stroke-width=\"0.8\"/>\n";
      if (cell >= 14.0) {
        svg << "<text x=\"" << cx << "\" y=\"" << cy + 4.0 << "\" text-anchor=\"middle\" font-size=\""
            << std::min(12.0, 0.5 * cell) << "\" fill=\"white\" stroke=\"black\" stroke-width=\"0.3\">" << k + 1
            << "</text>\n";
      }
    }
  };
  draw_panel(input.prior_variance, margin, "prior variance");
  draw_panel(input.posterior_variance, margin + panel + gap, "posterior variance (circles: chosen cells, in order)");

  // The colour bar.
  const double bar_top = top + panel + 20.0;
  const int steps = 64;
  const double bar_width = 2.0 * panel + gap;
  for (int s = 0; s < steps; ++s) {
    svg << "<rect x=\"" << margin + s * bar_width / steps << "\" y=\"" << bar_top << "\" width=\""
        << bar_width / steps + 0.5 << "\" height=\"" << bar_height << "\" fill=\"" << colour((s + 0.5) / steps)
        << "\"/>\n";
  }
  svg << "<text x=\"" << margin << "\" y=\"" << bar_top + bar_height + 14.0 << "\">" << number(low) << "</text>\n";
  svg << "<text x=\"" << margin + bar_width << "\" y=\"" << bar_top + bar_height + 14.0 << "\" text-anchor=\"end\">"
      << number(high) << "</text>\n";
  svg << "<text x=\"" << margin + bar_width / 2.0 << "\" y=\"" << bar_top + bar_height + 14.0
      << "\" text-anchor=\"middle\">marginal variance Sigma_ii</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace sextant::report
