// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

#ifndef CGAL_ENHANCE_FEATURES_H
#define CGAL_ENHANCE_FEATURES_H

#include <CGAL/config.h>
#include <CGAL/disable_warnings.h>

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/Feature_types.h>
#include <CGAL/Ridge_valley_3/internal/Input/Input.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_engine.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#if defined(CGAL_EIGEN3_ENABLED)
#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/SparseCholesky>
#endif

#include <cmath>
#include <cstddef>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
/**
   \ingroup PkgRidgeValley3Algorithms
   enhances the ridge and valley features of `points` around the feature polylines `lines`: moves the
   points near the lines and sets their normals by solving the position and normal least-squares
   problem of equation (7) of Nie et al. (sections 4 and 5 of the paper).

   Every point within the maintain radius \f$ R_m \f$ of the lines is affiliated to its nearest node;
   those closer than \f$ R_e \f$ form the <em>enhance region</em> and move, the others keep their position
   and normal as the boundary condition (Fig. 3 of the paper). The nodes are unknowns too: a node that
   coincides with a point (after `CGAL::Ridge_valley_3::augment_point_set()` with the same lines) is
   carried by it, the others are added internally. With the expected positions \f$ \tilde p_i \f$ and
   normals \f$ \tilde n_i \f$ of the enhance region, and \f$ j \f$ the 8 nearest points on the same side of
   the line, the new positions minimise
   \f[ \sum_i \lambda\, w_i \| \hat p_i - \tilde p_i \|^2 + \frac{1 - \lambda}{k_i} \sum_j \big( \tilde n_i \cdot (\hat p_i - \hat p_j) \big)^2 \f]
   a sparse linear least-squares problem solved with `sparse_linear_solver` (User Manual,
   \ref RV3_enhancement_objective). The expected positions and normals come from the mode
   (`CGAL::Ridge_valley_3::Enhancement_mode`, \ref RV3_enhancement_modes): `CONFORMAL` raises ridges and
   deepens valleys by \f$ \delta \f$, `SHARPEN` and `CAD` restore the edge where the planes on its two
   sides meet. By default each point moves along the normal of its node only (`Z_ONLY`), in frames
   turned by the rotation optimisation of equations (8)-(9) (\ref RV3_enhancement_parameterization).

   The points of the enhance regions receive their solved positions and, as normals, the normals of
   the new surface; nothing else is written. If there is nothing to enhance, the solver fails or the
   callback interrupts the computation, no point and no normal is written (bitwise unchanged) and the
   returned status says why (\ref RV3_enhancement_output).

   \tparam ConcurrencyTag enables sequential versus parallel algorithm (affiliation of the points).
           Possible values are `Sequential_tag`, `Parallel_tag`, and `Parallel_if_available_tag`. The result
           is the same for every tag.
   \tparam PointRange is a model of `Range`. The value type of its iterator is the key type of the
           named parameters `point_map` and `normal_map`.
   \tparam FeatureLineRange is a model of `ConstRange` with value type
           `CGAL::Ridge_valley_3::Feature_line<GT>` for any kernel `GT` (coordinates are read in `double`),
           typically the output of `CGAL::extract_ridge_valley_lines()`.

   \param points the point range, modified in place
   \param lines the feature polylines
   \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed
          below; start the chain with `CGAL::Ridge_valley_3::parameters::` to mix CGAL's and the package's names

   \cgalNamedParamsBegin
     \cgalParamNBegin{point_map}
       \cgalParamDescription{a property map associating points to the elements of the point set `points`}
       \cgalParamType{a model of `ReadWritePropertyMap` whose key type is the value type
                      of the iterator of `PointRange` and whose value type is `geom_traits::Point_3`}
       \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`}
     \cgalParamNEnd
     \cgalParamNBegin{normal_map}
       \cgalParamDescription{a property map associating normals to the elements of the point set `points`}
       \cgalParamType{a model of `ReadWritePropertyMap` whose key type is the value type
                      of the iterator of `PointRange` and whose value type is `geom_traits::Vector_3`}
       \cgalParamDefault{none: this parameter is required (a `static_assert` says so)}
       \cgalParamExtra{non-zero and consistently oriented (outward); moved points receive unit normals}
     \cgalParamNEnd
     \cgalParamNBegin{enhancement_mode}
       \cgalParamDescription{(package parameter) the kind of enhancement}
       \cgalParamType{`CGAL::Ridge_valley_3::Enhancement_mode`}
       \cgalParamDefault{`CGAL::Ridge_valley_3::Enhancement_mode::CONFORMAL`}
     \cgalParamNEnd
     \cgalParamNBegin{enhancement_amplitude}
       \cgalParamDescription{(package parameter) the amplitude \f$ \delta \f$: the displacement expected of the
                             nodes along their normal, in the unit of the point coordinates}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`0`: required (non-zero) in `CONFORMAL` mode unless `adaptive_regions` is `true`;
                         automatic in `SHARPEN` mode (the node's projection onto the intersection line of
                         its side planes); unused in `CAD` mode}
       \cgalParamExtra{`CONFORMAL`: any sign (negative attenuates); `SHARPEN`: must be \f$ \geq 0 \f$
                       (a negative value throws `std::invalid_argument`)}
     \cgalParamNEnd
     \cgalParamNBegin{position_weight}
       \cgalParamDescription{(package parameter) the weight \f$ \lambda \f$ of the position term against the
                             normal term of equation (7)}
       \cgalParamType{floating scalar value in \f$ (0, 1] \f$ (otherwise `std::invalid_argument`)}
       \cgalParamDefault{`0.5`}
     \cgalParamNEnd
     \cgalParamNBegin{enhance_radius}
       \cgalParamDescription{(package parameter) the radius \f$ R_e \f$ of the enhance region around the lines,
                             in the unit of the point coordinates}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{\f$ 3|\delta| \f$ when an amplitude is given (section 4 of the paper), \f$ 5\rho \f$ otherwise}
     \cgalParamNEnd
     \cgalParamNBegin{maintain_radius}
       \cgalParamDescription{(package parameter) the outer radius \f$ R_m \f$ of the maintain region}
       \cgalParamType{floating scalar value, \f$ \geq R_e \f$}
       \cgalParamDefault{\f$ 5|\delta| \f$ if an amplitude is given and `enhance_radius` is not (section 4 of the
                         paper), else \f$ 5 R_e / 3 \f$ (so \f$ 25\rho/3 \f$ with the default \f$ R_e = 5\rho \f$)}
     \cgalParamNEnd
     \cgalParamNBegin{adaptive_regions}
       \cgalParamDescription{(package parameter) dense feature lines (Fig. 8(e) and 12 of the paper): each node
                             takes the amplitude \f$ r/5 \f$ (with the sign of `enhancement_amplitude`), the enhance
                             radius \f$ r/3 \f$ and the maintain radius \f$ r \f$ from the extent \f$ r \f$ of its
                             affiliated points, so that the regions of close lines do not overlap
                             (\ref RV3_enhancement_dense)}
       \cgalParamType{Boolean}
       \cgalParamDefault{`false`}
     \cgalParamNEnd
     \cgalParamNBegin{enhancement_parameterization}
       \cgalParamDescription{(package parameter) how the points may move}
       \cgalParamType{`CGAL::Ridge_valley_3::Enhancement_parameterization`}
       \cgalParamDefault{`CGAL::Ridge_valley_3::Enhancement_parameterization::Z_ONLY`}
     \cgalParamNEnd
     \cgalParamNBegin{rotation_optimization}
       \cgalParamDescription{(package parameter) whether the node frames are turned by the rotation optimisation
                             of equations (8)-(9) before the solve (used by the `Z_ONLY` parameterization)}
       \cgalParamType{Boolean}
       \cgalParamDefault{`true`}
     \cgalParamNEnd
     \cgalParamNBegin{average_spacing}
       \cgalParamDescription{(package parameter) the sampling density \f$ \rho \f$ of `points`, the unit of the default lengths}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{as for the detection (\ref RV3_def_cloud); pass the value given to the detection}
     \cgalParamNEnd
     \cgalParamNBegin{prepared_cloud}
       \cgalParamDescription{(package parameter) the points prepared once for several calls: their
                             kd-tree, \f$ \rho \f$, stray points}
       \cgalParamType{`CGAL::Ridge_valley_3::Prepared_cloud`, from `CGAL::Ridge_valley_3::prepare_cloud()`
                     on the same points (the normals are not compared) and `average_spacing`}
       \cgalParamDefault{none: the call prepares the points itself}
       \cgalParamExtra{the results are the same; other points throw `std::invalid_argument`}
     \cgalParamNEnd
     \cgalParamNBegin{sparse_linear_solver}
       \cgalParamDescription{an instance of the sparse linear solver used for the normal equations (symmetric
                             positive definite) of the enhancement and of the rotation optimisation}
       \cgalParamType{a class model of `SparseLinearAlgebraWithFactorTraits_d`}
       \cgalParamDefault{if Eigen 3.3 (or greater) is available and `CGAL_EIGEN3_ENABLED` is defined,
                         `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >`;
                         otherwise the parameter is required}
     \cgalParamNEnd
     \cgalParamNBegin{callback}
       \cgalParamDescription{a mechanism to get feedback on the advancement of the algorithm
                             while it's running and to interrupt it if needed}
       \cgalParamType{an instance of `std::function<bool(double)>`.}
       \cgalParamDefault{unused}
       \cgalParamExtra{called with the advancement (between 0 and 1); if it returns `false`, the
                       algorithm stops, `points` are left unchanged and the status is `CANCELLED`}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `RidgeValleyTraits_3` (every \cgal kernel is one)}
       \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \pre `points` is not empty and has finite coordinates and non-zero normals; the nodes of `lines` have
        finite positions, non-zero tangents and normals not along them, and each line has two nodes at
        least; the parameters are in the ranges above (violations throw `std::invalid_argument`, and
        nothing is written)

   \warning A solver may fail, or be inaccurate, on very ill-conditioned systems (huge regions with tiny
            `position_weight`); the status then is `SOLVER_FAILED` and nothing is changed.

   Complexity: one sparse solve with one unknown per point of the enhance regions and per inserted node
   (three in `FREE_3D`), and one with one unknown per node.

   \return an `Enhancement_result` with the status, the counts and a message
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PointRange, typename FeatureLineRange,
          typename NamedParameters = parameters::Default_named_parameters>
Ridge_valley_3::Enhancement_result<typename Point_set_processing_3_np_helper<PointRange, NamedParameters>::Geom_traits>
enhance_features(PointRange& points, const FeatureLineRange& lines,
                 const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace RV = Ridge_valley_3;
  namespace RVI = Ridge_valley_3::internal;
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Point_map Point_map;
  typedef typename NP_helper::Normal_map Normal_map;
  typedef typename NP_helper::Geom_traits Geom_traits;
  static_assert(RVI::check_geom_traits<Geom_traits, true>(),
                "Ridge_valley_3: the geometric traits class is not a model of RidgeValleyTraits_3");
  typedef typename Geom_traits::FT FT;
  typedef typename Geom_traits::Point_3 Point_3;
  typedef typename Geom_traits::Vector_3 Vector_3;
  typedef RV::Enhancement_result<Geom_traits> Result;
  static_assert(NP_helper::has_normal_map(),
                "enhance_features(): requires a normal map (named parameter normal_map): the points' normals "
                "are read and the normals of the moved points are written");
  static_assert(std::is_same<typename boost::property_traits<Point_map>::value_type, Point_3>::value,
                "enhance_features(): requires 3D points (the point map's value type must be Geom_traits::Point_3)");

#if defined(CGAL_EIGEN3_ENABLED)
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> > Default_solver;
#else
  typedef bool Default_solver;
#endif
  typedef typename internal_np::Lookup_named_param_def<internal_np::sparse_linear_solver_t, NamedParameters,
                                                       Default_solver>::type Solver_traits;
  static_assert(!std::is_same<Solver_traits, bool>::value,
                "enhance_features(): requires Eigen 3.3 (link CGAL::Eigen3_support) or a `sparse_linear_solver`");

  Solver_traits solver = choose_parameter<Solver_traits>(get_parameter(np, internal_np::sparse_linear_solver));
  const RVI::Enh_parameters par = RVI::read_enhancement_parameters<FT>(np);

  // ---- points and normals, recentred, in double; the nodes of the lines in the same frame
  const Point_map point_map = NP_helper::get_point_map(points, np);
  const Normal_map normal_map = NP_helper::get_normal_map(points, np);
  if (!RVI::map_is_valid(normal_map)) RVI::enh_reject("the normal map is empty (the points have no normals)");
  Result result;
  result.message = "enhance_features(): no feature line";
  using std::begin;
  using std::end;
  // the stray points and rho first: their search structures are freed before the working copy is made
  std::vector<char> stray;
  double spacing = 0.;
  if (begin(lines) != end(lines))
    RVI::stray_points_and_spacing<ConcurrencyTag>(points, np, par.user_spacing, "enhance_features()", stray, spacing);
  RVI::Point_cloud cloud;
  RVI::copy_points(points, point_map, cloud, "enhance_features()");
  RVI::copy_normals(points, normal_map, cloud, "enhance_features()");
  std::vector<RVI::Enh_node> nodes = RVI::enh_nodes_of(lines, cloud.offset);
  if (nodes.empty()) return result;  // NOTHING_TO_ENHANCE
  RVI::Enh_outcome out;
  RVI::enhance_cloud<ConcurrencyTag>(cloud, nodes, std::move(stray), spacing, par, solver, out);
  result.status = out.status;
  result.message = "enhance_features(): " + out.message;
  if (out.status != RV::Enhancement_status::SUCCESS) return result;

  // ---- write (only now: all or nothing)
  std::size_t i = 0, moved = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    if (!out.moved[i]) continue;
    // input + displacement: exact coordinates (Epeck) and components that did not move stay bitwise
    const RVI::Dvector& d = out.displacement[moved];
    const RVI::Dvector& nv = out.normal[moved++];
    const Point_3 p = get(point_map, *it);
    put(point_map, *it, p + Vector_3(FT(d.x()), FT(d.y()), FT(d.z())));
    put(normal_map, *it, Vector_3(FT(nv.x()), FT(nv.y()), FT(nv.z())));
  }
  result.enhanced_points = out.enhanced;
  result.maintained_points = out.maintained;
  result.inserted_nodes = out.inserted_nodes;
  result.unknowns = out.unknowns;
  result.mean_amplitude = FT(out.mean_amplitude);
  return result;
}

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_ENHANCE_FEATURES_H
