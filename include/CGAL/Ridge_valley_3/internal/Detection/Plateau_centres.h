// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_PLATEAU_CENTRES_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_PLATEAU_CENTRES_H

#include <CGAL/Ridge_valley_3/internal/Detection/Detection_scales.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_curvature.h>
#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>

#include <CGAL/for_each.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  A feature point that took a plateau (claim_plateaus()) comes from a scale whose spacing is about
  a third of the plateau's width; its fitted extremum is placed to about a quarter of that spacing
  (area-uniform rounded box, fillet radius 0.1: median 0.7 rho off the fillet's centre line at 10^5
  points, 1.9 rho at 3 10^5, 4.4 rho at 10^6). The finest scale knows where the plateau is: its
  curvature (h = rho) rises to the plateau's level within a few rho of the plateau's borders. Each
  such point moves across its line to the mean place of the input points near it (within its
  scale's spacing along the line and its r across) whose signed curvature reaches half the
  plateau's level (the 90th percentile of the window's), that is the middle of the plateau, and
  along its normal to the mean height of the 8 input points nearest to that place. Left where it is
  when that half-level region reaches the window's ends (another feature shares the window), when
  fewer than 10 points reach the level, or when the move would exceed the scale's spacing.
*/
template <typename ConcurrencyTag>
void centre_on_plateaus(const Point_cloud& cloud, const std::vector<Mean_curvature_record>& curvatures,
                        double radius_in_spacings, std::vector<Scaled_feature>& features)
{
  constexpr std::size_t min_points = 10, surface_points = 8;
  constexpr double level_quantile = 0.9, level_share = 0.5, free_end = 0.9;
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, features.size()), [&](std::size_t f) -> bool {
    Scaled_feature& sf = features[f];
    if (!sf.plateau) return true;
    thread_local std::vector<std::size_t> near;
    thread_local std::vector<double> across, level, sorted;
    const Epd_point& e = sf.epd;
    const double r = radius_in_spacings * sf.spacing;
    const Dvector ax = CGAL::cross_product(e.normal, e.tangent);
    const Dvector& own = cloud.normals[sf.source];
    cloud.query->in_radius(e.position, r, near);
    across.clear();
    level.clear();
    for (std::size_t j : near) {
      const Mean_curvature_record& pc = curvatures[j];
      if (pc.status != Fit_status::SUCCESS) continue;
      const Dvector d = cloud.points[j] - e.position;
      if (std::abs(d * e.tangent) > sf.spacing) continue;
      const double c = (cloud.normals[j] * own) < 0. ? -pc.mean : pc.mean;
      across.push_back(d * ax);
      level.push_back(double(e.type) * c);
    }
    if (level.size() < min_points) return true;
    sorted.assign(level.begin(), level.end());
    const std::size_t q = std::size_t(level_quantile * double(sorted.size() - 1));
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(q), sorted.end());
    const double half = level_share * sorted[q];
    if (!(half > 0.)) return true;
    double sum = 0., reach = 0.;
    std::size_t count = 0;
    for (std::size_t k = 0; k < level.size(); ++k)
      if (level[k] >= half) {
        sum += across[k];
        reach = (std::max)(reach, std::abs(across[k]));
        ++count;
      }
    if (count < min_points || reach > free_end * r) return true;
    const double shift = sum / double(count);
    if (!(std::abs(shift) <= sf.spacing)) return true;
    Dpoint moved = e.position + shift * ax;
    // the coarse fit's height quadric leaves the point off the surface by up to a few rho (2.4 rho
    // at 10^6 points, spacing 17 rho): the nearest input points, not those within a radius
    cloud.query->k_nearest(moved, surface_points, near);
    double height = 0.;
    for (std::size_t j : near) height += (cloud.points[j] - moved) * e.normal;
    if (!near.empty()) moved = moved + (height / double(near.size())) * e.normal;
    sf.epd.position = moved;
    return true;
  });
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_PLATEAU_CENTRES_H
