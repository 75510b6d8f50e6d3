// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_INPUT_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_INPUT_H

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/internal/Input/Density_levels.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_curvature.h>
#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>
#include <CGAL/Ridge_valley_3/internal/Input/Stray_points.h>
#include <CGAL/Ridge_valley_3/internal/Input/Traits_check.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Kernel_traits.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

inline void check_length_parameter(double value, const char* name, const char* caller)
{
  if (!std::isfinite(value) || value < 0.)
    throw std::invalid_argument(std::string(caller) + ": `" + name +
                                "` must be a finite length >= 0 (0 selects the default)");
}

/// `false` for a map that knows it is empty, as the normal map that `CGAL::Point_set_3::parameters()`
/// passes for a point set without normals
template <typename Map>
bool map_is_valid(const Map& map)
{
  if constexpr (std::is_constructible<bool, Map>::value)
    return static_cast<bool>(map);
  else
    return true;
}

/// Everything a call derives from its input and named parameters before the per-point work.
struct Prepared_input
{
  Point_cloud cloud;
  Mls_settings mls;
  double normal_radius = 0.;
  // the normal fit's radius per density level (empty: normal_radius everywhere; Point_cloud.h's
  // normal_fit_radius())
  std::vector<double> normal_radius_of_level;
  // the lengths the user gave (0: not given)
  double user_spacing = 0., user_radius = 0., user_width = 0.;
  Density_levels density;  // asked for by the detection only (empty levels: none, or a uniform cloud)
  // stray points (internal/Input/Stray_points.h) are not in the cloud: cloud point k is input point
  // input_index[k], input point i is cloud point cloud_index[i] (no_cloud_point for a stray one);
  // both empty when the cloud holds every input point
  std::vector<std::size_t> input_index, cloud_index;
  static constexpr std::size_t no_cloud_point = std::size_t(-1);

  std::size_t input_of(std::size_t k) const { return input_index.empty() ? k : input_index[k]; }
  std::size_t input_size() const { return cloud_index.empty() ? cloud.size() : cloud_index.size(); }
  std::size_t cloud_of(std::size_t i) const { return cloud_index.empty() ? i : cloud_index[i]; }
};

/// `values[index[0]], values[index[1]], ...` in place of `values`
template <typename T>
void keep_only(const std::vector<std::size_t>& index, std::vector<T>& values)
{
  std::vector<T> kept;
  kept.reserve(index.size());
  for (std::size_t i : index) kept.push_back(values[i]);
  values.swap(kept);
}

/// leaves the points flagged in `stray` out of `in.cloud`'s points
inline void leave_out_stray_points(const std::vector<char>& stray, Prepared_input& in)
{
  in.input_index.clear();
  in.cloud_index.assign(stray.size(), Prepared_input::no_cloud_point);
  for (std::size_t i = 0; i < stray.size(); ++i)
    if (!stray[i]) {
      in.cloud_index[i] = in.input_index.size();
      in.input_index.push_back(i);
    }
  keep_only(in.input_index, in.cloud.points);
}

/// the MLS lengths from rho where the user gave none: r = 3 rho, h = r / 3; the grid of the radius
/// queries for r
inline void set_default_lengths(Prepared_input& in)
{
  const double rho = in.cloud.spacing > 0. ? in.cloud.spacing : 1.;  // all points identical: any unit
  in.mls.radius = in.user_radius > 0. ? in.user_radius : 3. * rho;
  in.mls.width = in.user_width > 0. ? in.user_width : in.mls.radius / 3.;
  // the grid is built for 3 rho (build_search_structure()); a radius given far from it gets its own
  if (in.user_radius > 0. && std::abs(in.user_radius - 3. * rho) > 0.5 * rho) in.cloud.query->use_grid(in.user_radius);
}

/// a fingerprint of the values of `map` over `range` (their coordinates in double): a call with a
/// prepared cloud checks that it gets the points (and normals) that the cloud was prepared from
template <typename PointRange, typename Map>
std::uint64_t fingerprint(const PointRange& range, Map map)
{
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, a 64-bit word (a coordinate's bit pattern) per step
  for (const auto& item : range) {
    const auto& v = get(map, item);
    const double c[3] = {CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())};
    for (double x : c) {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
  }
  return h;
}

/// What prepare_cloud() (Prepared_cloud.h) computes once for the calls that share it: the part of
/// prepare_input() that depends on the points, their normals and `average_spacing` only.
struct Shared_input
{
  Prepared_input in;  // the cloud, its kd-tree, rho and the stray points; the given normals
  bool given_normals = false;
  double user_spacing = 0.;
  std::uint64_t point_print = 0, normal_print = 0;

  /// the normals that the last call estimated (no normals given), with what they depend on: a later
  /// call that asks for the same radii takes them instead of estimating them again
  struct Estimated_normals
  {
    bool valid = false;
    double radius = 0.;
    std::vector<unsigned char> levels;
    std::vector<double> radius_of_level;
    std::vector<Dvector> normals;
    std::vector<char> unknown;
  };
  mutable Estimated_normals estimated;
};

/// the normals of `in.cloud` estimated with these radii (estimate_normals()), taken from `shared`
/// (null: no prepared cloud) when an earlier call estimated them with the same
template <typename ConcurrencyTag>
void estimate_or_reuse_normals(Prepared_input& in, double radius, const std::vector<double>& radius_of_level,
                               const Shared_input* shared)
{
  if (shared == nullptr) {
    estimate_normals<ConcurrencyTag>(in.cloud, radius, in.density.level, radius_of_level);
    return;
  }
  Shared_input::Estimated_normals& e = shared->estimated;
  if (!(e.valid && e.radius == radius && e.levels == in.density.level && e.radius_of_level == radius_of_level)) {
    estimate_normals<ConcurrencyTag>(in.cloud, radius, in.density.level, radius_of_level);
    e.valid = true;
    e.radius = radius;
    e.levels = in.density.level;
    e.radius_of_level = radius_of_level;
    e.normals = in.cloud.normals;
    e.unknown = in.cloud.normal_unknown;
    return;
  }
  in.cloud.normals = e.normals;
  in.cloud.normal_unknown = e.unknown;
  in.cloud.normals_estimated = true;
}

/// `average_spacing` of `np` (0: not given), checked
template <typename FT, typename NamedParameters>
double user_spacing_of(const NamedParameters& np, const char* caller)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const double spacing = CGAL::to_double(
    FT(choose_parameter(get_parameter(np, Ridge_valley_3::internal_np::average_spacing), FT(0))));
  check_length_parameter(spacing, "average_spacing", caller);
  return spacing;
}

/*
  The part of the preparation that every call does alike: the points copied and recentred, the
  kd-tree and rho, the stray points left out (rho and the kd-tree then without them), the given
  normals copied if `read_normals` (`given_normals`: whether it did, from a valid normal map of `np`).
*/
template <typename ConcurrencyTag, typename PointRange, typename NamedParameters>
void prepare_points(const PointRange& points, const NamedParameters& np, double user_spacing, const char* caller,
                    Prepared_input& in, bool& given_normals, bool read_normals = true)
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  copy_points(points, NP_helper::get_const_point_map(points, np), in.cloud, caller);
  build_search_structure<ConcurrencyTag>(in.cloud, user_spacing);
  measure_anisotropy<ConcurrencyTag>(in.cloud);
  const std::vector<char> stray = find_stray_points<ConcurrencyTag>(in.cloud);
  if (!stray.empty()) {
    leave_out_stray_points(stray, in);
    build_search_structure<ConcurrencyTag>(in.cloud, user_spacing);
    measure_anisotropy<ConcurrencyTag>(in.cloud);
  }
  given_normals = false;
  if constexpr (NP_helper::has_normal_map()) {
    if (!read_normals) return;
    const typename NP_helper::Normal_map normal_map = NP_helper::get_normal_map(points, np);
    given_normals = map_is_valid(normal_map);
    if (given_normals) {
      copy_normals(points, normal_map, in.cloud, caller);
      if (!in.input_index.empty()) keep_only(in.input_index, in.cloud.normals);
    }
  }
}

/// whether `np` has a valid normal map for `points`, and the fingerprint of its normals
template <typename PointRange, typename NamedParameters>
bool given_normal_print(const PointRange& points, const NamedParameters& np, std::uint64_t& print)
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  if constexpr (NP_helper::has_normal_map()) {
    const typename NP_helper::Normal_map normal_map = NP_helper::get_normal_map(points, np);
    if (!map_is_valid(normal_map)) return false;
    print = fingerprint(points, normal_map);
    return true;
  }
  return false;
}

/// throws std::invalid_argument unless `points` (and, if `check_normals`, the normals of `np`) and
/// `user_spacing` are those that `shared` was prepared from
template <typename PointRange, typename NamedParameters>
void check_shared_input(const Shared_input& shared, const PointRange& points, const NamedParameters& np,
                        double user_spacing, bool check_normals, const char* caller)
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  auto reject = [caller](const char* why) {
    throw std::invalid_argument(std::string(caller) + ": the prepared cloud (named parameter `prepared_cloud`) " + why);
  };
  using std::begin;
  using std::end;
  if (shared.in.input_size() == 0) reject("is empty (default-constructed)");
  if (std::size_t(std::distance(begin(points), end(points))) != shared.in.input_size() ||
      fingerprint(points, NP_helper::get_const_point_map(points, np)) != shared.point_print)
    reject("was prepared from other points");
  if (user_spacing != shared.user_spacing) reject("was prepared with another `average_spacing`");
  if (!check_normals) return;
  std::uint64_t print = 0;
  const bool given = given_normal_print(points, np, print);
  if (given != shared.given_normals) reject(given ? "was prepared without normals" : "was prepared with normals");
  if (given && print != shared.normal_print) reject("was prepared from other normals");
}

/*
  The stray points of `points` (one flag per point; empty: none) and rho of the others, from the
  prepared cloud of `np` if it has one (checked against the points, not the normals), computed as
  prepare_points() does otherwise: what the enhancement needs of the input preparation.
*/
template <typename ConcurrencyTag, typename PointRange, typename NamedParameters>
void stray_points_and_spacing(const PointRange& points, const NamedParameters& np, double user_spacing,
                              const char* caller, std::vector<char>& stray, double& spacing)
{
  Prepared_input own;
  const Prepared_input* in = &own;
  if constexpr (!parameters::is_default_parameter<NamedParameters, Ridge_valley_3::internal_np::prepared_cloud_t>::value) {
    const Shared_input& shared = parameters::get_parameter(np, Ridge_valley_3::internal_np::prepared_cloud).shared_input();
    check_shared_input(shared, points, np, user_spacing, false, caller);
    in = &shared.in;
  } else {
    bool given_normals = false;
    prepare_points<ConcurrencyTag>(points, np, user_spacing, caller, own, given_normals, false);
  }
  spacing = in->cloud.spacing;
  stray.clear();
  if (in->cloud_index.empty()) return;
  stray.resize(in->cloud_index.size());
  for (std::size_t i = 0; i < stray.size(); ++i) stray[i] = in->cloud_index[i] == Prepared_input::no_cloud_point;
}

/*
  Reads the points (and normals if a normal map is given), builds the shared kd-tree and resolves
  the data-dependent defaults: rho = average spacing, r = 3 rho, h = r / 3 (a Gaussian cut at 2h biases curvature by ~20 %, at 3h by ~1 %), normal radius = r.
  Stray points (internal/Input/Stray_points.h) are left out of the cloud, and rho is measured without them.
  With a prepared cloud in `np` (named parameter `prepared_cloud`), the points, rho, the kd-tree and the
  stray points are its own, after a check that it was prepared from these points and normals.
  With `max_density_level` > 0 (the detection) the points' density levels are measured
  (internal/Input/Density_levels.h); where some point is above level 0, rho is the level-0 points' spacing
  (unless given) and an estimated normal takes the default radius times its region's spacing over rho.
  Normals absent from the input are estimated and oriented; given normals that jump (the face normals
  of a mesh's samples) are replaced by jet normals near the jumps (smooth_normal_jumps()). Throws std::invalid_argument on
  an empty range, non-finite coordinates, bad normals or negative/non-finite lengths.
*/
template <typename ConcurrencyTag, typename PointRange, typename NamedParameters>
void prepare_input(const PointRange& points, const NamedParameters& np, const char* caller,
                   Prepared_input& in, unsigned int max_density_level = 0)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Const_point_map PointMap;
  typedef typename NP_helper::Geom_traits Geom_traits;
  typedef typename Geom_traits::FT FT;
  static_assert(std::is_same<typename boost::property_traits<PointMap>::value_type,
                             typename Geom_traits::Point_3>::value,
                "Ridge_valley_3: requires 3D points (the point map's value type must be Geom_traits::Point_3)");

  const double user_spacing = user_spacing_of<FT>(np, caller);
  const double user_radius =
    CGAL::to_double(FT(choose_parameter(get_parameter(np, CGAL::internal_np::neighbor_radius), FT(0))));
  const double user_width = CGAL::to_double(
    FT(choose_parameter(get_parameter(np, Ridge_valley_3::internal_np::gaussian_width), FT(0))));
  const double user_normal_radius = CGAL::to_double(
    FT(choose_parameter(get_parameter(np, Ridge_valley_3::internal_np::normal_radius), FT(0))));
  check_length_parameter(user_radius, "neighbor_radius", caller);
  check_length_parameter(user_width, "gaussian_width", caller);
  check_length_parameter(user_normal_radius, "normal_radius", caller);

  bool has_normals = false;
  const Shared_input* shared = nullptr;
  if constexpr (!parameters::is_default_parameter<NamedParameters, Ridge_valley_3::internal_np::prepared_cloud_t>::value) {
    shared = &get_parameter(np, Ridge_valley_3::internal_np::prepared_cloud).shared_input();
    check_shared_input(*shared, points, np, user_spacing, true, caller);
    in = shared->in;  // shares the kd-tree
    in.cloud.query->use_grid(3. * in.cloud.spacing);  // the grid of build_search_structure()
    has_normals = shared->given_normals;
  } else {
    prepare_points<ConcurrencyTag>(points, np, user_spacing, caller, in, has_normals);
  }
  in.user_spacing = user_spacing;
  in.user_radius = user_radius;
  in.user_width = user_width;
  in.mls.estimator = choose_parameter(get_parameter(np, Ridge_valley_3::internal_np::curvature_estimator),
                                      Curvature_estimator::SLOPE_FIT);

  if (max_density_level > 0) {
    in.density = density_levels<ConcurrencyTag>(in.cloud, max_density_level);
    if (!in.density.level.empty() && user_spacing == 0.) {
      in.cloud.spacing = in.density.spacing[0];
      in.cloud.query->use_grid(3. * in.cloud.spacing);
    }
  }
  set_default_lengths(in);
  in.normal_radius = user_normal_radius > 0. ? user_normal_radius : in.mls.radius;
  std::vector<double>& radius_of_level = in.normal_radius_of_level;
  if (!in.density.level.empty() && user_normal_radius == 0.)
    for (double sp : in.density.spacing) radius_of_level.push_back(sp > 0. ? in.normal_radius * sp / in.cloud.spacing : 0.);
  if (!has_normals) estimate_or_reuse_normals<ConcurrencyTag>(in, in.normal_radius, radius_of_level, shared);
  else smooth_normal_jumps<ConcurrencyTag>(in.cloud, in.normal_radius, in.density.level, radius_of_level);
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_INPUT_H
