// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_ENGINE_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_ENGINE_H

#include <CGAL/Ridge_valley_3/internal/Input/Density_levels.h>
#include <CGAL/Ridge_valley_3/internal/Input/Input.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_curvature.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Detection_scales.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Detection_smoothing.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Epd_fit.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Epd_results.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Plateau_centres.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>

#include <CGAL/for_each.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

/*
  The engine of CGAL::detect_ridge_valley_points(), called after prepare_input(): the noise model
  (Noise_model, resolved once), the finest scale (curvature and EPD of every point), the coarser
  scales (Scale_loop), and the merge of their feature points with the noisy input's refinements.
*/

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// the detection's own named parameters (the lengths are in Prepared_input)
struct Detection_parameters
{
  double threshold = 0.;      // epd_threshold (0: rho)
  bool screening = true;      // neighbor_screening
  unsigned int scales = 0;    // number_of_scales (0: as many as the cloud affords)
  bool paper = false;         // Detection_criterion::PAPER: one scale, the paper's test alone, no noise handling
};

/*
  What the noise of the input changes, resolved once (internal/Detection/Detection_smoothing.h):
  above Smoothing_settings::min_noise the positions are smoothed (their raw copy kept), the finest
  scale is widened unless the user gave a length, the EPD fits ask more contrast and significance,
  and the feature points found are located at the clean scale and settled on the raw surface.
*/
struct Noise_model
{
  Smoothing_settings smoothing;
  double noise = 0.;       // estimated, in rho
  bool noisy = false;
  bool widened = false;    // the finest scale grew with the noise
  Mls_settings narrow_mls;  // the finest scale's MLS lengths before any widening
  double epd_radius = 0.;   // the finest scale's EPD radius (widened or not)
  Raw_positions raw;        // the positions before smoothing

  /// no noise handling (the paper's criterion): the lengths as prepared
  void keep_as_is(const Prepared_input& in)
  {
    epd_radius = in.mls.radius;
    narrow_mls = in.mls;
  }

  /// estimates the noise of `in`'s cloud and smooths and widens it when it is noisy
  template <typename ConcurrencyTag>
  void resolve(Prepared_input& in)
  {
    noise = smooth_if_noisy<ConcurrencyTag>(in.cloud, smoothing, in.normal_radius, in.normal_radius_of_level,
                                             in.density.level, raw);
    noisy = noise > smoothing.min_noise;
    keep_as_is(in);
    widened = noisy && in.user_radius == 0. && in.user_width == 0.;
    if (widened) {
      widen_for_noise(in.cloud.spacing > 0. ? in.cloud.spacing : 1., noise, smoothing, in.mls, epd_radius);
      in.cloud.query->build_grid(epd_radius);  // the queries' radius (the grid serves radii >= half a cell)
    }
  }

  /// the EPD acceptance of a noisy cloud
  void adjust(Epd_settings& settings) const
  {
    if (!noisy) return;
    settings.noise = noise * settings.spacing;
    // the smoothed noise leaves curvature bumps of 10-20 % on surfaces of constant curvature: a noisy
    // cylinder gave 85 false ridge points at the clean 0.1, 27 at 0.25 (all near its open ends), with
    // the F1 of the quality benchmark's noisy surfaces unchanged to 0.002
    settings.min_contrast = 0.25;
  }

  /// the noise part of the coarser scales' lengths (0: the scales are not widened)
  double widening() const { return widened ? noise : 0.; }
};

/// the EPD settings of the finest scale
inline Epd_settings finest_scale_settings(const Point_cloud& cloud, const Detection_parameters& p,
                                          const Noise_model& model)
{
  Epd_settings settings;
  settings.spacing = cloud.spacing > 0. ? cloud.spacing : 1.;
  settings.radius = model.epd_radius;
  settings.threshold = p.threshold > 0. ? p.threshold : settings.spacing;
  settings.link_length = 2. * settings.spacing;
  settings.screening = p.screening;
  model.adjust(settings);
  if (p.paper) use_paper_criterion(settings);
  return settings;
}

/// the EPD settings of the narrow scale of a widened noisy cloud: those of the finest, within the
/// clean radius
inline Epd_settings narrow_settings(const Epd_settings& finest, const Noise_model& model)
{
  Epd_settings narrow = finest;
  narrow.radius = model.narrow_mls.radius;
  return narrow;
}

/// every scale's results, the subsamples of the coarser ones and the merged feature points
struct Detection_outcome
{
  // of the finest scale, per cloud point: the whole records until they are handed over
  // (detect_features()), then their mean curvatures only, for the merge
  std::vector<Point_curvature> curvatures;
  std::vector<Mean_curvature_record> finest_mean;
  std::vector<Scale_result> scales;         // scales[0]: the finest
  std::vector<std::unique_ptr<Scale_level> > levels;  // levels[k - 1]: the subsample of scale k
  std::vector<Scaled_feature> features;
  std::vector<Scaled_feature> strong_narrow;  // of a widened noisy cloud: strong_narrow_peaks()
};

/*
  The coarser scales: nested grid subsamples of spacing about 2^k rho (internal/Detection/Detection_scales.h),
  each tested with the lengths of the finest scale multiplied by its spacing ratio; the loop stops at
  `scales` or where a subsample gets too small. Returns false when the callback interrupted it.
*/
template <typename ConcurrencyTag>
class Scale_loop
{
  const Prepared_input& m_in;
  const Noise_model& m_model;
  const Epd_settings& m_finest;
  const unsigned int m_scales;
  const double m_coarse_share;  // the share of the progress of the coarser scales
  const bool m_keep_levels;     // the merge reads the subsamples again (refine_sparser_regions())

public:
  Scale_loop(const Prepared_input& in, const Noise_model& model, const Epd_settings& finest, unsigned int scales,
             double coarse_share, bool keep_levels)
    : m_in(in), m_model(model), m_finest(finest), m_scales(scales), m_coarse_share(coarse_share),
      m_keep_levels(keep_levels)
  {}

  bool run(Detection_outcome& out, Progress& progress) const
  {
    const std::vector<unsigned char>& density_level = m_in.density.level;
    for (unsigned int k = 1; k < m_scales; ++k) {
      std::unique_ptr<Scale_level> level(new Scale_level);
      const Scale_level* finer = out.levels.empty() ? nullptr : out.levels.back().get();
      const Point_cloud& support = finer ? finer->cloud : m_in.cloud;
      subsample_on_grid(support, finer ? &finer->source : nullptr, std::ldexp(m_finest.spacing, int(k)), density_level,
                        k, *level);
      if (level->cloud.size() < min_points_per_scale) break;
      build_search_structure<ConcurrencyTag>(level->cloud, 0.);
      const double factor =
        level->cloud.spacing > 0. ? level->cloud.spacing / m_finest.spacing : std::ldexp(1., int(k));
      Scale_result sr;
      sr.settings = scaled(m_finest, factor);
      // scale k takes half of what is left (the last one all of it)
      progress.start_stage(2 * level->cloud.size(), 1. - m_coarse_share * std::ldexp(1., 1 - int(k)),
                           m_coarse_share * std::ldexp(1., -int(k)) * (k + 1 == m_scales ? 2. : 1.));
      // the MLS curvatures of scale k come from the points of scale k - mls_support_lag (see Detection_scales.h)
      const Scale_level* mls_support = k > mls_support_lag ? out.levels[k - mls_support_lag - 1].get() : nullptr;
      const std::vector<Scale_settings> by_level =
        lengths_by_level(Scale_settings{scaled(m_in.mls, factor), sr.settings},
                         Scale_settings{m_model.narrow_mls, m_finest}, m_in.density.spacing, k, m_model.widening(),
                         m_model.smoothing);
      if (!detect_at_scale<ConcurrencyTag>(mls_support ? mls_support->cloud : m_in.cloud,
                                           mls_support ? &mls_support->source : nullptr, *level, by_level,
                                           density_level, k, sr.results, progress))
        return false;
      sr.source = level->source;
      out.scales.push_back(std::move(sr));
      out.levels.push_back(std::move(level));
      // the next scale reads the last subsample and the one mls_support_lag before it: the older
      // ones (their points and search structures) are freed unless the merge needs them
      if (!m_keep_levels && out.levels.size() > mls_support_lag)
        out.levels[out.levels.size() - mls_support_lag - 1].reset();
    }
    if (!m_keep_levels) out.levels.clear();
    return true;
  }
};

/// the curvature and the EPD of every point of the finest scale; false when interrupted
template <typename ConcurrencyTag>
bool detect_finest_scale(const Prepared_input& in, const Epd_settings& settings, double share, Progress& progress,
                         Detection_outcome& out)
{
  const Point_cloud& cloud = in.cloud;
  const std::size_t n = cloud.size();
  progress.start_stage(n, 0., 0.3 * share);
  if (!compute_mls_curvatures<ConcurrencyTag>(cloud, in.mls, out.curvatures, progress)) return false;
  progress.start_stage(n, 0.3 * share, 0.7 * share);
  const std::vector<unsigned char>& density_level = in.density.level;
  out.scales.resize(1);
  out.scales[0].settings = settings;
  return out.scales[0].results.fill<ConcurrencyTag>(n, [&](std::size_t i) {
    thread_local Epd_buffers buffers;
    return undersampled(density_level, i, 0) ? undersampled_epd_point() : epd_at(cloud, out.curvatures, i, settings, buffers);
  }, progress);
}

/// the feature points of the scales merged; on a noisy cloud located at the clean scale and settled
template <typename ConcurrencyTag>
void merge_feature_points(const Prepared_input& in, const Noise_model& model, const Epd_settings& settings,
                          Detection_outcome& out)
{
  const Point_cloud& cloud = in.cloud;
  const std::vector<unsigned char>& density_level = in.density.level;
  const std::size_t first_scale = first_kept_scale(out.scales, model.noisy);
  merge_scales(cloud.points, out.scales, first_scale, density_level, out.features);
  centre_on_plateaus<ConcurrencyTag>(cloud, out.finest_mean, settings.radius / settings.spacing, out.features);
  if (!model.noisy) return;
  if (model.epd_radius != model.narrow_mls.radius) {  // widened: the clean scale locates what the widened one found
    const Epd_settings narrow = narrow_settings(settings, model);
    add_unmatched_features(out.strong_narrow, settings.spacing, out.features);
    refine_noisy_positions<ConcurrencyTag>(cloud, model.narrow_mls, narrow, settings.threshold, 5. * settings.spacing,
                                           out.features);
    if (!density_level.empty())
      refine_sparser_regions<ConcurrencyTag>(out.levels, out.scales, density_level, model.narrow_mls, narrow,
                                             settings.threshold, 5. * settings.spacing, out.features);
  }
  pool_with_next_scale(out.scales, first_scale, out.features);
  settle_noisy_features(model.raw, settings.spacing, out.features, density_level);
}

/// hands the finest scale's curvature records to `take` and keeps their mean curvatures only
template <typename TakeCurvatures>
void hand_over_finest_curvatures(Detection_outcome& out, TakeCurvatures& take)
{
  take(static_cast<const std::vector<Point_curvature>&>(out.curvatures));
  out.finest_mean.resize(out.curvatures.size());
  for (std::size_t i = 0; i < out.curvatures.size(); ++i)
    out.finest_mean[i] = Mean_curvature_record{out.curvatures[i].c.mean, out.curvatures[i].status};
  std::vector<Point_curvature>().swap(out.curvatures);
}

/*
  The detection on a prepared input (prepare_input() with the density levels asked for): the scales
  afforded, the noise model, the finest scale, the coarser ones and the merge. Returns false when the
  callback interrupted it. Once the finest scale is done, its curvature records go to
  `take_curvatures` (called once, with one record per cloud point) and are freed: the detection keeps
  their mean curvatures only, and the records of every point (112 bytes) are the largest array of the
  coarser scales and of the merge otherwise.
*/
template <typename ConcurrencyTag, typename TakeCurvatures>
bool detect_features(Prepared_input& in, const Detection_parameters& p, Progress& progress, Detection_outcome& out,
                     TakeCurvatures take_curvatures)
{
  const unsigned int affordable = affordable_scales(in.cloud.size(), in.density.level);
  const unsigned int scales = p.paper ? 1u : p.scales > 0 ? (std::min)(p.scales, affordable) : affordable;
  limit_levels(scales - 1, in.density.level);
  Noise_model model;
  if (p.paper) model.keep_as_is(in);
  else model.resolve<ConcurrencyTag>(in);
  const Epd_settings settings = finest_scale_settings(in.cloud, p, model);
  // progress: the finest scale, then each coarser one (about as much work as the finest curvature
  // step: 4^-k points with 4^k neighbours each)
  const double coarse_share = scales > 1 ? 0.3 : 0.;
  // a widened noisy cloud: the narrow scale too, a fifth of the work of the widened finest (its
  // neighbourhoods within 3 rho against 7 rho: 7-18 % more time in all, Detection_smoothing.h)
  const bool narrow = model.epd_radius != model.narrow_mls.radius;
  const double finest_share = (1. - coarse_share) * (narrow ? 0.8 : 1.);
  if (!detect_finest_scale<ConcurrencyTag>(in, settings, finest_share, progress, out)) return false;
  hand_over_finest_curvatures(out, take_curvatures);
  if (narrow) {
    progress.start_stage(2 * in.cloud.size(), finest_share, 0.25 * finest_share);  // curvature, then EPD
    if (!strong_narrow_peaks<ConcurrencyTag>(in.cloud, model.narrow_mls, narrow_settings(settings, model),
                                             in.density.level, settings.threshold,
                                             model.smoothing.min_narrow_strength, progress, out.strong_narrow))
      return false;
  }
  // the subsamples of the coarser scales serve the merge on noisy clouds of several densities only
  const bool keep_levels = model.noisy && narrow && !in.density.level.empty();
  if (!Scale_loop<ConcurrencyTag>(in, model, settings, scales, coarse_share, keep_levels).run(out, progress))
    return false;
  merge_feature_points<ConcurrencyTag>(in, model, settings, out);
  return true;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_ENGINE_H
