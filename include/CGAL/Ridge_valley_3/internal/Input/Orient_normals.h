// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_ORIENT_NORMALS_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_ORIENT_NORMALS_H

#include <CGAL/Ridge_valley_3/internal/Search/Neighbor_query.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  Consistent orientation of unoriented normals, in two stages over the k-nearest-neighbour graph.

  1. Regions: neighbours whose normals agree within about 11 degrees (|n_i . n_j| >= 0.98) and whose
     offset lies near both tangent planes (its component along either normal at most half its
     length: not across a thin wall) are joined, each newly reached normal flipped to agree with the
     one that reached it. A region is a smooth piece of surface: a face of a CAD part, a patch of a
     freeform one.
  2. Regions against each other: every graph edge between two regions votes n_i . n_j; the regions are
     oriented along a maximum spanning tree of the summed votes, each flipped when its sum with the
     region that reaches it is negative. Each connected part starts from its highest point, whose
     normal is turned to +z (as CGAL::mst_orient_normals does for the whole cloud).

  Why not a minimum spanning tree over the points with cost 1 - |n_i . n_j| (Hoppe et al.,
  CGAL::mst_orient_normals): across a sharp edge the normals of the two faces meet at up to 90
  degrees, and with noise the tree passes from one face to the other through one pair of
  neighbours whose sign is a coin toss; one wrong pair flips everything behind it. CGAL's part
  (20000 random points, noise 0.2 rho): a pocket and its walls, 25 % of the points, came out inward.
  A region boundary is decided by all the edges along it, hundreds of pairs (the same cloud: 0.03 %
  wrong; test_estimate_mls_curvature, "estimated normals on a noisy CAD part"). And
  CGAL::mst_orient_normals orients the component of its seed only (two spheres 3 apart, 10000 random
  points: 5000 oriented; "estimated normals on separate parts").
  Points whose normal could not be estimated (`unknown`) join no region and cast no vote.
*/
constexpr double region_normal_agreement = 0.98;  // cos of about 11.5 degrees
constexpr double region_offset_along_normal = 0.5;

/// whether point `i` has an estimated normal (the estimation marks the points it could not fit)
template <typename Cloud>
bool has_normal(const Cloud& cloud, std::size_t i)
{
  return cloud.normal_unknown.empty() || !cloud.normal_unknown[i];
}

template <typename Cloud>
std::vector<std::pair<std::size_t, std::size_t> > neighbour_edges(const Cloud& cloud, std::size_t k)
{
  const std::size_t n = cloud.size();
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  edges.reserve(n * k);
  std::vector<std::size_t> nn;
  for (std::size_t i = 0; i < n; ++i) {
    cloud.query->k_nearest(cloud.points[i], (std::min)(k + 1, n), nn);
    for (std::size_t j : nn)
      if (j != i) edges.push_back(std::make_pair((std::min)(i, j), (std::max)(i, j)));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// stage 1: region of every point (regions numbered in the order of their highest point, `region_seed`),
// normals made consistent within each
template <typename Cloud>
void grow_normal_regions(Cloud& cloud, const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                const std::vector<std::size_t>& by_height, std::vector<std::size_t>& region,
                                std::vector<std::size_t>& region_seed)
{
  const std::size_t n = cloud.size();
  std::vector<std::vector<std::size_t> > smooth(n);
  for (const auto& e : edges) {
    const std::size_t i = e.first, j = e.second;
    if (!has_normal(cloud, i) || !has_normal(cloud, j)) continue;
    if (std::abs(cloud.normals[i] * cloud.normals[j]) < region_normal_agreement) continue;
    const auto offset = cloud.points[j] - cloud.points[i];
    const double limit = region_offset_along_normal * std::sqrt(offset.squared_length());
    if (std::abs(offset * cloud.normals[i]) > limit || std::abs(offset * cloud.normals[j]) > limit) continue;
    smooth[i].push_back(j);
    smooth[j].push_back(i);
  }
  const std::size_t none = std::size_t(-1);
  region.assign(n, none);
  region_seed.clear();
  std::vector<std::size_t> stack;
  for (std::size_t seed : by_height) {
    if (region[seed] != none) continue;
    const std::size_t r = region_seed.size();
    region_seed.push_back(seed);
    region[seed] = r;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (std::size_t j : smooth[i]) {
        if (region[j] != none) continue;
        region[j] = r;
        if (cloud.normals[i] * cloud.normals[j] < 0.) cloud.normals[j] = -cloud.normals[j];
        stack.push_back(j);
      }
    }
  }
}

// stage 2: whether each region is to be flipped
template <typename Cloud>
std::vector<char> orient_normal_regions(const Cloud& cloud, const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                        const std::vector<std::size_t>& region, const std::vector<std::size_t>& region_seed)
{
  const std::size_t regions = region_seed.size();
  std::unordered_map<std::uint64_t, double> votes;  // key: lower region * regions + higher region
  for (const auto& e : edges) {
    const std::size_t a = region[e.first], b = region[e.second];
    if (a == b || !has_normal(cloud, e.first) || !has_normal(cloud, e.second)) continue;
    votes[std::uint64_t((std::min)(a, b)) * regions + (std::max)(a, b)] += cloud.normals[e.first] * cloud.normals[e.second];
  }
  struct Link  // the vote between two regions, the strongest agreement or disagreement first
  {
    double vote;
    std::size_t from, to;
    bool operator<(const Link& other) const { return std::abs(vote) < std::abs(other.vote); }
  };
  std::vector<std::vector<Link> > touching(regions);
  for (const auto& v : votes) {
    const std::size_t a = std::size_t(v.first / regions), b = std::size_t(v.first % regions);
    touching[a].push_back(Link{v.second, a, b});
    touching[b].push_back(Link{v.second, b, a});
  }
  std::vector<char> flip(regions, 0), done(regions, 0);
  std::priority_queue<Link> heap;
  for (std::size_t r = 0; r < regions; ++r) {  // in the order of their highest points
    if (done[r]) continue;
    done[r] = 1;
    flip[r] = cloud.normals[region_seed[r]].z() < 0.;
    for (const Link& l : touching[r]) heap.push(l);
    while (!heap.empty()) {
      const Link l = heap.top();
      heap.pop();
      if (done[l.to]) continue;
      done[l.to] = 1;
      flip[l.to] = char(flip[l.from] ^ (l.vote < 0.));
      for (const Link& next : touching[l.to])
        if (!done[next.to]) heap.push(next);
    }
  }
  return flip;
}

template <typename Cloud>
void orient_normals_by_regions(Cloud& cloud, std::size_t k)
{
  const std::size_t n = cloud.size();
  std::vector<std::size_t> by_height(n);
  for (std::size_t i = 0; i < n; ++i) by_height[i] = i;
  std::sort(by_height.begin(), by_height.end(), [&](std::size_t a, std::size_t b) {
    return cloud.points[a].z() > cloud.points[b].z() || (cloud.points[a].z() == cloud.points[b].z() && a < b);
  });
  const std::vector<std::pair<std::size_t, std::size_t> > edges = neighbour_edges(cloud, k);
  std::vector<std::size_t> region, region_seed;
  grow_normal_regions(cloud, edges, by_height, region, region_seed);
  const std::vector<char> flip = orient_normal_regions(cloud, edges, region, region_seed);
  for (std::size_t i = 0; i < n; ++i)
    if (flip[region[i]]) cloud.normals[i] = -cloud.normals[i];
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_ORIENT_NORMALS_H
