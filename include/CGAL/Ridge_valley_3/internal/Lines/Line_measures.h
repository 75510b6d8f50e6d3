// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_MEASURES_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_MEASURES_H

#include <CGAL/Ridge_valley_3/internal/Search/Neighbor_query.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// the angle between two vectors in radians (0 when one is null)
inline double angle_between(const Dvector& a, const Dvector& b)
{
  const double aa = a.squared_length(), bb = b.squared_length();
  if (!(aa > 0.) || !(bb > 0.)) return 0.;
  const double c = (a * b) / std::sqrt(aa * bb);
  return std::acos(c < -1. ? -1. : (c > 1. ? 1. : c));
}

/// the measures of a line (`Feature_line::length`, `strength`, `sharpness`, `width`)
struct Line_measures
{
  double length = 0., strength = 0., sharpness = 0., width = 0.;
};

/// the measures of the polyline `p` from the values at its nodes: trapezoid rule over the segments,
/// and the closing segment of a loop; the width is the mean along the line
inline Line_measures measure_line(const std::vector<Dpoint>& p, const std::vector<double>& strength,
                                  const std::vector<double>& sharpness, const std::vector<double>& width, bool closed)
{
  Line_measures m;
  const std::size_t n = p.size();
  const std::size_t segments = closed ? n : (n > 0 ? n - 1 : 0);
  double width_integral = 0.;
  for (std::size_t i = 0; i < segments; ++i) {
    const std::size_t j = (i + 1) % n;
    const double ds = std::sqrt(CGAL::squared_distance(p[i], p[j]));
    m.length += ds;
    m.strength += 0.5 * ds * (strength[i] + strength[j]);
    m.sharpness += 0.5 * ds * (sharpness[i] + sharpness[j]);
    width_integral += 0.5 * ds * (width[i] + width[j]);
  }
  m.width = m.length > 0. ? width_integral / m.length : 0.;
  return m;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_MEASURES_H
