// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_SCALES_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_SCALES_H

#include <CGAL/Ridge_valley_3/internal/Detection/Epd_fit.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Epd_results.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_curvature.h>
#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>

#include <CGAL/for_each.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  Why several scales: the EPD fit sees a feature only if the curvature varies measurably across
  its neighbourhood. With r = 3 rho, doubling the density halves r, so the profile drop across r
  falls four-fold while the curvature noise stays: a ridge that is found in 20k points is lost in
  100k (measured on the paper's sine surface: 270 points at 23k, 1 at 92k, 3 at 365k). Scale k
  repeats the whole test on a subsample of spacing about 2^k rho, with every length (r, h, tau,
  screening link) multiplied by the same factor and the MLS curvature of the subsample's points
  computed from many more points than the subsample holds (all input points up to scale 2, then
  the points of scale k - 2: see mls_support_lag; computing it from the scale k - 1 subsample
  instead was measured: at 365k points, 13 instead of 261 feature points at the scale that
  resolves the sine surface). Features come from the finest scale that resolves
  them. The subsamples are nested: scale k is a grid subsample of scale k - 1.
*/
struct Scale_level
{
  Point_cloud cloud;                // the subsample, in the recentred frame of the full cloud
  std::vector<std::size_t> source;  // index of each subsample point in the full cloud, increasing
};

/// fewest points a coarser scale must keep to be worth testing (below, a feature line spans few samples)
constexpr std::size_t min_points_per_scale = 1000;
/// most scales tested (2^7 rho covers any cloud that has min_points_per_scale points at that scale)
constexpr unsigned int max_number_of_scales = 8;

/*
  Number of scales that a cloud of `n` points can afford: scale k keeps about n / 4^k points, and
  all the points of a sparser region (`levels`, Density_levels.h; empty: none) up to its level L,
  then a quarter per scale, so that such a region gets as many scales as a cloud of its density alone.
*/
inline unsigned int affordable_scales(std::size_t n, const std::vector<unsigned char>& levels = {})
{
  std::vector<double> at_level(max_number_of_scales, 0.);
  if (levels.empty()) at_level[0] = double(n);
  for (unsigned char l : levels) at_level[(std::min)(std::size_t(l), at_level.size() - 1)] += 1.;
  unsigned int k = 1;
  auto kept_at = [&](unsigned int scale) {
    double kept = 0.;
    for (unsigned int l = 0; l < at_level.size(); ++l) kept += std::ldexp(at_level[l], -2 * int(scale > l ? scale - l : 0));
    return kept;
  };
  while (k < max_number_of_scales && kept_at(k) >= double(min_points_per_scale)) ++k;
  return k;
}

/// the largest cell index of subsample_on_grid(), 2^62
constexpr double cell_index_bound = 4611686018427387904.;

/*
  Grid subsample of `finer` (the full cloud when `finer_source` is null, else a scale whose points
  have these full-cloud indices): per occupied cube of side `cell`, the point nearest the cube's
  centre (lowest index on ties), listed in increasing index order; the points whose density level
  (`levels`, by full-cloud index; empty: all 0) is at least `keep_level` are all kept: their region is
  already sampled at this scale's spacing. Deterministic and independent of threads.
*/
inline void subsample_on_grid(const Point_cloud& finer, const std::vector<std::size_t>* finer_source,
                              double cell, const std::vector<unsigned char>& levels, unsigned int keep_level,
                              Scale_level& level)
{
  struct Key_hash
  {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const
    {
      // unsigned: wraps where the signed product would overflow (undefined)
      return std::size_t(std::uint64_t(k[0]) * 73856093u) ^ std::size_t(std::uint64_t(k[1]) * 19349663u) ^
             std::size_t(std::uint64_t(k[2]) * 83492791u);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::pair<double, std::size_t>, Key_hash> best;
  best.reserve(finer.size() / 2);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < finer.size(); ++i) {
    if (!levels.empty() && levels[finer_source ? (*finer_source)[i] : i] >= keep_level) {
      kept.push_back(i);
      continue;
    }
    const Dpoint& p = finer.points[i];
    std::array<std::int64_t, 3> key;
    double d2 = 0.;
    for (int c = 0; c < 3; ++c) {
      // clamped before the conversion, undefined beyond the range of std::int64_t (a tiny cell, a far
      // point): the cells beyond 2^62 merge, which only thins a subsample there
      const double q = (std::max)(-cell_index_bound, (std::min)(cell_index_bound, std::floor(p[c] / cell)));
      key[std::size_t(c)] = std::int64_t(q);
      const double off = p[c] - (q + 0.5) * cell;
      d2 += off * off;
    }
    const auto it = best.find(key);
    if (it == best.end()) best.emplace(key, std::make_pair(d2, i));
    else if (d2 < it->second.first) it->second = std::make_pair(d2, i);
  }
  for (const auto& kv : best) kept.push_back(kv.second.second);
  std::sort(kept.begin(), kept.end());
  level.source.clear();
  level.cloud.points.clear();
  level.cloud.normals.clear();
  level.cloud.normal_unknown.clear();
  level.cloud.jet_normals.clear();
  for (std::size_t i : kept) {
    level.source.push_back(finer_source ? (*finer_source)[i] : i);
    level.cloud.points.push_back(finer.points[i]);
    level.cloud.normals.push_back(finer.normals[i]);
    if (!finer.normal_unknown.empty()) level.cloud.normal_unknown.push_back(finer.normal_unknown[i]);
    if (!finer.jet_normals.empty()) level.cloud.jet_normals.push_back(finer.jet_normals[i]);
  }
  level.cloud.offset = finer.offset;
  level.cloud.normals_estimated = finer.normals_estimated;
}

/// whether full-cloud point `i` lies in a region too sparse for scale `scale` (its density level,
/// Density_levels.h, above the scale)
inline bool undersampled(const std::vector<unsigned char>& levels, std::size_t i, unsigned int scale)
{
  return !levels.empty() && levels[i] > scale;
}

/// settings of scale `factor`: every length of the finest scale multiplied by `factor`
inline Mls_settings scaled(const Mls_settings& s, double factor)
{
  Mls_settings out = s;
  out.radius *= factor;
  out.width *= factor;
  return out;
}

inline Epd_settings scaled(const Epd_settings& s, double factor)
{
  Epd_settings out = s;
  out.radius *= factor;
  out.spacing *= factor;
  out.threshold *= factor;
  out.link_length *= factor;
  return out;
}

/*
  The MLS curvatures of scale k are computed from the points of scale k - mls_support_lag (all input
  points for k <= mls_support_lag): the Gaussian of scale k still averages about 16 times more points
  than the subsample of scale k holds (about 500 at the default radius), while each coarser scale
  costs a quarter of the one before instead of a full pass over the input. At 10^6 points the seven
  coarser scales take more time than the finest one when each reads every input point. A lag of 2
  against 3 (scale 3 from scale 1 or from the input): sine surface at 10^6 points, 175 against 166
  feature points, precision 1.000 against 0.994, scale 3 in 0.19 s against 0.72 s with 2 threads; the
  same at 10^5 and 3.65 10^5 points (a lag of 1 loses the lines: 13 against 261 points at 3.65 10^5).
*/
constexpr unsigned int mls_support_lag = 2;

/// the lengths of one scale's fits
struct Scale_settings
{
  Mls_settings mls;
  Epd_settings epd;
};

/*
  EPD test of every point of a coarser scale: MLS curvature of the subsample's points from the
  points of `support` (the full cloud when `support_source` is null, else a finer scale whose
  points have these full-cloud indices, increasing), then the EPD fits among the subsample's
  points. The points whose density level (`levels`, by full-cloud index; empty: all 0) exceeds
  `scale` are UNDERSAMPLED; the others take the lengths of their level, `by_level[level]`
  (lengths_by_level() in Detection_smoothing.h; a single entry: the same for all).
  `results[i]` belongs to `level.source[i]`. Returns false if the callback interrupted the computation.
*/
template <typename ConcurrencyTag>
bool detect_at_scale(const Point_cloud& support, const std::vector<std::size_t>* support_source,
                     const Scale_level& level, const std::vector<Scale_settings>& by_level,
                     const std::vector<unsigned char>& levels, unsigned int scale,
                     Epd_results& results, Progress& progress)
{
  const std::size_t n = level.cloud.size();
  auto lengths_of = [&](std::size_t i) -> const Scale_settings& {
    return by_level[levels.empty() ? 0 : (std::min)(std::size_t(levels[level.source[i]]), by_level.size() - 1)];
  };
  std::vector<Point_curvature> curvatures(n);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    thread_local Curvature_buffers buffers;
    // the scales are nested: the point is in the support, found by its full-cloud index
    const std::size_t j = support_source
      ? std::size_t(std::lower_bound(support_source->begin(), support_source->end(), level.source[i]) -
                    support_source->begin())
      : level.source[i];
    curvatures[i] = mls_curvature_at(support, j, lengths_of(i).mls, buffers);
    return progress.step();
  });
  if (progress.interrupted()) return false;
  return results.fill<ConcurrencyTag>(n, [&](std::size_t i) {
    thread_local Epd_buffers buffers;
    return undersampled(levels, level.source[i], scale) ? undersampled_epd_point()
                                                        : epd_at(level.cloud, curvatures, i, lengths_of(i).epd, buffers);
  }, progress);
}

/// The EPD results of one scale.
struct Scale_result
{
  Epd_results results;
  std::vector<std::size_t> source;  // full-cloud index of each result (empty: the identity)
  Epd_settings settings;            // lengths of the scale
  std::size_t source_of(std::size_t i) const { return source.empty() ? i : source[i]; }
  bool is_feature(std::size_t i) const
  {
    return results[i].status == Epd_point::PEAK && results[i].epd < settings.threshold;
  }
};

/// An accepted feature point, in the recentred frame, with the scale that found it.
struct Scaled_feature
{
  Epd_point epd;
  std::size_t source = 0;  // index in the full cloud
  double spacing = 0.;     // sampling spacing of its scale
  bool plateau = false;    // it took a plateau (claim_plateaus()): to be centred
};

/*
  The share of the feature points of `fine` that `coarse` confirms: a feature point of the same type
  within one spacing of `coarse`. On a noisy cloud the curvature noise of a scale falls by about 8
  per doubling (h^-2 and four times the points under the Gaussian) while a feature's curvature drop
  across r grows by 4: where the features are broad compared to rho, the finest scales see noise
  only. Measured on the noisy sine surface (0.2 rho, scales 0, 1, 2, 3): at 20k points 0.83, 0.85;
  at 100k 0.26, 0.91, 0.85; at 10^6 0.03, 0.00, 0.00, 0.91. A scale that resolves the lines agrees
  with the next one; one that sees noise does not (0.26 or less). The lowest agreement of a resolving
  scale seen: 0.57 at the two close ridges of the quality benchmark (scale 1 merges them), hence the
  bound 0.4 (min_noisy_scale_agreement). Between the two regimes (the sine at 50k points: 0.65) the
  finest scale is kept and mixes noise peaks with the lines (precision 0.69).
*/
inline double scale_agreement(const Scale_result& fine, const Scale_result& coarse)
{
  std::vector<Dpoint> confirming;
  std::vector<int> type;
  for (std::size_t j = 0; j < coarse.results.size(); ++j)
    if (coarse.is_feature(j)) {
      confirming.push_back(coarse.results[j].position);
      type.push_back(coarse.results[j].type);
    }
  std::size_t features = 0, confirmed = 0;
  std::unique_ptr<Neighbor_query> query;  // none for no confirming point
  if (!confirming.empty()) query.reset(new Neighbor_query(confirming));
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < fine.results.size(); ++i) {
    if (!fine.is_feature(i)) continue;
    ++features;
    if (!query) continue;
    query->in_radius(fine.results[i].position, coarse.settings.spacing, near);
    for (std::size_t j : near)
      if (type[j] == fine.results[i].type) { ++confirmed; break; }
  }
  return features > 0 ? double(confirmed) / double(features) : 1.;
}

/// the least agreement (scale_agreement()) of a noisy cloud's scale with the next one that keeps it
constexpr double min_noisy_scale_agreement = 0.4;

/// whether two feature points can belong to one line: same type, tangents within 30 degrees
inline bool on_one_line(const Epd_point& a, const Epd_point& b)
{
  static const double min_cos = std::cos(CGAL_PI / 6.);
  return a.type == b.type && std::abs(a.tangent * b.tangent) >= min_cos;
}

/*
  The share of the feature points of a scale that lie on a line of their own scale: at least two
  others on_one_line() with it, ahead or behind along its tangent by more than half a spacing and
  within three spacings, and less than half a spacing off the line through it. It answers, without
  a judge, the question that scale_agreement() asks the next scale: a scale that sees noise finds
  peaks in short arcs and scattered bumps, one that resolves the features finds lines. It matters
  where the next scale cannot judge: its r spans several close lines, which it merges or misses
  (the quality benchmark's two ridges 3 sigma apart, five lines 4.5 rho apart, 0.2 rho of noise,
  estimated normals: the next scale keeps 137 feature points against 2990, agreement 0.10, and the
  finest scale was left out for it: F1 0.006). Measured on the noisy sine surface (0.2 rho), scales
  that see noise: 0.78 at 92k points, 0.77 (scale 0) and 0.61 (scale 1) at 370k, 0.71 / 0.55 /
  0.74 at 10^6; scales that resolve lines, over the quality benchmark's surfaces clean and noisy
  with exact and estimated normals: 0.90 to 1.00 (two ridges above: 0.998). Hence the bound 0.85.
*/
inline double line_coherence(const Scale_result& scale)
{
  std::vector<std::size_t> feature;
  std::vector<Dpoint> positions;
  for (std::size_t j = 0; j < scale.results.size(); ++j)
    if (scale.is_feature(j)) {
      feature.push_back(j);
      positions.push_back(scale.results[j].position);
    }
  if (feature.empty()) return 1.;
  const double s = scale.settings.spacing;
  const Neighbor_query query(positions);
  std::vector<std::size_t> near;
  std::size_t on_lines = 0;
  for (std::size_t a = 0; a < feature.size(); ++a) {
    const Epd_point& e = scale.results[feature[a]];
    query.in_radius(e.position, 3. * s, near);
    int along_line = 0;
    for (std::size_t b : near) {
      const Epd_point& f = scale.results[feature[b]];
      if (b == a || !on_one_line(e, f)) continue;
      const Dvector d = f.position - e.position;
      const double along = d * e.tangent;
      if (std::abs(along) > 0.5 * s && (d - along * e.tangent).squared_length() < 0.25 * s * s) ++along_line;
    }
    if (along_line >= 2) ++on_lines;
  }
  return double(on_lines) / double(feature.size());
}

/// the least line_coherence() of a scale that a noisy cloud keeps whatever the next scale says
constexpr double min_line_coherence = 0.85;

/*
  The finest scale kept: on a noisy cloud, the first that agrees with the next one or whose feature
  points form lines. The coarsest scale has no judge and is kept only if its points form lines; when
  no scale qualifies, nothing tells the lines from the noise and the finest scale is kept, as on a
  clean cloud. Measured on joint (random samples, sigma = 1 rho, 0.2 rho of noise, exact normals):
  scale 0 agreement 0.289, coherence 0.841; scale 1 (133 feature points against 1042) agreement 0.000,
  coherence 0.842; scale 2 (39 points) coherence 0.769. From scale 2 on the points score F1 0.000, from
  scale 0 0.660.
*/
inline std::size_t first_kept_scale(const std::vector<Scale_result>& scales, bool noisy)
{
  if (!noisy) return 0;
  for (std::size_t k = 0; k < scales.size(); ++k) {
    const bool agrees = k + 1 < scales.size() && scale_agreement(scales[k], scales[k + 1]) >= min_noisy_scale_agreement;
    if (agrees || line_coherence(scales[k]) >= min_line_coherence) return k;
  }
  return 0;
}

/*
  Plateaus: where a feature's curvature is nearly constant across many spacings (a fillet of
  constant radius), the scales too fine to see the feature whole find peaks that do not drop on
  both sides (Epd_point::side_drop, below plateau_side_drop): a parabola fitted where the
  neighbourhood reaches the plateau's border on one side only, or a centre seen by symmetry only.
  A feature point of a coarser scale that is a resolved peak there (side drop at least
  resolved_side_drop) claims the finer feature points of its type within its r across its line and
  its spacing along it when their median side drop is that of a plateau: they are left out and the
  claiming point stays whatever the finer scales hold (a resolved point with no finer point of its
  type in that window is a plateau that the finer scales miss: it is judged by the other rules but
  centred as well, centre_on_plateaus()). The scales are visited finest first and
  each looks at the finer points still in play, so a line is taken by the first scale that
  resolves it. Measured on an area-uniform rounded box (fillet radius 0.1, 2 x 1.5 x 1): median
  side drop of the finest scale's feature points 0.10 at 10^5 points (4 rho either side of the
  fillet's centre), 0.43 at 2 10^4 (at the centre); of the scale that sees the fillet whole 0.97
  and 1.05.
*/
constexpr double plateau_side_drop = 0.5;
constexpr double resolved_side_drop = 0.8;

/// what claim_plateaus() decided for a feature point
enum class Plateau_role : char
{
  NONE,     // no plateau business: the other rules judge it
  CLAIMED,  // a finer point of a plateau that a coarser scale took: left out
  TAKES,    // the coarser point that took it: kept, centred
  ALONE     // a resolved peak with no finer point of its type in its window: judged by the other rules, centred
};

/*
  role[k][i]: the role of point i of scale k. `levels`: the density levels (Density_levels.h; empty:
  all 0). A point of a sparser region at the region's finest scale is never ALONE: the finer scales
  report nothing there, and centre_on_plateaus() would move it by the finest scale's curvatures, too
  narrow for the region (the clean sine with one half 4 times sparser: the ridge's points 1-1.7 rho off
  toward the dense half, none in the sparse half alone).
*/
inline void claim_plateaus(const std::vector<Scale_result>& scales, std::size_t first,
                           const std::vector<unsigned char>& levels, std::vector<std::vector<Plateau_role> >& role)
{
  role.assign(scales.size(), std::vector<Plateau_role>());
  for (std::size_t k = 0; k < scales.size(); ++k) role[k].assign(scales[k].results.size(), Plateau_role::NONE);
  std::vector<std::size_t> near;
  std::vector<double> drops;
  for (std::size_t k = first + 1; k < scales.size(); ++k) {
    std::vector<Dpoint> positions;  // the finer feature points still in play
    std::vector<std::pair<std::size_t, std::size_t> > ids;
    for (std::size_t j = first; j < k; ++j)
      for (std::size_t i = 0; i < scales[j].results.size(); ++i)
        if (scales[j].is_feature(i) && role[j][i] != Plateau_role::CLAIMED) {
          positions.push_back(scales[j].results[i].position);
          ids.push_back(std::make_pair(j, i));
        }
    if (positions.empty()) continue;
    const Neighbor_query query(positions);
    std::vector<std::pair<std::size_t, std::size_t> > taken;
    const Scale_result& sc = scales[k];
    for (std::size_t i = 0; i < sc.results.size(); ++i) {
      const Epd_point& e = sc.results[i];
      if (!sc.is_feature(i) || !(e.side_drop >= resolved_side_drop)) continue;
      query.in_radius(e.position, sc.settings.radius, near);
      drops.clear();
      const std::size_t before = taken.size();
      for (std::size_t m : near) {
        const Epd_point& f = scales[ids[m].first].results[ids[m].second];
        if (f.type != e.type || std::abs((f.position - e.position) * e.tangent) > sc.settings.spacing) continue;
        drops.push_back(f.side_drop);
        taken.push_back(ids[m]);
      }
      if (drops.empty()) {
        if (!undersampled(levels, sc.source_of(i), unsigned(k - 1))) role[k][i] = Plateau_role::ALONE;
        continue;
      }
      std::nth_element(drops.begin(), drops.begin() + std::ptrdiff_t(drops.size() / 2), drops.end());
      if (drops[drops.size() / 2] < plateau_side_drop) role[k][i] = Plateau_role::TAKES;
      else taken.resize(before);
    }
    for (const auto& t : taken) role[t.first][t.second] = Plateau_role::CLAIMED;
  }
}

/*
  Combines the features of all scales (finest first), sorted by source index:
  - persistence: a mild feature of scale k < K (K the coarsest; mild: its fitted profile drops by
    less than its peak value across r, contrast < 1; a crease, whose curvature vanishes within r,
    is its own evidence: near the corners of a rounded box the doubled scale misses it) is dropped
    if scale k + 1 has a say
    there (one of its points within 2 of its spacings has a sound fit: not degenerate, not on a
    border) and predicts no peak of the same type within that distance (a point of scale k + 1
    whose fit is a PEAK with EPD below its r: the extremum it extrapolates). A curvature bump made
    by sampling noise at scale k (measured: 219 off-line points at 100k points on an anisotropic
    grid of the sine surface; on a randomly sampled sphere of 20k points, 265 false points at one
    scale, 19 with the scales: the strong bumps of contrast >= 1 stay) does not survive the doubled
    Gaussian width; a ridge does. Where the coarser fits are all degenerate or on borders (its r
    exceeds the part), the finer scale decides alone.
  - noisy clouds: the scales finer than the first one that agrees with the next (scale_agreement())
    are left out.
  - plateaus: see claim_plateaus().
  - support: a feature of scale k > 0 is dropped if at least 3 kept features of finer scales and
    of the same type lie within its r across their line and within its spacing along it. A finer
    scale that resolves a line gives about two points per sampling interval of its own, hence 8
    or more in that window; one that sees a line only here and there (noise) leaves the gaps to
    the coarser scale.
*/
inline void merge_scales(const std::vector<Dpoint>& points, const std::vector<Scale_result>& scales,
                         std::size_t first, const std::vector<unsigned char>& levels,
                         std::vector<Scaled_feature>& features)
{
  constexpr std::size_t min_support = 3;
  features.clear();
  std::vector<std::vector<Plateau_role> > role;
  claim_plateaus(scales, first, levels, role);
  std::vector<std::size_t> near;
  // `first`: first_kept_scale() (noisy: the finer scales, which do not agree with the next one, see noise only)
  for (std::size_t k = first; k < scales.size(); ++k) {
    const Scale_result& sc = scales[k];
    // peaks predicted by the next coarser scale
    std::vector<Dpoint> predicted;
    std::vector<int> predicted_type;
    std::vector<Dpoint> sound;  // points of the next coarser scale with a sound fit
    std::unique_ptr<Neighbor_query> next, judges;
    double persistence = 0.;
    if (k + 1 < scales.size()) {
      const Scale_result& up = scales[k + 1];
      for (std::size_t j = 0; j < up.results.size(); ++j) {
        const Epd_point& e = up.results[j];
        if (e.status == Epd_point::PEAK && e.epd <= up.settings.radius) {
          predicted.push_back(e.position);
          predicted_type.push_back(e.type);
        }
        if (e.status != Epd_point::DEGENERATE && e.status != Epd_point::BORDER && e.status != Epd_point::UNDERSAMPLED)
          sound.push_back(points[up.source_of(j)]);
      }
      if (!predicted.empty()) next.reset(new Neighbor_query(predicted));
      if (!sound.empty()) judges.reset(new Neighbor_query(sound));
      persistence = 2. * up.settings.spacing;
    }
    // features of the finer scales, for the support rule (indexed before this scale adds any)
    std::vector<Dpoint> finer;
    for (const Scaled_feature& f : features) finer.push_back(f.epd.position);
    std::unique_ptr<Neighbor_query> query;
    if (k > 0 && !finer.empty()) query.reset(new Neighbor_query(finer));

    for (std::size_t i = 0; i < sc.results.size(); ++i) {
      if (!sc.is_feature(i) || role[k][i] == Plateau_role::CLAIMED) continue;
      const Epd_point& e = sc.results[i];
      if (role[k][i] == Plateau_role::TAKES) {
        features.push_back(Scaled_feature{e, sc.source_of(i), sc.settings.spacing, true});
        continue;
      }
      if (judges && e.contrast < 1.) {
        judges->in_radius(e.position, persistence, near);
        if (!near.empty()) {
          bool persists = false;
          if (next) {
            next->in_radius(e.position, persistence, near);
            for (std::size_t j : near)
              if (predicted_type[j] == e.type) { persists = true; break; }
          }
          if (!persists) continue;
        }
      }
      std::size_t support = 0;
      if (query) {
        query->in_radius(e.position, sc.settings.radius, near);
        for (std::size_t j : near) {
          const Epd_point& f = features[j].epd;
          if (f.type == e.type &&
              std::abs((e.position - f.position) * f.tangent) <= sc.settings.spacing)
            ++support;
        }
      }
      if (support < min_support)
        features.push_back(Scaled_feature{e, sc.source_of(i), sc.settings.spacing, role[k][i] == Plateau_role::ALONE});
    }
  }
  std::stable_sort(features.begin(), features.end(),
                   [](const Scaled_feature& a, const Scaled_feature& b) { return a.source < b.source; });
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_SCALES_H
