// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_ENGINE_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_ENGINE_H

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/Feature_types.h>
#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_regions.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_frames.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_targets.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_system.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

/*
  The engine of CGAL::enhance_features(): the named parameters read and checked once
  (read_enhancement_parameters()), the feature lines turned into nodes (enh_nodes_of()), and the
  stages from the regions to the solve (enhance_cloud()). Invalid input throws std::invalid_argument
  before anything is computed; the outcomes of valid input (nothing to enhance, solver failure,
  cancellation) are a status.
*/

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// the named parameters of the enhancement, in double
struct Enh_parameters
{
  std::function<bool(double)> callback;
  Enhancement_mode mode = Enhancement_mode::CONFORMAL;
  double delta = 0.;          // enhancement_amplitude
  double lambda = 0.5;        // position_weight
  double user_enhance = 0.;   // enhance_radius (0: default)
  double user_maintain = 0.;  // maintain_radius (0: default)
  double user_spacing = 0.;   // average_spacing (0: measured)
  bool adaptive = false;
  bool free_3d = false;
  bool rotation = true;
};

[[noreturn]] inline void enh_reject(const std::string& why)
{
  throw std::invalid_argument("enhance_features(): " + why);
}

/// reads and checks the named parameters; throws std::invalid_argument on a bad value
template <typename FT, typename NamedParameters>
Enh_parameters read_enhancement_parameters(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace RV_np = Ridge_valley_3::internal_np;
  auto length = [](const FT& v) { return CGAL::to_double(v); };
  Enh_parameters p;
  p.callback = choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>());
  p.mode = choose_parameter(get_parameter(np, RV_np::enhancement_mode), Enhancement_mode::CONFORMAL);
  p.delta = length(FT(choose_parameter(get_parameter(np, RV_np::enhancement_amplitude), FT(0))));
  p.lambda = length(FT(choose_parameter(get_parameter(np, RV_np::position_weight), FT(0.5))));
  p.user_enhance = length(FT(choose_parameter(get_parameter(np, RV_np::enhance_radius), FT(0))));
  p.user_maintain = length(FT(choose_parameter(get_parameter(np, RV_np::maintain_radius), FT(0))));
  p.user_spacing = length(FT(choose_parameter(get_parameter(np, RV_np::average_spacing), FT(0))));
  p.adaptive = choose_parameter(get_parameter(np, RV_np::adaptive_regions), false);
  p.free_3d = choose_parameter(get_parameter(np, RV_np::enhancement_parameterization),
                               Enhancement_parameterization::Z_ONLY) == Enhancement_parameterization::FREE_3D;
  p.rotation = choose_parameter(get_parameter(np, RV_np::rotation_optimization), true);

  if (!std::isfinite(p.delta)) enh_reject("the amplitude is not finite");
  if (!(p.lambda > 0. && p.lambda <= 1.)) enh_reject("`position_weight` must lie in (0, 1]");
  if (p.mode == Enhancement_mode::SHARPEN && p.delta < 0.)
    enh_reject("a negative amplitude is not allowed in SHARPEN mode (0 = automatic)");
  if (p.mode == Enhancement_mode::CONFORMAL && p.delta == 0. && !p.adaptive)
    enh_reject("CONFORMAL mode needs a non-zero `enhancement_amplitude` (or `adaptive_regions`)");
  for (double v : {p.user_enhance, p.user_maintain, p.user_spacing})
    if (!std::isfinite(v) || v < 0.) enh_reject("radii and `average_spacing` must be finite and >= 0");
  return p;
}

/// the nodes of `lines` in the frame of the cloud (world = local + offset), linked along their
/// lines, with their frames; throws std::invalid_argument on a line of fewer than two nodes or a
/// node with a non-finite position, a zero tangent or a normal along its tangent
template <typename FeatureLineRange>
std::vector<Enh_node> enh_nodes_of(const FeatureLineRange& lines, const Dvector& offset)
{
  std::vector<Enh_node> nodes;
  std::size_t line_id = 0;
  for (const auto& line : lines) {
    if (line.nodes.size() < 2) enh_reject("a feature line has fewer than two nodes");
    const std::size_t first = nodes.size(), count = line.nodes.size();
    for (std::size_t k = 0; k < count; ++k) {
      const auto& src = line.nodes[k];
      Enh_node nd;
      nd.p = to_double_point(src.position) - offset;
      Dvector t = to_double_vector(src.tangent), n = to_double_vector(src.normal);
      const double lt = std::sqrt(t.squared_length());
      if (!std::isfinite(nd.p.x()) || !std::isfinite(nd.p.y()) || !std::isfinite(nd.p.z()) || !(lt > 0.) ||
          !std::isfinite(lt))
        enh_reject("a feature-line node has a non-finite position or a bad tangent");
      t = t / lt;
      n = n - (n * t) * t;
      const double ln = std::sqrt(n.squared_length());
      if (!(ln > 1e-12) || !std::isfinite(ln)) enh_reject("a feature-line node has a zero or non-finite normal");
      nd.t = t;
      nd.n = n / ln;
      nd.s = CGAL::to_double(src.arc_length);
      nd.type = sign_of(line.type);
      nd.line = line_id;
      const std::size_t g = first + k;
      nd.prev = k > 0 ? g - 1 : (line.is_closed ? first + count - 1 : enh_none);
      nd.next = k + 1 < count ? g + 1 : (line.is_closed ? first : enh_none);
      nodes.push_back(nd);
    }
    ++line_id;
  }
  enh_set_frames(nodes);
  return nodes;
}

/// the enhance and maintain radii (R_e, R_m) of the parameters, or their defaults from rho
inline void enh_region_radii(const Enh_parameters& p, double rho, double& R_e, double& R_m)
{
  const bool delta_given = p.delta != 0.;
  R_e = p.user_enhance > 0. ? p.user_enhance : (delta_given ? 3. * std::abs(p.delta) : 5. * rho);
  R_m = p.user_maintain > 0. ? p.user_maintain
        : (p.user_enhance > 0. || !delta_given ? 5. * R_e / 3. : 5. * std::abs(p.delta));
  // adaptive regions: only the sign of the amplitude counts; R_m bounds the affiliation
  if (p.adaptive && !(p.user_maintain > 0.)) R_m = 25. * rho / 3.;
  if (!p.adaptive && R_m < R_e) enh_reject("`maintain_radius` is smaller than `enhance_radius`");
}

/// what enhance_cloud() computed for the input points (index i < cloud size)
struct Enh_outcome
{
  Enhancement_status status = Enhancement_status::SUCCESS;
  std::string message;                 // without the function's name
  std::vector<char> moved;             // 1: in an enhance region
  // of the moved points only, in the order of their indices
  std::vector<Dvector> displacement;   // new position - input position
  std::vector<Dvector> normal;         // the new unit normal
  std::size_t enhanced = 0, maintained = 0, inserted_nodes = 0, unknowns = 0;
  double mean_amplitude = 0.;
};

/*
  The stages of the enhancement on the recentred cloud (points and unit normals) and the nodes of
  its lines (non-empty): the regions, the rotation optimisation (8)-(9), the expected positions and
  normals of the mode, and the solve of (7). `stray`: the stray points of the cloud (empty: none),
  which are in no neighbourhood and never move; `spacing`: rho of the other points (prepare_points()
  in internal/Input/Input.h, as for the detection). The cloud's points and normals move into the
  working items: afterwards `cloud` holds its offset only. Throws std::invalid_argument when the radii
  contradict each other; every other outcome is out.status.
*/
template <typename ConcurrencyTag, typename SolverTraits>
void enhance_cloud(Point_cloud& cloud, std::vector<Enh_node>& nodes, std::vector<char> stray, double spacing,
                   const Enh_parameters& p, SolverTraits& solver, Enh_outcome& out)
{
  auto stop = [&out](Enhancement_status st, const std::string& why) { out.status = st; out.message = why; };
  const std::size_t N = cloud.size();
  Progress progress(p.callback);
  progress.start_stage(1, 0., 0.1);
  if (!progress.step()) return stop(Enhancement_status::CANCELLED, "cancelled by the callback");

  // ---- working items (the points and the inserted nodes), spacing
  double extent = 0.;
  for (const Dpoint& q : cloud.points)
    extent = (std::max)(extent, (std::max)(std::abs(q.x()), (std::max)(std::abs(q.y()), std::abs(q.z()))));
  std::vector<Dpoint> node_points;
  for (const Enh_node& nd : nodes) node_points.push_back(nd.p);
  const Neighbor_query node_query(node_points);
  Enh_items items;
  enh_build_items(std::move(cloud.points), std::move(cloud.normals), nodes, node_query, 1e-9 * (1. + extent), items);
  // from here on the cloud's points are the first items.pts (its offset still maps them to the world)
  if (!stray.empty()) stray.resize(items.pts.size(), 0);  // the nodes' own items are no stray points
  // the cloud's repeated points count once; freed by enh_solve() before its factorisation
  std::unique_ptr<const Neighbor_query> query(new Neighbor_query(items.pts, Coincident_points::ONCE, false, &stray));
  const double rho = spacing > 0. ? spacing : (extent > 0. ? 1e-3 * extent : 1.);  // all points coincide: a small length

  // ---- radii and regions
  double R_e = 0., R_m = 0.;
  enh_region_radii(p, rho, R_e, R_m);
  Enh_settings s;
  s.mode = p.mode;
  s.automatic_amplitude = p.mode == Enhancement_mode::SHARPEN && p.delta == 0. && !p.adaptive;
  s.free_3d = p.free_3d;
  s.rotation = p.rotation;
  s.lambda = p.lambda;
  s.rho = rho;
  s.band_min = 3. * rho;
  s.band_max = 5. * rho;
  s.slice = 2. * rho;
  const double limit = (std::max)(R_m, p.mode == Enhancement_mode::CAD ? s.band_max : 0.);
  enh_affiliate<ConcurrencyTag>(nodes, node_query, limit, items);
  for (std::size_t i = 0; i < N; ++i)
    if (!stray.empty() && stray[i]) { items.info[i].node = enh_none; items.info[i].cap = false; }
  if (p.adaptive) {
    enh_adaptive_radii(nodes, items, R_m, p.delta < 0. ? -1. : 1.);
  } else {
    for (Enh_node& nd : nodes) {
      nd.enhance_radius = R_e;
      nd.maintain_radius = R_m;
      nd.amplitude = p.mode == Enhancement_mode::CAD ? 0. : p.delta;
    }
  }
  enh_assign_regions(nodes, items);
  progress.start_stage(1, 0.1, 0.2);
  if (!progress.step()) return stop(Enhancement_status::CANCELLED, "cancelled by the callback");
  for (std::size_t i = 0; i < N; ++i) {
    if (items.info[i].region == Enh_region::ENHANCE) ++out.enhanced;
    if (items.info[i].region == Enh_region::MAINTAIN) ++out.maintained;
  }
  if (out.enhanced == 0)
    return stop(Enhancement_status::NOTHING_TO_ENHANCE, "no point lies within the enhance region of a feature line");

  // ---- rotation optimisation (8)-(9)
  if (p.rotation && !p.free_3d) {
    std::vector<double> dtheta;
    if (!enh_optimize_rotations(nodes, items, rho, solver, dtheta))
      return stop(Enhancement_status::SOLVER_FAILED, "the solver failed on the rotation optimisation");
    enh_assign_regions(nodes, items);  // sides in the turned frames
  }
  progress.start_stage(1, 0.3, 0.2);
  if (!progress.step()) return stop(Enhancement_status::CANCELLED, "cancelled by the callback");

  // ---- expected positions and normals, system (7)
  std::vector<Enh_node_planes> planes;
  enh_side_planes(nodes, items, *query, s, planes);
  std::vector<Enh_target> targets;
  enh_targets(nodes, items, planes, s, targets);
  std::vector<Dpoint> new_points;
  std::vector<Dvector> new_normals;
  const Enh_solve_status st = enh_solve(nodes, items, query, targets, s, solver, progress, new_points, new_normals,
                                        out.unknowns);
  if (st == Enh_solve_status::CANCELLED) return stop(Enhancement_status::CANCELLED, "cancelled by the callback");
  if (st == Enh_solve_status::SOLVER_FAILED)
    return stop(Enhancement_status::SOLVER_FAILED, "the sparse solver failed or gave a non-finite solution");

  // new_points and new_normals hold the items of the enhance region in their order: the cloud's
  // points first, then the inserted nodes
  out.moved.assign(N, 0);
  out.displacement.reserve(out.enhanced);
  out.normal.reserve(out.enhanced);
  for (std::size_t i = 0, moved = 0; i < N; ++i)
    if (items.info[i].region == Enh_region::ENHANCE) {
      const Dpoint w = cloud.to_world(new_points[moved]);
      if (!std::isfinite(w.x()) || !std::isfinite(w.y()) || !std::isfinite(w.z()))
        return stop(Enhancement_status::SOLVER_FAILED, "non-finite result");
      out.moved[i] = 1;
      out.displacement.push_back(new_points[moved] - items.pts[i]);
      out.normal.push_back(new_normals[moved]);
      ++moved;
    }
  double amp = 0.;
  for (const Enh_node& nd : nodes) amp += std::abs(nd.amplitude);
  out.mean_amplitude = amp / double(nodes.size());
  out.inserted_nodes = items.pts.size() - N;
  out.status = Enhancement_status::SUCCESS;
  out.message = std::to_string(out.enhanced) + " points enhanced, " + std::to_string(out.maintained) +
                " maintained, " + std::to_string(out.unknowns) + " unknowns";
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_ENGINE_H
