// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_SCALES_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_SCALES_H

#include <CGAL/Ridge_valley_3/internal/Epd_fit.h>
#include <CGAL/Ridge_valley_3/internal/Mls_curvature.h>
#include <CGAL/Ridge_valley_3/internal/Point_cloud.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>

#include <CGAL/for_each.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>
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
  computed from ALL input points (noise is averaged over 4^k times more points; computing it from
  the scale k - 1 subsample instead was measured: at 365k points, 13 instead of 261 feature points
  at the scale that resolves the sine surface). Features come from the finest scale that resolves
  them. The subsamples are nested: scale k is a grid subsample of scale k - 1.
*/
struct Scale_level
{
  Point_cloud cloud;                // the subsample, in the recentred frame of the full cloud
  std::vector<std::size_t> source;  // index of each subsample point in the full cloud, increasing
  double factor = 1.;               // spacing of the subsample / spacing of the full cloud
};

/// fewest points a coarser scale must keep to be worth testing (below, a feature line spans few samples)
constexpr std::size_t min_points_per_scale = 1000;
/// most scales tested (2^7 rho covers any cloud that has min_points_per_scale points at that scale)
constexpr unsigned int max_number_of_scales = 8;

/// number of scales that a cloud of `n` points can afford: scale k keeps about n / 4^k points
inline unsigned int affordable_scales(std::size_t n)
{
  unsigned int k = 1;
  double kept = double(n) / 4.;
  while (k < max_number_of_scales && kept >= double(min_points_per_scale)) { ++k; kept /= 4.; }
  return k;
}

/*
  Grid subsample of `finer` (the full cloud when `finer_source` is null, else a scale whose points
  have these full-cloud indices): per occupied cube of side `cell`, the point nearest the cube's
  centre (lowest index on ties), listed in increasing index order. Deterministic and independent
  of threads.
*/
inline void subsample_on_grid(const Point_cloud& finer, const std::vector<std::size_t>* finer_source,
                              double cell, Scale_level& level)
{
  struct Key_hash
  {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const
    {
      return std::size_t(k[0] * 73856093) ^ std::size_t(k[1] * 19349663) ^ std::size_t(k[2] * 83492791);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::pair<double, std::size_t>, Key_hash> best;
  best.reserve(finer.size() / 2);
  for (std::size_t i = 0; i < finer.size(); ++i) {
    const Dpoint& p = finer.points[i];
    std::array<std::int64_t, 3> key;
    double d2 = 0.;
    for (int c = 0; c < 3; ++c) {
      const double q = std::floor(p[c] / cell);
      key[std::size_t(c)] = std::int64_t(q);
      const double off = p[c] - (q + 0.5) * cell;
      d2 += off * off;
    }
    const auto it = best.find(key);
    if (it == best.end()) best.emplace(key, std::make_pair(d2, i));
    else if (d2 < it->second.first) it->second = std::make_pair(d2, i);
  }
  std::vector<std::size_t> kept;
  for (const auto& kv : best) kept.push_back(kv.second.second);
  std::sort(kept.begin(), kept.end());
  level.source.clear();
  level.cloud.points.clear();
  level.cloud.normals.clear();
  for (std::size_t i : kept) {
    level.source.push_back(finer_source ? (*finer_source)[i] : i);
    level.cloud.points.push_back(finer.points[i]);
    level.cloud.normals.push_back(finer.normals[i]);
  }
  level.cloud.offset = finer.offset;
  level.cloud.normals_estimated = finer.normals_estimated;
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
  EPD test of every point of a coarser scale: MLS curvature of the subsample's points from all
  points of `full`, then the EPD fits among the subsample's points. `results[i]` belongs to
  `level.source[i]`. Returns false if the callback interrupted the computation.
*/
template <typename ConcurrencyTag>
bool detect_at_scale(const Point_cloud& full, const Scale_level& level, const Mls_settings& mls,
                     const Epd_settings& epd, std::vector<Epd_point>& results, Progress& progress)
{
  const std::size_t n = level.cloud.size();
  std::vector<Point_curvature> curvatures(n);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    thread_local std::vector<std::size_t> idx;
    thread_local Local_neighborhood nb;
    curvatures[i] = mls_curvature_at(full, level.source[i], mls, idx, nb);
    return progress.step();
  });
  if (progress.interrupted()) return false;
  results.assign(n, Epd_point());
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    thread_local Epd_buffers buffers;
    results[i] = epd_at(level.cloud, curvatures, i, epd, buffers);
    return progress.step();
  });
  return !progress.interrupted();
}

/// An accepted feature point, in the recentred frame, with the scale that found it.
struct Scaled_feature
{
  Epd_point epd;
  std::size_t source = 0;  // index in the full cloud
  double spacing = 0.;     // sampling spacing of its scale
};

/*
  Adds the peaks of one scale to `accepted` (the features of the finer scales), except those that
  finer features of the same type already explain: at least `min_support` of them within `reach`
  (the scale's neighbourhood radius: the same line seen by a wider fit, or two close lines merged
  by it) across their line and within `spacing` along it. A finer scale that resolves a line gives
  about two points per sampling interval of its own, hence 8 or more in that window; one that
  sees a line only here and there (noise) leaves the gaps to the coarser scale.
*/
inline void add_coarser_features(const std::vector<Epd_point>& results, const std::vector<std::size_t>& source,
                                 double threshold, double spacing, double reach,
                                 std::vector<Scaled_feature>& accepted)
{
  constexpr std::size_t min_support = 3;
  std::vector<Dpoint> finer;
  for (const Scaled_feature& f : accepted) finer.push_back(f.epd.position);
  const std::size_t n_finer = accepted.size();
  std::unique_ptr<Neighbor_query> query;
  if (!finer.empty()) query.reset(new Neighbor_query(finer));
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Epd_point& e = results[i];
    if (e.status != Epd_point::PEAK || !(e.epd < threshold)) continue;
    std::size_t support = 0;
    if (query) {
      query->in_radius(e.position, reach, near);
      for (std::size_t j : near) {
        const Epd_point& f = accepted[j].epd;
        if (j < n_finer && f.type == e.type && std::abs((e.position - f.position) * f.tangent) <= spacing)
          ++support;
      }
    }
    if (support < min_support) accepted.push_back(Scaled_feature{e, source[i], spacing});
  }
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_SCALES_H
