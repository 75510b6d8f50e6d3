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
  // the lengths the user gave (0: not given)
  double user_spacing = 0., user_radius = 0., user_width = 0.;
  Density_levels density;  // asked for by the detection only (empty levels: none, or a uniform cloud)
  // stray points (internal/Input/Stray_points.h) are not in the cloud: cloud point k is input point
  // input_index[k], input point i is cloud point cloud_index[i] (no_cloud_point for a stray one);
  // both empty when the cloud holds every input point
  std::vector<std::size_t> input_index, cloud_index;
  static constexpr std::size_t no_cloud_point = std::size_t(-1);

  std::size_t input_of(std::size_t k) const { return input_index.empty() ? k : input_index[k]; }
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
  if (in.user_radius > 0. && std::abs(in.user_radius - 3. * rho) > 0.5 * rho) in.cloud.query->build_grid(in.user_radius);
}

/*
  Reads the points (and normals if a normal map is given), builds the shared kd-tree and resolves
  the data-dependent defaults: rho = average spacing, r = 3 rho, h = r / 3 (a Gaussian cut at 2h biases curvature by ~20 %, at 3h by ~1 %), normal radius = r.
  Stray points (internal/Input/Stray_points.h) are left out of the cloud, and rho is measured without them.
  With `max_density_level` > 0 (the detection) the points' density levels are measured
  (internal/Input/Density_levels.h); where some point is above level 0, rho is the level-0 points' spacing
  (unless given) and an estimated normal takes the default radius times its region's spacing over rho.
  Normals absent from the input are estimated and oriented. Throws std::invalid_argument on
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

  const PointMap point_map = NP_helper::get_const_point_map(points, np);
  const double user_spacing = CGAL::to_double(
    FT(choose_parameter(get_parameter(np, Ridge_valley_3::internal_np::average_spacing), FT(0))));
  const double user_radius =
    CGAL::to_double(FT(choose_parameter(get_parameter(np, CGAL::internal_np::neighbor_radius), FT(0))));
  const double user_width = CGAL::to_double(
    FT(choose_parameter(get_parameter(np, Ridge_valley_3::internal_np::gaussian_width), FT(0))));
  const double user_normal_radius = CGAL::to_double(
    FT(choose_parameter(get_parameter(np, Ridge_valley_3::internal_np::normal_radius), FT(0))));
  check_length_parameter(user_spacing, "average_spacing", caller);
  check_length_parameter(user_radius, "neighbor_radius", caller);
  check_length_parameter(user_width, "gaussian_width", caller);
  check_length_parameter(user_normal_radius, "normal_radius", caller);
  in.user_spacing = user_spacing;
  in.user_radius = user_radius;
  in.user_width = user_width;

  in.mls.estimator = choose_parameter(get_parameter(np, Ridge_valley_3::internal_np::curvature_estimator),
                                      Curvature_estimator::SLOPE_FIT);

  copy_points(points, point_map, in.cloud, caller);
  build_search_structure<ConcurrencyTag>(in.cloud, user_spacing);
  measure_anisotropy<ConcurrencyTag>(in.cloud);
  const std::vector<char> stray = find_stray_points<ConcurrencyTag>(in.cloud);
  if (!stray.empty()) {
    leave_out_stray_points(stray, in);
    build_search_structure<ConcurrencyTag>(in.cloud, user_spacing);
    measure_anisotropy<ConcurrencyTag>(in.cloud);
  }
  if (max_density_level > 0) {
    in.density = density_levels<ConcurrencyTag>(in.cloud, max_density_level);
    if (!in.density.level.empty() && user_spacing == 0.) {
      in.cloud.spacing = in.density.spacing[0];
      in.cloud.query->build_grid(3. * in.cloud.spacing);
    }
  }
  set_default_lengths(in);
  in.normal_radius = user_normal_radius > 0. ? user_normal_radius : in.mls.radius;
  std::vector<double> radius_of_level;  // empty: in.normal_radius for all
  if (!in.density.level.empty() && user_normal_radius == 0.)
    for (double sp : in.density.spacing) radius_of_level.push_back(sp > 0. ? in.normal_radius * sp / in.cloud.spacing : 0.);

  bool has_normals = false;
  if constexpr (NP_helper::has_normal_map()) {
    const typename NP_helper::Normal_map normal_map = NP_helper::get_normal_map(points, np);
    has_normals = map_is_valid(normal_map);
    if (has_normals) {
      copy_normals(points, normal_map, in.cloud, caller);
      if (!in.input_index.empty()) keep_only(in.input_index, in.cloud.normals);
    }
  }
  if (!has_normals)
    estimate_normals<ConcurrencyTag>(in.cloud, in.normal_radius, in.density.level, radius_of_level);
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_INPUT_H
