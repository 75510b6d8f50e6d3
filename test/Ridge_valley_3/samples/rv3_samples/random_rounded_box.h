// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A box with rounded edges sampled at random, uniformly by area, as ground truth for the density
// independence of the detection: the box [-A, A] (half sizes A) grown by a sphere of radius R, that
// is flat faces, quarter cylinders of radius R along the 12 edges and sphere octants at the 8
// corners, with analytic normals. The crest of each fillet is the line of the cylinder's points at
// 45 degrees between its two faces; at a fixed R the same object sampled at more points makes the
// fillet span more sample spacings.

#ifndef RV3_SAMPLES_RANDOM_ROUNDED_BOX_H
#define RV3_SAMPLES_RANDOM_ROUNDED_BOX_H

#include <rv3_samples/scan_lines.h>

#include <CGAL/Random.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rv3_samples {

struct Rounded_box_sample
{
  std::vector<std::array<double, 3> > points, normals;
  std::vector<int> part;  // 0 face, 1 fillet, 2 corner
};

/// the area of the box [-A, A] grown by a sphere of radius R
inline double rounded_box_area(const double* A, double R)
{
  const double pi = 3.14159265358979323846;
  return 8. * (A[0] * A[1] + A[1] * A[2] + A[2] * A[0]) + 4. * pi * R * (A[0] + A[1] + A[2]) + 4. * pi * R * R;
}

inline Rounded_box_sample random_rounded_box(const double* A, double R, std::size_t n, unsigned int seed)
{
  const double pi = 3.14159265358979323846;
  CGAL::Random rnd(seed);
  // parts: 6 faces (axis c, sign), 12 quarter cylinders (axis c, signs su, sv), 8 sphere octants
  std::vector<double> cumulated;
  double total = 0.;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 2; ++k) cumulated.push_back(total += 4. * A[(c + 1) % 3] * A[(c + 2) % 3]);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 4; ++k) cumulated.push_back(total += 2. * A[c] * pi * R / 2.);
  for (int k = 0; k < 8; ++k) cumulated.push_back(total += pi * R * R / 2.);
  Rounded_box_sample out;
  while (out.points.size() < n) {
    const std::size_t part =
      std::size_t(std::upper_bound(cumulated.begin(), cumulated.end(), rnd.get_double(0., total)) - cumulated.begin());
    std::array<double, 3> x, nr = {{0., 0., 0.}};
    if (part < 6) {
      const int c = int(part / 2), u = (c + 1) % 3, v = (c + 2) % 3;
      const double sign = part % 2 ? 1. : -1.;
      x[c] = sign * (A[c] + R); x[u] = rnd.get_double(-A[u], A[u]); x[v] = rnd.get_double(-A[v], A[v]);
      nr[c] = sign;
      out.part.push_back(0);
    } else if (part < 18) {
      const int c = int((part - 6) / 4), u = (c + 1) % 3, v = (c + 2) % 3;
      const double su = (part - 6) % 2 ? 1. : -1., sv = ((part - 6) / 2) % 2 ? 1. : -1.;
      const double t = rnd.get_double(0., pi / 2.);
      nr[u] = su * std::cos(t); nr[v] = sv * std::sin(t);
      x[c] = rnd.get_double(-A[c], A[c]); x[u] = su * A[u] + R * nr[u]; x[v] = sv * A[v] + R * nr[v];
      out.part.push_back(1);
    } else {
      double l2 = 0.;  // a uniform direction, folded into the octant
      do {
        l2 = 0.;
        for (int c = 0; c < 3; ++c) { nr[c] = rnd.get_double(-1., 1.); l2 += nr[c] * nr[c]; }
      } while (l2 > 1. || l2 < 1e-6);
      const std::size_t octant = part - 18;
      for (int c = 0; c < 3; ++c) {
        nr[c] = std::abs(nr[c]) / std::sqrt(l2) * ((octant >> c) & 1 ? 1. : -1.);
        x[c] = (nr[c] > 0. ? A[c] : -A[c]) + R * nr[c];
      }
      out.part.push_back(2);
    }
    out.points.push_back(x);
    out.normals.push_back(nr);
  }
  return out;
}

/// the rounded box as a scan-line cloud of about `n` points (scan_lines.h: planes along
/// oblique_scan_direction(), `gap_in_spacings` rho_even apart); `rho_even` receives sqrt(area / n)
inline Rounded_box_sample scan_line_rounded_box(const double* A, double R, std::size_t n, double gap_in_spacings,
                                                unsigned int seed, double& rho_even)
{
  const Scan_line_plan plan = plan_scan_lines(rounded_box_area(A, R), n, gap_in_spacings);
  rho_even = plan.rho_even;
  const Rounded_box_sample dense = random_rounded_box(A, R, plan.dense_points, seed);
  Rounded_box_sample out;
  for (std::size_t i : scan_line_indices(dense.points, oblique_scan_direction(), plan.gap, plan.width)) {
    out.points.push_back(dense.points[i]);
    out.normals.push_back(dense.normals[i]);
    out.part.push_back(dense.part[i]);
  }
  return out;
}

} // namespace rv3_samples

#endif // RV3_SAMPLES_RANDOM_ROUNDED_BOX_H
