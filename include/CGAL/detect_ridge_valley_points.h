// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

#ifndef CGAL_DETECT_RIDGE_VALLEY_POINTS_H
#define CGAL_DETECT_RIDGE_VALLEY_POINTS_H

#include <CGAL/config.h>
#include <CGAL/disable_warnings.h>

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/Feature_types.h>
#include <CGAL/Ridge_valley_3/internal/Input/Input.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Detection_engine.h>
#include <CGAL/estimate_mls_curvature.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/for_each.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {

/// \cond SKIP_IN_MANUAL
namespace internal {

/// value written in `epd_map` for points without a curvature peak: +infinity when `FT` has one
template <typename FT>
FT no_epd_value()
{
  if constexpr (std::numeric_limits<FT>::has_infinity)
    return std::numeric_limits<FT>::infinity();
  else
    return FT((std::numeric_limits<double>::max)());
}

} // namespace internal
/// \endcond

} // namespace Ridge_valley_3

/**
   \ingroup PkgRidgeValley3Algorithms
   detects the ridge and valley points of `points` with the extreme point distance (EPD) criterion
   of section 3 of Nie et al., and writes one `CGAL::Ridge_valley_3::Feature_point` per detected
   point in `output`, in the order of the source points in `points`.

   For every point \f$ p \f$, the mean curvatures of its neighbours within \f$ r \f$ (`neighbor_radius`),
   estimated on the MLS surface as `CGAL::estimate_mls_curvature()` does and screened by sign and
   connectivity (Fig. 4 of the paper), are fitted by a quadric in a local frame whose \f$ x \f$-axis runs
   across the feature. \f$ p \f$ is a feature point when the extremum of the fitted profile across the
   feature is a peak of \f$ |c| \f$ (a ridge: a maximum of positive curvature; a valley: a minimum of a
   negative one) at a distance \f$ d < \tau \f$ (`epd_threshold`) from \f$ p \f$; its position is that
   extremum lifted onto the height quadric of the same neighbours (User Manual, \ref RV3_detection_epd).

   Beyond the paper, and without parameters:
   - acceptance rules (enough data, not at a border, contrast, significance, bracketed extremum) keep
     planes, spheres and cylinders free of feature points (\ref RV3_detection_rules);
   - the test is repeated on coarser grid subsamples of spacing about \f$ 2^k\rho \f$ (`number_of_scales`),
     so that the features of dense, irregular or noisy clouds are found at the scale that resolves them,
     once (\ref RV3_detection_scales);
   - noisy positions are detected, smoothed and fitted at a wider scale; stray points are left out;
     regions sampled more sparsely start at their own scale; scan lines need no parameter
     (\ref RV3_detection_noise).

   Types refer to the normals: with consistently oriented outward normals, ridges are convex and valleys
   concave. A feature line is reported by several source points, about two per sampling step along it;
   `CGAL::extract_ridge_valley_lines()` merges them.

   \tparam ConcurrencyTag enables sequential versus parallel algorithm. Possible values are
           `Sequential_tag`, `Parallel_tag`, and `Parallel_if_available_tag`. The output is the
           same for every tag.
   \tparam PointRange is a model of `ConstRange`. The value type of its iterator is the key type
           of the named parameter `point_map`.
   \tparam OutputIterator is a model of `OutputIterator` accepting
           `CGAL::Ridge_valley_3::Feature_point<geom_traits>` values.

   \param points input point range
   \param output where the feature points are written, in increasing order of `source_index`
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
       \cgalParamDefault{none: normals are estimated (jet fitting within `normal_radius`) and oriented}
       \cgalParamExtra{not zero; consistently oriented (outward) for the types to be meaningful}
     \cgalParamNEnd
     \cgalParamNBegin{neighbor_radius}
       \cgalParamDescription{the radius \f$ r \f$ of the MLS curvature and of the EPD fits}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`3 * average_spacing` (section 6.1 of the paper); on noisy input, up to
                         `7 * average_spacing` (\ref RV3_detection_noise)}
     \cgalParamNEnd
     \cgalParamNBegin{average_spacing}
       \cgalParamDescription{(package parameter) the sampling density \f$ \rho \f$, the unit of every default length}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{the mean distance of a point to its 6 nearest other points, stray points left
                         out; with sparser regions, that of the densest one (\ref RV3_def_cloud)}
     \cgalParamNEnd
     \cgalParamNBegin{prepared_cloud}
       \cgalParamDescription{(package parameter) the points prepared once for several calls: their
                             kd-tree, \f$ \rho \f$, stray points, given normals}
       \cgalParamType{`CGAL::Ridge_valley_3::Prepared_cloud`, from `CGAL::Ridge_valley_3::prepare_cloud()`
                     on the same points, normals and `average_spacing`}
       \cgalParamDefault{none: the call prepares the points itself}
       \cgalParamExtra{the results are the same; other points or normals throw `std::invalid_argument`}
     \cgalParamNEnd
     \cgalParamNBegin{gaussian_width}
       \cgalParamDescription{(package parameter) the width \f$ h \f$ of the Gaussian weight of the MLS surface}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`neighbor_radius / 3`}
     \cgalParamNEnd
     \cgalParamNBegin{normal_radius}
       \cgalParamDescription{(package parameter) the radius of normal estimation when no normal map is given}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`neighbor_radius`}
     \cgalParamNEnd
     \cgalParamNBegin{epd_threshold}
       \cgalParamDescription{(package parameter) the EPD threshold \f$ \tau \f$}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`average_spacing` (the paper's choice); `0` also selects it}
     \cgalParamNEnd
     \cgalParamNBegin{neighbor_screening}
       \cgalParamDescription{(package parameter) whether the neighbours of each EPD fit are screened
                             (Fig. 4 of the paper, \ref RV3_detection_screening)}
       \cgalParamType{Boolean}
       \cgalParamDefault{`true`}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_scales}
       \cgalParamDescription{(package parameter) the number of scales tested; `1` is the paper's single scale}
       \cgalParamType{unsigned int}
       \cgalParamDefault{`0`: as many as the cloud affords (at least 1000 points per scale, at most 8)}
     \cgalParamNEnd
     \cgalParamNBegin{epd_map}
       \cgalParamDescription{(package parameter) receives the EPD of every input point at the finest
                             scale (Fig. 5(d) of the paper)}
       \cgalParamType{a model of `WritablePropertyMap` with the value type of `PointRange` as key type
                      and `geom_traits::FT` as value type}
       \cgalParamDefault{none}
       \cgalParamExtra{\f$ +\infty \f$ (or the largest `double`) where the finest scale has no peak
                       (\ref RV3_detection_rules)}
     \cgalParamNEnd
     \cgalParamNBegin{curvature_map}
       \cgalParamDescription{(package parameter) receives the MLS curvature of every input point, as
                             `CGAL::estimate_mls_curvature()` computes it}
       \cgalParamType{a model of `WritablePropertyMap` with the value type of `PointRange` as key type
                      and `CGAL::Ridge_valley_3::Mls_curvature<geom_traits>` as value type}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{detection_criterion}
       \cgalParamDescription{(package parameter) `Detection_criterion::PAPER` runs the paper's criterion alone: one
                             scale, \f$ d < \tau \f$ at every sound fit, the implicit MLS curvature, no acceptance
                             rule, no noise handling; `epd_map` then holds the EPD of every point
                             (\ref RV3_detection_paper)}
       \cgalParamType{`CGAL::Ridge_valley_3::Detection_criterion`}
       \cgalParamDefault{`CGAL::Ridge_valley_3::Detection_criterion::DEFAULT`}
     \cgalParamNEnd
     \cgalParamNBegin{curvature_estimator}
       \cgalParamDescription{(package parameter) the curvature estimator, as for `CGAL::estimate_mls_curvature()`}
       \cgalParamType{`CGAL::Ridge_valley_3::Curvature_estimator`}
       \cgalParamDefault{`CGAL::Ridge_valley_3::Curvature_estimator::SLOPE_FIT`}
     \cgalParamNEnd
     \cgalParamNBegin{fit_status_map}
       \cgalParamDescription{(package parameter) receives the outcome of the curvature fit at every
                             input point, as for `CGAL::estimate_mls_curvature()` (`Fit_status::STRAY_POINT`:
                             left out)}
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
                       `false`, the algorithm stops and returns `output` unchanged, without writing the
                       EPD map. The maps `curvature_map` and `fit_status_map` are written, for every
                       point, once the finest scale is done (at an advancement of 0.56 to 0.7, or at
                       the end with one scale), and the curvature records are freed then: interrupted
                       later, these two maps hold their values; interrupted earlier, they are untouched}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `RidgeValleyTraits_3` (every \cgal kernel is one)}
       \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \pre `points` is not empty, has finite coordinates and, if given, non-zero normals; lengths are
        finite and non-negative (violations throw `std::invalid_argument`, and nothing is written)

   Complexity: \f$ O(N (\log N + m^2)) \f$ for \f$ N \f$ points with \f$ m \f$ neighbours each, plus
   about one curvature pass per coarser scale (\ref RV3_performance).

   \return the output iterator past the last feature point written
*/
template <typename ConcurrencyTag, typename PointRange, typename OutputIterator,
          typename NamedParameters = parameters::Default_named_parameters>
OutputIterator detect_ridge_valley_points(const PointRange& points, OutputIterator output,
                                          const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace RV = Ridge_valley_3;
  namespace RVI = Ridge_valley_3::internal;
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Geom_traits Geom_traits;
  static_assert(RVI::check_geom_traits<Geom_traits>(),
                "Ridge_valley_3: the geometric traits class is not a model of RidgeValleyTraits_3");
  typedef typename Geom_traits::FT FT;
  typedef typename Geom_traits::Point_3 Point_3;
  typedef typename Geom_traits::Vector_3 Vector_3;
  typedef typename NP_helper::Value_type Value_type;
  typedef typename internal_np::Lookup_named_param_def<
    RV::internal_np::epd_t, NamedParameters, Constant_property_map<Value_type, FT> >::type EpdMap;
  typedef typename internal_np::Lookup_named_param_def<
    RV::internal_np::curvature_t, NamedParameters,
    Constant_property_map<Value_type, RV::Mls_curvature<Geom_traits> > >::type CurvatureMap;
  typedef typename internal_np::Lookup_named_param_def<
    RV::internal_np::fit_status_t, NamedParameters, Constant_property_map<Value_type, RV::Fit_status> >::type StatusMap;

  // by value: get_parameter() returns a copy, so a reference to the result of choose_parameter()
  // would dangle when the user passes a std::function (AddressSanitizer: stack-use-after-scope)
  const std::function<bool(double)> callback =
    choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>());
  const FT user_threshold = choose_parameter(get_parameter(np, RV::internal_np::epd_threshold), FT(0));
  const bool screening = choose_parameter(get_parameter(np, RV::internal_np::neighbor_screening), true);
  const unsigned int user_scales =
    choose_parameter(get_parameter(np, RV::internal_np::number_of_scales), 0u);
  const EpdMap epd_map = choose_parameter<EpdMap>(get_parameter(np, RV::internal_np::epd));
  const CurvatureMap curvature_map = choose_parameter<CurvatureMap>(get_parameter(np, RV::internal_np::curvature));
  const StatusMap status_map = choose_parameter<StatusMap>(get_parameter(np, RV::internal_np::fit_status));

  RVI::Detection_parameters par;
  par.threshold = CGAL::to_double(user_threshold);
  par.screening = screening;
  par.scales = user_scales;
  par.paper = choose_parameter(get_parameter(np, RV::internal_np::detection_criterion),
                               RV::Detection_criterion::DEFAULT) == RV::Detection_criterion::PAPER;
  RVI::check_length_parameter(par.threshold, "epd_threshold", "detect_ridge_valley_points()");

  RVI::Prepared_input in;
  // sparser regions start at a coarser scale, and rho is the densest region's (internal/Input/Density_levels.h)
  RVI::prepare_input<ConcurrencyTag>(points, np, "detect_ridge_valley_points()", in,
                                     par.paper ? 0u : (user_scales > 0 ? user_scales : RVI::max_number_of_scales) - 1);
  // the paper's criterion on the paper's curvature (equations (1)-(2)), unless the user chose one
  if (par.paper && parameters::is_default_parameter<NamedParameters, RV::internal_np::curvature_estimator_t>::value)
    in.mls.estimator = RV::Curvature_estimator::IMPLICIT_MLS;
  RVI::Progress progress(callback);
  RVI::Detection_outcome out;
  // sequential emission in index order: identical output for every concurrency tag. The curvature
  // and status maps are written as soon as the finest scale is done (the detection then frees its
  // curvature records), the EPD map and the feature points at the end.
  auto write_curvatures = [&](const std::vector<RVI::Point_curvature>& curvatures) {
    std::size_t i = 0;
    RVI::Point_curvature stray;
    stray.status = RV::Fit_status::STRAY_POINT;
    for (const auto& item : points) {
      const std::size_t k = in.cloud_of(i++);
      const RVI::Point_curvature& c = k == in.no_cloud_point ? stray : curvatures[k];
      put(curvature_map, item, RV::internal::to_user_curvature<Geom_traits>(c));
      put(status_map, item, c.status);
    }
  };
  if (!RVI::detect_features<ConcurrencyTag>(in, par, progress, out, write_curvatures))
    return output;
  const RVI::Point_cloud& cloud = in.cloud;
  const RVI::Epd_results& finest = out.scales[0].results;

  const FT no_epd = RVI::no_epd_value<FT>();
  std::size_t i = 0;
  for (const auto& item : points) {
    const std::size_t k = in.cloud_of(i++);
    if (k == in.no_cloud_point) {
      put(epd_map, item, no_epd);
      continue;
    }
    const RVI::Epd_point& e = finest[k];
    put(epd_map, item, e.status == RVI::Epd_point::PEAK ? FT(e.epd) : no_epd);
  }
  for (const RVI::Scaled_feature& sf : out.features) {
    const RVI::Epd_point& e = sf.epd;
    RV::Feature_point<Geom_traits> f;
    const RVI::Dpoint w = cloud.to_world(e.position);
    f.position = Point_3(FT(w.x()), FT(w.y()), FT(w.z()));
    f.normal = Vector_3(FT(e.normal.x()), FT(e.normal.y()), FT(e.normal.z()));
    f.tangent = Vector_3(FT(e.tangent.x()), FT(e.tangent.y()), FT(e.tangent.z()));
    f.type = RVI::feature_type_of(e.type);
    f.strength = FT(e.strength);
    f.k_max = FT(e.k_max);
    f.width = FT(e.width);
    f.contrast = FT((std::min)(e.contrast, 1.));
    f.epd = FT(e.epd);
    f.spacing = FT(sf.spacing);
    f.source_index = in.input_of(sf.source);
    for (int k = 0; k < 2; ++k)
      f.side_normals[std::size_t(k)] =
        Vector_3(FT(e.side_normals[k].x()), FT(e.side_normals[k].y()), FT(e.side_normals[k].z()));
    *output++ = f;
  }
  return output;
}

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_DETECT_RIDGE_VALLEY_POINTS_H
