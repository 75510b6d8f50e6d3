// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

#ifndef CGAL_SEGMENT_BY_FEATURE_LINES_H
#define CGAL_SEGMENT_BY_FEATURE_LINES_H

#include <CGAL/config.h>
#include <CGAL/disable_warnings.h>

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/Feature_types.h>
#include <CGAL/Ridge_valley_3/internal/Input/Input.h>
#include <CGAL/Ridge_valley_3/internal/Input/Traits_check.h>
#include <CGAL/Ridge_valley_3/internal/Lines/Line_measures.h>
#include <CGAL/Ridge_valley_3/internal/Segmentation/Line_barrier.h>
#include <CGAL/Ridge_valley_3/internal/Segmentation/Patch_growing.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {

/// \cond SKIP_IN_MANUAL
namespace Ridge_valley_3 {
namespace internal {


/// removes from each free end of `b` the nodes of `line` whose crease angle is below `min_angle`,
/// keeping two nodes at least, and leaves a shortened end out of the gap closing: a crease that fades
/// out ends inside its face (the face on both sides is one patch, as in the segmentation of a CAD
/// mesh), where a line that stops short of a corner keeps its crease to its end
template <typename Line>
void trim_fading_ends(const Line& line, double min_angle, Barrier_polyline& b)
{
  if (b.closed) return;
  auto fades = [&](std::size_t i) {
    const double angle = node_crease_angle(line.nodes[i]);
    return angle >= 0. && angle < min_angle;
  };
  std::size_t first = 0, last = b.nodes.size();
  if (b.free_start)
    while (last - first > 2 && fades(first)) ++first;
  if (b.free_end)
    while (last - first > 2 && fades(last - 1)) --last;
  if (first > 0) b.free_start = false;
  if (last < b.nodes.size()) b.free_end = false;
  b.nodes = std::vector<Dpoint>(b.nodes.begin() + std::ptrdiff_t(first), b.nodes.begin() + std::ptrdiff_t(last));
  b.tangents = std::vector<Dvector>(b.tangents.begin() + std::ptrdiff_t(first), b.tangents.begin() + std::ptrdiff_t(last));
}

/// the lines of crease angle `min_angle` or more (and those without side normals) in the local
/// coordinates of `cloud`; throws std::invalid_argument for a non-finite node
template <typename LineRange>
std::vector<Barrier_polyline> barrier_polylines(const LineRange& lines, const Point_cloud& cloud, double min_angle,
                                                const char* caller)
{
  std::vector<Barrier_polyline> out;
  for (const auto& line : lines) {
    Barrier_polyline b;
    b.closed = line.is_closed;
    b.free_start = line.start_junction == line.no_junction;
    b.free_end = line.end_junction == line.no_junction;
    for (const auto& node : line.nodes) {
      const Dpoint p = to_double_point(node.position);
      Dvector t = to_double_vector(node.tangent);
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(p[c]) || !std::isfinite(t[c]))
          throw std::invalid_argument(std::string(caller) + ": a line node has a NaN or infinite coordinate");
      const double l = std::sqrt(t.squared_length());
      b.nodes.push_back(p - cloud.offset);
      b.tangents.push_back(l > 0. ? t / l : t);
    }
    const double angle = crease_angle(line);
    if (angle >= 0. && angle < min_angle) continue;
    trim_fading_ends(line, min_angle, b);
    out.push_back(b);
  }
  return out;
}

/// the mean number of graph neighbours of a point, the point itself counted
inline double mean_neighbourhood_size(const Neighbour_graph& adjacent)
{
  if (adjacent.empty()) return 0.;
  double sum = 0.;
  for (std::size_t i = 0; i < adjacent.size(); ++i) sum += double(adjacent[i].size() + 1);
  return sum / double(adjacent.size());
}

/// graph radius of the segmentation, in units of the spacing: the neighbours of a point that the
/// region growing visits (about 12 on an even sampling)
constexpr double segmentation_graph_radius = 2.;

} // namespace internal
} // namespace Ridge_valley_3
/// \endcond

/**
   \ingroup PkgRidgeValley3Algorithms
   splits the points of `points` into the patches that the feature lines `lines` bound, and writes
   the patch of each point in `patch_id_map` (the segmentation of Fig. 6(e) of Nie et al.).

   The steps, with \f$ \rho \f$ the average spacing of `points`:
   1. the points closer than `barrier_width` to a line are barrier points. A line whose crease
      fades out towards a free end (at no junction) bounds patches only where its crease angle is at
      least `minimum_crease_angle`: the nodes below it at that end are left out, and the end is not
      extended (the face on both sides of a crease that fades is one patch, as in the segmentation
      of a CAD mesh by its dihedral angles). The other free ends are first extended along their
      tangent, by at most `gap_closing_length`, until they
      come within `barrier_width` of another line or leave the surface (no point within
      \f$ 2\rho \f$); an end whose extension meets no line is joined by a straight segment to the
      nearest other line within `gap_closing_length`, if any: detected lines stop short of corners,
      where the curvature of the blurred crests fades, and the extensions close those gaps;
   2. region growing: the connected components of the other points on the graph that links the
      points closer than \f$ 2\rho \f$ to each other; as `barrier_width` \f$ \ge \rho \f$, no link
      between two non-barrier points crosses a line;
   3. each barrier point gets the patch of the nearest patch point along the graph: the barrier is
      symmetric about its line, so the points on each side of a line join the patch of that side;
   4. the patches of fewer than `minimum_patch_size` points are merged, smallest first, into the
      adjacent patch that they touch by the most graph links; one that touches none (isolated points
      farther than \f$ 2\rho \f$ from every other, a clump off the surface) joins the patch of at least
      `minimum_patch_size` points nearest to it.

   A fillet between two faces is split at the line on its crest: a rounded box gives its 6 faces.
   A line that bounds nothing (a line ending in the middle of a face) cuts no patch.

   \tparam ConcurrencyTag enables sequential versus parallel algorithm (the kd-tree, the neighbour
           graph and the barrier test): `Sequential_tag` (default), `Parallel_tag` or
           `Parallel_if_available_tag`. The patches are the same for every tag.
   \tparam PointRange is a model of `ConstRange`. The value type of its iterator is the key type
           of the named parameter `point_map`.
   \tparam LineRange is a model of `ConstRange` whose value type is
           `CGAL::Ridge_valley_3::Feature_line<GeomTraits>`, as written by
           `CGAL::extract_ridge_valley_lines()`; `GeomTraits` may differ from the kernel of the points
   \tparam PatchIdMap is a model of `WritablePropertyMap` with the value type of `PointRange` as key
           type and `std::size_t` as value type

   \param points input point range
   \param lines the feature lines (ridges and valleys alike bound the patches)
   \param patch_id_map output map: the patch of each point, from `0` to the number of patches minus 1,
          numbered in the order of their first point in `points`
   \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
          listed below; start the chain with `CGAL::Ridge_valley_3::parameters::` to mix CGAL's
          and the package's names

   \cgalNamedParamsBegin
     \cgalParamNBegin{point_map}
       \cgalParamDescription{a property map associating points to the elements of the point set `points`}
       \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type
                      of the iterator of `PointRange` and whose value type is `geom_traits::Point_3`}
       \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `RidgeValleyTraits_3`}
       \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
     \cgalParamNEnd
     \cgalParamNBegin{average_spacing}
       \cgalParamDescription{(package parameter) the sampling density \f$ \rho \f$ from which the
                             default lengths derive, in the unit of the point coordinates}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{the mean distance of a point to its 6 nearest other points, as in
                         `CGAL::estimate_mls_curvature()`}
     \cgalParamNEnd
     \cgalParamNBegin{barrier_width}
       \cgalParamDescription{(package parameter) the points closer than this to a line are barrier
                             points, in the unit of the point coordinates}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`1.5 * average_spacing`}
       \cgalParamExtra{below \f$ \rho \f$, links of the graph (up to \f$ 2\rho \f$ long) may jump
                       over a line}
     \cgalParamNEnd
     \cgalParamNBegin{gap_closing_length}
       \cgalParamDescription{(package parameter) the longest extension of a free line end, in the unit
                             of the point coordinates; `0` selects the default, use a tiny positive
                             value to extend nothing}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`8 * average_spacing`}
     \cgalParamNEnd
     \cgalParamNBegin{minimum_crease_angle}
       \cgalParamDescription{(package parameter) the lines whose crease angle is smaller bound no
                             patch, in degrees; the crease angle of a line is the median over its nodes
                             of the angle between their two `side_normals` (`CGAL::Ridge_valley_3::crease_angle()`);
                             the nodes of smaller angle at a free end of the other lines bound
                             nothing either (step 1)}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`20`}
       \cgalParamExtra{on blurred CAD parts the crease angles of the detected lines fall into two
                       groups, 1 to 19 degrees (shallow crests along the facets of tessellated curved
                       faces) and 25 to 99 (the edges); lines without side normals (null vectors) always
                       bound patches; `0` keeps every line, as smooth ridges and valleys need}
     \cgalParamNEnd
     \cgalParamNBegin{minimum_patch_size}
       \cgalParamDescription{(package parameter) patches of fewer points are merged into a neighbour}
       \cgalParamType{`std::size_t`}
       \cgalParamDefault{the number of points in a disc of radius \f$ 5\rho \f$: 6.25 times the mean
                         number of points within \f$ 2\rho \f$ of a point}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \pre lengths are finite and non-negative, points and line nodes finite, `points` not empty
        (otherwise `std::invalid_argument` is thrown)

   Complexity: \f$ O(N \log N) \f$ for \f$ N \f$ points (kd-tree queries, Dijkstra on the graph).

   \return the number of patches
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PointRange, typename LineRange, typename PatchIdMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t segment_by_feature_lines(const PointRange& points, const LineRange& lines, PatchIdMap patch_id_map,
                                     const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace RV = Ridge_valley_3;
  namespace RVI = Ridge_valley_3::internal;
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Geom_traits Geom_traits;
  static_assert(RVI::check_geom_traits<Geom_traits>(),
                "Ridge_valley_3: the geometric traits class is not a model of RidgeValleyTraits_3");
  typedef typename std::iterator_traits<decltype(std::begin(lines))>::value_type Line;
  typedef typename RVI::Feature_line_traits<Line>::Geom_traits Line_traits;
  static_assert(RVI::check_geom_traits<Line_traits>(),
                "Ridge_valley_3: the geometric traits class of the lines is not a model of RidgeValleyTraits_3");
  typedef typename Geom_traits::FT FT;
  const char* caller = "segment_by_feature_lines()";

  auto length = [&](const FT& value, const char* name) {
    const double v = CGAL::to_double(value);
    RVI::check_length_parameter(v, name, caller);
    return v;
  };
  const double user_spacing = length(FT(choose_parameter(get_parameter(np, RV::internal_np::average_spacing), FT(0))), "average_spacing");
  const double user_width = length(FT(choose_parameter(get_parameter(np, RV::internal_np::barrier_width), FT(0))), "barrier_width");
  const double user_gap = length(FT(choose_parameter(get_parameter(np, RV::internal_np::gap_closing_length), FT(0))), "gap_closing_length");
  const std::size_t user_min_size = choose_parameter(get_parameter(np, RV::internal_np::minimum_patch_size), std::size_t(0));
  const double min_angle = CGAL::to_double(FT(choose_parameter(get_parameter(np, RV::internal_np::minimum_crease_angle), FT(20))));
  if (!(min_angle >= 0.) || !(min_angle <= 180.))
    throw std::invalid_argument(std::string(caller) + ": `minimum_crease_angle` must be in [0, 180] degrees");

  RVI::Point_cloud cloud;
  RVI::copy_points(points, NP_helper::get_const_point_map(points, np), cloud, caller);
  RVI::build_search_structure<ConcurrencyTag>(cloud, user_spacing);
  const double rho = cloud.spacing > 0. ? cloud.spacing : 1.;  // all points identical: any unit

  RVI::Barrier_settings barrier;
  barrier.width = user_width > 0. ? user_width : 1.5 * rho;
  barrier.step = 0.25 * (std::min)(barrier.width, rho);
  barrier.extension = user_gap > 0. ? user_gap : 8. * rho;
  barrier.surface_radius = RVI::segmentation_graph_radius * rho;
  const RVI::Line_barrier line_barrier(RVI::barrier_polylines(lines, cloud, min_angle, caller), barrier, *cloud.query);

  const RVI::Neighbour_graph adjacent =
    RVI::neighbour_graph<ConcurrencyTag>(*cloud.query, RVI::segmentation_graph_radius * rho);
  std::vector<char> grows(cloud.size());
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, cloud.size()), [&](std::size_t i) -> bool {
    grows[i] = !line_barrier.blocks(cloud.points[i]);
    return true;
  });
  std::vector<std::size_t> patch;
  std::size_t patches = RVI::grow_regions(adjacent, grows, patch);
  patches = RVI::fill_unassigned(adjacent, cloud.points, patches, patch);
  const double disc_ratio = 25. / 4.;  // (5 rho)^2 / (2 rho)^2
  const std::size_t min_size = user_min_size > 0 ? user_min_size
                             : std::size_t(std::ceil(disc_ratio * RVI::mean_neighbourhood_size(adjacent)));
  patches = RVI::merge_small_patches(adjacent, patches, min_size, patch);
  patches = RVI::join_isolated_patches(*cloud.query, patches, min_size, patch);

  std::size_t i = 0;
  for (const auto& item : points) put(patch_id_map, item, patch[i++]);
  return patches;
}

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SEGMENT_BY_FEATURE_LINES_H
