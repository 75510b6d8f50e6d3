// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

#ifndef CGAL_ENHANCE_FEATURES_H
#define CGAL_ENHANCE_FEATURES_H

#include <CGAL/config.h>
#include <CGAL/disable_warnings.h>

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/internal/Input/Input.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_regions.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_frames.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_targets.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_system.h>
#include <CGAL/Ridge_valley_3/Feature_types.h>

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
namespace Ridge_valley_3 {


/// \ingroup PkgRidgeValley3Algorithms
/// Outcome of `CGAL::enhance_features()`.
enum class Enhancement_status
{
  SUCCESS,             ///< the points of the enhance regions were moved and their normals set
  NOTHING_TO_ENHANCE,  ///< no feature line, or no point within the enhance region of any line: nothing changed
  INVALID_INPUT,       ///< a parameter or the input is invalid (see the message): nothing changed
  SOLVER_FAILED,       ///< the sparse solver failed or gave a non-finite solution: nothing changed
  CANCELLED            ///< the callback asked to stop: nothing changed
};

/// \ingroup PkgRidgeValley3Algorithms
/// What `CGAL::enhance_features()` did.
template <typename GeomTraits>
struct Enhancement_result
{
  typedef typename GeomTraits::FT FT;
  Enhancement_status status = Enhancement_status::INVALID_INPUT;  ///< outcome
  std::size_t enhanced_points = 0;   ///< points of the range in the enhance regions (moved, normals set)
  std::size_t maintained_points = 0; ///< points of the range in the maintain regions (kept unchanged)
  std::size_t inserted_nodes = 0;    ///< feature-line nodes that are not points of the range and were added to the system as seeds
  std::size_t unknowns = 0;          ///< unknowns of the linear system (one or three per moving point or seed)
  FT mean_amplitude = FT(0);         ///< mean over the nodes of the expected node displacement (\f$ |\delta| \f$, automatic or adaptive)
  std::string message;               ///< a human-readable explanation
  /// `true` if `status == SUCCESS`
  bool success() const { return status == Enhancement_status::SUCCESS; }
};

/// \cond SKIP_IN_MANUAL
namespace internal {
template <typename T> struct Feature_line_traits;
template <typename GT> struct Feature_line_traits<Feature_line<GT> > { typedef GT Geom_traits; };
} // namespace internal
/// \endcond

} // namespace Ridge_valley_3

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
                       (a negative value returns `INVALID_INPUT`)}
     \cgalParamNEnd
     \cgalParamNBegin{position_weight}
       \cgalParamDescription{(package parameter) the weight \f$ \lambda \f$ of the position term against the
                             normal term of equation (7)}
       \cgalParamType{floating scalar value in \f$ (0, 1] \f$ (otherwise `INVALID_INPUT`)}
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

  Result result;
  auto fail = [&](RV::Enhancement_status st, const std::string& msg) {
    result.status = st;
    result.message = std::string("enhance_features(): ") + msg;
    result.enhanced_points = result.maintained_points = result.inserted_nodes = result.unknowns = 0;
    result.mean_amplitude = FT(0);
    return result;
  };

  // ---- parameters
  const std::function<bool(double)> callback =
    choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>());
  const RV::Enhancement_mode mode =
    choose_parameter(get_parameter(np, RV::internal_np::enhancement_mode), RV::Enhancement_mode::CONFORMAL);
  const double delta = CGAL::to_double(FT(choose_parameter(get_parameter(np, RV::internal_np::enhancement_amplitude), FT(0))));
  const double lambda = CGAL::to_double(FT(choose_parameter(get_parameter(np, RV::internal_np::position_weight), FT(0.5))));
  const double user_enhance = CGAL::to_double(FT(choose_parameter(get_parameter(np, RV::internal_np::enhance_radius), FT(0))));
  const double user_maintain = CGAL::to_double(FT(choose_parameter(get_parameter(np, RV::internal_np::maintain_radius), FT(0))));
  const double user_spacing = CGAL::to_double(FT(choose_parameter(get_parameter(np, RV::internal_np::average_spacing), FT(0))));
  const bool adaptive = choose_parameter(get_parameter(np, RV::internal_np::adaptive_regions), false);
  const RV::Enhancement_parameterization parameterization = choose_parameter(
    get_parameter(np, RV::internal_np::enhancement_parameterization), RV::Enhancement_parameterization::Z_ONLY);
  const bool rotation = choose_parameter(get_parameter(np, RV::internal_np::rotation_optimization), true);
  Solver_traits solver = choose_parameter<Solver_traits>(get_parameter(np, internal_np::sparse_linear_solver));

  if (!std::isfinite(delta)) return fail(RV::Enhancement_status::INVALID_INPUT, "the amplitude is not finite");
  if (!(lambda > 0. && lambda <= 1.))
    return fail(RV::Enhancement_status::INVALID_INPUT, "`position_weight` must lie in (0, 1]");
  if (mode == RV::Enhancement_mode::SHARPEN && delta < 0.)
    return fail(RV::Enhancement_status::INVALID_INPUT, "a negative amplitude is not allowed in SHARPEN mode (0 = automatic)");
  if (mode == RV::Enhancement_mode::CONFORMAL && delta == 0. && !adaptive)
    return fail(RV::Enhancement_status::INVALID_INPUT, "CONFORMAL mode needs a non-zero `enhancement_amplitude` (or `adaptive_regions`)");
  for (double v : {user_enhance, user_maintain, user_spacing})
    if (!std::isfinite(v) || v < 0.)
      return fail(RV::Enhancement_status::INVALID_INPUT, "radii and `average_spacing` must be finite and >= 0");

  // ---- points and normals, recentred, in double
  const Point_map point_map = NP_helper::get_point_map(points, np);
  const Normal_map normal_map = NP_helper::get_normal_map(points, np);
  if (!RVI::map_is_valid(normal_map))
    return fail(RV::Enhancement_status::INVALID_INPUT, "the normal map is empty (the points have no normals)");
  RVI::Point_cloud cloud;
  try {
    RVI::copy_points(points, point_map, cloud, "enhance_features()");
    RVI::copy_normals(points, normal_map, cloud, "enhance_features()");
  } catch (const std::invalid_argument& e) {
    result.status = RV::Enhancement_status::INVALID_INPUT;
    result.message = e.what();
    return result;
  }
  const std::size_t N = cloud.size();

  // ---- nodes
  std::vector<RVI::Enh_node> nodes;
  std::size_t line_id = 0;
  for (const auto& line : lines) {
    if (line.nodes.size() < 2)
      return fail(RV::Enhancement_status::INVALID_INPUT, "a feature line has fewer than two nodes");
    const std::size_t first = nodes.size(), count = line.nodes.size();
    for (std::size_t k = 0; k < count; ++k) {
      const auto& src = line.nodes[k];
      RVI::Enh_node nd;
      nd.p = RVI::to_double_point(src.position) - cloud.offset;
      RVI::Dvector t = RVI::to_double_vector(src.tangent), n = RVI::to_double_vector(src.normal);
      const double lt = std::sqrt(t.squared_length());
      if (!std::isfinite(nd.p.x()) || !std::isfinite(nd.p.y()) || !std::isfinite(nd.p.z()) || !(lt > 0.) ||
          !std::isfinite(lt))
        return fail(RV::Enhancement_status::INVALID_INPUT, "a feature-line node has a non-finite position or a bad tangent");
      t = t / lt;
      n = n - (n * t) * t;
      const double ln = std::sqrt(n.squared_length());
      if (!(ln > 1e-12) || !std::isfinite(ln))
        return fail(RV::Enhancement_status::INVALID_INPUT, "a feature-line node has a zero or non-finite normal");
      nd.t = t;
      nd.n = n / ln;
      nd.s = CGAL::to_double(src.arc_length);
      nd.type = RVI::sign_of(line.type);
      nd.line = line_id;
      const std::size_t g = first + k;
      nd.prev = k > 0 ? g - 1 : (line.is_closed ? first + count - 1 : RVI::enh_none);
      nd.next = k + 1 < count ? g + 1 : (line.is_closed ? first : RVI::enh_none);
      nodes.push_back(nd);
    }
    ++line_id;
  }
  if (nodes.empty()) return fail(RV::Enhancement_status::NOTHING_TO_ENHANCE, "no feature line");
  RVI::enh_set_frames(nodes);

  RVI::Progress progress(callback);
  progress.start_stage(1, 0., 0.1);
  if (!progress.step()) return fail(RV::Enhancement_status::CANCELLED, "cancelled by the callback");

  // ---- working items, trees, spacing
  double extent = 0.;
  for (const RVI::Dpoint& p : cloud.points)
    extent = (std::max)(extent, (std::max)(std::abs(p.x()), (std::max)(std::abs(p.y()), std::abs(p.z()))));
  std::vector<RVI::Dpoint> node_points;
  for (const RVI::Enh_node& nd : nodes) node_points.push_back(nd.p);
  const RVI::Neighbor_query node_query(node_points);
  RVI::Enh_items items;
  RVI::enh_build_items(cloud.points, cloud.normals, nodes, node_query, 1e-9 * (1. + extent), items);
  // stray points (internal/Input/Stray_points.h): in no neighbourhood, never moved
  RVI::build_search_structure<ConcurrencyTag>(cloud, user_spacing);
  RVI::measure_anisotropy<ConcurrencyTag>(cloud);
  std::vector<char> stray = RVI::find_stray_points<ConcurrencyTag>(cloud);
  cloud.query.reset();
  if (!stray.empty()) stray.resize(items.pts.size(), 0);  // the nodes' own items are no stray points
  const RVI::Neighbor_query query(items.pts, RVI::Coincident_points::ONCE, false, &stray);  // the cloud's repeated points count once
  auto is_stray = [&stray](std::size_t i) { return !stray.empty() && stray[i]; };
  double rho = user_spacing;
  if (!(rho > 0.)) {
    std::vector<double> spacings;  // per point, the mean distance to its 6 nearest other input points
    std::vector<std::size_t> nn;
    for (std::size_t i = 0; i < N; ++i) {
      if (is_stray(i)) continue;
      query.k_nearest(items.pts[i], (std::min<std::size_t>)(items.pts.size(), 7 + 6), nn);
      std::size_t found = 0;
      double sum = 0.;
      for (std::size_t j : nn) {
        if (j >= N || items.pts[j] == items.pts[i] || found == 6) continue;  // itself, or a copy of it
        sum += std::sqrt(CGAL::squared_distance(items.pts[i], items.pts[j]));
        ++found;
      }
      if (found > 0) spacings.push_back(sum / double(found));
    }
    rho = RVI::trimmed_mean_spacing(spacings);  // stray points left out, as for the detection
    if (!(rho > 0.)) rho = extent > 0. ? 1e-3 * extent : 1.;
  }

  // ---- radii and regions
  const bool delta_given = delta != 0.;
  const double R_e = user_enhance > 0. ? user_enhance : (delta_given ? 3. * std::abs(delta) : 5. * rho);
  double R_m = user_maintain > 0. ? user_maintain
               : (user_enhance > 0. || !delta_given ? 5. * R_e / 3. : 5. * std::abs(delta));
  // adaptive regions: only the sign of the amplitude counts; R_m bounds the affiliation
  if (adaptive && !(user_maintain > 0.)) R_m = 25. * rho / 3.;
  if (!adaptive && R_m < R_e)
    return fail(RV::Enhancement_status::INVALID_INPUT, "`maintain_radius` is smaller than `enhance_radius`");
  RVI::Enh_settings s;
  s.mode = mode;
  s.automatic_amplitude = mode == RV::Enhancement_mode::SHARPEN && !delta_given && !adaptive;
  s.free_3d = parameterization == RV::Enhancement_parameterization::FREE_3D;
  s.rotation = rotation;
  s.lambda = lambda;
  s.rho = rho;
  s.band_min = 3. * rho;
  s.band_max = 5. * rho;
  s.slice = 2. * rho;
  const double limit = (std::max)(R_m, mode == RV::Enhancement_mode::CAD ? s.band_max : 0.);
  RVI::enh_affiliate<ConcurrencyTag>(nodes, node_query, limit, items);
  for (std::size_t i = 0; i < N; ++i)
    if (is_stray(i)) { items.info[i].node = RVI::enh_none; items.info[i].cap = false; }
  if (adaptive) {
    RVI::enh_adaptive_radii(nodes, items, R_m, delta < 0. ? -1. : 1.);
  } else {
    for (RVI::Enh_node& nd : nodes) {
      nd.enhance_radius = R_e;
      nd.maintain_radius = R_m;
      nd.amplitude = mode == RV::Enhancement_mode::CAD ? 0. : delta;
    }
  }
  RVI::enh_assign_regions(nodes, items);
  progress.start_stage(1, 0.1, 0.2);
  if (!progress.step()) return fail(RV::Enhancement_status::CANCELLED, "cancelled by the callback");

  std::size_t enhanced = 0, maintained = 0;
  for (std::size_t i = 0; i < N; ++i) {
    if (items.info[i].region == RVI::Enh_region::ENHANCE) ++enhanced;
    if (items.info[i].region == RVI::Enh_region::MAINTAIN) ++maintained;
  }
  if (enhanced == 0)
    return fail(RV::Enhancement_status::NOTHING_TO_ENHANCE, "no point lies within the enhance region of a feature line");

  // ---- rotation optimisation (8)-(9)
  if (rotation && !s.free_3d) {
    std::vector<double> dtheta;
    if (!RVI::enh_optimize_rotations(nodes, items, rho, solver, dtheta))
      return fail(RV::Enhancement_status::SOLVER_FAILED, "the solver failed on the rotation optimisation");
    RVI::enh_assign_regions(nodes, items);  // sides in the turned frames
  }
  progress.start_stage(1, 0.3, 0.2);
  if (!progress.step()) return fail(RV::Enhancement_status::CANCELLED, "cancelled by the callback");

  // ---- expected positions and normals
  std::vector<RVI::Enh_node_planes> planes;
  RVI::enh_side_planes(nodes, items, query, s, planes);
  std::vector<RVI::Enh_target> targets;
  RVI::enh_targets(nodes, items, planes, s, targets);

  // ---- system (7)
  std::vector<RVI::Dpoint> new_points;
  std::vector<RVI::Dvector> new_normals;
  std::size_t unknowns = 0;
  const RVI::Enh_solve_status st =
    RVI::enh_solve(nodes, items, query, targets, s, solver, progress, new_points, new_normals, unknowns);
  if (st == RVI::Enh_solve_status::CANCELLED) return fail(RV::Enhancement_status::CANCELLED, "cancelled by the callback");
  if (st == RVI::Enh_solve_status::SOLVER_FAILED)
    return fail(RV::Enhancement_status::SOLVER_FAILED, "the sparse solver failed or gave a non-finite solution");
  for (std::size_t i = 0; i < N; ++i)
    if (items.info[i].region == RVI::Enh_region::ENHANCE) {
      const RVI::Dpoint w = cloud.to_world(new_points[i]);
      if (!std::isfinite(w.x()) || !std::isfinite(w.y()) || !std::isfinite(w.z()))
        return fail(RV::Enhancement_status::SOLVER_FAILED, "non-finite result");
    }

  // ---- write (only now: all or nothing)
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    if (items.info[i].region != RVI::Enh_region::ENHANCE) continue;
    // input + displacement: exact coordinates (Epeck) and components that did not move stay bitwise
    const RVI::Dvector d = new_points[i] - items.pts[i];
    const RVI::Dvector& nv = new_normals[i];
    const Point_3 p = get(point_map, *it);
    put(point_map, *it, p + Vector_3(FT(d.x()), FT(d.y()), FT(d.z())));
    put(normal_map, *it, Vector_3(FT(nv.x()), FT(nv.y()), FT(nv.z())));
  }
  double amp = 0.;
  for (const RVI::Enh_node& nd : nodes) amp += std::abs(nd.amplitude);
  result.status = RV::Enhancement_status::SUCCESS;
  result.enhanced_points = enhanced;
  result.maintained_points = maintained;
  result.inserted_nodes = items.pts.size() - N;
  result.unknowns = unknowns;
  result.mean_amplitude = FT(amp / double(nodes.size()));
  result.message = "enhance_features(): " + std::to_string(enhanced) + " points enhanced, " +
                   std::to_string(maintained) + " maintained, " + std::to_string(unknowns) + " unknowns";
  return result;
}

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_ENHANCE_FEATURES_H
