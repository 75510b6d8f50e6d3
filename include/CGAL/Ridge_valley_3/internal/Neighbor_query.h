// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_QUERY_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_QUERY_H

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

typedef CGAL::Simple_cartesian<double> Dk;   // all numerics of the package run in double
typedef Dk::Point_3 Dpoint;
typedef Dk::Vector_3 Dvector;

/// what the queries return for points at exactly the same position
enum class Coincident_points
{
  ALL,  ///< every one of them (for small sets whose members all matter: line nodes, peaks)
  ONCE  ///< the first of them in input order only (for the cloud: a repeated point is no new evidence)
};

/*
  One kd-tree over the (recentred, double) points of a call, built once and shared read-only by
  every step and thread. Keys are indices into the point vector, so results map straight back to
  the user's range.

  The tree holds each distinct position once: CGAL's kd-tree cannot split a set of identical points
  (it peels them off one per level, whatever the splitter), which overflows the stack at some 10^4
  copies of a scanner's (0,0,0). With Coincident_points::ONCE the queries also return each position
  once, so that 10^5 copies cost a fit no more than one, and merged overlapping scans give the
  results of the merged surface.
*/
class Neighbor_query
{
  typedef CGAL::Search_traits_3<Dk> Base_traits;
  typedef CGAL::Pointer_property_map<Dpoint>::const_type Index_to_point_map;
  typedef CGAL::Search_traits_adapter<std::size_t, Index_to_point_map, Base_traits> Traits;
  typedef CGAL::Sliding_midpoint<Traits> Splitter;
  typedef CGAL::Kd_tree<Traits, Splitter, CGAL::Tag_true, CGAL::Tag_true> Tree;
  typedef CGAL::Distance_adapter<std::size_t, Index_to_point_map, CGAL::Euclidean_distance<Base_traits> > Distance;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits, Distance, Splitter, Tree> Knn;
  typedef CGAL::Fuzzy_sphere<Traits> Sphere;

  const std::vector<Dpoint>& m_points;
  const Coincident_points m_report;
  // only when some points coincide: the distinct positions (the tree's keys index them) and their
  // members, m_members[m_first[g] .. m_first[g + 1]) in input order
  std::vector<Dpoint> m_distinct;
  std::vector<std::size_t> m_first, m_members;
  const bool m_grouped;
  Index_to_point_map m_map;
  Tree m_tree;

  /// fills the groups when two points coincide; returns whether it did
  bool group_coincident_points()
  {
    std::vector<std::size_t> order(m_points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) {
      return m_points[a] < m_points[b] || (m_points[a] == m_points[b] && a < b);
    });
    bool any = false;
    for (std::size_t j = 1; j < order.size() && !any; ++j) any = m_points[order[j]] == m_points[order[j - 1]];
    if (!any) return false;
    for (std::size_t j = 0; j < order.size(); ++j)
      if (j == 0 || m_points[order[j]] != m_points[order[j - 1]]) {
        m_first.push_back(j);
        m_distinct.push_back(m_points[order[j]]);
      }
    m_first.push_back(order.size());
    m_members.swap(order);
    return true;
  }

  const std::vector<Dpoint>& keyed_points() const { return m_grouped ? m_distinct : m_points; }

  /// tree keys (`keys`, overwritten) to point indices in `out`, at most `limit` of them
  void to_points(std::vector<std::size_t>& keys, std::vector<std::size_t>& out,
                 std::size_t limit = (std::numeric_limits<std::size_t>::max)()) const
  {
    if (m_report == Coincident_points::ONCE) {
      for (std::size_t& g : keys) g = m_members[m_first[g]];
      out.swap(keys);
    } else {
      out.clear();
      for (std::size_t g : keys) {
        if (out.size() >= limit) break;
        const std::size_t count = (std::min)(m_first[g + 1] - m_first[g], limit - out.size());
        out.insert(out.end(), m_members.begin() + m_first[g], m_members.begin() + m_first[g] + count);
      }
    }
    if (out.size() > limit) out.resize(limit);
  }

  void search_k_nearest(const Dpoint& q, std::size_t k, std::vector<std::size_t>& out) const
  {
    out.clear();
    Knn search(m_tree, q, static_cast<unsigned int>(k), 0, true, Distance(m_map));
    for (typename Knn::iterator it = search.begin(); it != search.end(); ++it)
      out.push_back(it->first);
  }

public:
  explicit Neighbor_query(const std::vector<Dpoint>& points, Coincident_points report = Coincident_points::ALL)
    : m_points(points)
    , m_report(report)
    , m_grouped(group_coincident_points())
    , m_map(CGAL::make_property_map(keyed_points()))
    , m_tree(boost::counting_iterator<std::size_t>(0),
             boost::counting_iterator<std::size_t>(keyed_points().size()),
             Splitter(), Traits(m_map))
  {
    m_tree.build(); // build now: concurrent queries on a lazily built tree would race
  }

  /// the distinct positions among the points (the points themselves when none coincide)
  const std::vector<Dpoint>& distinct_points() const { return keyed_points(); }

  const std::vector<Dpoint>& points() const { return m_points; }
  std::size_t size() const { return m_points.size(); }
  const Dpoint& point(std::size_t i) const { return m_points[i]; }

  /// indices of the `k` nearest neighbours of `q` (the query point itself included when it is a data
  /// point; with Coincident_points::ONCE, one point per position)
  void k_nearest(const Dpoint& q, std::size_t k, std::vector<std::size_t>& out) const
  {
    if (!m_grouped) { search_k_nearest(q, k, out); return; }
    std::vector<std::size_t> keys;  // k positions hold at least k points, in order of distance
    search_k_nearest(q, k, keys);
    to_points(keys, out, k);
  }

  /// indices of the points within `radius` of `q` (with Coincident_points::ONCE, one per position)
  void in_radius(const Dpoint& q, double radius, std::vector<std::size_t>& out) const
  {
    out.clear();
    if (!m_grouped) { m_tree.search(std::back_inserter(out), Sphere(q, radius, 0., m_tree.traits())); return; }
    std::vector<std::size_t> keys;
    m_tree.search(std::back_inserter(keys), Sphere(q, radius, 0., m_tree.traits()));
    to_points(keys, out);
  }

  /*
    Neighbourhood used by every local fit: the points within `radius`; when fewer than `min_count`
    lie there (sparse regions), the `min_count` nearest points instead. Returns the radius that the
    neighbourhood really spans.
  */
  double neighborhood(const Dpoint& q, double radius, std::size_t min_count,
                      std::vector<std::size_t>& out) const
  {
    in_radius(q, radius, out);
    if (out.size() >= min_count)
      return radius;
    k_nearest(q, (std::min)(min_count, m_report == Coincident_points::ONCE ? keyed_points().size() : m_points.size()), out);
    double r2 = 0.;
    for (std::size_t i : out)
      r2 = (std::max)(r2, CGAL::squared_distance(q, m_points[i]));
    return (std::max)(radius, std::sqrt(r2));
  }
};

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_QUERY_H
