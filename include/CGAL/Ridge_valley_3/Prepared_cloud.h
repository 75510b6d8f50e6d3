// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

#ifndef CGAL_RIDGE_VALLEY_3_PREPARED_CLOUD_H
#define CGAL_RIDGE_VALLEY_3_PREPARED_CLOUD_H

#include <CGAL/config.h>
#include <CGAL/disable_warnings.h>

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/internal/Input/Input.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <cstddef>
#include <memory>

namespace CGAL {
namespace Ridge_valley_3 {

/*!
  \ingroup PkgRidgeValley3Algorithms

  What the functions of the package compute from a point cloud before their own work, computed
  once by `prepare_cloud()` and shared by the calls that get it as named parameter `prepared_cloud`:
  the points in double, recentred; the one kd-tree of the cloud (`CGAL::Kd_tree`); the average
  spacing \f$ \rho \f$; the stray points; the normals, if given.

  `CGAL::estimate_mls_curvature()`, `CGAL::detect_ridge_valley_points()` and
  `CGAL::enhance_features()` accept it; their results are the same as without it, bit for bit. Each
  call checks that it gets the points (and, except the enhancement, the normals or their absence) and
  the `average_spacing` the cloud was prepared from, and throws `std::invalid_argument` otherwise.
  Normals that the input does not have are estimated by the first call that needs them, with that
  call's radius (`normal_radius`), and kept for the next calls that ask for the same radii. The
  enhancement moves the points: a cloud prepared before it is one of the points before it.

  A prepared cloud is a handle: copies share the data, which lives as long as one of them. Calls that
  share it run one after another, not concurrently (each may rebuild the kd-tree's grid of cells for
  its own neighbourhood radius).
*/
class Prepared_cloud
{
public:
  /// an empty prepared cloud, which no function accepts
  Prepared_cloud() = default;

  /// the number of input points it was prepared from
  std::size_t number_of_points() const { return m_shared ? m_shared->in.input_size() : 0; }

  /// the number of stray points (`Fit_status::STRAY_POINT`), left out of every fit
  std::size_t number_of_stray_points() const
  {
    return m_shared ? m_shared->in.input_size() - m_shared->in.cloud.size() : 0;
  }

  /// the average spacing \f$ \rho \f$ of the points that are not stray (the named parameter
  /// `average_spacing` if it was given)
  double average_spacing() const { return m_shared ? m_shared->in.cloud.spacing : 0.; }

  /// whether the normals were given (otherwise each call estimates them)
  bool has_normals() const { return m_shared && m_shared->given_normals; }

  /// \cond SKIP_IN_MANUAL
  explicit Prepared_cloud(std::shared_ptr<const internal::Shared_input> shared) : m_shared(std::move(shared)) {}

  const internal::Shared_input& shared_input() const
  {
    static const internal::Shared_input empty;
    return m_shared ? *m_shared : empty;
  }
  /// \endcond

private:
  std::shared_ptr<const internal::Shared_input> m_shared;
};

/*!
  \ingroup PkgRidgeValley3Algorithms

  Prepares `points` for several calls of the package's functions (see `Prepared_cloud`): copies the
  points and their normals, builds the kd-tree, measures the average spacing and finds the stray
  points, as each function does on its own.

  \tparam ConcurrencyTag enables sequential versus parallel construction and measures
          (`CGAL::Sequential_tag`, `CGAL::Parallel_tag`, `CGAL::Parallel_if_available_tag`)
  \tparam PointRange a model of `ConstRange` whose iterator is a model of `ForwardIterator`
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

  \param points the input points
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
         listed below; give the calls that use the prepared cloud the same ones

  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{a property map associating points to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is `geom_traits::Point_3`}
      \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`}
    \cgalParamNEnd
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{a property map associating normals to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is `geom_traits::Vector_3`}
      \cgalParamDefault{none: the calls estimate the normals}
    \cgalParamNEnd
    \cgalParamNBegin{average_spacing}
      \cgalParamDescription{the average spacing \f$ \rho \f$ of the points}
      \cgalParamType{`geom_traits::FT`}
      \cgalParamDefault{measured: the mean distance to the 6 nearest points, stray points left out}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class}
      \cgalParamType{a model of `RidgeValleyTraits_3` (every \cgal kernel is one)}
      \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \pre `points` is not empty and has finite coordinates and non-zero normals (violations throw
       `std::invalid_argument`)

  \return the prepared cloud, to pass as named parameter `prepared_cloud`
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Prepared_cloud prepare_cloud(const PointRange& points, const NamedParameters& np = parameters::default_values())
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Geom_traits Geom_traits;
  static_assert(internal::check_geom_traits<Geom_traits>(),
                "Ridge_valley_3: the geometric traits class is not a model of RidgeValleyTraits_3");
  const char* caller = "prepare_cloud()";
  std::shared_ptr<internal::Shared_input> shared = std::make_shared<internal::Shared_input>();
  shared->user_spacing = internal::user_spacing_of<typename Geom_traits::FT>(np, caller);
  internal::prepare_points<ConcurrencyTag>(points, np, shared->user_spacing, caller, shared->in, shared->given_normals);
  shared->point_print = internal::fingerprint(points, NP_helper::get_const_point_map(points, np));
  internal::given_normal_print(points, np, shared->normal_print);
  return Prepared_cloud(std::move(shared));
}

} // namespace Ridge_valley_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_RIDGE_VALLEY_3_PREPARED_CLOUD_H
