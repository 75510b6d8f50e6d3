// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_MEASURES_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_MEASURES_H

#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>
#include <CGAL/Ridge_valley_3/internal/Search/Neighbor_query.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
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

/// the measures of a line (`Feature_line::length`, `strength`, `sharpness`, `width`, `contrast`)
struct Line_measures
{
  double length = 0., strength = 0., sharpness = 0., width = 0., contrast = 0.;
};

/// the values of a line's nodes that its measures integrate
struct Line_node_values
{
  std::vector<double> strength, sharpness, width, contrast;
};

/// the measures of the polyline `p` from the values at its nodes: trapezoid rule over the segments,
/// and the closing segment of a loop; the width and the contrast are means along the line
inline Line_measures measure_line(const std::vector<Dpoint>& p, const Line_node_values& v, bool closed)
{
  Line_measures m;
  const std::size_t n = p.size();
  const std::size_t segments = closed ? n : (n > 0 ? n - 1 : 0);
  double width_integral = 0., contrast_integral = 0.;
  for (std::size_t i = 0; i < segments; ++i) {
    const std::size_t j = (i + 1) % n;
    const double ds = std::sqrt(CGAL::squared_distance(p[i], p[j]));
    m.length += ds;
    m.strength += 0.5 * ds * (v.strength[i] + v.strength[j]);
    m.sharpness += 0.5 * ds * (v.sharpness[i] + v.sharpness[j]);
    width_integral += 0.5 * ds * (v.width[i] + v.width[j]);
    contrast_integral += 0.5 * ds * (v.contrast[i] + v.contrast[j]);
  }
  m.width = m.length > 0. ? width_integral / m.length : 0.;
  m.contrast = m.length > 0. ? contrast_integral / m.length : 0.;
  return m;
}

/// the angle between the two side normals of a line node, in degrees; -1 where they are missing
/// (null vectors)
template <typename Node>
double node_crease_angle(const Node& node)
{
  const Dvector a = to_double_vector(node.side_normals[0]), b = to_double_vector(node.side_normals[1]);
  const double a2 = a.squared_length(), b2 = b.squared_length();
  if (!(a2 > 0.) || !(b2 > 0.) || !std::isfinite(a2) || !std::isfinite(b2)) return -1.;
  return angle_between(a, b) * 180. / CGAL_PI;
}

/*
  The crease angle of a line, in degrees: the median over its nodes of the angle between their two
  side normals (the dihedral angle as the detection sees it, smaller than the true one on a blurred
  edge); -1 for a line whose nodes carry no side normals (null vectors, as lines made by hand).
*/
template <typename Line>
double crease_angle(const Line& line)
{
  std::vector<double> angles;
  for (const auto& node : line.nodes) {
    const double angle = node_crease_angle(node);
    if (angle >= 0.) angles.push_back(angle);
  }
  if (angles.empty()) return -1.;
  std::nth_element(angles.begin(), angles.begin() + std::ptrdiff_t(angles.size() / 2), angles.end());
  return angles[angles.size() / 2];
}

/// the `q`-quantile of `values` weighted by `weights` (the smallest value whose cumulated weight
/// reaches `q` of the total); 0 for an empty range or a null total weight
inline double weighted_quantile(std::vector<std::pair<double, double> > values_and_weights, double q)
{
  double total = 0.;
  for (const std::pair<double, double>& v : values_and_weights) total += v.second;
  if (values_and_weights.empty() || !(total > 0.)) return 0.;
  std::sort(values_and_weights.begin(), values_and_weights.end());
  double cumulated = 0.;
  for (const std::pair<double, double>& v : values_and_weights) {
    cumulated += v.second;
    if (cumulated >= q * total) return v.first;
  }
  return values_and_weights.back().first;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_MEASURES_H
