// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_SCREENING_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_SCREENING_H

#include <CGAL/Ridge_valley_3/internal/Point_cloud.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// Scratch buffers of one thread for `screen_neighbors()`.
struct Screening_buffers
{
  std::vector<std::size_t> candidates;  // sorted global indices that passed the sign test
  std::vector<char> reached;            // parallel to `candidates`
  std::vector<std::size_t> queue;       // positions in `candidates`
};

/*
  Neighbour screening of section 6.1 (Fig. 4) for the point `i` whose neighbourhood is `neighbors`
  (global indices; `i` need not be among them). `signed_curvature[j]` is the mean curvature of j expressed
  with respect to i's normal orientation (the caller flips unoriented neighbours).
    1. convexity: neighbours whose curvature sign differs from i's are dropped (a zero
       curvature counts as its own sign, so it only keeps zeros);
    2. connectivity: among the survivors, only those reached from i by region growing with links
       shorter than `link_length` are kept (links between neighbours only, as in Fig. 4).
  The result replaces `neighbors`, in increasing index order; i is always kept.
*/
template <typename SignedCurvature>
void screen_neighbors(const Point_cloud& cloud, std::size_t i, const SignedCurvature& signed_curvature,
                      double link_length, std::vector<std::size_t>& neighbors, Screening_buffers& buf)
{
  const double ci = signed_curvature(i);
  auto sign = [](double v) { return (v > 0.) - (v < 0.); };
  const int si = sign(ci);

  buf.candidates.clear();
  buf.candidates.push_back(i);  // also when a coincident point stands for i in `neighbors` (Coincident_points::ONCE)
  for (std::size_t j : neighbors)
    if (j != i && sign(signed_curvature(j)) == si) buf.candidates.push_back(j);
  std::sort(buf.candidates.begin(), buf.candidates.end());
  buf.candidates.erase(std::unique(buf.candidates.begin(), buf.candidates.end()), buf.candidates.end());

  buf.reached.assign(buf.candidates.size(), 0);
  buf.queue.clear();
  const std::size_t start =
    std::size_t(std::lower_bound(buf.candidates.begin(), buf.candidates.end(), i) - buf.candidates.begin());
  buf.reached[start] = 1;
  buf.queue.push_back(start);
  // links between candidates only: every candidate lies within r of i, so comparing the pairs of
  // the (few dozen) candidates is cheaper than one kd-tree query per reached point
  const double link2 = link_length * link_length;
  for (std::size_t head = 0; head < buf.queue.size(); ++head) {
    const Dpoint& g = cloud.points[buf.candidates[buf.queue[head]]];
    for (std::size_t k = 0; k < buf.candidates.size(); ++k)
      if (!buf.reached[k] && CGAL::squared_distance(g, cloud.points[buf.candidates[k]]) < link2) {
        buf.reached[k] = 1;
        buf.queue.push_back(k);
      }
  }
  neighbors.clear();
  for (std::size_t k = 0; k < buf.candidates.size(); ++k)
    if (buf.reached[k]) neighbors.push_back(buf.candidates[k]);
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_SCREENING_H
