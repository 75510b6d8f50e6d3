// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Compile-time check of the concept RidgeValleyTraits_3 (doc/Ridge_valley_3/Concepts): each public
// function calls check_geom_traits<GeomTraits>() first, so that a type that is not a model stops the
// build with a message naming the missing requirement, before the errors deep inside the package.

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_TRAITS_CHECK_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_TRAITS_CHECK_H

#include <CGAL/number_utils.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// what a missing nested type is replaced by, so that the checks after the first failure stay quiet
struct Missing_type {};

template <typename T, typename = void> struct Ft_of { typedef Missing_type type; };
template <typename T> struct Ft_of<T, std::void_t<typename T::FT> > { typedef typename T::FT type; };
template <typename T, typename = void> struct Point_of { typedef Missing_type type; };
template <typename T> struct Point_of<T, std::void_t<typename T::Point_3> > { typedef typename T::Point_3 type; };
template <typename T, typename = void> struct Vector_of { typedef Missing_type type; };
template <typename T> struct Vector_of<T, std::void_t<typename T::Vector_3> > { typedef typename T::Vector_3 type; };

/// `CGAL::to_double()` accepts a value of type T
template <typename T, typename = void> struct Has_to_double : std::false_type {};
template <typename T>
struct Has_to_double<T, std::void_t<decltype(CGAL::to_double(std::declval<const T&>()))> > : std::true_type {};

/// x(), y() and z() exist and give values that `CGAL::to_double()` accepts
template <typename T, typename = void> struct Has_coordinates : std::false_type {};
template <typename T>
struct Has_coordinates<T, std::void_t<decltype(CGAL::to_double(std::declval<const T&>().x())),
                                      decltype(CGAL::to_double(std::declval<const T&>().y())),
                                      decltype(CGAL::to_double(std::declval<const T&>().z()))> > : std::true_type {};

/// `P + V` exists and converts to P
template <typename P, typename V, typename = void> struct Has_translation : std::false_type {};
template <typename P, typename V>
struct Has_translation<P, V, std::void_t<decltype(std::declval<const P&>() + std::declval<const V&>())> >
  : std::is_convertible<decltype(std::declval<const P&>() + std::declval<const V&>()), P> {};

/*
  The requirements of the concept RidgeValleyTraits_3, each with its own message. `translation`:
  the function writes moved points (enhance_features()), which needs `Point_3 + Vector_3`.
*/
template <typename GeomTraits, bool translation = false>
constexpr bool check_geom_traits()
{
  typedef typename Ft_of<GeomTraits>::type FT;
  typedef typename Point_of<GeomTraits>::type Point_3;
  typedef typename Vector_of<GeomTraits>::type Vector_3;
  constexpr bool has_ft = !std::is_same<FT, Missing_type>::value;
  constexpr bool has_point = !std::is_same<Point_3, Missing_type>::value;
  constexpr bool has_vector = !std::is_same<Vector_3, Missing_type>::value;
  static_assert(has_ft, "Ridge_valley_3: the geometric traits class has no nested type FT (concept RidgeValleyTraits_3)");
  static_assert(has_point,
                "Ridge_valley_3: the geometric traits class has no nested type Point_3 (concept RidgeValleyTraits_3)");
  static_assert(has_vector,
                "Ridge_valley_3: the geometric traits class has no nested type Vector_3 (concept RidgeValleyTraits_3)");
  static_assert(!has_ft || (std::is_constructible<FT, double>::value && std::is_constructible<FT, int>::value),
                "Ridge_valley_3: RidgeValleyTraits_3::FT must be constructible from double and from int");
  static_assert(!has_ft || Has_to_double<FT>::value,
                "Ridge_valley_3: CGAL::to_double() must accept RidgeValleyTraits_3::FT");
  static_assert(!has_ft || !has_point || std::is_constructible<Point_3, FT, FT, FT>::value,
                "Ridge_valley_3: RidgeValleyTraits_3::Point_3 must be constructible from three FT");
  static_assert(!has_point || Has_coordinates<Point_3>::value,
                "Ridge_valley_3: RidgeValleyTraits_3::Point_3 must have x(), y() and z() accepted by CGAL::to_double()");
  static_assert(!has_ft || !has_vector ||
                  (std::is_constructible<Vector_3, FT, FT, FT>::value && std::is_constructible<Vector_3, int, int, int>::value),
                "Ridge_valley_3: RidgeValleyTraits_3::Vector_3 must be constructible from three FT and from three int");
  static_assert(!has_vector || Has_coordinates<Vector_3>::value,
                "Ridge_valley_3: RidgeValleyTraits_3::Vector_3 must have x(), y() and z() accepted by CGAL::to_double()");
  static_assert(!translation || !has_point || !has_vector || Has_translation<Point_3, Vector_3>::value,
                "Ridge_valley_3: enhance_features() needs Point_3 + Vector_3, convertible to Point_3 (concept RidgeValleyTraits_3)");
  return true;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_TRAITS_CHECK_H
