// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

#ifndef CGAL_RIDGE_VALLEY_3_PARAMETERS_H
#define CGAL_RIDGE_VALLEY_3_PARAMETERS_H

#include <CGAL/config.h>
#include <CGAL/Named_function_parameters.h>

#include <functional>
#include <type_traits>

namespace CGAL {
namespace Ridge_valley_3 {

/// \ingroup PkgRidgeValley3NamedParameters
/// Curvature estimators of `CGAL::estimate_mls_curvature()` (named parameter `curvature_estimator`).
enum class Curvature_estimator
{
  SLOPE_FIT,    ///< weighted least-squares fit of a cubic height function to the slopes of the neighbours' normals (default: unbiased on irregular samples)
  IMPLICIT_MLS  ///< the implicit MLS surface of equations (1)-(2) of the paper (exact on regular samples, biased by irregular ones)
};

/// \ingroup PkgRidgeValley3NamedParameters
/// Criteria of `CGAL::detect_ridge_valley_points()` (named parameter `detection_criterion`).
enum class Detection_criterion
{
  DEFAULT,  ///< the EPD criterion with the package's acceptance rules, several scales and the handling of noisy and irregular input
  PAPER     ///< the paper's criterion alone (section 3): one scale, screening, \f$ d < \tau \f$ at every sound fit, the implicit MLS curvature unless `curvature_estimator` says otherwise, no noise handling
};

/// \ingroup PkgRidgeValley3NamedParameters
/// Enhancement modes of `CGAL::enhance_features()` (section 4 of the paper).
enum class Enhancement_mode
{
  CONFORMAL,  ///< feature nodes pushed by a user amplitude along their normal, original normals kept
  SHARPEN,    ///< sharp feature recovery: side mean planes give expected positions and blended normals
  CAD         ///< CAD restoration: points projected onto the side mean planes fitted away from the line
};

/// \ingroup PkgRidgeValley3NamedParameters
/// How `CGAL::enhance_features()` lets the points move (section 5 of the paper).
enum class Enhancement_parameterization
{
  Z_ONLY,  ///< each point moves along the (rotation-optimised) normal of its feature-line node only: one unknown per point, no lateral sliding
  FREE_3D  ///< each point moves freely in space: three unknowns per point (Fig. 9(a) of the paper: points slide laterally)
};

/// \cond SKIP_IN_MANUAL
namespace internal_np {
#define CGAL_RV3_add_named_parameter(X, Y, Z) enum X { Y };
#include <CGAL/Ridge_valley_3/internal/parameters_list.h>
#undef CGAL_RV3_add_named_parameter
} // namespace internal_np
/// \endcond

/*!
  \ingroup PkgRidgeValley3NamedParameters
  A pack of named parameters that accepts both CGAL's parameter names and this package's.
  It derives from `CGAL::Named_function_parameters`, so the same pack can be passed to CGAL's own
  functions, which ignore the package's tags. Build one by starting a chain with a function of
  `CGAL::Ridge_valley_3::parameters`, or turn a pack made by CGAL into one with
  `CGAL::Ridge_valley_3::parameters::combine()`.
*/
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters
  : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_pack;
  typedef Named_function_parameters<T, Tag, Base> self;

  Named_function_parameters() : Cgal_pack() {}
  Named_function_parameters(const T& v) : Cgal_pack(v) {}
  Named_function_parameters(const T& v, const Base& b) : Cgal_pack(v, b) {}

  // CGAL's names, re-injected so that a chain started here keeps the package's members.
#define CGAL_RV3_member(X, Z)                                                    \
  template <typename K>                                                          \
  Named_function_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const   \
  {                                                                              \
    return Named_function_parameters<K, CGAL::internal_np::X, self>(k, *this);   \
  }
#define CGAL_add_named_parameter(X, Y, Z) CGAL_RV3_member(X, Z)
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) CGAL_RV3_member(X, Z)
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z) CGAL_RV3_member(X, Z)
#define CGAL_add_extra_named_parameter_with_compatibility(X, Y, Z) CGAL_RV3_member(X, Z)
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z)                          \
  template <typename K>                                                                        \
  Named_function_parameters<std::reference_wrapper<K>, CGAL::internal_np::X, self> Z(K& k) const \
  {                                                                                            \
    return Named_function_parameters<std::reference_wrapper<K>, CGAL::internal_np::X, self>(   \
      std::ref(k), *this);                                                                     \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_extra_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_ref_only

  // The package's names.
#define CGAL_RV3_add_named_parameter(X, Y, Z)                                    \
  template <typename K>                                                          \
  Named_function_parameters<K, Ridge_valley_3::internal_np::X, self> Z(const K& k) const \
  {                                                                              \
    return Named_function_parameters<K, Ridge_valley_3::internal_np::X, self>(k, *this); \
  }
#include <CGAL/Ridge_valley_3/internal/parameters_list.h>
#undef CGAL_RV3_add_named_parameter
#undef CGAL_RV3_member
  /// \endcond
};

/*!
  \ingroup PkgRidgeValley3NamedParameters
  Free functions that start a chain of named parameters. Every CGAL name (`point_map`,
  `normal_map`, `neighbor_radius`, `callback`, `geom_traits`, ...) and every package name
  (`epd_threshold`, `enhancement_mode`, ...) is available; the members of the returned pack
  offer both sets again, in any order.
*/
namespace parameters {

/// \cond SKIP_IN_MANUAL
typedef CGAL::parameters::Default_named_parameters Default_named_parameters;
using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::get_parameter_reference;
using CGAL::parameters::is_default_parameter;

#define CGAL_RV3_free(NS, X, Z)                                                  \
  template <typename K>                                                          \
  Named_function_parameters<K, NS::internal_np::X> Z(const K& k)                 \
  {                                                                              \
    return Named_function_parameters<K, NS::internal_np::X>(k);                  \
  }
#define CGAL_add_named_parameter(X, Y, Z) CGAL_RV3_free(CGAL, X, Z)
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) CGAL_RV3_free(CGAL, X, Z)
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z) CGAL_RV3_free(CGAL, X, Z)
#define CGAL_add_extra_named_parameter_with_compatibility(X, Y, Z) CGAL_RV3_free(CGAL, X, Z)
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z)                          \
  template <typename K>                                                                        \
  Named_function_parameters<std::reference_wrapper<K>, CGAL::internal_np::X> Z(K& k)           \
  {                                                                                            \
    return Named_function_parameters<std::reference_wrapper<K>, CGAL::internal_np::X>(std::ref(k)); \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_extra_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_ref_only
#define CGAL_RV3_add_named_parameter(X, Y, Z) CGAL_RV3_free(CGAL::Ridge_valley_3, X, Z)
#include <CGAL/Ridge_valley_3/internal/parameters_list.h>
#undef CGAL_RV3_add_named_parameter
#undef CGAL_RV3_free

namespace internal {
// Appends every entry of `np` on top of `base`; entries of `np` win over equal tags in `base`.
template <typename BasePack, typename T, typename Tag, typename B>
auto append(const BasePack& base, const CGAL::Named_function_parameters<T, Tag, B>& np)
{
  if constexpr (std::is_same<Tag, CGAL::internal_np::all_default_t>::value) {
    return base;
  } else if constexpr (std::is_same<B, CGAL::internal_np::No_property>::value) {
    return Named_function_parameters<T, Tag, BasePack>(np.v, base);
  } else {
    auto inner = append(base, static_cast<const B&>(np));
    return Named_function_parameters<T, Tag, decltype(inner)>(np.v, inner);
  }
}
} // namespace internal
/// \endcond

/// returns the default pack (no parameter set), as `CGAL::parameters::default_values()`.
inline Named_function_parameters<bool, CGAL::internal_np::all_default_t> default_values()
{
  return Named_function_parameters<bool, CGAL::internal_np::all_default_t>();
}

/*!
  returns a pack of this package holding the parameters of `np1` and of `np2`; where both set the
  same parameter, `np2`'s value is used. Typical use: `combine(point_set.parameters(), epd_threshold(t))`.
*/
template <typename T1, typename Tag1, typename B1, typename T2, typename Tag2, typename B2>
auto combine(const CGAL::Named_function_parameters<T1, Tag1, B1>& np1,
             const CGAL::Named_function_parameters<T2, Tag2, B2>& np2)
{
  return internal::append(internal::append(default_values(), np1), np2);
}

} // namespace parameters
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_PARAMETERS_H
