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
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

typedef CGAL::Simple_cartesian<double> Dk;   // all numerics of the package run in double
typedef Dk::Point_3 Dpoint;
typedef Dk::Vector_3 Dvector;

/*
  One kd-tree over the (recentred, double) points of a call, built once and shared read-only by
  every step and thread. Keys are indices into the point vector, so results map straight back to
  the user's range.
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
  Index_to_point_map m_map;
  Tree m_tree;

public:
  explicit Neighbor_query(const std::vector<Dpoint>& points)
    : m_points(points)
    , m_map(CGAL::make_property_map(points))
    , m_tree(boost::counting_iterator<std::size_t>(0),
             boost::counting_iterator<std::size_t>(points.size()),
             Splitter(), Traits(m_map))
  {
    m_tree.build(); // build now: concurrent queries on a lazily built tree would race
  }

  const std::vector<Dpoint>& points() const { return m_points; }
  std::size_t size() const { return m_points.size(); }
  const Dpoint& point(std::size_t i) const { return m_points[i]; }

  /// indices of the `k` nearest neighbours of `q` (the query point itself included when it is a data point)
  void k_nearest(const Dpoint& q, std::size_t k, std::vector<std::size_t>& out) const
  {
    out.clear();
    Knn search(m_tree, q, static_cast<unsigned int>(k), 0, true, Distance(m_map));
    for (typename Knn::iterator it = search.begin(); it != search.end(); ++it)
      out.push_back(it->first);
  }

  /// indices of the points within `radius` of `q`
  void in_radius(const Dpoint& q, double radius, std::vector<std::size_t>& out) const
  {
    out.clear();
    m_tree.search(std::back_inserter(out), Sphere(q, radius, 0., m_tree.traits()));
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
    k_nearest(q, (std::min)(min_count, m_points.size()), out);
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
