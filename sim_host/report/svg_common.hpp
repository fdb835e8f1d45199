#pragma once
// Small helpers for the SVG plots: a linear map from data to pixels, nice
// axis ticks, and a colour per index.
#include <string>
#include <vector>

namespace sextant::report {

struct Frame {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;                  // data range
  double left = 60, top = 30, width = 540, height = 480;  // plot area in pixels
  double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double py(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
};

// About `count` round tick positions covering [lo, hi].
std::vector<double> ticks(double lo, double hi, int count);
// A distinct colour for index i of n (hue wheel).
std::string colour(int i, int n);
// Axes with ticks and labels.
std::string axes(const Frame& f, const std::string& x_label, const std::string& y_label);
std::string escape(const std::string& text);

}  // namespace sextant::report
