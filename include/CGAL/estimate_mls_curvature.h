// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

#ifndef CGAL_ESTIMATE_MLS_CURVATURE_H
#define CGAL_ESTIMATE_MLS_CURVATURE_H

#include <CGAL/config.h>
#include <CGAL/disable_warnings.h>

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/Feature_types.h>
#include <CGAL/Ridge_valley_3/internal/Input/Input.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_curvature.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <functional>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {

/// \cond SKIP_IN_MANUAL
namespace internal {
template <typename GeomTraits>
Mls_curvature<GeomTraits> to_user_curvature(const Point_curvature& pc)
{
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Vector_3 V;
  const Level_set_curvature& c = pc.c;
  Mls_curvature<GeomTraits> out;
  out.mean_curvature = FT(c.mean);
  out.gaussian_curvature = FT(c.gaussian);
  out.k_max = FT(c.k_max);
  out.k_min = FT(c.k_min);
  out.max_direction = V(FT(c.max_direction[0]), FT(c.max_direction[1]), FT(c.max_direction[2]));
  out.min_direction = V(FT(c.min_direction[0]), FT(c.min_direction[1]), FT(c.min_direction[2]));
  out.normal = V(FT(c.normal[0]), FT(c.normal[1]), FT(c.normal[2]));
  return out;
}
} // namespace internal
/// \endcond

} // namespace Ridge_valley_3

/**
   \ingroup PkgRidgeValley3Algorithms
   estimates the mean, Gaussian and principal curvatures and the principal directions of every
   point of `points` on a moving-least-squares surface fitted to its neighbours within the radius
   \f$ r \f$, with Gaussian weights \f$ \theta(d) = e^{-d^2/h^2} \f$, and writes them in `curvature_map`.

   By default (`Curvature_estimator::SLOPE_FIT`) the surface is a cubic height function fitted to the
   slopes that the neighbours' normals give, which irregular samples do not bias; with
   `Curvature_estimator::IMPLICIT_MLS` it is the implicit MLS surface of equation (1) of Nie et al.,
   differentiated exactly at the point, with the curvature of its equation (2) (User Manual,
   \ref RV3_curvature_what, with the measured accuracy of both). Each neighbourhood is recentred on
   the point before the fit, so large coordinate offsets cost no precision.

   Normals: if a normal map is given, its normals are used; they should be consistently oriented,
   and each neighbour's normal is flipped to agree with the query point's, so an unoriented input
   still gives correct curvature magnitudes with signs relative to each point's own normal. Without
   a normal map, normals are estimated by jet fitting within `normal_radius` and oriented region by
   region: smooth regions by propagation, then against each other by the vote of all the edges
   between them, and each part outward where it reaches out farthest from the cloud (User Manual,
   \ref RV3_curvature_normals).

   \tparam ConcurrencyTag enables sequential versus parallel algorithm. Possible values are
           `Sequential_tag`, `Parallel_tag`, and `Parallel_if_available_tag`.
   \tparam PointRange is a model of `ConstRange`. The value type of its iterator is the key type
           of the named parameter `point_map`.
   \tparam CurvatureMap is a model of `WritablePropertyMap` with the value type of `PointRange`
           as key type and `CGAL::Ridge_valley_3::Mls_curvature<geom_traits>` as value type.

   \param points input point range
   \param curvature_map output map, written for every point
   \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
          listed below; start the chain with `CGAL::Ridge_valley_3::parameters::` to mix CGAL's
          and the package's names

   \cgalNamedParamsBegin
     \cgalParamNBegin{point_map}
       \cgalParamDescription{a property map associating points to the elements of the point set `points`}
       \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type
                      of the iterator of `PointRange` and whose value type is `geom_traits::Point_3`}
       \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`}
     \cgalParamNEnd
     \cgalParamNBegin{normal_map}
       \cgalParamDescription{a property map associating normals to the elements of the point set `points`}
       \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type
                      of the iterator of `PointRange` and whose value type is `geom_traits::Vector_3`}
       \cgalParamDefault{none: normals are estimated and oriented}
       \cgalParamExtra{normals need not be unit length but must not be zero}
     \cgalParamNEnd
     \cgalParamNBegin{neighbor_radius}
       \cgalParamDescription{the radius \f$ r \f$ of the spherical neighbourhood of each fit,
                             in the unit of the point coordinates}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`3 * average_spacing` (section 6.1 of the paper)}
       \cgalParamExtra{where fewer than 6 points lie within \f$ r \f$, the 6 nearest points are used
                       and \f$ h \f$ grows in proportion}
     \cgalParamNEnd
     \cgalParamNBegin{gaussian_width}
       \cgalParamDescription{(package parameter) the width \f$ h \f$ of the Gaussian weight
                             \f$ \theta(d) = e^{-d^2/h^2} \f$, in the unit of the point coordinates}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`neighbor_radius / 3`: the weight at the rim, \f$ e^{-9} \f$, is negligible, so the
                         cut at \f$ r \f$ biases curvature by about 1 % (at `neighbor_radius / 2` the bias is about 20 %)}
     \cgalParamNEnd
     \cgalParamNBegin{normal_radius}
       \cgalParamDescription{(package parameter) the neighbourhood radius of normal estimation when
                             no normal map is given; a larger value smooths noise (the paper uses \f$ 6\rho \f$
                             on noisy scans)}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`neighbor_radius`}
     \cgalParamNEnd
     \cgalParamNBegin{average_spacing}
       \cgalParamDescription{(package parameter) the sampling density \f$ \rho \f$ from which the
                             default radii derive}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{the mean distance of a point to its 6 nearest other points (the grid step on
                         a regular grid); `CGAL::compute_average_spacing()` with `k = 6` sums the same
                         distances but divides by 7, so it returns 6/7 of this value; stray points,
                         whose own mean exceeds 10 times the median, are left out of the mean}
     \cgalParamNEnd
     \cgalParamNBegin{prepared_cloud}
       \cgalParamDescription{(package parameter) the points prepared once for several calls: their
                             kd-tree, \f$ \rho \f$, stray points, given normals}
       \cgalParamType{`CGAL::Ridge_valley_3::Prepared_cloud`, from `CGAL::Ridge_valley_3::prepare_cloud()`
                     on the same points, normals and `average_spacing`}
       \cgalParamDefault{none: the call prepares the points itself}
       \cgalParamExtra{the results are the same; other points or normals throw `std::invalid_argument`}
     \cgalParamNEnd
     \cgalParamNBegin{curvature_estimator}
       \cgalParamDescription{(package parameter) the local surface whose curvature is taken}
       \cgalParamType{`CGAL::Ridge_valley_3::Curvature_estimator`}
       \cgalParamDefault{`CGAL::Ridge_valley_3::Curvature_estimator::SLOPE_FIT`}
     \cgalParamNEnd
     \cgalParamNBegin{fit_status_map}
       \cgalParamDescription{(package parameter) receives the outcome of the fit at each point}
       \cgalParamType{a model of `WritablePropertyMap` with the value type of `PointRange` as key type
                      and `CGAL::Ridge_valley_3::Fit_status` as value type}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{callback}
       \cgalParamDescription{a mechanism to get feedback on the advancement of the algorithm
                             while it's running and to interrupt it if needed}
       \cgalParamType{an instance of `std::function<bool(double)>`.}
       \cgalParamDefault{unused}
       \cgalParamExtra{called with the advancement (between 0 and 1), one call at a time; if it returns
                       `false`, the algorithm stops and `curvature_map` is left untouched}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `RidgeValleyTraits_3` (every \cgal kernel is one)}
       \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \pre `points` is not empty, has finite coordinates and, if given, non-zero normals; radii are
        finite and non-negative (violations throw `std::invalid_argument`, and nothing is written)

   Complexity: one kd-tree construction, then \f$ O(N (\log N + m)) \f$ for \f$ N \f$ points
   with \f$ m \f$ neighbours each.

   \return `false` if the callback interrupted the computation, `true` otherwise
*/
template <typename ConcurrencyTag, typename PointRange, typename CurvatureMap,
          typename NamedParameters = parameters::Default_named_parameters>
bool estimate_mls_curvature(const PointRange& points, CurvatureMap curvature_map,
                            const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Geom_traits Geom_traits;
  static_assert(Ridge_valley_3::internal::check_geom_traits<Geom_traits>(),
                "Ridge_valley_3: the geometric traits class is not a model of RidgeValleyTraits_3");
  typedef Ridge_valley_3::Fit_status Fit_status;
  typedef typename internal_np::Lookup_named_param_def<
    Ridge_valley_3::internal_np::fit_status_t, NamedParameters,
    Constant_property_map<typename NP_helper::Value_type, Fit_status> >::type StatusMap;

  const std::function<bool(double)> callback =  // a copy: get_parameter() returns a temporary
    choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>());
  const StatusMap status_map = choose_parameter<StatusMap>(
    get_parameter(np, Ridge_valley_3::internal_np::fit_status));

  Ridge_valley_3::internal::Prepared_input in;
  Ridge_valley_3::internal::prepare_input<ConcurrencyTag>(points, np, "estimate_mls_curvature()", in);

  Ridge_valley_3::internal::Progress progress(callback);
  progress.start_stage(in.cloud.size(), 0., 1.);
  std::vector<Ridge_valley_3::internal::Point_curvature> result;
  if (!Ridge_valley_3::internal::compute_mls_curvatures<ConcurrencyTag>(in.cloud, in.mls, result, progress))
    return false;

  std::size_t i = 0;
  Ridge_valley_3::internal::Point_curvature stray;
  stray.status = Fit_status::STRAY_POINT;
  for (const auto& item : points) {
    const std::size_t k = in.cloud_of(i);
    const Ridge_valley_3::internal::Point_curvature& c = k == in.no_cloud_point ? stray : result[k];
    put(curvature_map, item, Ridge_valley_3::internal::to_user_curvature<Geom_traits>(c));
    put(status_map, item, c.status);
    ++i;
  }
  return true;
}

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_ESTIMATE_MLS_CURVATURE_H
