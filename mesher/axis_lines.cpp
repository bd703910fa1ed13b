// SPDX-License-Identifier: GPL-3.0-or-later
// Grid lines along one axis of the tensor mesher.
#include <algorithm>
#include <cmath>

#include "device/contracts.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

namespace {

/// Target spacing at x: the axis maximum, tightened near each grading
/// plane. A geometric sequence h, h r, h r^2, ... has spacing
/// h + (r - 1) d at distance d from its plane, hence the linear law.
double target_spacing(double x, const AxisOptions& options) {
  double s = options.max_spacing;
  for (const AxisGrading& g : options.grading)
    s = std::min(s, g.h + (g.ratio - 1.0) * std::abs(x - g.at));
  for (const AxisZone& z : options.zones)
    if (x >= z.from && x <= z.to) s = std::min(s, z.max_spacing);
  return s;
}

/// Lines strictly inside (a, b): equally spaced in the metric dx / s(x),
/// with the smallest count that keeps every interval within s.
void fill_segment(double a, double b, const AxisOptions& options, std::vector<double>& out) {
  constexpr int kSamples = 4096;
  std::vector<double> metric(kSamples + 1, 0.0);
  const double dx = (b - a) / kSamples;
  for (int i = 1; i <= kSamples; ++i) {
    const double xm = a + (i - 0.5) * dx;
    metric[i] = metric[i - 1] + dx / target_spacing(xm, options);
  }
  const int n = std::max(1, static_cast<int>(std::ceil(metric.back() - 1e-9)));
  int i = 0;
  for (int k = 1; k < n; ++k) {
    const double goal = metric.back() * k / n;
    while (metric[i + 1] < goal) ++i;
    const double t = (goal - metric[i]) / (metric[i + 1] - metric[i]);
    out.push_back(a + (i + t) * dx);
  }
}

}  // namespace

std::vector<double> axis_lines(double lo, double hi, const std::vector<double>& region_bounds,
                               const AxisOptions& options) {
  // A zero spacing would never end; load_deck reads only positive ones.
  TESSERA_ASSERT(options.max_spacing > 0, "axis_lines: max_spacing must be > 0");
  std::vector<double> fixed{lo, hi};
  auto add_inside = [&](double x) {
    if (x > lo && x < hi) fixed.push_back(x);
  };
  for (double x : region_bounds) add_inside(x);
  for (double x : options.lines) add_inside(x);
  for (const AxisGrading& g : options.grading) add_inside(g.at);
  for (const AxisZone& z : options.zones) {
    add_inside(z.from);
    add_inside(z.to);
  }
  std::sort(fixed.begin(), fixed.end());
  // Merge lines closer than a relative tolerance: they are the same plane.
  const double tol = 1e-9 * std::max(1.0, hi - lo);
  std::vector<double> unique;
  for (double x : fixed)
    if (unique.empty() || x - unique.back() > tol) unique.push_back(x);
  unique.back() = hi;

  std::vector<double> lines{unique.front()};
  for (size_t s = 0; s + 1 < unique.size(); ++s) {
    fill_segment(unique[s], unique[s + 1], options, lines);
    lines.push_back(unique[s + 1]);
  }
  return lines;
}

}  // namespace tessera
