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
  Consistent orientation of unoriented normals, in three stages over the k-nearest-neighbour graph.

  1. Regions: neighbours whose normals agree within about 11 degrees (|n_i . n_j| >= 0.98) and whose
     offset lies near both tangent planes (its component along either normal at most half its
     length: not across a thin wall) are joined, each newly reached normal flipped to agree with the
     one that reached it, the most trusted points first (grow_normal_regions()). A region is a smooth
     piece of surface: a face of a CAD part, a patch of a freeform one.
  2. Regions against each other: every graph edge between two regions votes mirrored_agreement(); the
     regions are oriented along a maximum spanning tree of the summed votes, each flipped when its sum
     with the region that reaches it is negative. Each connected part starts from its highest point,
     whose normal is turned to +z (as CGAL::mst_orient_normals does for the whole cloud).
  3. Parts turned outward by their farthest points (orient_parts_outward()).

  Measured with 20000 random points of CGAL's meshes blurred by 1-3 rho, clean and with 0.1 and 0.2 rho
  of noise (three noise draws, 105 clouds; test_estimate_mls_curvature, "estimated normals on thin
  walls"): part blurred by 3 rho with 0.1 rho of noise, 241 and 194 of 19968 inward (two draws);
  rotor blurred by 2 rho with 0.2 rho, 8 of 13859. Why not votes n_i . n_j, depth-first spreading and
  no stage 3: on the same clouds they leave 8266, 18833 and 10384 inward. Still wrong: rotor
  blurred by 1 rho, 5000-13800 of 19840 inward; 4306 of its normals are more than 25 degrees off, as
  its blades are barely thicker than the jet's reach.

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
constexpr double min_part_link = 3.;  // a link between regions weaker than the votes of 3 edges in full agreement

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

// whether the offset between points i and j lies near the tangent plane of i (within
// region_offset_along_normal of its length)
template <typename Cloud>
bool offset_near_tangent_plane(const Cloud& cloud, std::size_t i, std::size_t j)
{
  const auto offset = cloud.points[j] - cloud.points[i];
  return std::abs(offset * cloud.normals[i]) <= region_offset_along_normal * std::sqrt(offset.squared_length());
}

// the share of each point's graph neighbours that lie near its tangent plane: near 1 where the normal
// is that of the surface; about 1/3 where it lies in the surface (a fit that spanned both sides of a
// thin wall), whose neighbours then lie in all directions around it
template <typename Cloud>
std::vector<double> tangent_share(const Cloud& cloud, const std::vector<std::pair<std::size_t, std::size_t> >& edges)
{
  std::vector<double> near(cloud.size(), 0.), all(cloud.size(), 0.);
  for (const auto& e : edges) {
    all[e.first] += 1.;
    all[e.second] += 1.;
    near[e.first] += offset_near_tangent_plane(cloud, e.first, e.second) ? 1. : 0.;
    near[e.second] += offset_near_tangent_plane(cloud, e.second, e.first) ? 1. : 0.;
  }
  for (std::size_t i = 0; i < near.size(); ++i) near[i] = all[i] > 0. ? near[i] / all[i] : 0.;
  return near;
}

// stage 1: region of every point (regions numbered in the order of their highest point, `region_seed`),
// normals made consistent within each. The orientation spreads through the most trusted points first
// (a maximum spanning tree on the lower tangent_share() of an edge's two ends), so that a few points
// with a wrong normal are reached last, from the good side, and pass on nothing
template <typename Cloud>
void grow_normal_regions(Cloud& cloud, const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                         const std::vector<std::size_t>& by_height, std::vector<std::size_t>& region,
                         std::vector<std::size_t>& region_seed)
{
  const std::size_t n = cloud.size();
  const std::vector<double> trust = tangent_share(cloud, edges);
  std::vector<std::vector<std::size_t> > smooth(n);
  for (const auto& e : edges) {
    const std::size_t i = e.first, j = e.second;
    if (!has_normal(cloud, i) || !has_normal(cloud, j)) continue;
    if (std::abs(cloud.normals[i] * cloud.normals[j]) < region_normal_agreement) continue;
    if (!offset_near_tangent_plane(cloud, i, j) || !offset_near_tangent_plane(cloud, j, i)) continue;
    smooth[i].push_back(j);
    smooth[j].push_back(i);
  }
  const std::size_t none = std::size_t(-1);
  region.assign(n, none);
  region_seed.clear();
  typedef std::pair<double, std::pair<std::size_t, std::size_t> > Step;  // trust, (from, to)
  std::priority_queue<Step> front;
  for (std::size_t seed : by_height) {
    if (region[seed] != none) continue;
    const std::size_t r = region_seed.size();
    region_seed.push_back(seed);
    region[seed] = r;
    for (std::size_t j : smooth[seed]) front.push(Step((std::min)(trust[seed], trust[j]), std::make_pair(seed, j)));
    while (!front.empty()) {
      const std::size_t i = front.top().second.first, j = front.top().second.second;
      front.pop();
      if (region[j] != none) continue;
      region[j] = r;
      if (cloud.normals[i] * cloud.normals[j] < 0.) cloud.normals[j] = -cloud.normals[j];
      for (std::size_t k : smooth[j])
        if (region[k] == none) front.push(Step((std::min)(trust[j], trust[k]), std::make_pair(j, k)));
    }
  }
}

// n_i . (n_j mirrored in the plane that bisects p_i p_j): 1 for two points of a sphere or a cylinder
// oriented alike, whatever their distance; across a thin wall or a crease it keeps the sign that the
// surface between them gives, where n_i . n_j turns it
template <typename Cloud>
double mirrored_agreement(const Cloud& cloud, std::size_t i, std::size_t j)
{
  const auto d = cloud.points[j] - cloud.points[i];
  const double l2 = d.squared_length();
  const double dot = cloud.normals[i] * cloud.normals[j];
  if (!(l2 > 0.)) return dot;
  return dot - 2. * (cloud.normals[i] * d) * (cloud.normals[j] * d) / l2;
}

// stage 2: whether each region is to be flipped
template <typename Cloud>
std::vector<char> orient_normal_regions(const Cloud& cloud, const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                        const std::vector<std::size_t>& region, const std::vector<std::size_t>& region_seed,
                                        std::vector<std::size_t>& part_of_region, std::vector<std::size_t>& parent_part,
                                        std::vector<std::size_t>& order)
{
  const std::size_t regions = region_seed.size();
  std::unordered_map<std::uint64_t, double> votes;  // key: lower region * regions + higher region
  for (const auto& e : edges) {
    const std::size_t a = region[e.first], b = region[e.second];
    if (a == b || !has_normal(cloud, e.first) || !has_normal(cloud, e.second)) continue;
    votes[std::uint64_t((std::min)(a, b)) * regions + (std::max)(a, b)] += mirrored_agreement(cloud, e.first, e.second);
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
  part_of_region.assign(regions, 0);
  parent_part.assign(regions, std::size_t(-1));
  order.clear();
  std::priority_queue<Link> heap;
  for (std::size_t r = 0; r < regions; ++r) {  // in the order of their highest points
    if (done[r]) continue;
    done[r] = 1;
    part_of_region[r] = r;
    order.push_back(r);
    flip[r] = cloud.normals[region_seed[r]].z() < 0.;
    for (const Link& l : touching[r]) heap.push(l);
    while (!heap.empty()) {
      const Link l = heap.top();
      heap.pop();
      if (done[l.to]) continue;
      done[l.to] = 1;
      // a region reached through a weak link starts a part of its own, turned by its own farthest
      // points if it has any (orient_parts_outward), else by the link
      part_of_region[l.to] = std::abs(l.vote) < min_part_link ? l.to : part_of_region[l.from];
      parent_part[l.to] = part_of_region[l.from];
      order.push_back(l.to);
      flip[l.to] = char(flip[l.from] ^ (l.vote < 0.));
      for (const Link& next : touching[l.to])
        if (!done[next.to]) heap.push(next);
    }
  }
  return flip;
}

// stage 3: each part turned outward by the points where it reaches out farthest from the whole
// cloud, in 26 directions u (the faces, edges and corners of a cube): at such a point the outward
// normal has n . u > 0, whatever the part's shape. A part is a connected piece of the cloud, or a
// piece that stage 2 reached through a weak link (a few edges, through points whose normals are
// unsure: the rim of a blade that the sampling barely resolves). A part that reaches no such point
// follows the part it was reached from, or keeps the orientation of its highest point. Not on a sheet
// (a height field, an open scan), whose farthest points above and below face the same way.
template <typename Cloud>
void orient_parts_outward(const Cloud& cloud, const std::vector<std::size_t>& region,
                          const std::vector<std::size_t>& part_of_region, const std::vector<std::size_t>& parent_part,
                          const std::vector<std::size_t>& order, std::vector<char>& flip)
{
  const std::size_t n = cloud.size(), none = std::size_t(-1);
  std::vector<std::size_t> far_piece;  // per direction: the part of its farthest point
  std::vector<double> far_side;        // per direction: n . u there
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        const Dvector u = Dvector(dx, dy, dz) / std::sqrt(double(dx * dx + dy * dy + dz * dz));
        std::size_t far = none;
        double reach = 0.;
        for (std::size_t i = 0; i < n; ++i) {
          if (!has_normal(cloud, i)) continue;
          const double d = (cloud.points[i] - CGAL::ORIGIN) * u;
          if (far == none || d > reach) { far = i; reach = d; }
        }
        if (far == none) return;
        const double side = cloud.normals[far] * u;
        far_piece.push_back(part_of_region[region[far]]);
        far_side.push_back(flip[region[far]] ? -side : side);
      }
  // only on a closed surface do the farthest points of opposite directions u and -u of one part both
  // face outward; a sheet (a height field) faces one way at both: its +z side is kept
  int closed = 0, open = 0;
  for (std::size_t d = 0; d < 13; ++d) {  // direction 25 - d is the opposite of d
    const std::size_t e = 25 - d;
    if (far_piece[d] != far_piece[e] || (std::min)(std::abs(far_side[d]), std::abs(far_side[e])) < 0.5) continue;
    (far_side[d] * far_side[e] > 0. ? closed : open) += 1;
  }
  if (closed <= open) return;
  std::unordered_map<std::size_t, double> outward;  // part -> sum of n . u at its farthest points
  for (std::size_t d = 0; d < far_piece.size(); ++d) outward[far_piece[d]] += far_side[d];
  std::vector<char> turn(flip.size(), 0);  // per part (indexed by its first region)
  for (std::size_t r : order) {
    if (part_of_region[r] != r) continue;
    const auto it = outward.find(r);
    turn[r] = it != outward.end() ? char(it->second < 0.) : parent_part[r] != none ? turn[parent_part[r]] : char(0);
  }
  for (std::size_t r = 0; r < flip.size(); ++r)
    if (turn[part_of_region[r]]) flip[r] = char(!flip[r]);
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
  std::vector<std::size_t> part_of_region, parent_part, order;
  std::vector<char> flip = orient_normal_regions(cloud, edges, region, region_seed, part_of_region, parent_part, order);
  orient_parts_outward(cloud, region, part_of_region, parent_part, order, flip);
  for (std::size_t i = 0; i < n; ++i)
    if (flip[region[i]]) cloud.normals[i] = -cloud.normals[i];
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_ORIENT_NORMALS_H
