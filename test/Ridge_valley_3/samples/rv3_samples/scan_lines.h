// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scan-line clouds, as a laser line scanner makes them (the paper's Fig. 15): points dense along the
// intersections of the surface with parallel planes, the planes far apart. Made from a dense
// area-uniform sample by keeping the points within half a `width` of the planes
// direction . x = k gap: along a line the points are spread at random, about
// 1 / (density width) apart, the lines gap / sin(angle between the surface and the planes) apart.

#ifndef RV3_SAMPLES_SCAN_LINES_H
#define RV3_SAMPLES_SCAN_LINES_H

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rv3_samples {

/// indices of the `points` within width / 2 of a plane direction . x = k gap (direction: unit vector)
inline std::vector<std::size_t> scan_line_indices(const std::vector<std::array<double, 3> >& points,
                                                  const std::array<double, 3>& direction, double gap, double width)
{
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double t = (points[i][0] * direction[0] + points[i][1] * direction[1] + points[i][2] * direction[2]) / gap;
    if (std::abs(t - std::round(t)) * gap < 0.5 * width) kept.push_back(i);
  }
  return kept;
}

/// the planes of a scan-line cloud of about `n` points on a surface of `area`, `gap_in_spacings` times
/// rho_even = sqrt(area / n) apart, and the dense area-uniform sample that they cut: a share
/// width / gap of it is kept, its points rho_even / gap_in_spacings apart along a line on average
struct Scan_line_plan
{
  double rho_even = 0., gap = 0., width = 0.;
  std::size_t dense_points = 0;
};

inline Scan_line_plan plan_scan_lines(double area, std::size_t n, double gap_in_spacings)
{
  Scan_line_plan plan;
  plan.rho_even = std::sqrt(area / double(n));
  plan.gap = gap_in_spacings * plan.rho_even;
  plan.width = 0.5 * plan.rho_even / gap_in_spacings;
  plan.dense_points = std::size_t(std::ceil(double(n) * plan.gap / plan.width));
  return plan;
}

/// the scan direction of the package's scan-line cases: oblique to the three axes, so that no face of
/// an axis-aligned part lies in a scan plane
inline std::array<double, 3> oblique_scan_direction()
{
  const double d[3] = {0.8, 0.5, 0.33}, l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return {{d[0] / l, d[1] / l, d[2] / l}};
}

} // namespace rv3_samples

#endif // RV3_SAMPLES_SCAN_LINES_H
