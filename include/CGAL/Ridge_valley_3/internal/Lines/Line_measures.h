// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_MEASURES_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_MEASURES_H

#include <CGAL/Ridge_valley_3/Feature_types.h>

#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// the angle between two vectors in radians (0 when one is null)
template <typename Vector_3>
double angle_between(const Vector_3& a, const Vector_3& b)
{
  const double aa = CGAL::to_double(a.squared_length()), bb = CGAL::to_double(b.squared_length());
  if (!(aa > 0.) || !(bb > 0.)) return 0.;
  const double c = CGAL::to_double(a * b) / std::sqrt(aa * bb);
  return std::acos(c < -1. ? -1. : (c > 1. ? 1. : c));
}

/// the measures of `line` (`Feature_line::length`, `strength`, `sharpness`, `width`) from its nodes'
/// positions and values: trapezoid rule over the segments, and the closing segment of a loop
template <typename GeomTraits>
void measure_line(Feature_line<GeomTraits>& line)
{
  typedef typename GeomTraits::FT FT;
  double length = 0., strength = 0., sharpness = 0., width = 0.;
  const std::size_t n = line.nodes.size();
  const std::size_t segments = line.is_closed ? n : (n > 0 ? n - 1 : 0);
  for (std::size_t i = 0; i < segments; ++i) {
    const Feature_line_node<GeomTraits>& a = line.nodes[i];
    const Feature_line_node<GeomTraits>& b = line.nodes[(i + 1) % n];
    const double ds = std::sqrt(CGAL::to_double(CGAL::squared_distance(a.position, b.position)));
    length += ds;
    strength += 0.5 * ds * CGAL::to_double(a.strength + b.strength);
    sharpness += 0.5 * ds * CGAL::to_double(a.sharpness + b.sharpness);
    width += 0.5 * ds * CGAL::to_double(a.width + b.width);
  }
  line.length = FT(length);
  line.strength = FT(strength);
  line.sharpness = FT(sharpness);
  line.width = FT(length > 0. ? width / length : 0.);
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_MEASURES_H
