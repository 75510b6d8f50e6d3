// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_SCREENING_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_SCREENING_H

#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>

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
  std::vector<std::size_t> unreached;   // positions in `candidates` not reached yet
  std::vector<double> xyz;              // coordinates of the candidates, 3 per candidate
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

  const std::size_t m = buf.candidates.size();
  buf.xyz.resize(3 * m);
  for (std::size_t k = 0; k < m; ++k) {
    const Dpoint& q = cloud.points[buf.candidates[k]];
    for (int c = 0; c < 3; ++c) buf.xyz[3 * k + std::size_t(c)] = q[c];
  }
  const std::size_t start =
    std::size_t(std::lower_bound(buf.candidates.begin(), buf.candidates.end(), i) - buf.candidates.begin());
  // links between candidates only: every candidate lies within r of i, so comparing the pairs of
  // the (few dozen) candidates is cheaper than one kd-tree query per reached point. The reached set
  // is the connected component of i whatever the visiting order, so a reached candidate leaves the
  // `unreached` list (swap with the last) and later scans are shorter. Raw pointers and local
  // counters: stores through a char flag array would make the compiler reload every buffer.
  buf.queue.resize(m);
  buf.unreached.resize(m);
  std::size_t* queue = buf.queue.data();
  std::size_t* unreached = buf.unreached.data();
  const double* xyz = buf.xyz.data();
  std::size_t queued = 0, left = 0;
  queue[queued++] = start;
  for (std::size_t k = 0; k < m; ++k)
    if (k != start) unreached[left++] = k;
  const double link2 = link_length * link_length;
  for (std::size_t head = 0; head < queued && left > 0; ++head) {
    const double gx = xyz[3 * queue[head]], gy = xyz[3 * queue[head] + 1], gz = xyz[3 * queue[head] + 2];
    for (std::size_t u = 0; u < left;) {
      const double* o = xyz + 3 * unreached[u];
      const double dx = gx - o[0], dy = gy - o[1], dz = gz - o[2];
      if (dx * dx + dy * dy + dz * dz < link2) {
        queue[queued++] = unreached[u];
        unreached[u] = unreached[--left];
      } else {
        ++u;
      }
    }
  }
  buf.reached.assign(m, 0);
  for (std::size_t k = 0; k < queued; ++k) buf.reached[queue[k]] = 1;
  neighbors.clear();
  for (std::size_t k = 0; k < buf.candidates.size(); ++k)
    if (buf.reached[k]) neighbors.push_back(buf.candidates[k]);
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_SCREENING_H
