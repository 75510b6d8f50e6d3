// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature lines as a barrier for the segmentation: the polylines sampled densely, their free
// ends extended along their tangent until they meet another line (gap closing), and the distance
// from a point to the nearest sample.

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_SEGMENTATION_LINE_BARRIER_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_SEGMENTATION_LINE_BARRIER_H

#include <CGAL/Ridge_valley_3/internal/Search/Neighbor_query.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// one feature line in the local (recentred) coordinates of the cloud
struct Barrier_polyline
{
  std::vector<Dpoint> nodes;
  std::vector<Dvector> tangents;   // unit, oriented from the first node to the last
  bool closed = false;
  bool free_start = false, free_end = false;  // an end at no junction: extended by gap closing
};

struct Barrier_settings
{
  double width = 0.;           // points closer than this to a line are barrier points
  double step = 0.;            // spacing of the samples along the lines
  double extension = 0.;       // longest extension of a free end
  double surface_radius = 0.;  // an extension stops where no cloud point is this close (it left the surface)
};

/*
  The samples of the lines (every `step` along each segment, ends included), each with the index of
  its line, and the queries on them.
*/
class Line_barrier
{
  std::vector<Dpoint> m_samples;
  std::vector<std::size_t> m_line;  // line of each sample
  std::size_t m_extension_samples = 0;
  Barrier_settings m_settings;
  std::unique_ptr<Neighbor_query> m_query;

  void sample_segment(const Dpoint& a, const Dpoint& b, std::size_t line)
  {
    const double length = std::sqrt(CGAL::squared_distance(a, b));
    const std::size_t pieces = (std::max<std::size_t>)(1, std::size_t(std::ceil(length / m_settings.step)));
    for (std::size_t k = 0; k < pieces; ++k) {
      m_samples.push_back(a + (double(k) / double(pieces)) * (b - a));
      m_line.push_back(line);
    }
  }

  /// whether some sample of a line other than `line` lies within `radius` of `q`
  static bool meets_other_line(const Neighbor_query& query, const std::vector<std::size_t>& line_of,
                               const Dpoint& q, double radius, std::size_t line)
  {
    thread_local std::vector<std::size_t> near;
    query.in_radius(q, radius, near);
    for (std::size_t s : near)
      if (line_of[s] != line) return true;
    return false;
  }

  /// extends the end `end` of line `line` in direction `direction` (unit), sample by sample, until it
  /// comes within the barrier width of another line, leaves the surface of `cloud`, or reaches the
  /// longest extension
  bool extend(const Neighbor_query& lines, const std::vector<std::size_t>& line_of, const Neighbor_query& cloud,
              const Dpoint& end, const Dvector& direction, std::size_t line)
  {
    thread_local std::vector<std::size_t> near;
    const std::size_t count = std::size_t(m_settings.extension / m_settings.step);
    for (std::size_t k = 1; k <= count; ++k) {
      const Dpoint q = end + (double(k) * m_settings.step) * direction;
      cloud.in_radius(q, m_settings.surface_radius, near);
      if (near.empty()) return false;
      m_samples.push_back(q);
      m_line.push_back(line);
      ++m_extension_samples;
      if (meets_other_line(lines, line_of, q, m_settings.width, line)) return true;
    }
    return false;
  }

  /// joins `end` to the nearest sample of another line within the longest extension, if any, by a
  /// straight segment: a line that stops short of a corner, or beside another line, off its tangent
  void bridge(const Neighbor_query& lines, const std::vector<Dpoint>& original, const std::vector<std::size_t>& line_of,
              const Dpoint& end, std::size_t line)
  {
    thread_local std::vector<std::size_t> near;
    lines.in_radius(end, m_settings.extension, near);
    std::size_t best = original.size();
    double best_d2 = 0.;
    for (std::size_t s : near) {
      if (line_of[s] == line) continue;
      const double d2 = CGAL::squared_distance(end, original[s]);
      if (best == original.size() || d2 < best_d2) { best = s; best_d2 = d2; }
    }
    if (best == original.size()) return;
    const std::size_t before = m_samples.size();
    sample_segment(end, original[best], line);
    m_extension_samples += m_samples.size() - before;
  }

public:
  Line_barrier(const std::vector<Barrier_polyline>& lines, const Barrier_settings& settings, const Neighbor_query& cloud)
    : m_settings(settings)
  {
    for (std::size_t l = 0; l < lines.size(); ++l) {
      const std::vector<Dpoint>& p = lines[l].nodes;
      for (std::size_t i = 0; i + 1 < p.size(); ++i) sample_segment(p[i], p[i + 1], l);
      if (lines[l].closed && p.size() > 2) sample_segment(p.back(), p.front(), l);
      if (!p.empty()) { m_samples.push_back(p.back()); m_line.push_back(l); }
    }
    if (m_samples.empty()) return;
    if (settings.extension > 0.) {
      // the extensions look for the original lines only: two free ends that face each other both
      // grow until they meet the other line's extension-free samples
      const std::vector<Dpoint> original = m_samples;
      const std::vector<std::size_t> original_line = m_line;
      const Neighbor_query query(original);
      for (std::size_t l = 0; l < lines.size(); ++l) {
        const Barrier_polyline& line = lines[l];
        if (line.closed || line.nodes.size() < 2) continue;
        if (line.free_start && !extend(query, original_line, cloud, line.nodes.front(), -line.tangents.front(), l))
          bridge(query, original, original_line, line.nodes.front(), l);
        if (line.free_end && !extend(query, original_line, cloud, line.nodes.back(), line.tangents.back(), l))
          bridge(query, original, original_line, line.nodes.back(), l);
      }
    }
    m_query.reset(new Neighbor_query(m_samples));
  }

  bool empty() const { return m_samples.empty(); }
  std::size_t extension_samples() const { return m_extension_samples; }

  /// whether `q` is closer than the barrier width to a line (within step / 2 of the polylines' distance)
  bool blocks(const Dpoint& q) const
  {
    if (!m_query) return false;
    thread_local std::vector<std::size_t> near;
    m_query->in_radius(q, m_settings.width, near);
    return !near.empty();
  }
};

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_SEGMENTATION_LINE_BARRIER_H
