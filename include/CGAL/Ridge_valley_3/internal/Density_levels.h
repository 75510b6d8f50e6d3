// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_DENSITY_LEVELS_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_DENSITY_LEVELS_H

// Density levels: where a part of the cloud is sampled more sparsely than the rest (a second scan
// from farther away, a mesh refined elsewhere), the finest scale's lengths (r = 3 rho, h = rho) are
// too short for it, and the scales of the detection are offset there (Detection_scales.h).

#include <CGAL/Ridge_valley_3/internal/Point_cloud.h>

#include <CGAL/for_each.h>
#include <CGAL/Iterator_range.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  The level of a point is the number of halvings of the density from the densest part of the
  cloud to the point's region: round(log2(s / s0)), at least 0, where s is the point's own spacing
  (the mean distance to its 6 nearest other positions) smoothed by density_smoothing_rounds median
  filters over itself and those 6 (each round widens the filter by one ring of neighbours, at any
  density), and s0 the median of the smoothed spacings. A connected part (through the 6 nearest) of
  level at least L with fewer than min_density_region_points points is level L - 1: the corners and
  borders of a uniform sample, whose one-sided neighbourhoods are sparser, are no region of their own.
  A region of level L is the finest scale's sampling thinned by about 4^L: scale L is its finest scale
  (it keeps every point of the region, subsample_on_grid()) and the finer scales, whose lengths are
  shorter than its spacing, report nothing there.
*/
constexpr int density_smoothing_rounds = 3;
constexpr int density_mean_rounds = 8;
constexpr std::size_t min_density_region_points = 200;
constexpr int density_dilation_rounds = 2;
constexpr double density_level_bound = 0.75;

struct Density_levels
{
  std::vector<unsigned char> level;  // per point; empty when all are level 0
  // per level, the mean own spacing of its points (trimmed_mean_spacing(); 0 for a level without point):
  // the spacing of the region as a cloud of its own
  std::vector<double> spacing;
};

/// the median of `v` (modified)
inline float median_in_place(std::vector<float>& v)
{
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// the root of `i` in the union-find forest `parent` (paths halved on the way)
inline std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i)
{
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// lowers to L - 1 the points of the connected parts of level >= L smaller than min_density_region_points
inline void drop_small_regions(const std::vector<std::uint32_t>& nearest, const std::vector<unsigned char>& count,
                               std::size_t k, std::vector<unsigned char>& level)
{
  const std::size_t n = level.size();
  const unsigned char top = *std::max_element(level.begin(), level.end());
  std::vector<std::uint32_t> parent(n), size(n);
  for (unsigned char L = top; L >= 1; --L) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = std::uint32_t(i);
    for (std::size_t i = 0; i < n; ++i)
      if (level[i] >= L)
        for (std::size_t a = 0; a < count[i]; ++a) {
          const std::uint32_t j = nearest[k * i + a];
          if (level[j] >= L) parent[find_root(parent, std::uint32_t(i))] = find_root(parent, j);
        }
    std::fill(size.begin(), size.end(), 0u);
    for (std::size_t i = 0; i < n; ++i)
      if (level[i] >= L) ++size[find_root(parent, std::uint32_t(i))];
    for (std::size_t i = 0; i < n; ++i)
      if (level[i] >= L && size[find_root(parent, std::uint32_t(i))] < min_density_region_points) level[i] = L - 1;
  }
}

/// the density levels of the cloud's points (see above), at most `max_level` (the coarsest scale tested)
template <typename ConcurrencyTag>
Density_levels density_levels(const Point_cloud& cloud, unsigned int max_level)
{
  constexpr std::size_t k = 6;
  Density_levels out;
  const std::size_t n = cloud.size();
  if (!(cloud.spacing > 0.) || max_level == 0 || n < 2 * min_density_region_points || n >= (std::size_t(1) << 32))
    return out;
  const Neighbor_query& query = *cloud.query;
  std::vector<float> own(n, 0.f), radius(n, 0.f);
  std::vector<std::uint32_t> nearest(k * n);  // the k nearest other positions of each point
  std::vector<unsigned char> count(n, 0);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    thread_local std::vector<std::size_t> nn;
    thread_local std::vector<std::pair<double, std::size_t> > d;
    const Dpoint& p = cloud.points[i];
    // the k + 1 nearest (the point's own position among them), taken from those within 2 rho (about
    // 13 on random samples: the grid's fast query) where there are enough
    query.neighborhood(p, 2. * cloud.spacing, k + 1, nn);
    d.clear();
    for (std::size_t j : nn)
      if (cloud.points[j] != p) d.emplace_back(CGAL::squared_distance(p, cloud.points[j]), j);
    const std::size_t m = (std::min)(k, d.size());
    std::partial_sort(d.begin(), d.begin() + std::ptrdiff_t(m), d.end());
    double sum = 0.;
    for (std::size_t a = 0; a < m; ++a) {
      sum += std::sqrt(d[a].first);
      nearest[k * i + a] = std::uint32_t(d[a].second);
    }
    count[i] = (unsigned char)m;
    own[i] = m > 0 ? float(sum / double(m)) : 0.f;
    radius[i] = m > 0 ? float(std::sqrt(d[m - 1].first)) : 0.f;
    return true;
  });
  std::vector<float> spacing(radius), smoothed(n);
  for (int round = 0; round < density_smoothing_rounds; ++round) {
    CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
      thread_local std::vector<float> v;
      v.assign(1, spacing[i]);
      for (std::size_t a = 0; a < count[i]; ++a) v.push_back(spacing[nearest[k * i + a]]);
      smoothed[i] = median_in_place(v);
      return true;
    });
    spacing.swap(smoothed);
  }
  for (float& x : spacing) x = std::log2((std::max)(x, 1e-30f));
  for (int round = 0; round < density_mean_rounds; ++round) {
    CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
      double sum = spacing[i];
      for (std::size_t a = 0; a < count[i]; ++a) sum += spacing[nearest[k * i + a]];
      smoothed[i] = float(sum / double(count[i] + 1));
      return true;
    });
    spacing.swap(smoothed);
  }
  for (float& x : spacing) x = std::exp2(x);
  smoothed = spacing;
  const double reference = median_in_place(smoothed);
  if (!(reference > 0.)) return out;
  out.level.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double halvings = std::floor(std::log2(double(spacing[i]) / reference) + 1. - density_level_bound);
    out.level[i] = (unsigned char)((std::max)(0., (std::min)(double(max_level), halvings)));
  }
  drop_small_regions(nearest, count, k, out.level);
  // the transition takes the sparser level: there a finer scale lacks points on one side of every
  // neighbourhood, while a coarser one only holds more points than it needs
  for (int round = 0; round < density_dilation_rounds; ++round) {
    std::vector<unsigned char> dilated(out.level);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t a = 0; a < count[i]; ++a) dilated[i] = (std::max)(dilated[i], out.level[nearest[k * i + a]]);
    out.level.swap(dilated);
  }
  std::vector<std::vector<double> > of_level(max_level + 1);
  for (std::size_t i = 0; i < n; ++i) of_level[out.level[i]].push_back(double(own[i]));
  if (of_level[0].size() == n) {
    out.level.clear();
    return out;
  }
  for (const std::vector<double>& v : of_level) out.spacing.push_back(trimmed_mean_spacing(v));
  return out;
}

/// the levels above `max_level` (the coarsest scale tested) lowered to it; all cleared if none remains above 0
inline void limit_levels(unsigned int max_level, std::vector<unsigned char>& level)
{
  bool any = false;
  for (unsigned char& l : level) {
    l = (unsigned char)((std::min)(unsigned(l), max_level));
    any = any || l > 0;
  }
  if (!any) level.clear();
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_DENSITY_LEVELS_H
