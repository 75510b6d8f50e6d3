// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

#ifndef CGAL_EXTRACT_RIDGE_VALLEY_LINES_H
#define CGAL_EXTRACT_RIDGE_VALLEY_LINES_H

#include <CGAL/config.h>
#include <CGAL/disable_warnings.h>

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/internal/Input/Input.h>
#include <CGAL/Ridge_valley_3/internal/Lines/Line_extraction.h>
#include <CGAL/Ridge_valley_3/internal/Lines/Line_joining.h>
#include <CGAL/Ridge_valley_3/internal/Lines/Line_measures.h>
#include <CGAL/Ridge_valley_3/Feature_types.h>

#include <CGAL/iterator.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {

/// \cond SKIP_IN_MANUAL
namespace internal {
template <typename T>
struct Feature_point_traits;
template <typename GeomTraits>
struct Feature_point_traits<Feature_point<GeomTraits> >
{
  typedef GeomTraits Geom_traits;
};
} // namespace internal
/// \endcond

/// \ingroup PkgRidgeValley3Algorithms
/// The value of the named parameters `minimum_line_crease_angle` and `minimum_line_contrast` that
/// asks for the automatic threshold of the line significance rule (see `line_significance_thresholds()`).
constexpr double automatic_threshold = -1.;

/// \ingroup PkgRidgeValley3Algorithms
/// The thresholds of the line significance rule, resolved for one set of lines by
/// `line_significance_thresholds()` and applied by `is_significant_line()`.
struct Line_significance_thresholds
{
  double crease_angle = 0.;  ///< the smallest crease angle of a kept line, in degrees
  double contrast = 0.;      ///< the smallest `Feature_line::contrast` of a kept line
};

/// \cond SKIP_IN_MANUAL
namespace internal {
/// throws std::invalid_argument unless each threshold is automatic_threshold or in its range
inline void check_significance_thresholds(double angle, double contrast, const char* caller)
{
  if (!(angle >= 0. || angle == automatic_threshold) || !(angle <= 180.))
    throw std::invalid_argument(std::string(caller) + ": `minimum_line_crease_angle` must be in [0, 180] degrees or automatic_threshold");
  if (!(contrast >= 0. || contrast == automatic_threshold) || !(contrast <= 1.))
    throw std::invalid_argument(std::string(caller) + ": `minimum_line_contrast` must be in [0, 1] or automatic_threshold");
}

/// the thresholds of the significance rule for `lines`: `angle` and `contrast` as given, or, when
/// automatic_threshold, half the length-weighted 90th percentile of the lines' values (over the lines
/// that have one: side normals, a contrast above 0)
template <typename LineRange>
Line_significance_thresholds significance_thresholds(const LineRange& lines, double angle, double contrast,
                                                     const char* caller)
{
  check_significance_thresholds(angle, contrast, caller);
  std::vector<std::pair<double, double> > angles, contrasts;
  for (const auto& line : lines) {
    const double length = CGAL::to_double(line.length), a = crease_angle(line), c = CGAL::to_double(line.contrast);
    if (!(length > 0.) || !std::isfinite(length)) continue;
    if (a >= 0.) angles.emplace_back(a, length);
    if (c > 0. && std::isfinite(c)) contrasts.emplace_back(c, length);
  }
  const double share = 0.5, quantile = 0.9;
  Line_significance_thresholds t;
  t.crease_angle = angle == automatic_threshold ? share * weighted_quantile(angles, quantile) : angle;
  t.contrast = contrast == automatic_threshold ? share * weighted_quantile(contrasts, quantile) : contrast;
  return t;
}
} // namespace internal
/// \endcond

/// \ingroup PkgRidgeValley3Algorithms
/// The crease angle of a line, in degrees: the median over its nodes of the angle between their two
/// `side_normals` (the dihedral angle as the detection sees it: on a blurred edge, smaller than the
/// true one); -1 for a line whose nodes carry no side normals (null vectors, as in lines made by hand).
template <typename GeomTraits>
double crease_angle(const Feature_line<GeomTraits>& line)
{
  return internal::crease_angle(line);
}

/**
   \ingroup PkgRidgeValley3Algorithms
   resolves the thresholds of the line significance rule for `lines`: a line is significant when its
   crease angle (`crease_angle()`) and its `contrast` both reach their threshold
   (`is_significant_line()`).

   The rule separates the features of a model from the gentle crests of its rounded parts: a crest of
   a blob has a small crease angle and a small contrast (its curvature hardly falls across the
   neighbourhood), an edge, a fold, an ear's rim or a neck's valley a large one. Each threshold is
   either given in absolute terms or automatic (`automatic_threshold`): half the value reached by the
   model's most pronounced lines, the 90th percentile of the lines' values weighted by their length.
   Relative thresholds keep the lines of a model whose only features are gentle (the sine surface of
   the paper's Fig. 5: crease angles about 30 degrees and contrast 0.3 on both of its lines) and drop
   the crests of a model that also has pronounced features (CGAL's kitten scan: 17 of its 58 lines kept,
   the rims of its ears and base, its tail, the valley of its neck). The measured precision and recall
   against lines labelled by hand are in the benchmarks' README, section "Line significance".

   \param lines the lines, typically the output of `CGAL::extract_ridge_valley_lines()` with the rule off
   \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones below

   \cgalNamedParamsBegin
     \cgalParamNBegin{minimum_line_crease_angle}
       \cgalParamDescription{(package parameter) the smallest crease angle of a significant line, in
                             degrees, or `automatic_threshold`}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`automatic_threshold`}
     \cgalParamNEnd
     \cgalParamNBegin{minimum_line_contrast}
       \cgalParamDescription{(package parameter) the smallest `contrast` of a significant line, in [0, 1],
                             or `automatic_threshold`}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`automatic_threshold`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \pre each threshold is `automatic_threshold`, or the angle in [0, 180] and the contrast in [0, 1]
        (otherwise `std::invalid_argument` is thrown)
*/
template <typename LineRange, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Line_significance_thresholds line_significance_thresholds(const LineRange& lines,
                                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double angle = CGAL::to_double(choose_parameter(get_parameter(np, internal_np::minimum_line_crease_angle),
                                                        automatic_threshold));
  const double contrast = CGAL::to_double(choose_parameter(get_parameter(np, internal_np::minimum_line_contrast),
                                                           automatic_threshold));
  return internal::significance_thresholds(lines, angle, contrast, "line_significance_thresholds()");
}

/// \ingroup PkgRidgeValley3Algorithms
/// whether `line` passes the significance rule of `thresholds`: its crease angle and its `contrast`
/// reach theirs. A line without side normals passes the angle test, a line of contrast 0 (made from
/// feature points without one) the contrast test.
template <typename GeomTraits>
bool is_significant_line(const Feature_line<GeomTraits>& line, const Line_significance_thresholds& thresholds)
{
  const double angle = internal::crease_angle(line), contrast = CGAL::to_double(line.contrast);
  return (angle < 0. || angle >= thresholds.crease_angle) && (!(contrast > 0.) || contrast >= thresholds.contrast);
}

/**
   \ingroup PkgRidgeValley3Algorithms
   writes the lines of `lines` that the significance rule with `thresholds` keeps (`is_significant_line()`)
   to `kept`, and the others to `dropped`.

   A line extracted by `CGAL::extract_ridge_valley_lines()` ends wherever another one meets it, so
   dropping a line leaves the lines it met cut at their junction. Where two kept lines are the only
   kept ones at a junction and continue each other there (turning by at most 50 degrees, the
   extraction's limit of a sharp turn, measured three nodes away), they are written as one line (a
   loop if they close one), with the node at the junction once, its tangent and normal taken across
   it, and the measures of the whole. Two ends of kept lines of the same type that face each other
   across a gap, each free or at a junction where no other kept line ends (each end's
   direction, three nodes back, within 30 degrees of the gap; the gap at most 16 times the median
   distance between consecutive nodes of the kept lines, which is 1.2 \f$ \rho \f$ on \f$ 10^5 \f$
   random samples of CGAL's part) are joined
   too, the shortest gaps first: the detection misses a few points along an edge here and there, and
   the extraction bridges 1.5 `maximum_link_length` at most. On a dense sample of a tessellated
   part the creases between facets meet the edges every few \f$ \rho \f$: without the joining, each
   edge would come out in as many pieces (benchmarks README, "Sharp CAD meshes").

   \tparam GeomTraits a model of `RidgeValleyTraits_3`
   \tparam KeptOutputIterator, DroppedOutputIterator output iterators accepting
           `CGAL::Ridge_valley_3::Feature_line<GeomTraits>`

   \return the two output iterators past the last lines written
*/
template <typename GeomTraits, typename KeptOutputIterator, typename DroppedOutputIterator>
std::pair<KeptOutputIterator, DroppedOutputIterator>
select_significant_lines(const std::vector<Feature_line<GeomTraits> >& lines, const Line_significance_thresholds& thresholds,
                         KeptOutputIterator kept, DroppedOutputIterator dropped)
{
  std::vector<char> keep;
  for (const Feature_line<GeomTraits>& line : lines) {
    keep.push_back(is_significant_line(line, thresholds) ? 1 : 0);
    if (!keep.back()) *dropped++ = line;
  }
  if (std::find(keep.begin(), keep.end(), 0) == keep.end())
    return std::make_pair(std::copy(lines.begin(), lines.end(), kept), dropped);
  for (const Feature_line<GeomTraits>& line : internal::Kept_line_joining<GeomTraits>(lines, keep).joined()) *kept++ = line;
  return std::make_pair(kept, dropped);
}

} // namespace Ridge_valley_3

/**
   \ingroup PkgRidgeValley3Algorithms
   connects the feature points found by `CGAL::detect_ridge_valley_points()` into ridge and valley
   polylines (end of section 3 of Nie et al.: iterative refinement and minimum spanning tree), and
   writes them in `lines`.

   The steps, ridges and valleys being treated apart (they are never joined), exact repeats of a
   feature point (same position and type) counting once:
   1. refinement (thinning): three times, each feature point moves onto the principal line of the
      feature points of its type within \f$ 2\rho \f$ (Gaussian-weighted PCA), where that neighbourhood is
      clearly linear (largest eigenvalue above 80 % of the trace, so not at junctions); detections from
      both sides of a sharp crest form two rows a fraction of \f$ \rho \f$ apart, which this collapses;
   2. feature points closer than `merge_distance` are merged into one node (mean position, normal and
      tangent), in lexicographic order of the positions: the lines do not depend on the order of `features`;
   3. a minimum spanning forest joins the nodes with edges shorter than `maximum_link_length`; the
      cost of an edge is its length, up to doubled when it runs across both its ends' tangents, so
      that the trees follow the lines rather than zig-zag across them;
   4. spurs, branches that end free less than `minimum_spur_length` after a junction, are pruned,
      and connected pieces shorter than `minimum_line_length` are dropped (isolated detections);
   5. where CAD edges meet, the detections stop short of the corner: sharp turns of a line (above
      50 degrees, measured three nodes away) become junctions; a free end is joined to the nearest
      node within 1.5 `maximum_link_length` ahead of it (60-degree cone around its direction;
      junctions, turns and ends first), which makes T and Y junctions; branches between two
      junctions shorter than \f$ 2\rho \f$, or between a turn and a junction shorter than
      `minimum_spur_length`, are contracted, and spurs pruned again;
   6. the forest is split at its junctions into polylines; a junction is placed at the least-squares
      intersection of the end directions of its lines (within `maximum_link_length` of its node),
      and all lines ending there share it;
   7. node positions are refined by `number_of_iterations` steps of Taubin smoothing
      (\f$ \lambda = 0.5, \mu = -0.53 \f$: no shrinkage, so the line does not drift off the feature),
      with end nodes and junctions fixed;
   8. every node receives a unit tangent (central difference), the merged normal made orthogonal to
      it, and its arc length from the first node; its `strength` (\f$ |k_{max}| \f$), `sharpness` (the
      angle between its side normals) and `width` are those of the feature points merged into it;
   9. each line receives its measures, integrals of the nodes' values along it (trapezoid rule):
      `length`, `strength` (\f$ \int |k_{max}| ds \f$), `sharpness` (\f$ \int \theta ds \f$, \f$ \theta \f$
      the angle between the side normals) and the means of `width` and `contrast` (see
      `CGAL::Ridge_valley_3::Feature_line`);
   10. only with `minimum_line_crease_angle` or `minimum_line_contrast` (the significance rule, off by
      default): the lines that do not reach the thresholds that
      `CGAL::Ridge_valley_3::line_significance_thresholds()` resolves for all the lines are not written,
      and the kept lines that only dropped ones had cut, or that a short gap parts, are joined again
      (`CGAL::Ridge_valley_3::select_significant_lines()`).

   \tparam FeatureRange a model of `ConstRange` with value type `CGAL::Ridge_valley_3::Feature_point<GeomTraits>`
   \tparam OutputIterator an output iterator accepting `CGAL::Ridge_valley_3::Feature_line<GeomTraits>`

   \param features the feature points, typically the output of `CGAL::detect_ridge_valley_points()`
   \param lines where the polylines are written
   \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
          listed below; start the chain with `CGAL::Ridge_valley_3::parameters::`

   \cgalNamedParamsBegin
     \cgalParamNBegin{average_spacing}
       \cgalParamDescription{(package parameter) the sampling density \f$ \rho \f$ of the point cloud the
                             features come from, unit of the default lengths below}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{the median of the feature points' `spacing` (the sampling spacing of the
                         scale that detected each of them); for feature points without one (`spacing`
                         0, made by hand), the median distance to the second nearest other feature point
                         of the same type}
     \cgalParamNEnd
     \cgalParamNBegin{merge_distance}
       \cgalParamDescription{(package parameter) feature points of the same type closer than this become one node}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`0.5 * average_spacing`}
     \cgalParamNEnd
     \cgalParamNBegin{maximum_link_length}
       \cgalParamDescription{(package parameter) the longest edge of the spanning trees: farther nodes are never joined}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`4 * average_spacing`}
     \cgalParamNEnd
     \cgalParamNBegin{minimum_spur_length}
       \cgalParamDescription{(package parameter) free branches shorter than this after a junction are pruned}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`4 * average_spacing`}
     \cgalParamNEnd
     \cgalParamNBegin{minimum_line_length}
       \cgalParamDescription{(package parameter) connected pieces (all their lines together) shorter than this are dropped}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`5 * average_spacing`}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_iterations}
       \cgalParamDescription{the number of Taubin smoothing steps (each a \f$ \lambda \f$ and a \f$ \mu \f$ pass)}
       \cgalParamType{unsigned int}
       \cgalParamDefault{`10`}
     \cgalParamNEnd
     \cgalParamNBegin{minimum_line_crease_angle}
       \cgalParamDescription{(package parameter) lines of a smaller crease angle
                             (`CGAL::Ridge_valley_3::crease_angle()`) are not written, in degrees, or
                             `CGAL::Ridge_valley_3::automatic_threshold` (half that of the most
                             pronounced lines, see `CGAL::Ridge_valley_3::line_significance_thresholds()`)}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`0` (every line)}
     \cgalParamNEnd
     \cgalParamNBegin{minimum_line_contrast}
       \cgalParamDescription{(package parameter) lines of a smaller `contrast` are not written, in [0, 1],
                             or `CGAL::Ridge_valley_3::automatic_threshold`}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`0` (every line)}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \pre lengths are finite and non-negative, the significance thresholds as in
        `CGAL::Ridge_valley_3::line_significance_thresholds()` (otherwise `std::invalid_argument` is thrown)

   Complexity: \f$ O(N \log N) \f$ for \f$ N \f$ feature points (grid-based neighbour search, Kruskal).

   \return the output iterator past the last line written; lines are written in a deterministic order
           (that of their first node's first feature point)
*/
template <typename FeatureRange, typename OutputIterator,
          typename NamedParameters = parameters::Default_named_parameters>
OutputIterator extract_ridge_valley_lines(const FeatureRange& features, OutputIterator lines,
                                          const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace RV = Ridge_valley_3;
  namespace RVI = Ridge_valley_3::internal;
  typedef typename std::iterator_traits<decltype(std::begin(features))>::value_type Feature;
  typedef typename RVI::Feature_point_traits<Feature>::Geom_traits Geom_traits;
  static_assert(RVI::check_geom_traits<Geom_traits>(),
                "Ridge_valley_3: the geometric traits class is not a model of RidgeValleyTraits_3");
  typedef typename Geom_traits::FT FT;
  typedef typename Geom_traits::Point_3 Point_3;
  typedef typename Geom_traits::Vector_3 Vector_3;
  const char* caller = "extract_ridge_valley_lines()";

  std::vector<RVI::Line_input_point> in;
  for (const Feature& f : features) {
    RVI::Line_input_point q;
    q.p = RVI::to_double_point(f.position);
    q.n = RVI::to_double_vector(f.normal);
    q.t = RVI::to_double_vector(f.tangent);
    q.type = RVI::sign_of(f.type);
    q.k_max = std::abs(CGAL::to_double(f.k_max));
    q.width = CGAL::to_double(f.width);
    q.contrast = CGAL::to_double(f.contrast);
    if (!std::isfinite(q.k_max)) q.k_max = 0.;
    if (!std::isfinite(q.width)) q.width = 0.;
    q.contrast = std::isfinite(q.contrast) ? (std::min)((std::max)(q.contrast, 0.), 1.) : 0.;
    for (int k = 0; k < 2; ++k) {  // a side normal that is not finite counts as none
      const RVI::Dvector v = RVI::to_double_vector(f.side_normals[std::size_t(k)]);
      if (std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z())) q.side[k] = v;
    }
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(q.p[c]))
        throw std::invalid_argument(std::string(caller) + ": a feature point has a NaN or infinite coordinate");
    in.push_back(q);
  }
  // a canonical order (lexicographic: position, type, normal, tangent), so that the greedy merge and
  // the spanning forest, and hence the lines, do not depend on the order of `features`
  std::sort(in.begin(), in.end(), [](const RVI::Line_input_point& a, const RVI::Line_input_point& b) {
    const auto key = [](const RVI::Line_input_point& q) {
      return std::make_tuple(q.p.x(), q.p.y(), q.p.z(), q.type, q.n.x(), q.n.y(), q.n.z(), q.t.x(), q.t.y(), q.t.z());
    };
    return key(a) < key(b);
  });
  // exact repeats (same position and type) count once, as repeated points do in the detection: they
  // would only weigh the refinement, and 10^4 copies would make its neighbourhoods quadratic
  in.erase(std::unique(in.begin(), in.end(), [](const RVI::Line_input_point& a, const RVI::Line_input_point& b) {
             return a.p == b.p && a.type == b.type;
           }), in.end());
  // recentre, as the detection does, for precision far from the origin
  RVI::Dvector offset = CGAL::NULL_VECTOR;
  if (!in.empty()) {
    double lo[3], hi[3];
    for (int c = 0; c < 3; ++c) { lo[c] = std::numeric_limits<double>::infinity(); hi[c] = -lo[c]; }
    for (const RVI::Line_input_point& q : in)
      for (int c = 0; c < 3; ++c) { lo[c] = (std::min)(lo[c], q.p[c]); hi[c] = (std::max)(hi[c], q.p[c]); }
    offset = RVI::Dvector(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]));
    for (RVI::Line_input_point& q : in) q.p = q.p - offset;
  }

  auto length_parameter = [&](double value, const char* name) {
    RVI::check_length_parameter(value, name, caller);
    return value;
  };
  double rho = length_parameter(CGAL::to_double(FT(choose_parameter(
                                  get_parameter(np, RV::internal_np::average_spacing), FT(0)))), "average_spacing");
  const double merge = length_parameter(CGAL::to_double(FT(choose_parameter(
                                          get_parameter(np, RV::internal_np::merge_distance), FT(0)))), "merge_distance");
  const double link = length_parameter(CGAL::to_double(FT(choose_parameter(
                                         get_parameter(np, RV::internal_np::maximum_link_length), FT(0)))), "maximum_link_length");
  const double spur = length_parameter(CGAL::to_double(FT(choose_parameter(
                                         get_parameter(np, RV::internal_np::minimum_spur_length), FT(0)))), "minimum_spur_length");
  const double shortest = length_parameter(CGAL::to_double(FT(choose_parameter(
                                             get_parameter(np, RV::internal_np::minimum_line_length), FT(0)))), "minimum_line_length");
  // the significance rule: off (0) unless asked for
  const double min_angle = CGAL::to_double(choose_parameter(get_parameter(np, RV::internal_np::minimum_line_crease_angle), 0.));
  const double min_contrast = CGAL::to_double(choose_parameter(get_parameter(np, RV::internal_np::minimum_line_contrast), 0.));
  RVI::check_significance_thresholds(min_angle, min_contrast, caller);

  auto median = [](std::vector<double>& d) {
    if (d.empty()) return 0.;
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    return d[d.size() / 2];
  };
  if (!(rho > 0.)) {
    // the sampling spacing at which the points were detected (median over the points: a few found
    // at a coarser scale do not widen the links of the others)
    std::vector<double> d;
    for (const Feature& f : features) {
      const double sp = CGAL::to_double(f.spacing);
      if (std::isfinite(sp) && sp > 0.) d.push_back(sp);
    }
    rho = median(d);
  }
  if (!(rho > 0.) && in.size() >= 3) {
    // feature points made by hand (no spacing): the median distance to the second nearest other
    // feature point of the same type (detection gives about two per sampling interval along a line)
    std::vector<RVI::Dpoint> pts;
    for (const RVI::Line_input_point& q : in) pts.push_back(q.p);
    const RVI::Neighbor_query query(pts);
    std::vector<double> d;
    std::vector<std::size_t> nn;
    for (std::size_t i = 0; i < in.size(); ++i) {
      query.k_nearest(pts[i], (std::min<std::size_t>)(in.size(), 12), nn);
      int found = 0;
      for (std::size_t j : nn)
        if (j != i && in[j].type == in[i].type && ++found == 2) {
          d.push_back(std::sqrt(CGAL::squared_distance(pts[i], pts[j])));
          break;
        }
    }
    rho = median(d);
  }

  if (!(rho > 0.)) return lines;  // fewer than 3 points, or all of them coincide: no line

  RVI::Line_settings s;
  s.spacing = rho;
  s.merge_distance = merge > 0. ? merge : 0.5 * rho;
  s.link_length = link > 0. ? link : 4. * rho;
  s.spur_length = spur > 0. ? spur : 4. * rho;
  s.min_line_length = shortest > 0. ? shortest : 5. * rho;
  s.iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 10u);

  RVI::Feature_graph graph(in, s);
  std::vector<RVI::Line_result> result;
  std::vector<RVI::Dpoint> junctions;
  graph.extract(result, junctions);

  std::vector<RV::Feature_line<Geom_traits> > all;
  for (const RVI::Line_result& l : result) {
    RV::Feature_line<Geom_traits> line;
    line.type = RVI::feature_type_of(l.type);
    line.start_junction = l.start_junction;
    line.end_junction = l.end_junction;
    line.is_closed = l.closed;
    RVI::Line_node_values values{l.k_max, {}, l.width, l.contrast};
    // the sharpness of each node: the angle between its side normals
    for (const std::array<RVI::Dvector, 2>& side : l.side) values.sharpness.push_back(RVI::angle_between(side[0], side[1]));
    for (std::size_t i = 0; i < l.p.size(); ++i) {
      RV::Feature_line_node<Geom_traits> node;
      const RVI::Dpoint w = l.p[i] + offset;
      node.position = Point_3(FT(w.x()), FT(w.y()), FT(w.z()));
      node.tangent = Vector_3(FT(l.t[i].x()), FT(l.t[i].y()), FT(l.t[i].z()));
      node.normal = Vector_3(FT(l.n[i].x()), FT(l.n[i].y()), FT(l.n[i].z()));
      node.arc_length = FT(l.s[i]);
      for (std::size_t k = 0; k < 2; ++k) {
        const RVI::Dvector& v = l.side[i][k];
        node.side_normals[k] = Vector_3(FT(v.x()), FT(v.y()), FT(v.z()));
      }
      node.strength = FT(l.k_max[i]);
      node.sharpness = FT(values.sharpness[i]);
      node.width = FT(l.width[i]);
      node.contrast = FT(l.contrast[i]);
      line.nodes.push_back(node);
    }
    // the one place the measures are set, on the final nodes
    const RVI::Line_measures m = RVI::measure_line(l.p, values, l.closed);
    line.length = FT(m.length);
    line.strength = FT(m.strength);
    line.sharpness = FT(m.sharpness);
    line.width = FT(m.width);
    line.contrast = FT(m.contrast);
    all.push_back(line);
  }
  const RV::Line_significance_thresholds thresholds = RVI::significance_thresholds(all, min_angle, min_contrast, caller);
  return RV::select_significant_lines(all, thresholds, lines, CGAL::Emptyset_iterator()).first;
}

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_EXTRACT_RIDGE_VALLEY_LINES_H
