// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_SYSTEM_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_SYSTEM_H

// Enhancement, step 4: equation (7) as a sparse linear least-squares problem.
// Unknowns: for every item of the enhance region, its height u along its node's (rotated) normal z
// (z-only parameterization: p^ = p + u z), or its displacement (free 3D: p^ = p + u). Items of the
// maintain region and outside are fixed: they enter the normal rows of their enhance neighbours as
// known positions, which makes the maintain region the boundary condition of the solve.
// Rows:
//   lambda w_i |p^_i - p~_i|^2                       (w_i = 1 for points with an expected position,
//                                                    a small anchor otherwise)
//   (1 - lambda) / k_i (n~_i . (p^_i - p^_j))^2      for the k_i neighbours j of i on its side of the line
// The achieved normal of a moved point is the least-variance direction of the new positions of the
// point and those neighbours, oriented along the expected normal.

#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_targets.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_solver.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

enum class Enh_solve_status { OK, SOLVER_FAILED, CANCELLED };

/// the neighbours of item i that enter its normal rows: same side of the same line, or on the line
inline void enh_admissible_neighbors(std::size_t i, const std::vector<Enh_node>& nodes, const Enh_items& items,
                                     const Neighbor_query& query, std::size_t k, std::vector<std::size_t>& nn,
                                     std::vector<std::size_t>& out)
{
  out.clear();
  query.k_nearest(items.pts[i], k + 1, nn);
  const Enh_item& a = items.info[i];
  for (std::size_t j : nn) {
    if (j == i) continue;
    const Enh_item& b = items.info[j];
    bool ok = a.side == 0 || b.side == 0 || a.node == enh_none || b.node == enh_none ||
              nodes[a.node].line != nodes[b.node].line || a.side == b.side;
    if (ok && CGAL::squared_distance(items.pts[i], items.pts[j]) > 0.) out.push_back(j);
  }
}

/// the system of (7) and its solution; `targets`: one per item of the enhance region, in the items'
/// order (enh_targets()). `out_p` / `out_n` receive the new positions and normals of those items only,
/// in the same order (the items outside the enhance region keep theirs: a million points hold 157420
/// moved ones on fandisk, and full copies would be the enhancement's largest arrays). The search
/// structure `query` is freed once the rows are set up: the neighbours that the achieved normals
/// read are gathered with them, and the factorisation, the enhancement's peak, runs without it.
template <typename SolverTraits>
Enh_solve_status enh_solve(const std::vector<Enh_node>& nodes, const Enh_items& items,
                           std::unique_ptr<const Neighbor_query>& query, const std::vector<Enh_target>& targets,
                           const Enh_settings& s, SolverTraits& solver, Progress& progress,
                           std::vector<Dpoint>& out_p, std::vector<Dvector>& out_n, std::size_t& unknowns)
{
  const std::size_t n = items.pts.size();
  const std::size_t dim = s.free_3d ? 3 : 1;
  std::vector<std::size_t> col(n, enh_none);
  std::size_t cols = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (items.info[i].region == Enh_region::ENHANCE) { col[i] = cols; cols += dim; }
  unknowns = cols;
  const Dvector axes[3] = {Dvector(1., 0., 0.), Dvector(0., 1., 0.), Dvector(0., 0., 1.)};
  auto basis = [&](std::size_t i, std::size_t k) -> Dvector {
    return s.free_3d ? axes[k] : nodes[items.info[i].node].n;
  };

  Enh_least_squares ls(cols);
  // the admissible neighbours of the current item for its rows; those of its achieved normal (twice
  // as many) in compressed rows, one per item of the enhance region
  std::vector<std::size_t> neighbors, nn;
  std::vector<std::size_t> normal_first{0};
  std::vector<std::uint32_t> normal_neighbors;
  if (n > (std::numeric_limits<std::uint32_t>::max)())
    throw std::length_error("enhance_features(): more than 2^32 points and nodes");
  normal_first.reserve(cols / dim + 1);
  normal_neighbors.reserve(cols / dim * 2 * s.neighbors);  // at most 2 k each: no growth's doubled capacity
  progress.start_stage(n, 0.5, 0.3);
  for (std::size_t i = 0; i < n; ++i) {
    if (!progress.step()) return Enh_solve_status::CANCELLED;
    if (col[i] == enh_none) continue;
    // a larger same-side neighbourhood than the rows' (near the line the rows see mostly nodes, in a row)
    enh_admissible_neighbors(i, nodes, items, *query, 2 * s.neighbors, nn, neighbors);
    for (std::size_t j : neighbors) normal_neighbors.push_back(std::uint32_t(j));
    normal_first.push_back(normal_neighbors.size());
    const Enh_target& tg = targets[col[i] / dim];
    // position rows
    for (std::size_t k = 0; k < dim; ++k) {
      const Dvector d = basis(i, k);
      const std::size_t c[1] = {col[i] + k};
      const double a[1] = {1.};
      ls.add_row(c, a, 1, d * (tg.p - items.pts[i]), s.lambda * tg.w_pos);
    }
    enh_admissible_neighbors(i, nodes, items, *query, s.neighbors, nn, neighbors);
    if (!tg.normal_rows || neighbors.empty() || !(s.lambda < 1.)) continue;
    const double w = (1. - s.lambda) / double(neighbors.size());
    for (std::size_t j : neighbors) {
      std::size_t c[6];
      double a[6];
      std::size_t m = 0;
      for (std::size_t k = 0; k < dim; ++k) { c[m] = col[i] + k; a[m] = tg.n * basis(i, k); ++m; }
      if (col[j] != enh_none)
        for (std::size_t k = 0; k < dim; ++k) { c[m] = col[j] + k; a[m] = -(tg.n * basis(j, k)); ++m; }
      ls.add_row(c, a, m, -(tg.n * (items.pts[i] - items.pts[j])), w);
    }
  }
  query.reset();
  progress.start_stage(1, 0.8, 0.1);
  std::vector<double> x;
  if (!ls.solve(solver, x)) return Enh_solve_status::SOLVER_FAILED;
  if (!progress.step()) return Enh_solve_status::CANCELLED;

  out_p.assign(cols / dim, Dpoint());
  for (std::size_t i = 0; i < n; ++i) {
    if (col[i] == enh_none) continue;
    Dvector d = CGAL::NULL_VECTOR;
    for (std::size_t k = 0; k < dim; ++k) d = d + x[col[i] + k] * basis(i, k);
    // a restoration moves no point farther than the corner of its rounded edge lies (Enh_target::reach)
    const double l2 = d.squared_length();
    const double reach = targets[col[i] / dim].reach;
    if (l2 > CGAL::square(reach)) d = d * (reach / std::sqrt(l2));
    out_p[col[i] / dim] = items.pts[i] + d;
  }
  std::vector<double>().swap(x);
  auto new_position = [&](std::size_t j) -> const Dpoint& {
    return col[j] == enh_none ? items.pts[j] : out_p[col[j] / dim];
  };
  // achieved normals
  out_n.assign(cols / dim, CGAL::NULL_VECTOR);
  progress.start_stage(n, 0.9, 0.1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!progress.step()) return Enh_solve_status::CANCELLED;
    if (col[i] == enh_none) continue;
    const Dvector expected = targets[col[i] / dim].n;
    Dvector& normal = out_n[col[i] / dim];
    normal = expected;
    neighbors.assign(normal_neighbors.begin() + std::ptrdiff_t(normal_first[col[i] / dim]),
                     normal_neighbors.begin() + std::ptrdiff_t(normal_first[col[i] / dim + 1]));
    if (neighbors.size() < 3) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    auto add = [&](const Dpoint& q) { mean += Eigen::Vector3d(q.x(), q.y(), q.z()); ++count; };
    add(new_position(i));
    for (std::size_t j : neighbors) add(new_position(j));
    mean /= double(count);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    auto acc = [&](const Dpoint& q) {
      const Eigen::Vector3d d = Eigen::Vector3d(q.x(), q.y(), q.z()) - mean;
      cov += d * d.transpose();
    };
    acc(new_position(i));
    for (std::size_t j : neighbors) acc(new_position(j));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    if (es.info() != Eigen::Success || !(es.eigenvalues()(1) > 1e-6 * es.eigenvalues()(2))) continue;
    const Eigen::Vector3d v = es.eigenvectors().col(0);
    Dvector nv(v(0), v(1), v(2));
    if (nv * expected < 0.) nv = -nv;
    const double l = std::sqrt(nv.squared_length());
    if (l > 0. && std::isfinite(l)) normal = nv / l;
  }
  return Enh_solve_status::OK;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_SYSTEM_H
