// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_ORIENT_NORMALS_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_ORIENT_NORMALS_H

#include <CGAL/Ridge_valley_3/internal/Search/Neighbor_query.h>

#include <cmath>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

struct Point_cloud;

/*
  Consistent orientation of unoriented normals: Prim's minimum spanning tree over the k-nearest
  neighbour graph with edge cost 1 - |n_i . n_j|, flipping each newly reached normal to agree with
  its parent. Each connected component is seeded at its highest point, whose normal is turned to
  +z (as CGAL::mst_orient_normals does for the whole cloud).
  Why not CGAL::mst_orient_normals itself: it orients the component of its seed only and reorders
  the range (two spheres 3 apart, 10000 random points: 5000 oriented; test_estimate_mls_curvature,
  "estimated normals on separate parts").
*/
template <typename Cloud>
void orient_normals_by_mst(Cloud& cloud, std::size_t k)
{
  const std::size_t n = cloud.size();
  std::vector<std::vector<std::size_t> > adjacency(n);
  std::vector<std::size_t> nn;
  for (std::size_t i = 0; i < n; ++i) {
    cloud.query->k_nearest(cloud.points[i], (std::min)(k + 1, n), nn);
    for (std::size_t j : nn)
      if (j != i) { adjacency[i].push_back(j); adjacency[j].push_back(i); }
  }
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cloud.points[a].z() > cloud.points[b].z() || (cloud.points[a].z() == cloud.points[b].z() && a < b);
  });

  typedef std::pair<double, std::pair<std::size_t, std::size_t> > Edge;  // cost, (parent, child)
  std::vector<char> reached(n, 0);
  for (std::size_t seed : order) {
    if (reached[seed]) continue;
    if (cloud.normals[seed].z() < 0.) cloud.normals[seed] = -cloud.normals[seed];
    reached[seed] = 1;
    std::priority_queue<Edge, std::vector<Edge>, std::greater<Edge> > heap;
    auto push_edges = [&](std::size_t i) {
      for (std::size_t j : adjacency[i])
        if (!reached[j])
          heap.push(Edge(1. - std::abs(cloud.normals[i] * cloud.normals[j]), std::make_pair(i, j)));
    };
    push_edges(seed);
    while (!heap.empty()) {
      const std::size_t parent = heap.top().second.first, child = heap.top().second.second;
      heap.pop();
      if (reached[child]) continue;
      reached[child] = 1;
      if (cloud.normals[parent] * cloud.normals[child] < 0.) cloud.normals[child] = -cloud.normals[child];
      push_edges(child);
    }
  }
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_ORIENT_NORMALS_H
