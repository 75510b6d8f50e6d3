// What the program keeps per input point of the curvature and the detection, and the property maps
// through which the package writes it there. The package's Mls_curvature holds 13 doubles (104
// bytes: the directions and the normal too); the program writes four curvatures to `_points.ply`,
// as floats, and colours by the mean curvature. Written straight into compact vectors, the records
// take 24 + 8 + 1 bytes per point during the detection; Point_set properties of the package's types
// would take 113, and a copy into vectors afterwards 104 more.

#ifndef RV3_TOOL_POINT_RECORDS_H
#define RV3_TOOL_POINT_RECORDS_H

#include <CGAL/Point_set_3.h>
#include <CGAL/Ridge_valley_3/Feature_types.h>

#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <vector>

namespace rv3_tool {

/// the curvatures of a point that the outputs use: the mean at full precision (its colour scale),
/// the others as `_points.ply` stores them
struct Point_curvature_values
{
  double mean = 0.;
  float gaussian = 0.f, k_max = 0.f, k_min = 0.f;
};

/// a writable property map of the points of a Point_set into `values`, by point index
template <typename PointSet, typename T>
struct Index_write_map
{
  typedef typename PointSet::Index key_type;
  typedef T value_type;
  typedef T reference;
  typedef boost::writable_property_map_tag category;
  std::vector<T>* values = nullptr;

  friend void put(const Index_write_map& m, key_type i, const T& v) { (*m.values)[std::size_t(i)] = v; }
};

/// the same for the package's curvature records: the values of Point_curvature_values, and the MLS
/// normal into `normals` when that is not null (a cloud without normals gets them)
template <typename PointSet, typename Kernel>
struct Curvature_write_map
{
  typedef typename PointSet::Index key_type;
  typedef CGAL::Ridge_valley_3::Mls_curvature<Kernel> value_type;
  typedef value_type reference;
  typedef boost::writable_property_map_tag category;
  std::vector<Point_curvature_values>* values = nullptr;
  std::vector<typename Kernel::Vector_3>* normals = nullptr;

  friend void put(const Curvature_write_map& m, key_type i, const value_type& c)
  {
    Point_curvature_values& v = (*m.values)[std::size_t(i)];
    v.mean = CGAL::to_double(c.mean_curvature);
    v.gaussian = static_cast<float>(CGAL::to_double(c.gaussian_curvature));
    v.k_max = static_cast<float>(CGAL::to_double(c.k_max));
    v.k_min = static_cast<float>(CGAL::to_double(c.k_min));
    if (m.normals) (*m.normals)[std::size_t(i)] = c.normal;
  }
};

} // namespace rv3_tool

#endif // RV3_TOOL_POINT_RECORDS_H
