// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The patches of a cloud that a barrier splits: region growing on the neighbour graph over the
// points off the barrier, the barrier points given to the nearest patch along the graph, and the
// small patches merged into the neighbour they touch most.

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_SEGMENTATION_PATCH_GROWING_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_SEGMENTATION_PATCH_GROWING_H

#include <CGAL/Ridge_valley_3/internal/Search/Neighbor_query.h>

#include <CGAL/for_each.h>
#include <CGAL/Iterator_range.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

constexpr std::size_t no_patch = (std::numeric_limits<std::size_t>::max)();

/// a graph in compressed rows: the neighbours of point i are `targets[offsets[i]]` to
/// `targets[offsets[i + 1] - 1]`, in increasing order. The targets are 32-bit: with 12-13
/// neighbours a point, they are the segmentation's largest array.
struct Neighbour_graph
{
  typedef std::uint32_t Target;
  struct Row
  {
    const Target* first;
    const Target* last;
    const Target* begin() const { return first; }
    const Target* end() const { return last; }
    std::size_t size() const { return std::size_t(last - first); }
  };
  std::vector<std::size_t> offsets{0};
  std::vector<Target> targets;

  std::size_t size() const { return offsets.size() - 1; }
  bool empty() const { return size() == 0; }
  Row operator[](std::size_t i) const
  {
    return Row{targets.data() + offsets[i], targets.data() + offsets[i + 1]};
  }
};

/*
  The symmetric neighbour graph: the points within `radius` of each point (itself left out). The
  queries run twice, in parallel with Parallel_tag (to count, then to fill the rows in place: one
  array for all rows, where a vector per point costs a million allocations and their slack); the
  graph is the same for every tag. A query returns one point per position, so a repeated point may
  miss from its neighbours' rows: the reverse edges that no query found are added.
*/
template <typename ConcurrencyTag>
Neighbour_graph neighbour_graph(const Neighbor_query& query, double radius)
{
  const std::size_t n = query.size();
  if (n > (std::numeric_limits<Neighbour_graph::Target>::max)())
    throw std::length_error("segment_by_feature_lines(): more than 2^32 points");
  Neighbour_graph found;
  found.offsets.assign(n + 1, 0);
  // each point's neighbours, sorted, itself left out: the same in both passes
  auto each_point = [&](auto&& f) {
    CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
      thread_local std::vector<std::size_t> near;
      query.in_radius(query.point(i), radius, near);
      near.erase(std::remove(near.begin(), near.end(), i), near.end());
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      f(i, near);
      return true;
    });
  };
  each_point([&](std::size_t i, const std::vector<std::size_t>& near) { found.offsets[i + 1] = near.size(); });
  for (std::size_t i = 0; i < n; ++i) found.offsets[i + 1] += found.offsets[i];
  found.targets.resize(found.offsets[n]);
  each_point([&](std::size_t i, const std::vector<std::size_t>& near) {
    std::copy(near.begin(), near.end(), found.targets.begin() + std::ptrdiff_t(found.offsets[i]));
  });
  // the reverse edges that no query found
  std::vector<std::pair<std::size_t, std::size_t> > missing;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j : found[i]) {
      const Neighbour_graph::Row r = found[j];
      if (!std::binary_search(r.begin(), r.end(), i)) missing.push_back(std::make_pair(j, i));
    }
  if (missing.empty()) return found;
  std::sort(missing.begin(), missing.end());
  Neighbour_graph graph;
  graph.offsets.assign(n + 1, 0);
  graph.targets.reserve(found.targets.size() + missing.size());
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t row = graph.targets.size();
    graph.targets.insert(graph.targets.end(), found[i].begin(), found[i].end());
    for (; m < missing.size() && missing[m].first == i; ++m)
      graph.targets.push_back(Neighbour_graph::Target(missing[m].second));
    std::sort(graph.targets.begin() + std::ptrdiff_t(row), graph.targets.end());
    graph.targets.erase(std::unique(graph.targets.begin() + std::ptrdiff_t(row), graph.targets.end()), graph.targets.end());
    graph.offsets[i + 1] = graph.targets.size();
  }
  return graph;
}

/// connected components of the points with `grows[i]` over the edges between such points; the
/// others get no_patch; returns the number of components
inline std::size_t grow_regions(const Neighbour_graph& adjacent, const std::vector<char>& grows,
                                std::vector<std::size_t>& patch)
{
  patch.assign(adjacent.size(), no_patch);
  std::size_t count = 0;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < adjacent.size(); ++seed) {
    if (!grows[seed] || patch[seed] != no_patch) continue;
    patch[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (std::size_t j : adjacent[i])
        if (grows[j] && patch[j] == no_patch) { patch[j] = count; stack.push_back(j); }
    }
    ++count;
  }
  return count;
}

/*
  Gives each point without a patch the patch of the nearest point with one, the distance measured
  along the graph (multi-source Dijkstra): the barrier is symmetric about its line, so the fronts from
  its two sides meet on the line. Points that no patch reaches start patches of their own, one per
  connected component. Returns the number of patches.
*/
inline std::size_t fill_unassigned(const Neighbour_graph& adjacent, const std::vector<Dpoint>& points,
                                   std::size_t patches, std::vector<std::size_t>& patch)
{
  typedef std::pair<double, std::size_t> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
  std::vector<double> distance(points.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (patch[i] != no_patch) { distance[i] = 0.; queue.push(Item(0., i)); }
  std::vector<char> settled(points.size(), 0);
  auto run = [&]() {
    while (!queue.empty()) {
      const Item top = queue.top();
      queue.pop();
      const std::size_t i = top.second;
      if (settled[i]) continue;
      settled[i] = 1;
      for (std::size_t j : adjacent[i]) {
        if (settled[j] || (patch[j] != no_patch && distance[j] == 0.)) continue;
        const double d = top.first + std::sqrt(CGAL::squared_distance(points[i], points[j]));
        if (d < distance[j]) { distance[j] = d; patch[j] = patch[i]; queue.push(Item(d, j)); }
      }
    }
  };
  run();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (patch[i] == no_patch) {
      patch[i] = patches++;
      distance[i] = 0.;
      queue.push(Item(0., i));
      run();
    }
  return patches;
}

/// renumbers the ids in `patch` (below `patches`) 0, 1, ... in the order of their first point; returns
/// the number of distinct ids
inline std::size_t renumber_patches(std::size_t patches, std::vector<std::size_t>& patch)
{
  std::vector<std::size_t> id(patches, no_patch);
  std::size_t count = 0;
  for (std::size_t& p : patch) {
    if (id[p] == no_patch) id[p] = count++;
    p = id[p];
  }
  return count;
}

/*
  Merges each patch of fewer than `min_size` points, smallest first, into the adjacent patch that it
  touches by the most graph edges (ties: the larger one, then the lower index); a small patch that
  touches none stays (join_isolated_patches()). Patch ids are then renumbered 0, 1, ... in the order
  of their first point. Returns the number of patches.
*/
inline std::size_t merge_small_patches(const Neighbour_graph& adjacent, std::size_t patches,
                                       std::size_t min_size, std::vector<std::size_t>& patch)
{
  std::vector<std::size_t> size(patches, 0), parent(patches);
  for (std::size_t p = 0; p < patches; ++p) parent[p] = p;
  for (std::size_t p : patch) ++size[p];
  std::vector<std::map<std::size_t, std::size_t> > contacts(patches);
  for (std::size_t i = 0; i < adjacent.size(); ++i)
    for (std::size_t j : adjacent[i])
      if (patch[i] != patch[j]) ++contacts[patch[i]][patch[j]];
  std::vector<std::size_t> order(patches);
  for (std::size_t p = 0; p < patches; ++p) order[p] = p;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return size[a] < size[b] || (size[a] == size[b] && a < b);
  });
  for (std::size_t small : order) {
    if (size[small] >= min_size) continue;  // it may have grown by merges
    // the contacts by current patch: entries of patches merged since then count for their root
    std::map<std::size_t, std::size_t> by_root;
    for (const auto& c : contacts[small]) {
      const std::size_t other = find_root(parent, c.first);
      if (other != small) by_root[other] += c.second;
    }
    std::size_t best = no_patch, best_count = 0;
    for (const auto& c : by_root)
      if (best == no_patch || c.second > best_count || (c.second == best_count && size[c.first] > size[best])) {
        best = c.first;
        best_count = c.second;
      }
    if (best == no_patch) continue;
    parent[small] = best;
    size[best] += size[small];
    // the other patches' entries for `small` now lead to `best` through find_root()
    for (const auto& c : by_root)
      if (c.first != best) contacts[best][c.first] += c.second;
    contacts[small].clear();
  }
  for (std::size_t& p : patch) p = find_root(parent, p);
  return renumber_patches(patches, patch);
}

/*
  A patch of fewer than `min_size` points that merge_small_patches() left alone touches no other patch
  along the graph: isolated samples farther than the graph radius from every other point, or a clump
  off the surface. It joins the patch of at least `min_size` points nearest to it in space (the
  nearest such point of all its points, found by `query`); without one among the 4096 nearest points
  of each of its points it stays. Patch ids are renumbered as merge_small_patches() does. Returns the
  number of patches.
*/
inline std::size_t join_isolated_patches(const Neighbor_query& query, std::size_t patches, std::size_t min_size,
                                         std::vector<std::size_t>& patch)
{
  std::vector<std::size_t> size(patches, 0);
  for (std::size_t p : patch) ++size[p];
  std::vector<std::vector<std::size_t> > members(patches);
  for (std::size_t i = 0; i < patch.size(); ++i)
    if (size[patch[i]] < min_size) members[patch[i]].push_back(i);
  std::vector<std::size_t> target(patches);
  for (std::size_t p = 0; p < patches; ++p) target[p] = p;
  std::vector<std::size_t> near;
  for (std::size_t p = 0; p < patches; ++p) {
    if (members[p].empty()) continue;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i : members[p])
      for (std::size_t k = members[p].size() + 16; ; k *= 2) {
        query.k_nearest(query.point(i), k, near);
        bool found = false;
        for (std::size_t j : near)
          if (size[patch[j]] >= min_size) {
            found = true;
            const double d = CGAL::squared_distance(query.point(i), query.point(j));
            if (d < best_distance) { best_distance = d; target[p] = patch[j]; }
          }
        if (found || k >= 4096 || near.size() < k) break;
      }
  }
  for (std::size_t& p : patch) p = target[p];
  return renumber_patches(patches, patch);
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_SEGMENTATION_PATCH_GROWING_H
