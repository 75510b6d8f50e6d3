// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_STRAY_POINTS_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_STRAY_POINTS_H

// Stray points (scanner outliers): points that lie on no surface of the cloud. Every function that
// reads a cloud leaves them out of all neighbourhoods, so that no fit, plane sample or target
// rests on them, and reports nothing for them.

#include <CGAL/Ridge_valley_3/internal/Curvature/Height_quadric.h>
#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>

#include <CGAL/for_each.h>
#include <CGAL/Iterator_range.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  A point is stray when
    (a) it lies off the layer its stray_neighbors nearest other points span: farther from the
        height quadric fitted to them (quadric_residuals()) than stray_off_layer times its own
        spacing (at least its distance to the surface: an outlier farther than about 0.6 of the
        surface's spacing) and than stray_off_thickness times the layer's thickness (the RMS distance of the
        neighbours to the quadric: their noise). The thickness term keeps the points of noisy,
        creased or doubly scanned surfaces, whose own distance to the layer is of the order of its
        thickness; the spacing term the points of clean surfaces, whose layer has no thickness; or
    (b) its neighbours form no layer (the smallest extent of their covariance above
        stray_no_layer of the middle one: points in a volume) and its own spacing exceeds
        stray_sparse times the cloud's median: outliers scattered through a volume, whose nearest
        points are other outliers. A sparse part of a surface forms a layer and stays.
  The spacing of a point is the mean distance to its 6 nearest other positions, as for rho.
  Measured on the quality benchmark's rounded box (20 000 area-uniform points, rho_even =
  sqrt(area / N)) with 1 % / 5 % of uniform outliers in its bounding box: 99.5 % of the outliers found
  beyond 4 rho_even, 100 % / 85-92 % of those 1-4 rho_even from the surface, 30-42 % of those nearer
  (which act as noise); no point of the surface. On the test and benchmark surfaces without outliers
  (grids, random samples, scan lines, fandisk blurred, clean and with 0.2 rho of noise) it finds none.
*/
constexpr std::size_t stray_neighbors = 24;  // 16 took a few noisy points (a 6-coefficient quadric fits 16 too closely)
// the neighbours: those within stray_radius rho (served by the cloud's grid of cells grid_cell rho:
// five times faster than the 24 nearest from the kd-tree at 10^6 points), at least stray_neighbors
constexpr double stray_radius = 3.5;  // about 38 points on random samples: the 24 nearest are among them
constexpr double grid_cell = 3.;  // the cell of the cloud's grid (build_search_structure()), in rho
constexpr double stray_off_layer = 0.5;
// scan lines (Point_cloud::surround_radius > 0): the 6 nearest points lie along the point's own line,
// their spacing a fraction of the gap between lines and of the noise of a scan (0.2 rho_even of noise
// is 0.5 rho on the scan-line box at 2.5 rho_even between lines, where 1 rho took noisy points)
constexpr double stray_off_layer_anisotropic = 1.5;
constexpr double stray_off_thickness = 8.;
constexpr double stray_no_layer = 0.25;
constexpr double stray_min_spread = 0.05;  // (a) needs neighbours that span a surface: not along one scan line
constexpr double stray_sparse = 4.;

/*
  The layer of (a): a height quadric over the plane of the neighbours `local` of `p` (their centroid
  `mean` and principal axes `axes`, the normal first), fitted to them by least squares. `off`: the
  distance of `p` from it along the normal; `thickness`: the RMS distance of the neighbours. A
  quadric, not the plane: on curved parts (fillets a few rho wide) the plane's residuals are the
  curvature's, and they hid outliers 3 rho away. Returns false when the fit is ill-conditioned
  (Height_quadric.h).
*/
inline bool quadric_residuals(const std::vector<Dpoint>& local, const Dpoint& p, const Eigen::Vector3d& mean,
                              const Eigen::Matrix3d& axes, double& off, double& thickness)
{
  double scale = 0.;  // the coordinates in units of the neighbourhood's extent: a well-conditioned system
  auto local_frame = [&](const Dpoint& q) {
    return Eigen::Vector3d(axes.transpose() * (Eigen::Vector3d(q.x(), q.y(), q.z()) - mean));
  };
  // the height l(0) along the normal over the tangent coordinates (l(1), l(2))
  auto height_off_quadric = [](const Eigen::Matrix<double, 6, 1>& c, const Eigen::Vector3d& l) {
    return l(0) - height_quadric_value(c, l(1), l(2));
  };
  for (const Dpoint& q : local) scale = (std::max)(scale, local_frame(q).norm());
  if (!(scale > 0.) || local.size() < 9) return false;
  // normal equations (6 x 6): a few times faster than a QR of the neighbours' rows, and as exact
  // in these scaled coordinates
  Height_quadric_system<1> system;
  for (const Dpoint& q : local) {
    const Eigen::Vector3d l = local_frame(q) / scale;
    system.add(l(1), l(2), l(0));
  }
  Eigen::Matrix<double, 6, 1> c;
  if (!system.solve(c)) return false;
  double sum = 0.;
  for (const Dpoint& q : local) {
    const double e = height_off_quadric(c, local_frame(q) / scale);
    sum += e * e;
  }
  thickness = scale * std::sqrt(sum / double(local.size()));
  off = scale * std::abs(height_off_quadric(c, local_frame(p) / scale));
  return std::isfinite(off) && std::isfinite(thickness);
}

/*
  One pass of the rule above over the positions that `query` serves: flags, one per distinct
  position of `query`; `median`: the cloud's median spacing (Point_cloud::median_spacing), for (b).
*/
template <typename ConcurrencyTag>
std::vector<char> stray_pass(const Neighbor_query& query, double off_layer_factor, double median, double radius)
{
  const std::vector<Dpoint>& distinct = query.distinct_points();
  std::vector<char> flag(distinct.size(), 0);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, distinct.size()), [&](std::size_t g) -> bool {
    thread_local std::vector<std::size_t> nn;
    thread_local std::vector<std::pair<double, std::size_t> > near;
    thread_local std::vector<Dpoint> local;
    const Dpoint& p = distinct[g];
    // the stray_neighbors nearest, taken from the points within `radius` (the grid's fast query)
    query.neighborhood(p, radius, stray_neighbors + 1, nn);
    near.clear();
    for (std::size_t j : nn)
      if (query.point(j) != p) near.emplace_back(CGAL::squared_distance(p, query.point(j)), j);
    if (near.size() > stray_neighbors) {
      std::nth_element(near.begin(), near.begin() + std::ptrdiff_t(stray_neighbors - 1), near.end());
      near.resize(stray_neighbors);
    }
    if (near.size() < 6) return true;
    std::nth_element(near.begin(), near.begin() + 5, near.end());
    double spacing = 0.;  // the point's own: the mean distance to its 6 nearest
    for (std::size_t k = 0; k < 6; ++k) spacing += std::sqrt(near[k].first) / 6.;
    local.clear();
    for (const auto& d : near) local.push_back(query.point(d.second));
    Eigen::Vector3d mean;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig = principal_axes(local, &mean);
    if (eig.info() != Eigen::Success) return true;
    const Eigen::Vector3d ev = eig.eigenvalues().cwiseMax(0.);
    bool off_layer = false;
    // the quadric only where the plane leaves room for it: at most half of the threshold off the
    // plane, a point is no farther off the quadric unless the curvature of its neighbourhood exactly
    // hides its offset (most points of a surface end here, the pass twice as fast)
    const double off_plane = std::abs(eig.eigenvectors().col(0).dot(Eigen::Vector3d(p.x(), p.y(), p.z()) - mean));
    if (ev(1) > stray_min_spread * ev(2) && off_plane > 0.5 * off_layer_factor * spacing) {
      double off = 0., thickness = 0.;
      if (quadric_residuals(local, p, mean, eig.eigenvectors(), off, thickness))
        off_layer = off > off_layer_factor * spacing && off > stray_off_thickness * thickness;
    }
    const bool in_volume = ev(0) > stray_no_layer * ev(1) && spacing > stray_sparse * median;
    flag[g] = off_layer || in_volume;
    return true;
  });
  return flag;
}

/*
  Flags the stray points of `cloud` (see above) with 1 in the returned vector, one flag per point;
  empty when there are none, or when more than half of the points would be. The cloud's search
  structure, spacing, median spacing and anisotropy must be known (build_search_structure(),
  measure_anisotropy()); copies of one position share the verdict. Outliers close to one another
  hide each other (their neighbourhoods are thicker layers): the rule is applied again to the points
  left, without the stray ones, up to stray_passes times (5 % of uniform outliers in the rounded
  box's bounding box: 74 % of those 1-4 rho_even from the surface found in one pass, 89 % in three).
*/
constexpr int stray_passes = 3;

template <typename ConcurrencyTag>
std::vector<char> find_stray_points(const Point_cloud& cloud)
{
  const std::vector<Dpoint>& points = cloud.points;
  const Neighbor_query& query = *cloud.query;
  const double radius = stray_radius * cloud.spacing, median = cloud.median_spacing;
  const double off_layer_factor = cloud.surround_radius > 0. ? stray_off_layer_anisotropic : stray_off_layer;
  if (query.distinct_points().size() <= stray_neighbors) return std::vector<char>();
  std::vector<char> stray(points.size(), 0);
  std::size_t count = 0;
  std::unique_ptr<Neighbor_query> without;  // the query without the stray points found so far
  for (int pass = 0; pass < stray_passes; ++pass) {
    const Neighbor_query& q = pass == 0 ? query : *without;
    const std::vector<char> flag = stray_pass<ConcurrencyTag>(q, off_layer_factor, median, radius);
    std::size_t found = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!stray[i] && flag[q.position_of(i)]) { stray[i] = 1; ++found; }
    count += found;
    if (found == 0 || 2 * count > points.size()) break;
    without.reset();  // one query at a time
    without.reset(new Neighbor_query(points, Coincident_points::ONCE, is_parallel<ConcurrencyTag>(), &stray));
    without->build_grid(grid_cell * cloud.spacing);
  }
  // outliers are a minority: a cloud that is mostly "stray" is no scanned surface, all of it is data
  if (count == 0 || 2 * count > points.size()) stray.clear();
  return stray;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_STRAY_POINTS_H
