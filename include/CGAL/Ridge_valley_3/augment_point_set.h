// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

#ifndef CGAL_RIDGE_VALLEY_3_AUGMENT_POINT_SET_H
#define CGAL_RIDGE_VALLEY_3_AUGMENT_POINT_SET_H

#include <CGAL/config.h>
#include <CGAL/disable_warnings.h>

#include <CGAL/Ridge_valley_3/Feature_types.h>
#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/internal/Input/Traits_check.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/number_utils.h>

#include <cstddef>
#include <iterator>
#include <set>
#include <tuple>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Ridge_valley_3 {

template <typename GeomTraits> struct Feature_line;

/// \cond SKIP_IN_MANUAL
namespace internal {

template <typename T> struct Augment_value { static const int kind = 0; };
template <typename GT> struct Augment_value<Feature_point<GT> > { static const int kind = 1; typedef GT Geom_traits; };
template <typename GT> struct Augment_value<Feature_line<GT> > { static const int kind = 2; typedef GT Geom_traits; };

/*
  Point and vector of the point set from those of the features. The features' coordinates are
  doubles converted to their FT (the package computes in double), so the conversion through double
  is exact, and it needs nothing of the features' traits class but what RidgeValleyTraits_3 asks.
*/
template <typename Point, typename Vector>
struct Augment_converter
{
  template <typename P> Point point(const P& p) const
  {
    return Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  template <typename V> Vector vector(const V& v) const
  {
    return Vector(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
  }
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgRidgeValley3Algorithms
  inserts feature points, or the nodes of feature lines, into `point_set`: the augmented point cloud
  \f$ P' = P \cup P_f \f$ of section 3 of Nie et al., on which `CGAL::enhance_features()` works.

  Every inserted point gets its normal (the normal map is added, with the null vector for the points
  already there, if `point_set` has none) and two properties, added on the first call and reused
  afterwards:
  - `"is_feature"` (`bool`): `true` for the inserted points, `false` for the others;
  - `"feature_type"` (`int`): `+1` for a ridge, `-1` for a valley (the sign of the mean curvature
    with outward normals), `0` for the others.

  `CGAL::IO::write_PLY()` writes `"feature_type"` but leaves `bool` properties such as
  `"is_feature"` out: in a file, the inserted points are those with a non-zero `"feature_type"`.

  The points already in `point_set` keep their indices, positions, normals and every other property
  unchanged (bit for bit); inserted points get default values for the other properties. A point
  set with removed (garbage) points reuses their indices, as `CGAL::Point_set_3::insert()` does.

  \tparam Point, Vector the point and vector types of the point set
  \tparam FeatureRange is a model of `ConstRange` whose value type is either
          `CGAL::Ridge_valley_3::Feature_point<GeomTraits>` (the detected feature points are inserted,
          at their `position` with their `normal`) or `CGAL::Ridge_valley_3::Feature_line<GeomTraits>`
          (the line nodes are inserted, at their `position` with their `normal`; a junction shared by
          several lines and the repeated last node of a closed line are inserted once). Coordinates are
          converted through `double` (exact: the package computes them in `double`), so `GeomTraits`
          may differ from the kernel of `Point`.

  \param point_set the point set, augmented in place
  \param features the feature points or feature lines
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

  \cgalNamedParamsBegin
    \cgalParamNBegin{twofold_normals}
      \cgalParamDescription{(package parameter) insert each feature point or node as two points at its
                            position, with the two normals of its `side_normals` (the twofold normal of
                            section 3 of the paper: a sharp edge seen from its two faces, for rendering and
                            reconstruction), instead of one point with its `normal`}
      \cgalParamType{Boolean}
      \cgalParamDefault{`false`}
      \cgalParamExtra{`CGAL::enhance_features()` counts points at one position once: augment without
                      this option for the enhancement}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \return the number of points inserted
*/
template <typename Point, typename Vector, typename FeatureRange,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t augment_point_set(CGAL::Point_set_3<Point, Vector>& point_set, const FeatureRange& features,
                              const NamedParameters& np = parameters::default_values())
{
  typedef typename std::iterator_traits<typename FeatureRange::const_iterator>::value_type Value;
  typedef internal::Augment_value<Value> Kind;
  static_assert(Kind::kind != 0,
                "augment_point_set(): the range's value type must be CGAL::Ridge_valley_3::Feature_point "
                "or CGAL::Ridge_valley_3::Feature_line");
  typedef typename Kind::Geom_traits GT;
  static_assert(internal::check_geom_traits<GT>(),
                "Ridge_valley_3: the geometric traits class is not a model of RidgeValleyTraits_3");
  typedef CGAL::Point_set_3<Point, Vector> Point_set;
  typedef typename Point_set::template Property_map<bool> Flag_map;
  typedef typename Point_set::template Property_map<int> Type_map;

  if (!point_set.has_normal_map()) point_set.add_normal_map();
  Flag_map is_feature = point_set.template add_property_map<bool>("is_feature", false).first;
  Type_map feature_type = point_set.template add_property_map<int>("feature_type", 0).first;
  const internal::Augment_converter<Point, Vector> conv;

  const bool twofold = parameters::choose_parameter(
    parameters::get_parameter(np, internal_np::twofold_normals), false);
  // room for every insertion at once: growing by insertions doubles the capacity of each property
  // array, a cloud's size more than a large cloud needs, and the enhancement holds it throughout
  std::size_t to_insert = 0;
  if constexpr (Kind::kind == 1) to_insert = std::size_t(std::distance(features.begin(), features.end()));
  else
    for (const Value& line : features) to_insert += line.nodes.size();  // junction copies counted
  point_set.reserve(point_set.size() + (twofold ? 2 : 1) * to_insert);
  std::size_t inserted = 0;
  auto insert_one = [&](const typename GT::Point_3& p, const typename GT::Vector_3& n, Feature_type type) {
    typename Point_set::iterator it = point_set.insert(conv.point(p), conv.vector(n));
    put(is_feature, *it, true);
    put(feature_type, *it, internal::sign_of(type));
    ++inserted;
  };
  auto insert = [&](const auto& feature, Feature_type type) {
    if (!twofold) { insert_one(feature.position, feature.normal, type); return; }
    for (std::size_t k = 0; k < 2; ++k) insert_one(feature.position, feature.side_normals[k], type);
  };

  if constexpr (Kind::kind == 1) {
    for (const Value& f : features) insert(f, f.type);
  } else {
    // junction nodes are exact copies in every line that ends there: insert each position once
    std::set<std::tuple<double, double, double, int> > seen;
    for (const Value& line : features)
      for (const auto& node : line.nodes) {
        const std::tuple<double, double, double, int> key(
          CGAL::to_double(node.position.x()), CGAL::to_double(node.position.y()),
          CGAL::to_double(node.position.z()), internal::sign_of(line.type));
        if (seen.insert(key).second) insert(node, line.type);
      }
  }
  return inserted;
}

} // namespace Ridge_valley_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_RIDGE_VALLEY_3_AUGMENT_POINT_SET_H
