// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers
//
// The package's public result types, in one header that every function's header includes: a
// program that only enhances (enhance_features.h) or augments a point set does not compile the
// detection.

#ifndef CGAL_RIDGE_VALLEY_3_FEATURE_TYPES_H
#define CGAL_RIDGE_VALLEY_3_FEATURE_TYPES_H

#include <CGAL/config.h>

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {

/// \ingroup PkgRidgeValley3Algorithms
/// Outcome of the local fit at one point (see the `fit_status_map` named parameter).
enum class Fit_status
{
  SUCCESS,            ///< curvatures computed
  TOO_FEW_NEIGHBORS,  ///< fewer than three points in the neighbourhood: all curvatures set to 0
  DEGENERATE,         ///< the neighbours coincide, the weighted normals cancel or the MLS gradient vanishes: all curvatures set to 0
  STRAY_POINT         ///< an outlier, on no surface of the cloud (far off the layer its neighbours span): left out of every fit, all curvatures set to 0
};

/*!
  \ingroup PkgRidgeValley3Algorithms
  Curvature of the MLS surface at one point, as written by `CGAL::estimate_mls_curvature()`.
  Curvatures are in the inverse unit of the point coordinates. Signs refer to the point's normal:
  with outward normals, a convex bump (a ridge) has positive mean curvature and a concave groove
  (a valley) negative; flipping the normal flips `mean_curvature`, `k_max` and `k_min`
  (`gaussian_curvature` does not change).
*/
template <typename GeomTraits>
struct Mls_curvature
{
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Vector_3 Vector_3;

  FT mean_curvature = FT(0);      ///< (k_max + k_min) / 2, equation (2) of the paper with the factor 1/2
  FT gaussian_curvature = FT(0);  ///< k_max * k_min, from the bordered Hessian of g
  FT k_max = FT(0);               ///< principal curvature of largest magnitude (signed)
  FT k_min = FT(0);               ///< the other principal curvature, |k_min| <= |k_max|
  Vector_3 max_direction = Vector_3(0, 0, 0);  ///< unit tangent direction of `k_max` (across a ridge)
  Vector_3 min_direction = Vector_3(0, 0, 0);  ///< unit tangent direction of `k_min` (along a ridge)
  Vector_3 normal = Vector_3(0, 0, 0);         ///< unit MLS normal, on the side of the point's normal
};

/// \ingroup PkgRidgeValley3Algorithms
/// Kind of a feature point found by `CGAL::detect_ridge_valley_points()`.
enum class Feature_type
{
  RIDGE,  ///< a peak of positive mean curvature (convex crest, with outward normals)
  VALLEY  ///< a trough of negative mean curvature (concave groove, with outward normals)
};

/*!
  \ingroup PkgRidgeValley3Algorithms
  A ridge-valley feature point, as written by `CGAL::detect_ridge_valley_points()`: the curvature
  extremum found from one input point (the source), lifted onto the local surface.
*/
template <typename GeomTraits>
struct Feature_point
{
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;

  Point_3 position;             ///< the curvature extremum on the local height quadric, in input coordinates
  Vector_3 normal;              ///< unit normal of the local height quadric at `position`, on the side of the source's normal
  Vector_3 tangent;             ///< unit feature direction (the source's minimum-curvature direction made orthogonal to `normal`), sign arbitrary
  Feature_type type = Feature_type::RIDGE;  ///< ridge or valley
  FT strength = FT(0);          ///< \f$ |f(x_{max})| \f$: absolute mean curvature of the fitted profile at the extremum (inverse unit of the coordinates)
  /// principal curvature of largest magnitude at the source (inverse unit of the coordinates), signed as
  /// `Mls_curvature::k_max` with respect to `normal`: the MLS `k_max` of the source point at the scale
  /// that found the point (the source lies within the EPD threshold of the extremum). Across a ridge it is
  /// the curvature across the line, about `2 * strength` where the surface is flat along the line.
  FT k_max = FT(0);
  /// width of the feature across the line (unit of the coordinates): the full width at half maximum of
  /// the fitted curvature profile \f$ f \f$ (the distance between the two places across the line where
  /// the parabola \f$ f \f$ falls to \f$ f(x_{max})/2 \f$); a measure of the fit at the scale that found the point
  FT width = FT(0);
  /// the share by which the fitted curvature profile \f$ f \f$ falls from its extremum within the
  /// neighbourhood radius \f$ r \f$ of the scale that found the point, on either side of the line:
  /// \f$ 1 - f(x_{max} \pm r) / f(x_{max}) = 2 r^2 / w^2 \f$ with \f$ w \f$ the `width`, capped at 1
  /// (no unit). Near 1 where the feature is narrower than the neighbourhood (an edge, a fold), small
  /// on a gentle crest of a rounded shape, whose curvature stays nearly the same across the whole
  /// neighbourhood (the default acceptance rules keep down to 0.1; the paper's criterion alone, lower)
  FT contrast = FT(0);
  FT epd = FT(0);               ///< extremum point distance \f$ d = |x_{max}| \f$ of the source point (unit of the coordinates)
  FT spacing = FT(0);           ///< sampling spacing of the scale that found the point: the average spacing \f$ \rho \f$ at the finest scale, about \f$ 2^k \rho \f$ at scale \f$ k \f$ (see `number_of_scales`); `position` is accurate to a fraction of it
  std::size_t source_index = 0; ///< position of the source point in the input range
  /// twofold normal (section 3 of the paper): the mean normal of the (screened) neighbours on each side
  /// of the line, farther than \f$ \rho/2 \f$ from it; `side_normals[0]` is on the side of
  /// \f$ -(normal \times tangent) \f$, `side_normals[1]` on the side of \f$ normal \times tangent \f$.
  /// On a ridge they diverge (each leans away from the line), on a valley they converge. Equal to
  /// `normal` for a side without neighbours.
  std::array<Vector_3, 2> side_normals = {{Vector_3(0, 0, 0), Vector_3(0, 0, 0)}};
};

/*!
  \ingroup PkgRidgeValley3Algorithms
  One node of a `Feature_line`.
*/
template <typename GeomTraits>
struct Feature_line_node
{
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;

  Point_3 position;          ///< refined position on the feature line
  Vector_3 tangent;          ///< unit tangent, oriented from the first node of the line to the last
  Vector_3 normal;           ///< unit surface normal, orthogonal to `tangent`
  FT arc_length = FT(0);     ///< length of the polyline from the first node to this one
  /// the twofold normal of section 3 of the paper at this node: the mean `side_normals` of the feature
  /// points merged into it, `side_normals[0]` on the side of \f$ -(normal \times tangent) \f$,
  /// `side_normals[1]` on the side of \f$ normal \times tangent \f$ (unit vectors; `normal` where the
  /// feature points carried none)
  std::array<Vector_3, 2> side_normals = {{Vector_3(0, 0, 0), Vector_3(0, 0, 0)}};
  /// \f$ |k_{max}| \f$ at this node (inverse unit of the coordinates): the mean of `abs(Feature_point::k_max)`
  /// over the feature points merged into it (0 for feature points made without it)
  FT strength = FT(0);
  /// the angle between `side_normals[0]` and `side_normals[1]`, in radians: small on a gentle crest, about
  /// the angle between the two faces' normals (\f$ \pi/2 \f$ on the edge of a box) at a sharp edge
  FT sharpness = FT(0);
  /// the mean `Feature_point::width` of the feature points merged into it (unit of the coordinates)
  FT width = FT(0);
  /// the mean `Feature_point::contrast` of the feature points merged into it (no unit, in [0, 1])
  FT contrast = FT(0);
};

/*!
  \ingroup PkgRidgeValley3Algorithms
  A ridge or valley polyline, as written by `CGAL::extract_ridge_valley_lines()`.
  Lines that meet at a junction share the junction as an end node: their end nodes there have the
  same position and the same junction index.
*/
template <typename GeomTraits>
struct Feature_line
{
  /// value of `start_junction` and `end_junction` for a free end
  static constexpr std::size_t no_junction = (std::numeric_limits<std::size_t>::max)();
  typedef typename GeomTraits::FT FT;

  Feature_type type = Feature_type::RIDGE;           ///< ridge or valley (a line never mixes them)
  std::vector<Feature_line_node<GeomTraits> > nodes;  ///< at least two nodes, in order along the line
  std::size_t start_junction = no_junction;          ///< junction at `nodes.front()`, or `no_junction`
  std::size_t end_junction = no_junction;            ///< junction at `nodes.back()`, or `no_junction`
  bool is_closed = false;  ///< `true` for a loop: the last node connects back to the first (not repeated)
  /// \name Measures
  /// Integrals along the polyline by the trapezoid rule on the nodes' values, over its segments (and, for a
  /// closed line, the segment from the last node back to the first), in the unit \f$ L \f$ of the
  /// coordinates. They rank the lines: a long, strongly bent crest has a large `strength`, a sharp
  /// edge a large `sharpness`, a gentle crest over a rounded shape small values of both.
  /// @{
  FT length = FT(0);     ///< the length of the polyline (\f$ L \f$), `nodes.back().arc_length` plus the closing segment of a loop
  FT strength = FT(0);   ///< \f$ \int |k_{max}| \, ds \f$ of the nodes' `strength` (no unit: an inverse length times a length); `strength / length` is the mean \f$ |k_{max}| \f$
  /// \f$ \int \theta \, ds \f$ of the nodes' `sharpness` \f$ \theta \f$, the angle between the two side normals
  /// (radians times \f$ L \f$); `sharpness / length` is the mean angle between the surfaces on either side.
  /// It measures the contrast across the line with what the detection already has, the twofold normal:
  /// the turn of the normal across the line within the side neighbourhoods (a few \f$ \rho \f$), the whole
  /// dihedral angle at a sharp edge, about \f$ |k_{max}| \f$ times the neighbourhood's width on a gentle crest.
  FT sharpness = FT(0);
  FT width = FT(0);      ///< mean of the nodes' `width` along the line, \f$ \frac{1}{length} \int w \, ds \f$ (\f$ L \f$; 0 for a line of length 0)
  /// mean of the nodes' `contrast` along the line, \f$ \frac{1}{length} \int c \, ds \f$ (no unit, in [0, 1];
  /// 0 for a line of length 0): how much the line's curvature stands out from the surface beside it
  FT contrast = FT(0);
  /// @}
};

/// \ingroup PkgRidgeValley3Algorithms
/// Outcome of `CGAL::enhance_features()` on valid input (invalid input throws `std::invalid_argument`).
enum class Enhancement_status
{
  SUCCESS,             ///< the points of the enhance regions were moved and their normals set
  NOTHING_TO_ENHANCE,  ///< no feature line, or no point within the enhance region of any line: nothing changed
  SOLVER_FAILED,       ///< the sparse solver failed or gave a non-finite solution: nothing changed
  CANCELLED            ///< the callback asked to stop: nothing changed
};

/// \ingroup PkgRidgeValley3Algorithms
/// What `CGAL::enhance_features()` did.
template <typename GeomTraits>
struct Enhancement_result
{
  typedef typename GeomTraits::FT FT;
  Enhancement_status status = Enhancement_status::NOTHING_TO_ENHANCE;  ///< outcome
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

/// +1 for a ridge, -1 for a valley (the sign of the mean curvature with outward normals), as the
/// internal types and the `"feature_type"` property store a type
inline int sign_of(Feature_type type) { return type == Feature_type::RIDGE ? 1 : -1; }

/// the type of a sign: ridge for a positive one
inline Feature_type feature_type_of(int sign) { return sign > 0 ? Feature_type::RIDGE : Feature_type::VALLEY; }
/// the traits class of a range of feature lines
template <typename T> struct Feature_line_traits;
template <typename GT> struct Feature_line_traits<Feature_line<GT> > { typedef GT Geom_traits; };

} // namespace internal
/// \endcond

} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_FEATURE_TYPES_H
