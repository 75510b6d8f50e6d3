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
#include <CGAL/Ridge_valley_3/internal/Input/Density_levels.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Detection_scales.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Detection_smoothing.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Plateau_centres.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Epd_fit.h>
#include <CGAL/Ridge_valley_3/internal/Input/Input.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_curvature.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>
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

   The mean curvature \f$ c \f$ of every point is first estimated on the MLS surface, as
   `CGAL::estimate_mls_curvature()` does. Then, for every point \f$ p \f$:
   - a local frame is set with origin \f$ p \f$, \f$ z \f$ the MLS normal of \f$ p \f$ (on the side of its
     normal), \f$ x \f$ the direction of the principal curvature of largest magnitude (across the
     feature) and \f$ y = z \times x \f$; local coordinates are divided by the average spacing \f$ \rho \f$;
   - the neighbours within `neighbor_radius` \f$ r \f$ are screened as in Fig. 4 of the paper (if
     `neighbor_screening` is `true`): those whose mean curvature sign differs from that of \f$ p \f$
     are dropped, then only those connected to \f$ p \f$ by region growing with links shorter than
     \f$ 2\rho \f$ are kept;
   - the least-squares fit \f$ c \approx b_0 x^2 + b_1 y^2 + b_2 xy + b_3 x + b_4 y + b_5 \f$ of the
     neighbours' mean curvatures gives the curvature profile across the feature
     \f$ f(x) = b_0 x^2 + b_3 x + b_5 \f$, its extremum \f$ x_{max} = -b_3 / (2 b_0) \f$ and the
     EPD \f$ d = |x_{max}| \f$;
   - \f$ p \f$ is a feature point when the extremum is a peak of \f$ |c| \f$ (\f$ b_0 \f$ and
     \f$ f(x_{max}) \f$ have opposite signs: a ridge is a maximum of positive curvature, a valley a
     minimum of negative curvature; a curvature minimum between two ridges is no feature) and
     \f$ d < \tau \f$ (`epd_threshold`);
   - its position is \f$ (x_{max}, 0) \f$ lifted onto the height quadric
     \f$ z = a_0 x^2 + a_1 y^2 + a_2 xy + a_3 x + a_4 y + a_5 \f$ fitted to the same neighbours' positions.

   The paper's test \f$ d < \tau \f$ alone turns any estimation noise on a surface of nearly constant
   curvature into feature points. A point is therefore a feature point only if its fit is sound and
   its peak is resolved at the scale \f$ r \f$; otherwise its fit is called degenerate (\f$ b_0 \approx 0 \f$),
   it gets no EPD and never gives a feature point:
   - at least 10 neighbours remain after screening, and the design matrix is well conditioned
     (ratio of extreme singular values below \f$ 10^6 \f$, in coordinates divided by \f$ \rho \f$);
   - \f$ p \f$ is not near an open border of the cloud: in each of 16 directions of the tangent plane some
     neighbour lies at least \f$ r/2 \f$ ahead of \f$ p \f$ (one-sided neighbourhoods bias the MLS curvature
     and the fits; the centroid of the neighbourhood, also a border sign, wanders by more than \f$ r/10 \f$
     at half the points of a random sample);
   - contrast: the fitted profile drops by at least 10 % at the distance \f$ r \f$ from the extremum,
     \f$ |b_0| r^2 \geq 0.1\, |f(x_{max})| \f$;
   - significance: \f$ |b_0| \f$ is at least 3 standard errors of \f$ b_0 \f$ (from the residuals of the
     curvature fit), and the bending \f$ |a_0| \f$ of the height quadric across the feature is at least
     10 standard errors of \f$ a_0 \f$ (from the residuals of the height fit, i.e.\ the position noise);
   - the curvature radius at the extremum is below \f$ 100 r \f$, \f$ |f(x_{max})|\, r \geq 0.01 \f$
     (flatter is flat);
   - the extremum is bracketed by data: at least 3 neighbours lie on each side of it, farther than
     \f$ \rho/2 \f$ along \f$ x \f$.

   These rules keep planes, spheres and cylinders free of feature points. Their price is a limit of
   resolution at one scale: a ridge whose curvature varies by less than 10 % across the
   neighbourhood is not found, and the noise of the curvature estimate must stay below the
   variation of the curvature across the feature. As \f$ r = 3\rho \f$ shrinks with the density, a
   single scale would lose the features of dense clouds (the paper's sine surface: 270 feature
   points at 23k points, 1 at 92k). The test is therefore repeated at coarser scales
   (`number_of_scales`): scale \f$ k \f$ works on a grid subsample of the cloud of spacing about
   \f$ 2^k\rho \f$, with \f$ r \f$, the Gaussian width, \f$ \tau \f$ and the screening link multiplied by the
   subsample's spacing ratio, and with the MLS curvature of the subsample's points computed from all
   input points (which averages noise over more points). A feature point of scale \f$ k > 0 \f$ is kept
   only where no feature point of the same type from a finer scale lies within its neighbourhood
   radius; its `spacing` tells its scale, and its position is accurate to a fraction of that spacing.
   A feature whose curvature is a plateau across many \f$ \rho \f$ (a fillet of constant radius) is
   taken by the first scale that sees it whole, a peak whose data drop on both sides: the finer
   scales' points there, shoulders of the plateau that do not, are left out, and the coarse point moves
   to the middle of the plateau that the finest curvature shows (manual, "Several Scales").
   Coarser scales also find the features of irregular or noisy samples (Gaussian noise of
   \f$ 0.2\rho \f$) that the finest scale cannot resolve.

   Noisy input is detected and handled without parameters. The noise of the positions along the
   normals is estimated first, as the median over the points of the residual standard deviation of
   a height quadric fitted within \f$ 2\rho \f$ (clean or jittered samples give a few thousandths
   of \f$ \rho \f$). Above \f$ \sigma_0 = 0.05\rho \f$:
   - the positions are smoothed before the curvature step (the paper smooths first, its Fig. 13(b)):
     three times, every point moves along its normal onto the height quadric fitted to its
     neighbours within \f$ 3\rho \f$ with Gaussian weights of width \f$ 1.5\rho \f$; estimated normals
     are replaced by the quadric's; the normals and curvatures of the output and of
     `curvature_map` are those of the smoothed cloud;
   - unless `neighbor_radius` or `gaussian_width` is given, the finest scale grows with the noise
     \f$ \sigma \f$: \f$ h = (1 + 0.6\,t)\rho \f$, MLS radius \f$ 3h \f$, EPD radius
     \f$ r = (3 + 4\,t)\rho \f$, with \f$ t = \min(1, (\sigma - \sigma_0) / 0.1\rho) \f$ (so
     \f$ r = 7\rho \f$ and \f$ h = 1.6\rho \f$ from \f$ 0.15\rho \f$ of noise on; the coarser
     scales are multiplied from these);
   - the contrast rule asks \f$ |c| \f$ to drop by 25 % across \f$ r \f$ (10 % on clean input), and
     significance also asks the bending \f$ |a_0| \f$ to be at least 3 standard errors of
     \f$ a_0 \f$ computed with the estimated noise \f$ \sigma \f$ (after smoothing the residuals are
     correlated and understate it);
   - the feature points of the widened scale move across their line to the extremum of the EPD fit
     at \f$ h = \rho \f$, \f$ r = 3\rho \f$ (the shifts averaged along the line within \f$ 5\rho \f$,
     none beyond \f$ \tau \f$): wide fits shift asymmetric features such as the feet of a bump;
   - the scales finer than the first one whose feature points the next scale confirms (at least 40 %
     with a feature point of the same type within that scale's spacing) are left out: on dense clouds
     the finest scales see the noise only (noisy sine surface at 10^5-10^6 points: precision 0.05-0.31
     without this rule, 1.00 with it); a scale whose feature points form lines (at least 85 % of them
     with two others of their type along their tangent within 3 spacings) is kept all the same, as
     where the next scale's radius spans several close lines and cannot confirm them;
   - a feature point of the finest scale kept whose place is uncertain (standard error of its
     extremum at least 0.1 spacing) takes the inverse-variance mean of its place across the line and
     that of the nearest feature point of the same type of the next scale (at most 1.5 spacings
     across): between the two regimes the finest scale finds the lines but the next one places them
     (noisy sine surface at 30k / 50k / 70k points: precision 0.89 / 0.69 / 0.63 -> 0.98 / 0.85 / 0.76);
   - the feature points are put back on their line and on the surface: each moves by the mean offset,
     across its tangent, of the feature points of its type within 1.5 spacings whose tangent is
     within 30 degrees of its own (twice), then along its normal onto the height quadric of the
     unsmoothed positions within \f$ 3\rho \f$ (wide fits and smoothing both cut into convex
     features).
   On the package's quality benchmark (Gaussian noise of \f$ 0.2\rho \f$ on four analytic surfaces)
   this raises F1 from 0.02-0.68 to 0.95-1.00 (0.91-1.00 over three noise seeds); a noisy cloud costs
   about 2-4 times a clean one of the same size (the neighbourhoods of the EPD fits hold about 5 times
   more points), a clean one a few percent more than without the noise estimate. A `neighbor_radius`
   given on noisy input switches the widening off (see the manual, "Noisy and Irregular Data").

   Curvature signs, hence ridge versus valley, refer to the normals: with consistently oriented
   outward normals, ridges are convex and valleys concave. Each neighbour's curvature is expressed
   with respect to the orientation of \f$ p \f$'s normal, so unoriented normals do not break the fits, but
   then the type of a feature point is only relative to its source's normal.

   Several source points near a feature line give feature points at nearly the same position (about
   two per sampling interval along the line); `CGAL::extract_ridge_valley_lines()` merges them.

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
       \cgalParamDefault{none: normals are estimated by jet fitting within `normal_radius` and
                         oriented by a minimum spanning tree}
       \cgalParamExtra{normals need not be unit length but must not be zero; they should be
                       consistently oriented (outward) for ridge and valley types to be meaningful}
     \cgalParamNEnd
     \cgalParamNBegin{neighbor_radius}
       \cgalParamDescription{the radius \f$ r \f$ of the spherical neighbourhoods of the MLS curvature
                             and of the EPD fits, in the unit of the point coordinates}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`3 * average_spacing` (section 6.1 of the paper)}
       \cgalParamExtra{where fewer than 10 points lie within \f$ r \f$, the 10 nearest points are used}
     \cgalParamNEnd
     \cgalParamNBegin{average_spacing}
       \cgalParamDescription{(package parameter) the sampling density \f$ \rho \f$: unit of the local
                             coordinates, link length of the screening (\f$ 2\rho \f$) and default of the
                             radii and of `epd_threshold`}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{the mean distance of a point to its 6 nearest other points, stray points
                         left out (as for `CGAL::estimate_mls_curvature()`); on a cloud with sparser
                         regions, that of its densest region, the others starting at coarser scales
                         (the manual's "Density jumps")}
     \cgalParamNEnd
     \cgalParamNBegin{gaussian_width}
       \cgalParamDescription{(package parameter) the width \f$ h \f$ of the Gaussian weight of the MLS
                             surface, in the unit of the point coordinates}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`neighbor_radius / 3`}
       \cgalParamExtra{setting it apart from `neighbor_radius` lets a large fitting radius keep a sharp
                       curvature estimate}
     \cgalParamNEnd
     \cgalParamNBegin{normal_radius}
       \cgalParamDescription{(package parameter) the neighbourhood radius of normal estimation when
                             no normal map is given; a larger value smooths noise (the paper uses \f$ 6\rho \f$
                             on noisy scans)}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`neighbor_radius`}
     \cgalParamNEnd
     \cgalParamNBegin{epd_threshold}
       \cgalParamDescription{(package parameter) the EPD threshold \f$ \tau \f$: a point is a feature point
                             when its curvature peak lies closer than \f$ \tau \f$ along the direction of
                             maximum curvature, in the unit of the point coordinates}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`average_spacing` (the paper's choice: the feature points found lie within
                         \f$ \rho \f$ of the true line); `0` also selects it}
     \cgalParamNEnd
     \cgalParamNBegin{neighbor_screening}
       \cgalParamDescription{(package parameter) whether the neighbours of each EPD fit are screened by
                             curvature sign and connectivity (Fig. 4 of the paper)}
       \cgalParamType{Boolean}
       \cgalParamDefault{`true`}
       \cgalParamExtra{without screening, a neighbourhood that reaches an adjacent feature line mixes
                       two extrema in one quadric and misplaces or misses feature points (Fig. 8(c) of the paper)}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_scales}
       \cgalParamDescription{(package parameter) the number of scales tested: `1` is the paper's single
                             scale \f$ r \f$; scale \f$ k \f$ tests a grid subsample of spacing about \f$ 2^k \rho \f$}
       \cgalParamType{unsigned int}
       \cgalParamDefault{`0`: as many as the cloud affords (each coarser scale keeps at least 1000 points,
                         at most 8 scales)}
       \cgalParamExtra{each coarser scale costs about as much as the curvature step of the finest one}
     \cgalParamNEnd
     \cgalParamNBegin{epd_map}
       \cgalParamDescription{(package parameter) receives the EPD of every input point at the finest
                             scale (the heat map of Fig. 5(d)), in the unit of the point coordinates}
       \cgalParamType{a model of `WritablePropertyMap` with the value type of `PointRange` as key type
                      and `geom_traits::FT` as value type}
       \cgalParamDefault{none}
       \cgalParamExtra{points without a curvature peak (degenerate fit, or an extremum that is a
                       minimum of \f$ |c| \f$) receive \f$ +\infty \f$ if `geom_traits::FT` has an infinity
                       (`double`), otherwise the largest finite `double`}
       \cgalParamExtra{the points of a region sampled much more sparsely than the densest one (the
                       manual's "Density jumps") receive the same: the finest scale does not test them}
       \cgalParamExtra{it is the finest scale's map also on a dense noisy cloud whose finest scale sees
                       noise only and gives no feature point (see the manual's section on noisy input):
                       there it shows the noise, and the feature points come from coarser scales}
     \cgalParamNEnd
     \cgalParamNBegin{curvature_map}
       \cgalParamDescription{(package parameter) receives the MLS curvature of every input point, as
                             `CGAL::estimate_mls_curvature()` computes it}
       \cgalParamType{a model of `WritablePropertyMap` with the value type of `PointRange` as key type
                      and `CGAL::Ridge_valley_3::Mls_curvature<geom_traits>` as value type}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{fit_status_map}
       \cgalParamDescription{(package parameter) receives the outcome of the curvature fit at every
                             input point, as for `CGAL::estimate_mls_curvature()`: among others
                             `Fit_status::STRAY_POINT` for a stray point, which the detection leaves out}
       \cgalParamType{a model of `WritablePropertyMap` with the value type of `PointRange` as key type
                      and `CGAL::Ridge_valley_3::Fit_status` as value type}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{callback}
       \cgalParamDescription{a mechanism to get feedback on the advancement of the algorithm
                             while it's running and to interrupt it if needed}
       \cgalParamType{an instance of `std::function<bool(double)>`.}
       \cgalParamDefault{unused}
       \cgalParamExtra{It is called regularly when the algorithm is running: the current advancement
                       (between 0. and 1.) is passed as parameter. If it returns `true`, then the
                       algorithm continues its execution normally; if it returns `false`, the
                       algorithm is stopped, nothing is written to `output`, `epd_map`, `curvature_map`
                       nor `fit_status_map`, and `output` is returned unchanged.}
       \cgalParamExtra{The callback is called from worker threads, one call at a time, when
                       `ConcurrencyTag` is `Parallel_tag`.}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `Kernel`}
       \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \pre `points` is not empty, has finite coordinates and, if given, non-zero normals; lengths are
        finite and non-negative (violations throw `std::invalid_argument`, and nothing is written)

   Complexity: one kd-tree construction shared by all steps, then \f$ O(N (\log N + m^2)) \f$ for
   \f$ N \f$ points with \f$ m \f$ neighbours each (the screening compares pairs of neighbours), plus,
   per coarser scale \f$ k \f$, a kd-tree over its subsample and \f$ O(N m) \f$ for its MLS
   curvatures up to scale 2, \f$ O(4^{2-k} N m) \f$ beyond (their support is the scale \f$ k - 2 \f$).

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

  const double threshold = CGAL::to_double(user_threshold);
  RVI::check_length_parameter(threshold, "epd_threshold", "detect_ridge_valley_points()");

  RVI::Prepared_input in;
  // sparser regions start at a coarser scale, and rho is the densest region's (internal/Input/Density_levels.h)
  RVI::prepare_input<ConcurrencyTag>(points, np, "detect_ridge_valley_points()", in,
                                     (user_scales > 0 ? user_scales : RVI::max_number_of_scales) - 1);
  const unsigned int affordable = RVI::affordable_scales(in.cloud.size(), in.density.level);
  const unsigned int scales = user_scales > 0 ? (std::min)(user_scales, affordable) : affordable;
  const RVI::Density_levels& density = in.density;
  RVI::limit_levels(scales - 1, in.density.level);
  const std::vector<unsigned char>& density_level = density.level;
  // noisy input (internal/Detection/Detection_smoothing.h): smoothed positions, and a larger scale of the
  // finest level unless the user set it
  const RVI::Smoothing_settings smoothing;
  RVI::Raw_positions raw;
  const double noise = RVI::smooth_if_noisy<ConcurrencyTag>(in.cloud, smoothing, density_level, raw);  // in rho
  const bool noisy = noise > smoothing.min_noise;
  double epd_radius = in.mls.radius;
  const RVI::Mls_settings narrow_mls = in.mls;  // the scale before any widening
  const bool widened = noisy && in.user_radius == 0. && in.user_width == 0.;
  if (widened) {
    RVI::widen_for_noise(in.cloud.spacing > 0. ? in.cloud.spacing : 1., noise, smoothing, in.mls, epd_radius);
    in.cloud.query->build_grid(epd_radius);  // the queries' radius (the grid serves radii >= half a cell)
  }
  const RVI::Point_cloud& cloud = in.cloud;
  const std::size_t n = cloud.size();

  // progress: curvature and EPD of the finest scale, then each coarser scale (about as much work
  // as the finest curvature step: 4^-k points with 4^k neighbours each)
  RVI::Progress progress(callback);
  const double coarse_share = scales > 1 ? 0.3 : 0.;
  progress.start_stage(n, 0., 0.3 * (1. - coarse_share));
  std::vector<RVI::Point_curvature> curvatures;
  if (!RVI::compute_mls_curvatures<ConcurrencyTag>(cloud, in.mls, curvatures, progress))
    return output;

  RVI::Epd_settings settings;
  settings.spacing = cloud.spacing > 0. ? cloud.spacing : 1.;
  settings.radius = epd_radius;
  settings.threshold = threshold > 0. ? threshold : settings.spacing;
  settings.link_length = 2. * settings.spacing;
  settings.screening = screening;
  if (noisy) {
    settings.noise = noise * settings.spacing;
    // the smoothed noise leaves curvature bumps of 10-20 % on surfaces of constant curvature: a noisy
    // cylinder gave 85 false ridge points at the clean 0.1, 27 at 0.25 (all near its open ends), with
    // the F1 of the quality benchmark's noisy surfaces unchanged to 0.002
    settings.min_contrast = 0.25;
  }

  progress.start_stage(n, 0.3 * (1. - coarse_share), 0.7 * (1. - coarse_share));
  std::vector<RVI::Epd_point> result(n);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    thread_local RVI::Epd_buffers buffers;
    if (RVI::undersampled(density_level, i, 0)) result[i].status = RVI::Epd_point::UNDERSAMPLED;
    else result[i] = RVI::epd_at(cloud, curvatures, i, settings, buffers);
    return progress.step();
  });
  if (progress.interrupted())
    return output;

  // coarser scales: nested grid subsamples of spacing ~2^k rho (see internal/Detection/Detection_scales.h)
  std::vector<RVI::Scale_result> scale_results(1);
  scale_results[0].results = std::move(result);
  scale_results[0].settings = settings;
  std::vector<std::unique_ptr<RVI::Scale_level> > levels;  // levels[k - 1]: the subsample of scale k
  for (unsigned int k = 1; k < scales; ++k) {
    std::unique_ptr<RVI::Scale_level> level(new RVI::Scale_level);
    const RVI::Scale_level* finer = levels.empty() ? nullptr : levels.back().get();
    const RVI::Point_cloud& support = finer ? finer->cloud : cloud;
    RVI::subsample_on_grid(support, finer ? &finer->source : nullptr, std::ldexp(settings.spacing, int(k)), density_level, k,
                           *level);
    if (level->cloud.size() < RVI::min_points_per_scale) break;
    RVI::build_search_structure<ConcurrencyTag>(level->cloud, 0.);
    const double factor =
      level->cloud.spacing > 0. ? level->cloud.spacing / settings.spacing : std::ldexp(1., int(k));
    RVI::Scale_result sr;
    sr.settings = RVI::scaled(settings, factor);
    // scale k takes half of what is left (the last one all of it)
    progress.start_stage(2 * level->cloud.size(), 1. - coarse_share * std::ldexp(1., 1 - int(k)),
                         coarse_share * std::ldexp(1., -int(k)) * (k + 1 == scales ? 2. : 1.));
    // the MLS curvatures of scale k come from the points of scale k - mls_support_lag (see Detection_scales.h)
    const RVI::Scale_level* mls_support =
      k > RVI::mls_support_lag ? levels[k - RVI::mls_support_lag - 1].get() : nullptr;
    const std::vector<RVI::Scale_settings> by_level =
      RVI::lengths_by_level(RVI::Scale_settings{RVI::scaled(in.mls, factor), sr.settings},
                            RVI::Scale_settings{narrow_mls, settings}, density.spacing, k, widened ? noise : 0., smoothing);
    if (!RVI::detect_at_scale<ConcurrencyTag>(mls_support ? mls_support->cloud : cloud,
                                              mls_support ? &mls_support->source : nullptr, *level, by_level,
                                              density_level, k, sr.results, progress))
      return output;
    sr.source = level->source;
    scale_results.push_back(std::move(sr));
    levels.push_back(std::move(level));
  }
  std::vector<RVI::Scaled_feature> features;
  const std::size_t first_scale = RVI::first_kept_scale(scale_results, noisy);
  RVI::merge_scales(cloud.points, scale_results, first_scale, density_level, features);
  RVI::centre_on_plateaus<ConcurrencyTag>(cloud, curvatures, settings.radius / settings.spacing, features);
  if (noisy) {
    if (epd_radius != narrow_mls.radius) {  // widened: the clean scale locates what the widened one found
      RVI::Epd_settings narrow = settings;
      narrow.radius = narrow_mls.radius;
      RVI::refine_noisy_positions<ConcurrencyTag>(cloud, narrow_mls, narrow, settings.threshold,
                                                  5. * settings.spacing, features);
      if (!density_level.empty())
        RVI::refine_sparser_regions<ConcurrencyTag>(levels, scale_results, density_level, narrow_mls, narrow,
                                                    settings.threshold, 5. * settings.spacing, features);
    }
    RVI::pool_with_next_scale(scale_results, first_scale, features);
    RVI::settle_noisy_features(raw, settings.spacing, features, density_level);
  }
  const std::vector<RVI::Epd_point>& finest = scale_results[0].results;

  // sequential emission in index order: identical output for every concurrency tag
  const FT no_epd = RVI::no_epd_value<FT>();
  std::size_t i = 0;
  RVI::Point_curvature stray;
  stray.status = RV::Fit_status::STRAY_POINT;
  for (const auto& item : points) {
    const std::size_t k = in.cloud_of(i++);
    if (k == in.no_cloud_point) {
      put(epd_map, item, no_epd);
      put(curvature_map, item, RV::internal::to_user_curvature<Geom_traits>(stray));
      put(status_map, item, stray.status);
      continue;
    }
    const RVI::Epd_point& e = finest[k];
    put(epd_map, item, e.status == RVI::Epd_point::PEAK ? FT(e.epd) : no_epd);
    put(curvature_map, item, RV::internal::to_user_curvature<Geom_traits>(curvatures[k]));
    put(status_map, item, curvatures[k].status);
  }
  for (const RVI::Scaled_feature& sf : features) {
    const RVI::Epd_point& e = sf.epd;
    RV::Feature_point<Geom_traits> f;
    const RVI::Dpoint w = cloud.to_world(e.position);
    f.position = Point_3(FT(w.x()), FT(w.y()), FT(w.z()));
    f.normal = Vector_3(FT(e.normal.x()), FT(e.normal.y()), FT(e.normal.z()));
    f.tangent = Vector_3(FT(e.tangent.x()), FT(e.tangent.y()), FT(e.tangent.z()));
    f.type = RVI::feature_type_of(e.type);
    f.strength = FT(e.strength);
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
