// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_POINT_CLOUD_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_POINT_CLOUD_H

#include <CGAL/Ridge_valley_3/internal/Search/Neighbor_query.h>

#include <CGAL/Ridge_valley_3/internal/Input/Orient_normals.h>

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
  average spacing rho and the one kd-tree that every step queries. Copies share the kd-tree (a
  prepared cloud's, see Prepared_cloud.h): it indexes the positions of the cloud it was built on,
  which the copies hold too.
*/
struct Point_cloud
{
  std::vector<Dpoint> points;
  std::vector<Dvector> normals;
  Dvector offset = CGAL::NULL_VECTOR;  // world = local + offset
  double spacing = 0.;
  double median_spacing = 0.;   // the median of the sampled spacings whose trimmed mean is `spacing` (the user's spacing if given)
  double surround_radius = 0.;  // > 0: an anisotropic cloud (scan lines), the least radius of its normal and noise fits
  bool normals_estimated = false;
  // estimated normals only: 1 where no surface spans the point's neighbourhood (collinear or
  // coincident neighbours), whose normal is then a placeholder and no fit may use it as its own
  std::vector<char> normal_unknown;
  // given normals: 1 where smooth_normal_jumps() replaced the normal by a jet's (empty: none replaced)
  std::vector<char> jet_normals;
  std::shared_ptr<Neighbor_query> query;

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

/// the median of non-empty `v` (reordered)
template <typename T>
T median_in_place(std::vector<T>& v)
{
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

inline double median_of(std::vector<double> values)
{
  return values.empty() ? 0. : median_in_place(values);
}

inline double trimmed_mean_spacing(const std::vector<double>& spacings)
{
  if (spacings.empty()) return 0.;
  const double bound = max_spacing_over_median * median_of(spacings);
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
  if (user_spacing > 0.) {
    cloud.spacing = cloud.median_spacing = user_spacing;
    cloud.query->build_grid(3. * cloud.spacing);
    return;
  }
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
  cloud.median_spacing = median_of(mean_distance);
  cloud.query->build_grid(3. * cloud.spacing);
}

/// the principal axes of `pts`: eigenvalues (ascending) and eigenvectors of their covariance (not
/// divided by the number of points); their centroid in `centroid` if given
inline Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal_axes(const std::vector<Dpoint>& pts,
                                                                    Eigen::Vector3d* centroid = nullptr)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Dpoint& p : pts) mean += Eigen::Vector3d(p.x(), p.y(), p.z());
  mean /= double(pts.size());
  if (centroid) *centroid = mean;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Dpoint& p : pts) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - mean;
    cov += d * d.transpose();
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov);
}

/// the second extent of `pts` over the first (eigenvalues of their covariance); 0 for fewer than 6
/// points, coincident ones or a failed decomposition
inline double surface_spread(const std::vector<Dpoint>& pts)
{
  if (pts.size() < 6) return 0.;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig = principal_axes(pts);
  const Eigen::Vector3d& ev = eig.eigenvalues();
  if (eig.info() != Eigen::Success || !std::isfinite(ev(2)) || !(ev(2) > 0.)) return 0.;
  return ev(1) / ev(2);
}

/// below this surface_spread() the points are collinear or coincide: no surface (and no jet) through them
constexpr double min_jet_spread = 1e-12;

/*
  A neighbourhood spans a surface for normal estimation when its second extent (eigenvalue of its
  covariance) is at least min_surface_spread of the first: a scan line crossing a fillet of radius
  R over a length of 0.8 R gives about 0.02, a disc 1, a half disc at a border 0.5.
*/
constexpr double min_surface_spread = 0.05;
constexpr std::size_t max_normal_neighbors = 576;

/*
  Anisotropic sampling (scan lines: points dense along parallel lines, the lines far apart). The
  spacing rho, the mean distance to the 6 nearest points, measures the spacing along the lines, and
  the local fits of the normal estimation and of the noise handling, a few rho wide, then see one
  line: a jet or a height quadric through one noisy line is no surface's (scan-line rounded box, 0.2
  rho_even of noise, planes 2.5 rho_even apart: 69 % of the estimated normals more than 20 degrees
  off, and no feature point). The coverage radius of a point is the smallest radius within which
  its neighbours surround it: the largest, over 8 sectors of 45 degrees of the plane of its nearest
  points, of the distance to its nearest neighbour in the sector. Measured as a multiple of rho
  (median over 4096 points): 1.2 on a grid, 1.4-1.9 on jittered grids, 2.5 on area-uniform random
  samples; 4.0 / 5.2 / 8.2 on the scan-line box of the quality benchmark with planes 2 / 2.5 / 3
  rho_even apart (about the gap between lines). Beyond isotropic_coverage_bound the cloud is
  anisotropic and those fits take at least surround_radius = surround_over_coverage times the median
  coverage radius, about two lines on each side (the normals more than 20 degrees off: 0.04 %).
*/
constexpr double isotropic_coverage_bound = 3.;
constexpr double surround_over_coverage = 2.;
constexpr std::size_t coverage_sample_size = 4096;

/// the coverage radius of `q` among its nearest positions (32 of them, doubled while they lie along one
/// line or leave a sector empty, up to 512); 0 where they never surround it (a border, a curve)
inline double coverage_radius(const Point_cloud& cloud, const Dpoint& q, std::vector<std::size_t>& nn,
                              std::vector<Dpoint>& local)
{
  for (std::size_t k = 32; k <= 512; k *= 2) {
    cloud.query->k_nearest(q, k + 1, nn);
    if (nn.size() < 9) return 0.;
    local.clear();
    for (std::size_t j : nn) local.push_back(cloud.points[j]);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig = principal_axes(local);
    if (eig.info() != Eigen::Success) return 0.;
    if (!(eig.eigenvalues()(1) > min_surface_spread * eig.eigenvalues()(2))) continue;  // along one line: farther
    const Eigen::Vector3d e1 = eig.eigenvectors().col(2), e2 = eig.eigenvectors().col(1);
    double nearest[8];
    std::fill(nearest, nearest + 8, std::numeric_limits<double>::infinity());
    for (std::size_t j : nn) {
      const Dvector d = cloud.points[j] - q;
      const double len = std::sqrt(d.squared_length());
      if (!(len > 0.)) continue;
      const double a = std::atan2(d.x() * e2(0) + d.y() * e2(1) + d.z() * e2(2), d.x() * e1(0) + d.y() * e1(1) + d.z() * e1(2));
      const int sector = (std::min)(7, int((a + CGAL_PI) / (2. * CGAL_PI) * 8.));
      nearest[sector] = (std::min)(nearest[sector], len);
    }
    const double radius = *std::max_element(nearest, nearest + 8);
    if (std::isfinite(radius)) return radius;
  }
  return 0.;
}

/// the median coverage radius of the cloud (over a systematic sample of coverage_sample_size of its
/// distinct positions, cloud.query built); 0 where no sampled point is surrounded
template <typename ConcurrencyTag>
double median_coverage_radius(const Point_cloud& cloud)
{
  const std::vector<Dpoint>& distinct = cloud.query->distinct_points();
  const std::size_t m = (std::min)(coverage_sample_size, distinct.size());
  std::vector<double> radius(m, 0.);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, m), [&](std::size_t s) -> bool {
    thread_local std::vector<std::size_t> nn;
    thread_local std::vector<Dpoint> local;
    radius[s] = coverage_radius(cloud, distinct[s * distinct.size() / m], nn, local);
    return true;
  });
  radius.erase(std::remove(radius.begin(), radius.end(), 0.), radius.end());
  if (radius.empty()) return 0.;
  std::nth_element(radius.begin(), radius.begin() + std::ptrdiff_t(radius.size() / 2), radius.end());
  return radius[radius.size() / 2];
}

/// sets cloud.surround_radius: 0 for an isotropic cloud, else surround_over_coverage times its median
/// coverage radius
template <typename ConcurrencyTag>
void measure_anisotropy(Point_cloud& cloud)
{
  cloud.surround_radius = 0.;
  const double median = median_coverage_radius<ConcurrencyTag>(cloud);
  if (median > 0. && cloud.spacing > 0. && median > isotropic_coverage_bound * cloud.spacing)
    cloud.surround_radius = surround_over_coverage * median;
}

/// the radius of the normal fit of point `i`: `normal_radius`, or in a sparser region (Density_levels.h)
/// the radius of a cloud sampled as its region; at least the cloud's surround_radius
inline double normal_fit_radius(const Point_cloud& cloud, std::size_t i, double normal_radius,
                                const std::vector<unsigned char>& levels, const std::vector<double>& radius_of_level)
{
  const double radius = levels.empty() || radius_of_level.empty() || !(radius_of_level[levels[i]] > 0.)
                        ? normal_radius : radius_of_level[levels[i]];
  return (std::max)(radius, cloud.surround_radius);
}

/// the unit normal of a degree-3 jet (CGAL::Monge_via_jet_fitting) fitted to the neighbours of point `i`
/// within `radius` (at least 18 of them, more until they span a surface), unoriented; false where no
/// surface spans them
inline bool jet_normal(const Point_cloud& cloud, std::size_t i, double radius, Dvector& normal)
{
  typedef CGAL::Monge_via_jet_fitting<Dk, Dk, CGAL::Eigen_svd> Monge;
  thread_local std::vector<std::size_t> idx;  // reused: no allocation per point
  thread_local std::vector<Dpoint> local;
  cloud.query->neighborhood(cloud.points[i], radius, 18, idx);
  // Monge_via_jet_fitting expresses the jet at the first point of its range: the query first, and
  // the neighbours relative to it (the jet's moments of raw coordinates lose the digits of a
  // neighbourhood far from the origin: a stray point 10^6 diagonals away moves the bounding box's
  // centre, the origin, millions of units from the cloud)
  auto gather = [&]() {
    local.assign(1, CGAL::ORIGIN);
    for (std::size_t j : idx)
      if (j != i) local.push_back(CGAL::ORIGIN + (cloud.points[j] - cloud.points[i]));
  };
  gather();
  // along one scan line the neighbours lie on a curve, whose jet is no surface's: the nearest
  // points, doubled, until they reach across (min_surface_spread)
  double spread = surface_spread(local);
  for (std::size_t k = 2 * (std::max)(idx.size(), std::size_t(18)); spread < min_surface_spread && k <= max_normal_neighbors;
       k *= 2) {
    cloud.query->k_nearest(cloud.points[i], k, idx);
    gather();
    spread = surface_spread(local);
  }
  if (!(spread > min_jet_spread)) return false;  // Eigen's SVD breaks on such input
  Monge monge;
  const Dvector nrm = monge(local.begin(), local.end(), 3, 2).normal_direction();
  const double l = std::sqrt(nrm.squared_length());
  if (!(l > 0.) || !std::isfinite(l)) return false;
  normal = nrm / l;
  return true;
}

/*
  Normals for a cloud that has none: jet_normal() within `normal_radius` or the cloud's
  surround_radius, whichever is larger, then oriented over the 18-nearest-neighbour graph: within smooth
  regions by propagation, regions against each other by the vote of all the edges between them,
  each part outward at the points where it reaches out farthest (Orient_normals.h).
*/
template <typename ConcurrencyTag>
void estimate_normals(Point_cloud& cloud, double normal_radius, const std::vector<unsigned char>& levels = {},
                      const std::vector<double>& radius_of_level = {})
{
  const std::size_t n = cloud.size();
  cloud.normals.assign(n, Dvector(0., 0., 1.));
  cloud.normal_unknown.assign(n, 1);
  if (n < 6) { cloud.normals_estimated = true; return; }
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    Dvector normal;
    if (jet_normal(cloud, i, normal_fit_radius(cloud, i, normal_radius, levels, radius_of_level), normal)) {
      cloud.normals[i] = normal;
      cloud.normal_unknown[i] = 0;
    }
    return true;
  });
  orient_normals_by_regions(cloud, 18);
  cloud.normals_estimated = true;
}

/*
  Given normals that jump: the face normals of a mesh's samples turn by the dihedral angle between two
  points on either side of a sharp edge, however close. Every fit of the package works in the tangent
  frame of a point's normal, in which the other face is a wall (a neighbour whose normal leans more
  than 78 degrees gives no slope) or a step of the slopes: with the face normals of CGAL's fandisk
  (20000 random samples) the curvature is zero along its sharp edges and the detection finds 4 % of
  them. Near such jumps the normals are replaced by jet normals, oriented as the given ones, which
  turn across the edge over the width of the jet (the sharp edge as the fits see it at this density);
  elsewhere the given normals stay. A jump: two points whose normals differ by an angle of at least
  normal_jump_angle (and by less than 180 degrees minus it: not the two sides of a thin part) and
  that lie closer than that angle over normal_jump_rate; on a smooth surface that needs a curvature
  radius below 0.86 rho (two points of a circle 150 degrees apart), a feature that the sampling does
  not resolve: a blurred 90-degree edge of sigma = rho turns by about 44 degrees per rho, and with 60
  degrees per rho the exact normals of a fillet of radius rho (test_extract_ridge_valley_lines) count
  as jumps between points 90 degrees apart on it. Replaced: the points within the normal-fit radius of
  such a pair's points (the radius of the pair's point), so that the jet normals meet the given ones where the fits stop seeing the other face;
  cloud.jet_normals flags them.
*/
constexpr double normal_jump_angle = 30.;  // degrees
constexpr double normal_jump_rate = 90.;   // degrees per rho

template <typename ConcurrencyTag>
void smooth_normal_jumps(Point_cloud& cloud, double normal_radius, const std::vector<unsigned char>& levels = {},
                         const std::vector<double>& radius_of_level = {})
{
  const std::size_t n = cloud.size();
  cloud.jet_normals.clear();
  if (n < 6 || cloud.normals.size() != n) return;
  const double degree = CGAL_PI / 180., jump_cosine = std::cos(normal_jump_angle * degree);
  const double reach = (180. - normal_jump_angle) / normal_jump_rate * cloud.spacing;
  std::vector<char> at_jump(n, 0);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    thread_local std::vector<std::size_t> near;
    cloud.query->in_radius(cloud.points[i], reach, near);
    for (std::size_t j : near) {
      const double c = cloud.normals[i] * cloud.normals[j];
      if (!(c < jump_cosine && c > -jump_cosine)) continue;
      const double distance = std::sqrt(CGAL::squared_distance(cloud.points[i], cloud.points[j]));
      if (distance * normal_jump_rate < std::acos(c) / degree * cloud.spacing) { at_jump[i] = 1; break; }
    }
    return true;
  });
  // the points whose normal fit reaches a jump: the balls of the jump points, which are few
  std::vector<char> near_jump(n, 0);
  std::vector<std::size_t> near;
  for (std::size_t j = 0; j < n; ++j) {
    if (!at_jump[j]) continue;
    cloud.query->in_radius(cloud.points[j], normal_fit_radius(cloud, j, normal_radius, levels, radius_of_level), near);
    for (std::size_t i : near) near_jump[i] = 1;
  }
  if (std::find(near_jump.begin(), near_jump.end(), char(1)) == near_jump.end()) return;
  std::vector<Dvector> smoothed(cloud.normals);
  std::vector<char> replaced(n, 0);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    Dvector normal;
    if (!near_jump[i] || !jet_normal(cloud, i, normal_fit_radius(cloud, i, normal_radius, levels, radius_of_level), normal))
      return true;
    smoothed[i] = normal * cloud.normals[i] < 0. ? -normal : normal;
    replaced[i] = 1;
    return true;
  });
  cloud.normals.swap(smoothed);
  if (std::find(replaced.begin(), replaced.end(), char(1)) != replaced.end()) cloud.jet_normals.swap(replaced);
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_POINT_CLOUD_H
