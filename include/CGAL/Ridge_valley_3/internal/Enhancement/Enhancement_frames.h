// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_FRAMES_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_FRAMES_H

// Enhancement, step 2: the parameterization of section 5 of the paper. Every node carries a local
// frame (x = line tangent, z = node normal, y = z x x); the line is unrolled by its arc length, so
// the affiliated points of a node have local coordinates (s + x, y, z) and form a height field over
// (s + x, y). In the z-only mode only their z (the height along the node normal) is unknown.
//
// Rotation optimisation, equations (8)-(9): the frame of node a turns by a small angle dtheta_a
// about its tangent, which maps local coordinates to (x, y - z dtheta_a, z + y dtheta_a). A point q
// affiliated to node a has heights z_a(q) and z_c(q) in the frames of a and of its neighbour c on
// the line; for consistent frames they agree (an unrolled height field without steps between the
// strips of neighbouring nodes: the folds of Fig. 10(c), (e)). The angles minimise
//   sum_a rho^2 dtheta_a^2 + sum_q sum_{c = a-1, a+1} (z_a(q) + y_a(q) dtheta_a - z_c(q) - y_c(q) dtheta_c)^2,
// a linear least-squares problem solved with the same sparse solver as the enhancement.

#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_regions.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_solver.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// frames: b = n x t (n made orthogonal to t beforehand)
inline void enh_set_frames(std::vector<Enh_node>& nodes)
{
  for (Enh_node& nd : nodes) nd.b = CGAL::cross_product(nd.n, nd.t);
}

/// the rotation of equation (8); returns false if the solver fails (frames unchanged then)
template <typename SolverTraits>
bool enh_optimize_rotations(std::vector<Enh_node>& nodes, const Enh_items& items, double rho,
                            SolverTraits& solver, std::vector<double>& dtheta)
{
  const std::size_t M = nodes.size();
  Enh_least_squares ls(M);
  for (std::size_t a = 0; a < M; ++a) {
    const std::size_t c[1] = {a};
    const double v[1] = {1.};
    ls.add_row(c, v, 1, 0., rho * rho);
  }
  for (std::size_t i = 0; i < items.cloud_size; ++i) {
    const Enh_item& it = items.info[i];
    if (it.region != Enh_region::ENHANCE || it.is_node || it.node == enh_none) continue;
    const std::size_t a = it.node;
    const Dvector da = items.pts[i] - nodes[a].p;
    const double za = da * nodes[a].n, ya = da * nodes[a].b;
    for (std::size_t o : {nodes[a].prev, nodes[a].next}) {
      if (o == enh_none) continue;
      const Dvector dc = items.pts[i] - nodes[o].p;
      const double zc = dc * nodes[o].n, yc = dc * nodes[o].b;
      const std::size_t cols[2] = {a, o};
      const double coef[2] = {ya, -yc};
      ls.add_row(cols, coef, 2, zc - za, 1.);
    }
  }
  if (!ls.solve(solver, dtheta)) return false;
  for (std::size_t a = 0; a < M; ++a) {
    Enh_node& nd = nodes[a];
    const double c = std::cos(dtheta[a]), s = std::sin(dtheta[a]);
    // z' = z + y dtheta: the new z axis is n cos + b sin
    const Dvector n = c * nd.n + s * nd.b;
    nd.n = n / std::sqrt(n.squared_length());
    nd.b = CGAL::cross_product(nd.n, nd.t);
  }
  return true;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_FRAMES_H
