// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_DENSITY_LEVELS_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_DENSITY_LEVELS_H

// Density levels: where a part of the cloud is sampled more sparsely than the rest (a second scan
// from farther away, a mesh refined elsewhere), the finest scale's lengths (r = 3 rho, h = rho) are
// too short for it, and the scales of the detection are offset there (Detection_scales.h).

#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>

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
  cloud to the point's region: floor(log2(s / s0) + 1 - density_level_bound), at least 0, where s is
  the distance to the point's 6th nearest other position smoothed by density_smoothing_rounds
  median filters and then density_mean_rounds means of its logarithm over itself and those 6 (each
  round widens the filter by one ring of neighbours, at any density), and s0 the median of the
  smoothed values. The 6th nearest, not the mean of the 6 as for rho: the mean is 17 % larger on a
  grid than on a random sample of the same density, and a grid thinned at random 4-fold measured only
  1.7 times sparser (log2 0.78, at the bound). The bound 0.75, not 0.5: a region scanned twice with a
  small offset is about 1.4 times denser than the single scan next to it (log2 0.4-0.5 on the quality
  benchmark's overlapD, 95th percentile 0.71-0.74), and stays one level; a 4-fold density step
  measures 0.84-0.92. A connected part (through the 6 nearest) of level at least L with fewer than
  min_density_region_points points is level L - 1: the corners and borders of a uniform sample,
  whose one-sided neighbourhoods are sparser, are no region of their own. The parts above level 0
  then grow by density_dilation_rounds rings: at the transition a finer scale lacks points on one
  side of every neighbourhood, while a coarser one only holds more points than it needs.
  A region of level L is the finest scale's sampling thinned by about 4^L: scale L is its finest
  scale (it keeps every point of the region, subsample_on_grid(), and takes the lengths of a cloud
  sampled as the region) and the finer scales report nothing there. On every uniform cloud of the
  tests and benchmarks (grids, random samples, scan lines, holes, outliers, doubled scans, clean and
  with 0.2 rho of noise) no point is above level 0, and nothing changes.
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


/// each point's 6 nearest other positions, with its own spacing (their mean distance, as for rho)
/// and the distance to the 6th
struct Nearest_six
{
  static constexpr std::size_t k = 6;
  std::vector<std::uint32_t> index;  // k per point
  std::vector<unsigned char> count;  // how many of them exist (fewer only in tiny clouds)
  std::vector<float> own, sixth;

  template <typename F>
  void for_each_neighbour(std::size_t i, const F& f) const
  {
    for (std::size_t a = 0; a < count[i]; ++a) f(index[k * i + a]);
  }
};

template <typename ConcurrencyTag>
Nearest_six nearest_six(const Point_cloud& cloud)
{
  constexpr std::size_t k = Nearest_six::k;
  const std::size_t n = cloud.size();
  Nearest_six out;
  out.index.assign(k * n, 0);
  out.count.assign(n, 0);
  out.own.assign(n, 0.f);
  out.sixth.assign(n, 0.f);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    thread_local std::vector<std::size_t> nn;
    thread_local std::vector<std::pair<double, std::size_t> > d;
    const Dpoint& p = cloud.points[i];
    // the k + 1 nearest (the point's own position among them), taken from those within 2 rho (about
    // 13 on random samples: the grid's fast query) where there are enough
    cloud.query->neighborhood(p, 2. * cloud.spacing, k + 1, nn);
    d.clear();
    for (std::size_t j : nn)
      if (cloud.points[j] != p) d.emplace_back(CGAL::squared_distance(p, cloud.points[j]), j);
    const std::size_t m = (std::min)(k, d.size());
    std::partial_sort(d.begin(), d.begin() + std::ptrdiff_t(m), d.end());
    double sum = 0.;
    for (std::size_t a = 0; a < m; ++a) {
      sum += std::sqrt(d[a].first);
      out.index[k * i + a] = std::uint32_t(d[a].second);
    }
    out.count[i] = (unsigned char)m;
    out.own[i] = m > 0 ? float(sum / double(m)) : 0.f;
    out.sixth[i] = m > 0 ? float(std::sqrt(d[m - 1].first)) : 0.f;
    return true;
  });
  return out;
}

/// the sixth-nearest distances smoothed (see above): median rounds, then mean rounds of their logarithm
template <typename ConcurrencyTag>
std::vector<float> smoothed_sixth(const Nearest_six& near)
{
  const std::size_t n = near.own.size();
  std::vector<float> value(near.sixth), next(n);
  auto rounds = [&](int count, const auto& filter) {
    for (int round = 0; round < count; ++round) {
      CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
        next[i] = filter(i);
        return true;
      });
      value.swap(next);
    }
  };
  rounds(density_smoothing_rounds, [&](std::size_t i) {
    thread_local std::vector<float> v;
    v.assign(1, value[i]);
    near.for_each_neighbour(i, [&](std::uint32_t j) { v.push_back(value[j]); });
    return median_in_place(v);
  });
  for (float& x : value) x = std::log2((std::max)(x, 1e-30f));
  rounds(density_mean_rounds, [&](std::size_t i) {
    double sum = value[i];
    near.for_each_neighbour(i, [&](std::uint32_t j) { sum += value[j]; });
    return float(sum / double(near.count[i] + 1));
  });
  for (float& x : value) x = std::exp2(x);
  return value;
}

/// lowers to L - 1 the points of the connected parts of level >= L smaller than min_density_region_points
inline void drop_small_regions(const Nearest_six& near, std::vector<unsigned char>& level)
{
  const std::size_t n = level.size();
  const unsigned char top = *std::max_element(level.begin(), level.end());
  std::vector<std::uint32_t> parent(n), size(n);
  for (unsigned char L = top; L >= 1; --L) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = std::uint32_t(i);
    for (std::size_t i = 0; i < n; ++i)
      if (level[i] >= L)
        near.for_each_neighbour(i, [&](std::uint32_t j) {
          if (level[j] >= L) parent[find_root(parent, std::uint32_t(i))] = find_root(parent, std::uint32_t(j));
        });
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
  Density_levels out;
  const std::size_t n = cloud.size();
  if (!(cloud.spacing > 0.) || max_level == 0 || n < 2 * min_density_region_points || n >= (std::size_t(1) << 32))
    return out;
  const Nearest_six near = nearest_six<ConcurrencyTag>(cloud);
  const std::vector<float> spacing = smoothed_sixth<ConcurrencyTag>(near);
  std::vector<float> sorted(spacing);
  const double reference = median_in_place(sorted);
  if (!(reference > 0.)) return out;
  out.level.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double halvings = std::floor(std::log2(double(spacing[i]) / reference) + 1. - density_level_bound);
    out.level[i] = (unsigned char)((std::max)(0., (std::min)(double(max_level), halvings)));
  }
  drop_small_regions(near, out.level);
  for (int round = 0; round < density_dilation_rounds; ++round) {  // the transition takes the sparser level
    std::vector<unsigned char> dilated(out.level);
    for (std::size_t i = 0; i < n; ++i)
      near.for_each_neighbour(i, [&](std::uint32_t j) { dilated[i] = (std::max)(dilated[i], out.level[j]); });
    out.level.swap(dilated);
  }
  std::vector<std::vector<double> > of_level(max_level + 1);
  for (std::size_t i = 0; i < n; ++i) of_level[out.level[i]].push_back(double(near.own[i]));
  if (of_level[0].size() == n) {
    out.level.clear();
    return out;
  }
  for (const std::vector<double>& v : of_level) out.spacing.push_back(trimmed_mean_spacing(v));
  return out;
}

/// the spacing of point `i`'s region: `rho` doubled per density level (`levels` empty: all 0)
inline double region_spacing(double rho, const std::vector<unsigned char>& levels, std::size_t i)
{
  return levels.empty() ? rho : std::ldexp(rho, int(levels[i]));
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
