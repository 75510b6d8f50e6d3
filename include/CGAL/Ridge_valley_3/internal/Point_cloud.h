// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_POINT_CLOUD_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_POINT_CLOUD_H

#include <CGAL/Ridge_valley_3/internal/Neighbor_query.h>

#include <CGAL/Ridge_valley_3/internal/Orient_normals.h>

#include <CGAL/Eigen_svd.h>
#include <Eigen/Eigenvalues>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/for_each.h>
#include <CGAL/Iterator_range.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  The working copy of a call: the user's points in double, recentred on their bounding-box centre
  (so geo-referenced coordinates keep their precision), unit normals (given or estimated), the
  average spacing rho and the one kd-tree that every step queries.
*/
struct Point_cloud
{
  std::vector<Dpoint> points;
  std::vector<Dvector> normals;
  Dvector offset = CGAL::NULL_VECTOR;  // world = local + offset
  double spacing = 0.;
  bool normals_estimated = false;
  // estimated normals only: 1 where no surface spans the point's neighbourhood (collinear or
  // coincident neighbours), whose normal is then a placeholder and no fit may use it as its own
  std::vector<char> normal_unknown;
  std::unique_ptr<Neighbor_query> query;

  std::size_t size() const { return points.size(); }
  Dpoint to_world(const Dpoint& p) const { return p + offset; }
};

template <typename Point>
Dpoint to_double_point(const Point& p)
{
  return Dpoint(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <typename Vector>
Dvector to_double_vector(const Vector& v)
{
  return Dvector(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
}

/// copies the points, recentres them and checks them; throws std::invalid_argument on bad input
template <typename PointRange, typename PointMap>
void copy_points(const PointRange& range, PointMap point_map, Point_cloud& cloud, const char* caller)
{
  cloud.points.clear();
  using std::begin;
  using std::end;
  cloud.points.reserve(std::size_t(std::distance(begin(range), end(range))));
  for (const auto& item : range)
    cloud.points.push_back(to_double_point(get(point_map, item)));
  if (cloud.points.empty())
    throw std::invalid_argument(std::string(caller) + ": the point range is empty");
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) { lo[c] = std::numeric_limits<double>::infinity(); hi[c] = -lo[c]; }
  for (const Dpoint& p : cloud.points)
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(p[c]))
        throw std::invalid_argument(std::string(caller) + ": a point has a NaN or infinite coordinate");
      lo[c] = (std::min)(lo[c], p[c]);
      hi[c] = (std::max)(hi[c], p[c]);
    }
  cloud.offset = Dvector(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]));
  for (Dpoint& p : cloud.points)
    p = p - cloud.offset;
}

/// copies and normalises the user's normals; zero or non-finite normals are an error
template <typename PointRange, typename NormalMap>
void copy_normals(const PointRange& range, NormalMap normal_map, Point_cloud& cloud, const char* caller)
{
  cloud.normals.clear();
  cloud.normals.reserve(cloud.points.size());
  for (const auto& item : range) {
    const Dvector n = to_double_vector(get(normal_map, item));
    const double l = std::sqrt(n.squared_length());
    if (!(l > 0.) || !std::isfinite(l))
      throw std::invalid_argument(std::string(caller) + ": a normal is zero, NaN or infinite");
    cloud.normals.push_back(n / l);
  }
}

/*
  The mean of the points' spacings (each the mean distance to its nearest neighbours), leaving out
  those beyond max_spacing_over_median times their median: stray points. A plain mean lets one point
  10^4 away from a cloud of 12k points 6 units wide raise rho from 0.063 to 0.86 (its own spacing
  is 10^4); on the package's test and benchmark clouds no point is left out (the largest spacing,
  at an open corner or a density step, is a few medians).
*/
constexpr double max_spacing_over_median = 10.;

inline double trimmed_mean_spacing(std::vector<double> spacings)
{
  if (spacings.empty()) return 0.;
  std::vector<double> sorted(spacings);
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double bound = max_spacing_over_median * sorted[sorted.size() / 2];
  double total = 0.;
  std::size_t count = 0;
  for (double d : spacings)
    if (!(d > bound)) { total += d; ++count; }
  return count > 0 ? total / double(count) : 0.;
}

/// Builds the shared kd-tree and the average spacing rho: the mean distance to the 6 nearest other
/// points (CGAL::compute_average_spacing() divides the same sum by k + 1), stray points left out
/// (trimmed_mean_spacing()), over the distinct
/// positions: 10^5 copies of a scanner's (0,0,0) would otherwise drive rho, and every radius, to zero.
/// From 2 spacing_sample_size distinct positions on, the mean is taken over spacing_sample_size of
/// them, a systematic sample of the input order (at 10^6 points, all of them took 0.5 s, as long as
/// the kd-tree; the sample's mean was within 0.1 % of the full one on the benchmark surfaces).
constexpr std::size_t spacing_sample_size = std::size_t(1) << 17;

template <typename ConcurrencyTag>
void build_search_structure(Point_cloud& cloud, double user_spacing)
{
  cloud.query.reset(new Neighbor_query(cloud.points, Coincident_points::ONCE, is_parallel<ConcurrencyTag>()));
  // grid cells of the default neighbourhood radius 3 rho (the radius of the fits)
  if (user_spacing > 0.) { cloud.spacing = user_spacing; cloud.query->build_grid(3. * cloud.spacing); return; }
  const std::vector<Dpoint>& distinct = cloud.query->distinct_points();
  const std::size_t k = (std::min<std::size_t>)(6, distinct.size() - 1);
  // the sample: all positions, or 8192 runs of 16 consecutive ones spread evenly over the input
  // (runs, not single points: consecutive queries stay close in memory, scattered single queries
  // took as long as all of them; and a periodic input order, such as interleaved scan lines, cannot alias)
  const bool sampled = distinct.size() >= 2 * spacing_sample_size;
  const std::size_t m = sampled ? spacing_sample_size : distinct.size();
  const std::size_t run = 16, runs = spacing_sample_size / run;
  auto sample = [&](std::size_t s) -> std::size_t {
    return sampled ? (s / run) * distinct.size() / runs + s % run : s;
  };
  std::vector<double> mean_distance(m, 0.);
  if (k > 0) {
    CGAL::for_each<ConcurrencyTag>(
      CGAL::make_counting_range<std::size_t>(0, m), [&](std::size_t s) -> bool {
        thread_local std::vector<std::size_t> nn;  // reused: no allocation per point
        const Dpoint& q = distinct[sample(s)];
        cloud.query->k_nearest(q, k + 1, nn);
        double sum = 0.;
        for (std::size_t j : nn) sum += std::sqrt(CGAL::squared_distance(q, cloud.points[j]));
        mean_distance[s] = sum / double(k);  // the query point itself adds 0
        return true;
      });
  }
  cloud.spacing = trimmed_mean_spacing(mean_distance);
  cloud.query->build_grid(3. * cloud.spacing);
}

/// `false` when the points are too few, coincide or are collinear: no surface (and no jet) through them
inline bool spans_a_surface(const std::vector<Dpoint>& pts, double min_ratio = 1e-12)
{
  if (pts.size() < 6) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Dpoint& p : pts) mean += Eigen::Vector3d(p.x(), p.y(), p.z());
  mean /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Dpoint& p : pts) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - mean;
    cov += d * d.transpose();
  }
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov, Eigen::EigenvaluesOnly).eigenvalues();
  return std::isfinite(ev(2)) && ev(2) > 0. && ev(1) > min_ratio * ev(2);  // two directions of extent
}

/*
  Normals for a cloud that has none: a degree-2 jet (CGAL::Monge_via_jet_fitting) fitted within
  `normal_radius` (at least 18 points), then oriented by propagation along a minimum spanning tree
  of the 18-nearest-neighbour graph weighted by 1 - |n_i . n_j| (Hoppe et al., as
  CGAL::mst_orient_normals), seeded at the highest point with its normal turned to +z, per
  connected component.
*/
/*
  A neighbourhood spans a surface for normal estimation when its second extent (eigenvalue of its
  covariance) is at least min_surface_spread of the first: a scan line crossing a fillet of radius
  R over a length of 0.8 R gives about 0.02, a disc 1, a half disc at a border 0.5.
*/
constexpr double min_surface_spread = 0.05;
constexpr std::size_t max_normal_neighbors = 576;

template <typename ConcurrencyTag>
void estimate_normals(Point_cloud& cloud, double normal_radius)
{
  typedef CGAL::Monge_via_jet_fitting<Dk, Dk, CGAL::Eigen_svd> Monge;
  const std::size_t n = cloud.size();
  cloud.normals.assign(n, Dvector(0., 0., 1.));
  cloud.normal_unknown.assign(n, 1);
  if (n < 6) { cloud.normals_estimated = true; return; }
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    thread_local std::vector<std::size_t> idx;  // reused: no allocation per point
    thread_local std::vector<Dpoint> local;
    cloud.query->neighborhood(cloud.points[i], normal_radius, 18, idx);
    // Monge_via_jet_fitting expresses the jet at the first point of its range: the query first
    // relative to the query point: the jet's moments of raw coordinates lose the digits of a
    // neighbourhood far from the origin (a stray point 10^6 diagonals away moves the bounding box's
    // centre, the origin, millions of units from the cloud)
    auto gather = [&]() {
      local.assign(1, CGAL::ORIGIN);
      for (std::size_t j : idx)
        if (j != i) local.push_back(CGAL::ORIGIN + (cloud.points[j] - cloud.points[i]));
    };
    gather();
    // along one scan line the neighbours lie on a curve, whose jet is no surface's: the nearest
    // points, doubled, until they reach across (min_surface_spread)
    for (std::size_t k = 2 * (std::max)(idx.size(), std::size_t(18)); !spans_a_surface(local, min_surface_spread) &&
                                                                        k <= max_normal_neighbors; k *= 2) {
      cloud.query->k_nearest(cloud.points[i], k, idx);
      gather();
    }
    if (!spans_a_surface(local)) return true;  // keep the default: Eigen's SVD breaks on such input
    Monge monge;
    const Dvector nrm = monge(local.begin(), local.end(), 3, 2).normal_direction();
    const double l = std::sqrt(nrm.squared_length());
    if (l > 0. && std::isfinite(l)) { cloud.normals[i] = nrm / l; cloud.normal_unknown[i] = 0; }
    return true;
  });
  orient_normals_by_mst(cloud, 18);
  cloud.normals_estimated = true;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_POINT_CLOUD_H
