// Tests of CGAL::extract_ridge_valley_lines() against analytic ground truth:
//  (1) synthetic feature points: a Y junction with a spur and an isolated pair, next to a valley
//      line; ridges and valleys are never joined, spurs and isolated points disappear; kernels,
//      input order, bad input;
//  (2) the paper's sine surface (Fig. 5): detection + extraction give one ridge and one valley line,
//      on the true lines, covering them, with correct tangents, normals and arc lengths;
//  (3) a box with slightly rounded edges: 12 lines meeting three by three at 8 junctions, each on
//      its true edge, the junctions at the true corners; on jittered grids, and sampled at random by
//      area with fillets 6.5 rho and 14.5 rho wide (the same object at 2 10^4 and 10^5 points);
//  (4) segment_by_feature_lines() on the lines of the random rounded box: its 6 faces, each fillet
//      split at its crest line, against the analytic labelling (the face of the largest normal component);
//      a hand-made crease that fades out inside a plane does not split it, a pronounced one does;
//  (5) the lines' measures (length, strength, sharpness, width): on hand-made feature points with known
//      values (a straight line and a loop, three kernels), on the sine surface against its curvature and
//      normals, on the rounded boxes against the fillet's curvature 1/R and the faces' right angle;
//  (6) the significance rule: its thresholds on hand-made lines (three kernels), the kept lines joined
//      again where dropped ones cut them (hand-made, three kernels), and on a rounded roof
//      crossed by gentle waves, where it keeps the roof's crest only; the sine's two lines are kept.
// Ground truth comes from the surface equations only, never from the package.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/segment_by_feature_lines.h>
#include <CGAL/Point_set_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <random>
#include <set>
#include <vector>

#include "test_utils.h"  // CHECK: a check that survives Release builds
#include <rv3_samples/random_rounded_box.h>
#include <rv3_samples/rand_index.h>

namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
typedef CGAL::Simple_cartesian<double> Sc;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef Sc::Point_3 Point;
typedef Sc::Vector_3 Vector;
typedef std::pair<Point, Vector> PN;


const double PI = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------------
// Ground truth helpers

// A straight segment a + t u, t in [0, len] (|u| = 1).
struct Segment_truth
{
  Point a;
  Vector u;
  double len;
  double distance(const Point& q) const
  {
    const double t = (std::max)(0., (std::min)(len, (q - a) * u));
    return std::sqrt(CGAL::squared_distance(q, a + t * u));
  }
  Point at(double t) const { return a + t * u; }
};

Vector unit(const Vector& v) { return v / std::sqrt(v.squared_length()); }

// rho as the package defines it (test_utils.h)
double spacing_of(const std::vector<PN>& pts)
{
  std::vector<Point> p;
  for (const PN& x : pts) p.push_back(x.first);
  return test::reference_spacing(p);
}

std::vector<RV::Feature_point<Sc> > detect(const std::vector<PN>& pts, bool with_normals = true)
{
  std::vector<RV::Feature_point<Sc> > f;
  if (with_normals)
    CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
      pts, std::back_inserter(f),
      RV_np::point_map(CGAL::First_of_pair_property_map<PN>()).normal_map(CGAL::Second_of_pair_property_map<PN>()));
  else  // the package estimates them
    CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
      pts, std::back_inserter(f), RV_np::point_map(CGAL::First_of_pair_property_map<PN>()));
  return f;
}

// unit tangents and normals, orthogonal; arc length = cumulative polyline length, increasing
template <typename K>
bool basic_invariants(const RV::Feature_line<K>& l)
{
  CHECK(l.nodes.size() >= 2);
  double s = 0.;
  for (std::size_t i = 0; i < l.nodes.size(); ++i) {
    const auto& nd = l.nodes[i];
    const double lt = CGAL::to_double(nd.tangent.squared_length()), ln = CGAL::to_double(nd.normal.squared_length());
    CHECK(std::abs(lt - 1.) < 1e-9 && std::abs(ln - 1.) < 1e-9);
    CHECK(std::abs(CGAL::to_double(nd.tangent * nd.normal)) < 1e-9);
    if (i > 0) s += std::sqrt(CGAL::to_double(CGAL::squared_distance(l.nodes[i - 1].position, nd.position)));
    CHECK(std::abs(CGAL::to_double(nd.arc_length) - s) <= 1e-9 * (1. + s));
    if (i > 0) CHECK(nd.arc_length > l.nodes[i - 1].arc_length);
  }
  return true;
}

// the measures are what Feature_line documents: node sharpness = angle between the side normals;
// length, the integrals of the node values (trapezoid rule) and the mean width, recomputed here
// over the segments and the closing segment of a loop, agree to rounding
template <typename K>
bool measures_consistent(const RV::Feature_line<K>& l)
{
  const auto d = [](const auto& x) { return CGAL::to_double(x); };
  const std::size_t n = l.nodes.size();
  double length = 0., strength = 0., sharpness = 0., width = 0.;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = l.nodes[i];
    const auto &s0 = a.side_normals[0], &s1 = a.side_normals[1];
    const double c = d(s0 * s1) / std::sqrt(d(s0.squared_length()) * d(s1.squared_length()));
    CHECK(std::abs(d(a.sharpness) - std::acos((std::max)(-1., (std::min)(1., c)))) < 1e-9);
    if (i + 1 == n && !l.is_closed) break;
    const auto& b = l.nodes[(i + 1) % n];
    const double ds = std::sqrt(d(CGAL::squared_distance(a.position, b.position)));
    length += ds;
    strength += 0.5 * ds * (d(a.strength) + d(b.strength));
    sharpness += 0.5 * ds * (d(a.sharpness) + d(b.sharpness));
    width += 0.5 * ds * (d(a.width) + d(b.width));
  }
  CHECK(std::abs(d(l.length) - length) <= 1e-9 * length);
  CHECK(std::abs(d(l.strength) - strength) <= 1e-9 * (1. + strength));
  CHECK(std::abs(d(l.sharpness) - sharpness) <= 1e-9 * (1. + sharpness));
  CHECK(std::abs(d(l.width) - width / length) <= 1e-9 * (1. + width / length));
  return true;
}

// ------------------------------------------------------------------------------------------------
// (1) Synthetic feature points: junction, spur, isolated points, ridge next to valley

template <typename K>
RV::Feature_point<K> make_feature(const Point& p, const Vector& t, RV::Feature_type type)
{
  typedef typename K::Point_3 KP;
  typedef typename K::Vector_3 KV;
  RV::Feature_point<K> f;
  f.position = KP(p.x(), p.y(), p.z());
  f.tangent = KV(t.x(), t.y(), t.z());
  f.normal = KV(0., 0., 1.);
  f.type = type;
  f.side_normals[0] = f.side_normals[1] = f.normal;
  return f;
}

template <typename K>
std::vector<RV::Feature_point<K> > synthetic(double rho, unsigned int seed, std::vector<Segment_truth>& branches,
                                             Segment_truth& valley)
{
  CGAL::Random rnd(seed);
  std::vector<RV::Feature_point<K> > f;
  // three ridge branches of length 30 rho from the origin, at 0, 120 and 230 degrees, two feature
  // points per rho/2 step with lateral noise 0.1 rho (denser than a detection)
  const double angles[3] = {0., 2. * PI / 3., 230. * PI / 180.};
  branches.clear();
  for (double a : angles) {
    const Vector d(std::cos(a), std::sin(a), 0.), side(-std::sin(a), std::cos(a), 0.);
    branches.push_back(Segment_truth{Point(0., 0., 0.), d, 30. * rho});
    for (double t = 0.5 * rho; t <= 30. * rho; t += 0.5 * rho)
      for (int k = 0; k < 2; ++k)
        f.push_back(make_feature<K>(Point(0., 0., 0.) + t * d + rnd.get_double(-0.1, 0.1) * rho * side, d,
                                    RV::Feature_type::RIDGE));
  }
  // a spur of 2.5 rho leaving branch 0 at 15 rho, at right angle
  for (double t = 0.5 * rho; t <= 2.5 * rho; t += 0.5 * rho)
    f.push_back(make_feature<K>(Point(15. * rho, t, 0.), Vector(0., 1., 0.), RV::Feature_type::RIDGE));
  // an isolated pair far away
  f.push_back(make_feature<K>(Point(100. * rho, 100. * rho, 0.), Vector(1., 0., 0.), RV::Feature_type::RIDGE));
  f.push_back(make_feature<K>(Point(100.5 * rho, 100. * rho, 0.), Vector(1., 0., 0.), RV::Feature_type::RIDGE));
  // a valley line parallel to branch 0 at 1.5 rho (closer than the link length)
  valley = Segment_truth{Point(5. * rho, -1.5 * rho, 0.), Vector(1., 0., 0.), 20. * rho};
  for (double t = 0.; t <= 20. * rho; t += 0.5 * rho)
    f.push_back(make_feature<K>(valley.at(t), Vector(1., 0., 0.), RV::Feature_type::VALLEY));
  return f;
}

bool test_synthetic()
{
  const double rho = 0.01;
  std::vector<Segment_truth> branches;
  Segment_truth valley;
  const std::vector<RV::Feature_point<Sc> > f = synthetic<Sc>(rho, 7, branches, valley);
  std::vector<RV::Feature_line<Sc> > lines;
  CGAL::extract_ridge_valley_lines(f, std::back_inserter(lines), RV_np::average_spacing(rho));
  int ridges = 0, valleys = 0;
  std::map<std::size_t, int> degree;
  for (const auto& line : lines) {
    CHECK(basic_invariants(line));
    if (line.type == RV::Feature_type::VALLEY) {
      ++valleys;
      for (const auto& nd : line.nodes) CHECK(valley.distance(nd.position) < 0.5 * rho);  // never pulled to the ridge
      CHECK(line.start_junction == RV::Feature_line<Sc>::no_junction &&
            line.end_junction == RV::Feature_line<Sc>::no_junction);
      continue;
    }
    ++ridges;
    // each ridge line follows one branch (nodes within 0.5 rho: the lateral noise is 0.1 rho)
    for (const auto& nd : line.nodes) {
      double d = std::numeric_limits<double>::infinity();
      for (const Segment_truth& b : branches) d = (std::min)(d, b.distance(nd.position));
      CHECK(d < 0.5 * rho);
    }
    if (line.start_junction != RV::Feature_line<Sc>::no_junction) ++degree[line.start_junction];
    if (line.end_junction != RV::Feature_line<Sc>::no_junction) ++degree[line.end_junction];
  }
  std::cout << "  synthetic: " << f.size() << " feature points -> " << ridges << " ridge lines, " << valleys
            << " valley line(s), " << degree.size() << " junction(s)" << std::endl;
  // the spur is pruned (else 4 or 5 ridge lines), the isolated pair dropped, the valley kept apart
  CHECK(ridges == 3 && valleys == 1);
  CHECK(degree.size() == 1 && degree.begin()->second == 3);

  // the same input through Epick and Epeck gives the same lines
  {
    std::vector<Segment_truth> b2;
    Segment_truth v2;
    const std::vector<RV::Feature_point<Epeck> > fe = synthetic<Epeck>(rho, 7, b2, v2);
    std::vector<RV::Feature_line<Epeck> > le;
    CGAL::extract_ridge_valley_lines(fe, std::back_inserter(le), RV_np::average_spacing(rho));
    CHECK(le.size() == lines.size());
    for (std::size_t k = 0; k < le.size(); ++k) {
      CHECK(le[k].nodes.size() == lines[k].nodes.size() && le[k].type == lines[k].type);
      for (std::size_t i = 0; i < le[k].nodes.size(); ++i)
        CHECK(CGAL::to_double(le[k].nodes[i].position.x()) == lines[k].nodes[i].position.x() &&
              CGAL::to_double(le[k].nodes[i].position.y()) == lines[k].nodes[i].position.y());
    }
    const std::vector<RV::Feature_point<Epick> > fi = synthetic<Epick>(rho, 7, b2, v2);
    std::vector<RV::Feature_line<Epick> > li;
    CGAL::extract_ridge_valley_lines(fi, std::back_inserter(li), RV_np::average_spacing(rho));
    CHECK(li.size() == lines.size());
    std::cout << "  Epick, Epeck: identical lines: OK" << std::endl;
  }

  // reversed input order: the same topology
  {
    std::vector<RV::Feature_point<Sc> > rev(f.rbegin(), f.rend());
    std::vector<RV::Feature_line<Sc> > l3;
    CGAL::extract_ridge_valley_lines(rev, std::back_inserter(l3), RV_np::average_spacing(rho));
    int r3 = 0, v3 = 0;
    for (const auto& line : l3) (line.type == RV::Feature_type::RIDGE ? r3 : v3)++;
    CHECK(r3 == 3 && v3 == 1);
  }

  // bad and degenerate input
  {
    std::vector<RV::Feature_point<Sc> > none;
    std::vector<RV::Feature_line<Sc> > out;
    CGAL::extract_ridge_valley_lines(none, std::back_inserter(out));
    CHECK(out.empty());
    std::vector<RV::Feature_point<Sc> > one(1, f.front());
    CGAL::extract_ridge_valley_lines(one, std::back_inserter(out), RV_np::average_spacing(rho));
    CHECK(out.empty());
    std::vector<RV::Feature_point<Sc> > same(10, f.front());  // all at one place
    CGAL::extract_ridge_valley_lines(same, std::back_inserter(out));
    CHECK(out.empty());
    bool thrown = false;
    try { CGAL::extract_ridge_valley_lines(f, std::back_inserter(out), RV_np::maximum_link_length(-1.)); }
    catch (const std::invalid_argument&) { thrown = true; }
    CHECK(thrown);
    // a NaN or infinite feature position: std::invalid_argument, nothing written
    for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
      std::vector<RV::Feature_point<Sc> > g = f;
      g[g.size() / 2].position = Sc::Point_3(bad, 0., 0.);
      std::vector<RV::Feature_line<Sc> > none_written;
      thrown = false;
      try { CGAL::extract_ridge_valley_lines(g, std::back_inserter(none_written)); }
      catch (const std::invalid_argument&) { thrown = true; }
      CHECK(thrown && none_written.empty());
    }
    std::cout << "  degenerate and bad input: OK" << std::endl;
  }
  return true;
}

// ------------------------------------------------------------------------------------------------
// (5) Measures of hand-made lines, whose values are known exactly

// a feature point with normal z, tangent t, the given |k_max| and width, and side normals tilted by
// +-half_angle about t (so `half_angle` is half the angle between them)
template <typename K>
RV::Feature_point<K> measured_feature(const Point& p, const Vector& t, double k_max, double width, double half_angle)
{
  typedef typename K::Vector_3 KV;
  RV::Feature_point<K> f = make_feature<K>(p, t, RV::Feature_type::RIDGE);
  f.k_max = k_max;
  f.width = width;
  const Vector across = CGAL::cross_product(Vector(0., 0., 1.), t);
  const Vector v0 = std::cos(half_angle) * Vector(0., 0., 1.) - std::sin(half_angle) * across;
  const Vector v1 = std::cos(half_angle) * Vector(0., 0., 1.) + std::sin(half_angle) * across;
  f.side_normals[0] = KV(v0.x(), v0.y(), v0.z());
  f.side_normals[1] = KV(v1.x(), v1.y(), v1.z());
  return f;
}

/*
  A straight ridge, feature points every rho/2 from 0 to 30 rho, |k_max| = 4 / rho (signed -4 / rho: the
  magnitude counts), width 0.3 rho, side normals 90 degrees apart: length 30 rho less what the merge takes
  at the ends (nodes are means of points within rho/2: at most rho/4 at each end), strength 4 length / rho,
  sharpness (pi/2) length and width 0.3 rho, to rounding (every node holds the same values).
  A loop of radius R = 20 rho, points every rho/4 of arc at angle phi, |k_max| = (1 + cos phi) / rho, width
  rho (2 + sin phi) / 10, side normals 60 degrees apart: closed, length 2 pi R', strength 2 pi R' / rho,
  sharpness (pi/3) 2 pi R', width rho / 5, where R' = R (1 - 3 rho^2 / (4 R^2)): the three refinement
  passes each project a point onto the principal line of its neighbours (Gaussian weight of width rho,
  variance rho^2 / 2 along the arc), whose centroid lies rho^2 / (4 R) inside the circle. Tolerance 5e-4
  relative: the truncation of the weight at 2 rho (6e-5), the inscribed polygon of nodes about rho/2
  apart (2e-6), the merge of points rho/4 apart (1e-4 rho inward) and Taubin smoothing (the circle is
  its lowest mode) stay below it; the closing segment, rho/2 = 4e-3 of the length, would show if it were
  left out.
*/
template <typename K>
bool test_synthetic_measures(const std::string& kernel)
{
  const double rho = 0.01;
  std::vector<RV::Feature_point<K> > straight;
  for (double t = 0.; t <= 30. * rho + 1e-12; t += 0.5 * rho)
    straight.push_back(measured_feature<K>(Point(t, 0., 0.), Vector(1., 0., 0.), -4. / rho, 0.3 * rho, PI / 4.));
  std::vector<RV::Feature_line<K> > lines;
  CGAL::extract_ridge_valley_lines(straight, std::back_inserter(lines), RV_np::average_spacing(rho));
  CHECK(lines.size() == 1);
  const RV::Feature_line<K>& l = lines.front();
  CHECK(measures_consistent(l));
  const double length = CGAL::to_double(l.length);
  CHECK(!l.is_closed && std::abs(length - 30. * rho) <= 0.5 * rho + 1e-12);
  CHECK(std::abs(CGAL::to_double(l.strength) - 4. * length / rho) <= 1e-9 * length / rho);
  CHECK(std::abs(CGAL::to_double(l.sharpness) - PI / 2. * length) <= 1e-9 * length);
  CHECK(std::abs(CGAL::to_double(l.width) - 0.3 * rho) <= 1e-9 * rho);

  const double R = 20. * rho;
  std::vector<RV::Feature_point<K> > loop;
  const int count = int(std::lround(2. * PI * R / (0.25 * rho)));
  for (int k = 0; k < count; ++k) {
    const double phi = 2. * PI * k / count;
    loop.push_back(measured_feature<K>(Point(R * std::cos(phi), R * std::sin(phi), 0.), Vector(-std::sin(phi), std::cos(phi), 0.),
                                       (1. + std::cos(phi)) / rho, 0.1 * rho * (2. + std::sin(phi)), PI / 6.));
  }
  std::vector<RV::Feature_line<K> > loops;
  CGAL::extract_ridge_valley_lines(loop, std::back_inserter(loops), RV_np::average_spacing(rho));
  CHECK(loops.size() == 1 && loops.front().is_closed);
  const RV::Feature_line<K>& c = loops.front();
  CHECK(measures_consistent(c));
  const double perimeter = 2. * PI * R * (1. - 0.75 * rho * rho / (R * R));
  std::cout << "  " << kernel << " measures: straight line length " << length / rho << " rho (true 30, less the merged ends), loop length "
            << CGAL::to_double(c.length) / perimeter << " x 2 pi R', strength " << CGAL::to_double(c.strength) * rho / perimeter
            << " x 2 pi R' / rho, sharpness " << CGAL::to_double(c.sharpness) / (PI / 3. * perimeter)
            << " x (pi/3) 2 pi R', width " << CGAL::to_double(c.width) / (0.2 * rho) << " x rho/5" << std::endl;
  CHECK(std::abs(CGAL::to_double(c.length) / perimeter - 1.) < 5e-4);
  CHECK(std::abs(CGAL::to_double(c.strength) * rho / perimeter - 1.) < 5e-4);
  CHECK(std::abs(CGAL::to_double(c.sharpness) / (PI / 3. * perimeter) - 1.) < 5e-4);
  CHECK(std::abs(CGAL::to_double(c.width) / (0.2 * rho) - 1.) < 5e-4);
  return true;
}

/*
  (6) The significance rule on hand-made lines, whose crease angles, contrasts and lengths are set:
  lines of length 1, 1, 1 and 7 with crease angles 10, 20, 30 and 80 degrees and contrasts 0.2, 0.9,
  0.4 and 0.8. The length-weighted 90th percentile is the value of the 7-long line (the cumulated
  length reaches 9 of 10 there), so the automatic thresholds are 40 degrees and 0.4; kept: the
  80-degree line only (the 30-degree one fails the angle, the 20-degree one both). Given thresholds
  15 degrees and 0.5: the 20- and 80-degree lines. A line without side normals passes the angle test,
  one of contrast 0 the contrast test. Out-of-range thresholds throw.
*/
template <typename K>
RV::Feature_line<K> line_with(double angle_degrees, double contrast, double length, bool side_normals = true)
{
  typedef typename K::Vector_3 KV;
  RV::Feature_line<K> line;
  const double h = 0.5 * angle_degrees * PI / 180.;
  for (int k = 0; k < 3; ++k) {
    RV::Feature_line_node<K> node;
    node.position = typename K::Point_3(k, 0, 0);
    if (side_normals) {
      node.side_normals[0] = KV(0., -std::sin(h), std::cos(h));
      node.side_normals[1] = KV(0., std::sin(h), std::cos(h));
    }
    line.nodes.push_back(node);
  }
  line.length = length;
  line.contrast = contrast;
  return line;
}

template <typename K>
bool test_significance_rule()
{
  std::vector<RV::Feature_line<K> > lines = {line_with<K>(10., 0.2, 1.), line_with<K>(20., 0.9, 1.),
                                             line_with<K>(30., 0.4, 1.), line_with<K>(80., 0.8, 7.)};
  const RV::Line_significance_thresholds automatic = RV::line_significance_thresholds(lines);
  CHECK(std::abs(automatic.crease_angle - 40.) < 1e-9 && std::abs(automatic.contrast - 0.4) < 1e-9);
  CHECK(std::abs(RV::crease_angle(lines[3]) - 80.) < 1e-9);
  std::vector<bool> kept;
  for (const auto& l : lines) kept.push_back(RV::is_significant_line(l, automatic));
  CHECK((kept == std::vector<bool>{false, false, false, true}));
  const RV::Line_significance_thresholds given =
    RV::line_significance_thresholds(lines, RV_np::minimum_line_crease_angle(15.).minimum_line_contrast(0.5));
  CHECK(given.crease_angle == 15. && given.contrast == 0.5);
  kept.clear();
  for (const auto& l : lines) kept.push_back(RV::is_significant_line(l, given));
  CHECK((kept == std::vector<bool>{false, true, false, true}));
  // one threshold automatic, the other given
  const RV::Line_significance_thresholds mixed =
    RV::line_significance_thresholds(lines, RV_np::minimum_line_crease_angle(0.));
  CHECK(mixed.crease_angle == 0. && std::abs(mixed.contrast - 0.4) < 1e-9);
  // unknown values pass their test
  CHECK(RV::crease_angle(line_with<K>(5., 0.9, 1., false)) < 0.);
  CHECK(RV::is_significant_line(line_with<K>(5., 0.9, 1., false), given));
  CHECK(RV::is_significant_line(line_with<K>(20., 0., 1.), given));
  CHECK(!RV::is_significant_line(line_with<K>(10., 0., 1.), given));
  // bad thresholds
  bool threw = false;
  try { RV::line_significance_thresholds(lines, RV_np::minimum_line_crease_angle(181.)); } catch (const std::invalid_argument&) { threw = true; }
  CHECK(threw);
  threw = false;
  try { RV::line_significance_thresholds(lines, RV_np::minimum_line_contrast(-0.5)); } catch (const std::invalid_argument&) { threw = true; }
  CHECK(threw);
  threw = false;
  std::vector<RV::Feature_point<K> > none;
  std::vector<RV::Feature_line<K> > out;
  try { CGAL::extract_ridge_valley_lines(none, std::back_inserter(out), RV_np::minimum_line_contrast(1.5)); } catch (const std::invalid_argument&) { threw = true; }
  CHECK(threw);
  return true;
}

/*
  (6) The kept lines joined again where dropped ones cut them (select_significant_lines()), on
  hand-made lines in the plane z = 0 (normal +z) with crease angles 80 degrees (kept) or 10 (dropped;
  threshold 40): a straight edge from x = 0 to 30 in three pieces, the middle one running backwards,
  met at x = 10 and x = 20 by weak lines, comes out as one line of length 30, free at both ends, its
  tangents along +x and its side normals in one frame; an L of two kept lines turning by 90 degrees at
  a junction that a weak line shares stays two lines there (a corner); a kept line whose junction
  holds only a weak line keeps that junction; a circle in two halves, met by weak lines at both
  junctions, comes out closed with each node once; two collinear lines 4 node spacings apart become
  one, two lines whose gap runs 63 degrees off their direction do not.
*/
template <typename K>
RV::Feature_line<K> hand_line(const std::vector<std::array<double, 3> >& p, double angle_degrees,
                              std::size_t start_junction, std::size_t end_junction)
{
  typedef typename K::Vector_3 KV;
  RV::Feature_line<K> line;
  const double h = 0.5 * angle_degrees * PI / 180.;
  double s = 0.;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::array<double, 3>& a = p[i == 0 ? 0 : i - 1];
    const std::array<double, 3>& b = p[i + 1 == p.size() ? i : i + 1];
    const double dx = b[0] - a[0], dy = b[1] - a[1], l = std::sqrt(dx * dx + dy * dy);
    const double tx = dx / l, ty = dy / l;  // n x t = (-ty, tx, 0) for n = +z
    if (i > 0) s += std::hypot(p[i][0] - p[i - 1][0], p[i][1] - p[i - 1][1]);
    RV::Feature_line_node<K> node;
    node.position = typename K::Point_3(p[i][0], p[i][1], p[i][2]);
    node.tangent = KV(tx, ty, 0.);
    node.normal = KV(0., 0., 1.);
    node.arc_length = s;
    node.side_normals[0] = KV(std::sin(h) * ty, -std::sin(h) * tx, std::cos(h));
    node.side_normals[1] = KV(-std::sin(h) * ty, std::sin(h) * tx, std::cos(h));
    node.sharpness = 2. * h;
    line.nodes.push_back(node);
  }
  line.length = s;
  line.start_junction = start_junction;
  line.end_junction = end_junction;
  return line;
}

inline std::vector<std::array<double, 3> > segment_points(double x0, double y0, double x1, double y1, int steps)
{
  std::vector<std::array<double, 3> > p;
  for (int i = 0; i <= steps; ++i) p.push_back({{x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps, 0.}});
  return p;
}

template <typename K>
bool test_kept_line_joining()
{
  typedef RV::Feature_line<K> Line;
  const std::size_t free_end = Line::no_junction;
  std::vector<std::array<double, 3> > upper, lower;  // the circle of radius 5 around (50, 0) in halves
  for (int i = 0; i <= 16; ++i) {
    const double a = PI * i / 16.;
    upper.push_back({{50. + 5. * std::cos(a), 5. * std::sin(a), 0.}});
    lower.push_back({{50. + 5. * std::cos(PI + a), 5. * std::sin(PI + a), 0.}});
  }
  const std::vector<Line> lines = {
    hand_line<K>(segment_points(0, 0, 10, 0, 10), 80., free_end, 0),       // the edge, first piece
    hand_line<K>(segment_points(20, 0, 10, 0, 10), 80., 1, 0),             // its middle piece, backwards
    hand_line<K>(segment_points(20, 0, 30, 0, 10), 80., 1, free_end),      // its last piece
    hand_line<K>(segment_points(10, 0, 10, 5, 5), 10., 0, free_end),       // weak lines meeting it
    hand_line<K>(segment_points(20, 0, 20, -5, 5), 10., 1, free_end),
    hand_line<K>(segment_points(0, 10, 10, 10, 10), 80., free_end, 2),     // the L: a corner at (10, 10)
    hand_line<K>(segment_points(10, 10, 10, 20, 10), 80., 2, free_end),
    hand_line<K>(segment_points(10, 10, 15, 10, 5), 10., 2, free_end),     // a weak line there too
    hand_line<K>(segment_points(0, 30, 10, 30, 10), 80., free_end, 3),     // kept, alone at junction 3
    hand_line<K>(segment_points(10, 30, 10, 35, 5), 10., 3, free_end),
    hand_line<K>(upper, 80., 5, 4),                                        // the circle, from (55, 0)
    hand_line<K>(lower, 80., 4, 5),                                        // and from (45, 0)
    hand_line<K>(segment_points(45, 0, 40, 0, 5), 10., 4, free_end),
    hand_line<K>(segment_points(55, 0, 60, 0, 5), 10., 5, free_end),
    hand_line<K>(segment_points(0, 50, 10, 50, 10), 80., free_end, free_end),  // a gap of 4 between them
    hand_line<K>(segment_points(24, 50, 14, 50, 10), 80., free_end, free_end),
    hand_line<K>(segment_points(0, 60, 10, 60, 10), 80., free_end, free_end),  // not facing: 63 degrees off
    hand_line<K>(segment_points(13, 66, 23, 66, 10), 80., free_end, free_end)};
  RV::Line_significance_thresholds t;
  t.crease_angle = 40.;
  t.contrast = 0.;
  std::vector<Line> kept, dropped;
  RV::select_significant_lines(lines, t, std::back_inserter(kept), std::back_inserter(dropped));
  CHECK(dropped.size() == 6 && kept.size() == 8);
  if (kept.size() != 8) return false;
  // the edge: one line, x from 0 to 30, each node once, tangents +x, sides in the first piece's frame
  const Line& edge = kept[0];
  CHECK(edge.nodes.size() == 31 && !edge.is_closed && edge.start_junction == free_end && edge.end_junction == free_end);
  CHECK(std::abs(CGAL::to_double(edge.length) - 30.) < 1e-9);
  CHECK(std::abs(CGAL::to_double(edge.nodes.back().arc_length) - 30.) < 1e-9);
  const double h = 40. * PI / 180.;
  for (std::size_t i = 0; i < edge.nodes.size(); ++i) {
    const auto& nd = edge.nodes[i];
    CHECK(std::abs(CGAL::to_double(nd.position.x()) - double(i)) < 1e-12);
    CHECK(std::abs(CGAL::to_double(nd.tangent.x()) - 1.) < 1e-12);
    CHECK(std::abs(CGAL::to_double(nd.side_normals[0].y()) + std::sin(h)) < 1e-12);  // the -y side, -(n x t)
    CHECK(std::abs(CGAL::to_double(nd.side_normals[1].y()) - std::sin(h)) < 1e-12);
  }
  CHECK(std::abs(RV::crease_angle(edge) - 80.) < 1e-9);
  // the corner stays: two lines ending at junction 2
  CHECK(kept[1].end_junction == 2 && kept[2].start_junction == 2);
  CHECK(kept[1].nodes.size() == 11 && kept[2].nodes.size() == 11);
  // alone at its junction: keeps the junction's index
  CHECK(kept[3].nodes.size() == 11 && kept[3].start_junction == free_end && kept[3].end_junction == 3);
  // the circle: closed, 32 nodes (17 + 17, the two shared ones once), perimeter of the 32-gon
  const Line& circle = kept[4];
  CHECK(circle.is_closed && circle.nodes.size() == 32 && circle.start_junction == free_end);
  CHECK(std::abs(CGAL::to_double(circle.length) - 32. * 2. * 5. * std::sin(PI / 32.)) < 1e-9);
  // the gap bridged: one line of 22 nodes from x = 0 to 24, tangents +x; the pair off the cone stays apart
  const Line& bridged = kept[5];
  CHECK(bridged.nodes.size() == 22 && std::abs(CGAL::to_double(bridged.length) - 24.) < 1e-9);
  for (const auto& nd : bridged.nodes) CHECK(std::abs(CGAL::to_double(nd.tangent.x()) - 1.) < 1e-12);
  CHECK(kept[6].nodes.size() == 11 && kept[7].nodes.size() == 11);
  // without a dropped line the lines are written as they are
  RV::Line_significance_thresholds none;
  kept.clear();
  RV::select_significant_lines(lines, none, std::back_inserter(kept), CGAL::Emptyset_iterator());
  CHECK(kept.size() == lines.size() && kept[1].nodes.front().position == lines[1].nodes.front().position);
  return true;
}

/*
  (6) The significance rule on detected lines: a rounded roof z = -s sqrt(x^2 + R^2) (slope s = 1, so
  its faces meet at 90 degrees; fillet radius R about 1.4 rho) with gentle waves a cos(2 pi y / L) across
  it (L = 40 rho, a = 1.5 rho: |k| = a (2 pi / L)^2 = 0.037 / rho on the wave crests, against 1 / (2 R) on
  the roof's crest), sampled at random, uniformly in (x, y), exact normals. Without the rule the lines
  include the waves' crests and troughs, gentle lines across the faces; the rule (automatic thresholds)
  keeps the roof's crest (x = 0) and drops every line farther than 3 rho from it. The bounds: every kept
  node within 1.5 rho of the crest (the detection's feature points lie within rho of it, plus the
  wave's lift of the crest, 0.1 rho over a 3-rho fit), the kept lines covering 90 % of the crest
  within rho, away from the domain's borders (3 rho, where the detection's fits are cut), and one of
  them alone covering as much: the crest is one line, not the pieces that the dropped wave lines cut.
*/
bool test_significance_on_roof()
{
  const double rho_even = 0.01, half = 40. * rho_even, s = 1., R = 1.4 * rho_even, L = 40. * rho_even, a = 1.5 * rho_even;
  CGAL::Random rnd(7);
  std::vector<PN> pts;
  const std::size_t n = std::size_t(std::lround(4. * half * half / (rho_even * rho_even)));
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rnd.get_double(-half, half), y = rnd.get_double(-half, half);
    const double q = std::sqrt(x * x + R * R), w = 2. * PI / L;
    const double z = -s * q + a * std::cos(w * y);
    const double zx = -s * x / q, zy = -a * w * std::sin(w * y);
    pts.push_back(PN(Point(x, y, z), unit(Vector(-zx, -zy, 1.))));
  }
  const double rho = spacing_of(pts);
  const std::vector<RV::Feature_point<Sc> > features = detect(pts);
  std::vector<RV::Feature_line<Sc> > all, kept;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(all));
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(kept),
                                   RV_np::minimum_line_crease_angle(RV::automatic_threshold)
                                     .minimum_line_contrast(RV::automatic_threshold));
  auto off_crest = [&](const RV::Feature_line<Sc>& l) {
    std::size_t far = 0;
    for (const auto& nd : l.nodes) far += std::abs(nd.position.x()) > 3. * rho;
    return 2 * far > l.nodes.size();
  };
  std::size_t gentle = 0, kept_off = 0;
  double worst = 0.;
  for (const auto& l : all) gentle += off_crest(l);
  for (const auto& l : kept) {
    kept_off += off_crest(l);
    for (const auto& nd : l.nodes) worst = (std::max)(worst, std::abs(nd.position.x()));
  }
  // the crest's coverage by the kept lines, and by the longest one alone: the wave lines that meet the
  // crest cut it at their junctions, and once they are dropped its pieces are joined again
  std::size_t longest = 0;
  for (std::size_t k = 0; k < kept.size(); ++k)
    if (kept[k].nodes.size() > kept[longest].nodes.size()) longest = k;
  int covered = 0, covered_by_one = 0, total = 0;
  for (double y = -half + 3. * rho; y <= half - 3. * rho; y += rho / 4.) {
    ++total;
    const Point q(0., y, -s * R + a * std::cos(2. * PI / L * y));
    bool near = false, near_longest = false;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const auto& l = kept[k];
      for (std::size_t i = 0; i + 1 < l.nodes.size(); ++i) {
        const Point& p0 = l.nodes[i].position;
        const Point& p1 = l.nodes[i + 1].position;
        if (Segment_truth{p0, unit(p1 - p0), std::sqrt(CGAL::squared_distance(p0, p1))}.distance(q) > rho) continue;
        near = true;
        near_longest = near_longest || k == longest;
      }
    }
    covered += near;
    covered_by_one += near_longest;
  }
  const RV::Line_significance_thresholds t = RV::line_significance_thresholds(all);
  std::cout << "  roof with waves: " << all.size() << " lines (" << gentle << " off the crest), " << kept.size()
            << " significant (thresholds " << t.crease_angle << " degrees, contrast " << t.contrast << "), "
            << kept_off << " of them off the crest; farthest kept node " << worst / rho << " rho; crest covered "
            << double(covered) / total << ", by its longest kept line " << double(covered_by_one) / total << std::endl;
  CHECK(gentle >= 2);  // the rule has lines to drop
  CHECK(kept_off == 0);
  CHECK(worst <= 1.5 * rho);
  CHECK(double(covered) >= 0.9 * double(total));
  CHECK(double(covered_by_one) >= 0.9 * double(total));
  return true;
}

// ------------------------------------------------------------------------------------------------
// (2) The sine surface

// z = 2 sin x (1 + y/10), sampled uniformly on the surface (columns equally spaced in arc length
// along x), step s, jitter +-0.1 s, analytic normals (as in test_detect_ridge_valley_points.cpp).
std::vector<PN> sine_surface(double s, unsigned int seed)
{
  CGAL::Random rnd(seed);
  const double amp = 2. * (1. + PI / 20.), jitter = 0.1;
  const int table = 20000;
  std::vector<double> arc(table + 1, 0.);
  for (int k = 1; k <= table; ++k) {
    const double x0 = 2. * PI * (k - 1) / table, x1 = 2. * PI * k / table;
    arc[k] = arc[k - 1] + 0.5 * (std::sqrt(1. + amp * amp * std::cos(x0) * std::cos(x0)) +
                                 std::sqrt(1. + amp * amp * std::cos(x1) * std::cos(x1))) * (x1 - x0);
  }
  auto x_of_arc = [&](double l) {
    l = (std::max)(0., (std::min)(arc[table], l));
    const std::size_t k = std::size_t(std::lower_bound(arc.begin(), arc.end(), l) - arc.begin());
    if (k == 0) return 0.;
    return 2. * PI * (double(k - 1) + (l - arc[k - 1]) / (arc[k] - arc[k - 1])) / table;
  };
  const int nx = int(std::floor(arc[table] / s + 0.5)), ny = int(std::floor(PI / s + 0.5));
  std::vector<PN> out;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const double x = x_of_arc((i + rnd.get_double(-jitter, jitter)) * arc[table] / nx);
      const double y = (std::max)(0., (std::min)(PI, (j + rnd.get_double(-jitter, jitter)) * PI / ny));
      const double a = 1. + y / 10.;
      out.push_back(PN(Point(x, y, 2. * std::sin(x) * a), unit(Vector(-2. * std::cos(x) * a, -0.2 * std::sin(x), 1.))));
    }
  return out;
}

// mean curvature of z = 2 a sin x, a = 1 + y/10 (with the upward normal)
double sine_mean_curvature(double x, double y)
{
  const double a = 1. + y / 10.;
  const double fx = 2. * a * std::cos(x), fy = 0.2 * std::sin(x), fxx = -2. * a * std::sin(x), fxy = 0.2 * std::cos(x);
  return (-2. * fx * fy * fxy + (1. + fy * fy) * fxx) / (2. * std::pow(1. + fx * fx + fy * fy, 1.5));
}

// the trapezoid rule of `value(node)` along the polyline of `line` (open)
template <typename F>
double integral_along(const RV::Feature_line<Sc>& line, const F& value)
{
  double sum = 0.;
  for (std::size_t i = 0; i + 1 < line.nodes.size(); ++i)
    sum += 0.5 * (value(line.nodes[i]) + value(line.nodes[i + 1])) *
           std::sqrt(CGAL::squared_distance(line.nodes[i].position, line.nodes[i + 1].position));
  return sum;
}

/*
  (5) The measures of the sine surface's two lines against the surface, evaluated at each node's y on
  the true crest x0 = pi/2 (valley 3 pi/2) and integrated along the polyline as the package does:
  - strength: |k_max| = 2a / sqrt(1.04) there (z_x = 0, z_y = 0.2, z_xx = -2a, z_xy = z_yy = 0, so
    k_min = 0); within 3 %, the accuracy of the MLS k_max on a cylinder (test_estimate_mls_curvature),
    the curvature radius here being 12 rho;
  - width: the full width at half maximum of the parabola osculating the mean-curvature profile across
    the crest, 2 sqrt(|H| / |H_xx|) (H from the surface equation, H_xx by central differences; arc
    length across equals x to second order, z_x being 0). Within 10 %: the package fits its parabola
    over r = 3 rho, which widens it by 3.5 % (the same fit of the exact H on a fine grid of the disc),
    to MLS curvatures (3 %), with the extremum's scatter;
  - sharpness: the mean over the line's feature points of the angle between their side normals as
    Feature_point defines them (the mean normals of the source's neighbours within r = 3 times the
    spacing of the scale that found the point, beyond half that spacing across the crest, x here, on each
    side), computed on the exact normals of the sample, times the length. Within 2 %: a node takes the
    angle of its merged points' mean side normals rather than their mean angle, and the trapezoid
    weighs the nodes rather than the points equally; the detection's screening keeps every neighbour of
    a crest of one curvature sign.
*/
bool check_sine_measures(const std::vector<PN>& pts, const std::vector<RV::Feature_point<Sc> >& features,
                         const std::vector<RV::Feature_line<Sc> >& lines, double rho)
{
  for (const auto& line : lines) {
    CHECK(measures_consistent(line));
    const double x0 = line.type == RV::Feature_type::RIDGE ? PI / 2. : 3. * PI / 2.;
    const double strength = integral_along(line, [](const RV::Feature_line_node<Sc>& nd) {
      return 2. * (1. + nd.position.y() / 10.) / std::sqrt(1.04);
    });
    const double width = integral_along(line, [x0](const RV::Feature_line_node<Sc>& nd) {
      const double y = nd.position.y(), e = 1e-3, h = sine_mean_curvature(x0, y);
      const double hxx = (sine_mean_curvature(x0 + e, y) + sine_mean_curvature(x0 - e, y) - 2. * h) / (e * e);
      return 2. * std::sqrt(std::abs(h / hxx));
    }) / line.length;
    // the side normals' angle of each feature point of the line's type, on the exact normals
    double angle_sum = 0.;
    std::size_t angle_count = 0;
    for (const auto& f : features) {
      if (f.type != line.type) continue;
      const Point& source = pts[f.source_index].first;
      const double radius = 3. * f.spacing;
      Vector side[2] = {CGAL::NULL_VECTOR, CGAL::NULL_VECTOR};
      for (const PN& q : pts) {
        const double u = q.first.x() - f.position.x();
        if (std::abs(u) > 0.5 * f.spacing && CGAL::squared_distance(q.first, source) <= radius * radius)
          side[u < 0. ? 0 : 1] = side[u < 0. ? 0 : 1] + q.second;
      }
      angle_sum += std::acos(side[0] * side[1] / std::sqrt(side[0].squared_length() * side[1].squared_length()));
      ++angle_count;
    }
    const double sharpness = angle_sum / double(angle_count) * line.length;
    std::cout << "    " << (line.type == RV::Feature_type::RIDGE ? "ridge" : "valley") << " measures: length " << line.length
              << ", strength " << line.strength << " (surface " << strength << "), sharpness " << line.sharpness
              << " (exact normals " << sharpness << "), width " << line.width / rho << " rho (osculating parabola "
              << width / rho << " rho)" << std::endl;
    CHECK(std::abs(line.strength / strength - 1.) < 0.03);
    CHECK(std::abs(line.width / width - 1.) < 0.10);
    CHECK(std::abs(line.sharpness / sharpness - 1.) < 0.02);
  }
  return true;
}

bool test_sine_surface()
{
  const std::vector<PN> pts = sine_surface(0.04, 1);
  const double rho = spacing_of(pts), r = 3. * rho;
  const std::vector<RV::Feature_point<Sc> > features = detect(pts);
  std::vector<RV::Feature_line<Sc> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines), RV_np::average_spacing(rho));
  const double l = std::sqrt(1.04);
  const Segment_truth ridge = {Point(PI / 2., 0., 2.), Vector(0., 1. / l, 0.2 / l), PI * l};
  const Segment_truth valley = {Point(3. * PI / 2., 0., -2.), Vector(0., 1. / l, -0.2 / l), PI * l};
  std::cout << "  sine surface: " << features.size() << " feature points -> " << lines.size() << " lines";
  for (const auto& line : lines)
    std::cout << " [" << (line.type == RV::Feature_type::RIDGE ? "ridge" : "valley") << ", " << line.nodes.size()
              << " nodes, length " << line.nodes.back().arc_length << "]";
  std::cout << std::endl;
  // one line per feature: the two lines are far apart, nothing may connect or split them
  CHECK(lines.size() == 2);
  CHECK(lines[0].type != lines[1].type);
  double worst = 0., worst_angle = 0.;
  for (const auto& line : lines) {
    CHECK(basic_invariants(line));
    CHECK(!line.is_closed && line.start_junction == RV::Feature_line<Sc>::no_junction &&
          line.end_junction == RV::Feature_line<Sc>::no_junction);
    const Segment_truth& truth = line.type == RV::Feature_type::RIDGE ? ridge : valley;
    for (const auto& nd : line.nodes) {
      worst = (std::max)(worst, truth.distance(nd.position));
      worst_angle = (std::max)(worst_angle, std::acos((std::min)(1., std::abs(nd.tangent * truth.u))) * 180. / PI);
    }
    // coverage: every point of the true line (a band r cut at its ends, as for the detection) is
    // within rho of the polyline
    int covered = 0, total = 0;
    for (double t = r; t <= truth.len - r; t += rho / 4.) {
      ++total;
      const Point q = truth.at(t);
      for (std::size_t i = 0; i + 1 < line.nodes.size(); ++i) {
        const Point& a = line.nodes[i].position;
        const Point& b = line.nodes[i + 1].position;
        if (Segment_truth{a, unit(b - a), std::sqrt(CGAL::squared_distance(a, b))}.distance(q) <= rho) {
          ++covered;
          break;
        }
      }
    }
    CHECK(double(covered) >= 0.95 * double(total));
    // no zig-zag: the polyline is at most 5 % longer than the whole true line
    CHECK(CGAL::to_double(line.nodes.back().arc_length) <= 1.05 * truth.len);
  }
  // the significance rule with automatic thresholds keeps both: the sine's gentle lines are its
  // most pronounced ones (crease angles about 30 degrees, contrast 0.3)
  std::vector<RV::Feature_line<Sc> > significant;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(significant),
                                   RV_np::average_spacing(rho)
                                     .minimum_line_crease_angle(RV::automatic_threshold)
                                     .minimum_line_contrast(RV::automatic_threshold));
  CHECK(significant.size() == 2);
  // the default average spacing, estimated from the feature points, gives the same two lines
  std::vector<RV::Feature_line<Sc> > by_default;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(by_default));
  CHECK(by_default.size() == 2 && by_default[0].type != by_default[1].type);
  std::cout << "    max node distance " << worst / rho << " rho, max tangent angle " << worst_angle << " deg"
            << std::endl;
  // the nodes are smoothed detections, which are within rho of the lines already
  CHECK(worst < rho);
  // tangents of a straight line after smoothing, from nodes about rho/2 apart: within 10 degrees
  CHECK(worst_angle < 10.);
  return check_sine_measures(pts, features, lines, rho);
}

// ------------------------------------------------------------------------------------------------
// (3) A box with slightly rounded edges

// The rounded box of test_utils.h (flat faces, quarter-cylinder edges, sphere-octant corners).
std::vector<PN> rounded_box(const double* A, double R, double s, unsigned int seed)
{
  return test::rounded_box(A, R, s, seed).pts;
}

double median_of(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Bounds of check_rounded_box_lines(), in the unit of the coordinates.
struct Box_line_bounds
{
  double node;         // every node within this distance of its edge's crest...
  double corner_zone;  // ... unless it lies within this distance of a corner
  double junction;     // every junction within this distance of its corner
  // strength / length of every line within [strength_low, strength_high] / R (see check_box_measures())
  double strength_low = 0.9, strength_high = 1.25;
};

/*
  (5) The measures of the rounded box's lines. The fillets (quarter-cylinders of radius R) and the
  corners (sphere octants of radius R) have |k_max| = 1/R everywhere, so strength / length = 1/R: the
  MLS k_max at the scale that found the points, which overshoots where its fits reach the curvature's
  step from 1/R to 0 at the fillet's border (measured on these boxes: within 5 % at the finest scale
  on fillets over 4 rho, 12 % at the coarser scales, whose spacing makes the fillet 2-4 of theirs, 18 %
  for fillets of 1-1.5 rho); bounds [0.9, 1.25] / R, [0.7, 1.25] / R on noisy clouds, smoothed before the
  fits (the smoothing spreads the fillet: measured 0.78-0.83). Each side normal is a mean of unit normals
  of one half of the fillet and its face, all within the quarter circle of normals between the crest's and
  the face's, at least rho/2 across the crest, where the normal has turned by min(rho / (2R), pi/4): the
  mean angle between them, sharpness / length, lies in [2 min(rho / (2R), pi/4), pi/2]. On a fillet of
  rho, the neighbours beyond rho/2 still on the fillet (up to pi R / 4 = 0.79 rho across) are 15 % of a
  3-rho disc's and lean at most 16 degrees less than the face: the mean angle is at least 85 degrees.
*/
bool check_box_measures(const std::vector<RV::Feature_line<Sc> >& lines, double R, double rho, const Box_line_bounds& bounds)
{
  double lo = std::numeric_limits<double>::infinity(), hi = 0., lo_angle = PI, hi_angle = 0.;
  for (const auto& line : lines) {
    CHECK(measures_consistent(line));
    lo = (std::min)(lo, line.strength * R / line.length);
    hi = (std::max)(hi, line.strength * R / line.length);
    lo_angle = (std::min)(lo_angle, line.sharpness / line.length);
    hi_angle = (std::max)(hi_angle, line.sharpness / line.length);
  }
  const double turn = (std::min)(rho / (2. * R), PI / 4.);
  std::cout << "    measures: strength / length " << lo << " to " << hi << " / R, sharpness / length " << lo_angle * 180. / PI
            << " to " << hi_angle * 180. / PI << " deg (bounds " << 2. * turn * 180. / PI << " to 90)" << std::endl;
  CHECK(lo >= bounds.strength_low && hi <= bounds.strength_high);
  CHECK(lo_angle >= 2. * turn && hi_angle <= PI / 2. + 1e-9);
  if (R <= rho) CHECK(lo_angle >= 85. * PI / 180.);
  return true;
}

// The lines of the rounded box [-A, A] + sphere(R) sampled as `pts`: 12 lines, one per edge, meeting
// three by three at 8 junctions, within `bounds` of the edges and corners.
bool check_rounded_box_lines(const std::vector<PN>& pts, const double* A, double R, double rho,
                             const Box_line_bounds& bounds, const std::string& label, bool with_normals = true)
{
  const std::vector<RV::Feature_point<Sc> > features = detect(pts, with_normals);
  std::vector<RV::Feature_line<Sc> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));  // lengths from the scales that found the points

  // true edges: the crest of each fillet, extended to the corner points where three crests meet
  const double e = R / std::sqrt(2.);
  std::vector<Segment_truth> edges;
  std::vector<Point> corners;
  for (int c = 0; c < 3; ++c) {
    const int u = (c + 1) % 3, v = (c + 2) % 3;
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2) {
        double a[3], d[3] = {0., 0., 0.};
        a[c] = -(A[c] + e); a[u] = su * (A[u] + e); a[v] = sv * (A[v] + e);
        d[c] = 1.;
        edges.push_back(Segment_truth{Point(a[0], a[1], a[2]), Vector(d[0], d[1], d[2]), 2. * (A[c] + e)});
      }
  }
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2) corners.push_back(Point(sx * (A[0] + e), sy * (A[1] + e), sz * (A[2] + e)));

  std::map<std::size_t, int> degree;
  std::map<std::size_t, Point> junction_at;
  std::vector<int> edge_hits(edges.size(), 0);
  bool all_ridges = true, shared = true;
  double worst = 0.;
  // twofold normals: on the side n x t (side 1) or -(n x t) (side 0) of a node lies the face of its
  // edge whose outward normal has a positive component along that direction; each side normal must be
  // nearer to that face's normal than to the other face's
  std::size_t sides = 0, sides_right = 0;
  std::vector<double> side_angles;
  auto angle = [](const Vector& p, const Vector& q) {
    return std::acos((std::max)(-1., (std::min)(1., p * q / std::sqrt(p.squared_length() * q.squared_length())))) *
           180. / CGAL_PI;
  };
  for (const auto& line : lines) {
    CHECK(basic_invariants(line));
    all_ridges = all_ridges && line.type == RV::Feature_type::RIDGE;
    // the edge this line follows: the one nearest to its middle node
    const Point mid = line.nodes[line.nodes.size() / 2].position;
    std::size_t best = 0;
    for (std::size_t k = 1; k < edges.size(); ++k)
      if (edges[k].distance(mid) < edges[best].distance(mid)) best = k;
    ++edge_hits[best];
    for (const auto& nd : line.nodes) {
      double to_corner = std::numeric_limits<double>::infinity();
      for (const Point& c : corners) to_corner = (std::min)(to_corner, std::sqrt(CGAL::squared_distance(nd.position, c)));
      if (to_corner < bounds.corner_zone) continue;
      worst = (std::max)(worst, edges[best].distance(nd.position));
      Vector face[2];
      int f = 0;
      for (int q = 0; q < 3 && f < 2; ++q)
        if (edges[best].u[q] == 0.) {
          double m[3] = {0., 0., 0.};
          m[q] = edges[best].a[q] > 0. ? 1. : -1.;
          face[f++] = Vector(m[0], m[1], m[2]);
        }
      const Vector across = CGAL::cross_product(nd.normal, nd.tangent);
      for (int k = 0; k < 2; ++k) {
        const Vector dir = k == 1 ? across : -across;
        const Vector& own = dir * face[0] > dir * face[1] ? face[0] : face[1];
        const Vector& other = dir * face[0] > dir * face[1] ? face[1] : face[0];
        const double a_own = angle(nd.side_normals[std::size_t(k)], own);
        ++sides;
        sides_right += a_own < angle(nd.side_normals[std::size_t(k)], other) ? 1 : 0;
        side_angles.push_back(a_own);
      }
    }
    for (int end = 0; end < 2; ++end) {
      const std::size_t j = end == 0 ? line.start_junction : line.end_junction;
      if (j == RV::Feature_line<Sc>::no_junction) continue;
      ++degree[j];
      const Point p = end == 0 ? line.nodes.front().position : line.nodes.back().position;
      if (junction_at.count(j)) shared = shared && junction_at[j] == p;  // the lines share the junction node
      junction_at[j] = p;
    }
  }
  double worst_corner = 0.;
  for (const auto& jp : junction_at) {
    double d = std::numeric_limits<double>::infinity();
    for (const Point& c : corners) d = (std::min)(d, std::sqrt(CGAL::squared_distance(jp.second, c)));
    worst_corner = (std::max)(worst_corner, d);
  }
  int three = 0;
  for (const auto& jd : degree) three += jd.second == 3 ? 1 : 0;
  std::cout << "  " << label << " (fillet " << R / rho << " rho, rho = " << rho << "): " << pts.size() << " points, "
            << features.size() << " feature points -> " << lines.size() << " lines, " << junction_at.size()
            << " junctions (" << three << " of degree 3), max node distance to its edge " << worst / rho
            << " rho (beyond " << bounds.corner_zone / rho << " rho of the corners)"
            << ", max junction distance to its corner " << worst_corner / rho << " rho; side normals nearer to their own face at "
            << sides_right << " of " << sides << ", angle to it median "
            << (side_angles.empty() ? 0. : median_of(side_angles)) << " deg" << std::endl;
  CHECK(all_ridges && shared);
  CHECK(lines.size() == 12);
  for (int h : edge_hits) CHECK(h == 1);  // one line per edge
  CHECK(junction_at.size() == 8 && three == 8);
  CHECK(worst < bounds.node);
  CHECK(worst_corner < bounds.junction);
  CHECK(double(sides_right) >= 0.95 * double(sides));
  return check_box_measures(lines, R, rho, bounds);
}

// `fillet`: radius of the rounded edges in rho
bool test_rounded_box(double fillet)
{
  const double A[3] = {0.6, 0.45, 0.35}, s = 0.03;
  const double rho = spacing_of(rounded_box(A, 0.05, s, 5));  // the flat faces set rho
  const double R = fillet * rho;
  // every node within rho of its edge's crest (the detections are), junctions within rho of the corners
  return check_rounded_box_lines(rounded_box(A, R, s, 5), A, R, rho, Box_line_bounds{rho, 0., rho}, "rounded box");
}

// the points of a rounded-box sample (rv3_tool) with their analytic normals
std::vector<PN> box_points(const rv3_samples::Rounded_box_sample& sample)
{
  std::vector<PN> pts;
  for (std::size_t i = 0; i < sample.points.size(); ++i) {
    const auto& p = sample.points[i];
    const auto& v = sample.normals[i];
    pts.push_back(PN(Point(p[0], p[1], p[2]), Vector(v[0], v[1], v[2])));
  }
  return pts;
}

// Issue 15: the same object at several densities gives the same lines. The rounded box 2 x 1.5 x 1
// with fillets of radius 0.1, sampled at random uniformly by area: at 2 10^4 points the fillet is
// 6.5 rho wide, at 10^5 points 14.5 rho, a plateau of curvature that the finest scale sees as two
// shoulders. The nodes within rho of the fillets' centre lines; not within 2 R of a corner, where
// the crests end on the sphere octant (umbilic: no crest) and the lines bend to their junction;
// the junctions within R / sqrt(2) of the corner, the distance from where the crests end to the
// point where their extensions meet.
bool test_random_rounded_box(std::size_t n)
{
  const double R = 0.1, A[3] = {1. - R, 0.75 - R, 0.5 - R};
  const std::vector<PN> pts = box_points(rv3_samples::random_rounded_box(A, R, n, 3));
  const double rho = spacing_of(pts);
  return check_rounded_box_lines(pts, A, R, rho, Box_line_bounds{rho, 2. * R, R / std::sqrt(2.)},
                                 "random rounded box");
}

// Issue 15: a scan-line cloud (rv3_samples/scan_lines.h) of the same rounded box, about n points on
// planes oblique to the axes and `gap` rho_even apart, rho_even = sqrt(area / n) the spacing of n
// points spread evenly (at gap 2.5: 4.2 times the mean distance to the 6 nearest points, which
// measures the spacing along the lines). The points come from the coarser scales, whose grid
// subsamples are isotropic once their spacing exceeds the gap; the lines join the crossings of the
// scan lines with the fillets. Bounds as for the random box, in rho_even, the resolution across the
// lines; with normals given and estimated (on a scan line the 18 nearest points lie on one curve:
// the normal estimation widens its neighbourhood until it spans a surface), and with Gaussian noise
// along the normals and estimated normals (the normal and smoothing fits of an anisotropic cloud
// reach two lines on each side, Point_cloud::surround_radius; without it: 14 lines, valleys among
// them, nodes 5.3 rho_even off).
bool test_scan_line_rounded_box(std::size_t n, double gap, bool with_normals, double noise = 0.)
{
  const double R = 0.1, A[3] = {1. - R, 0.75 - R, 0.5 - R};
  double rho_even = 0.;
  std::vector<PN> pts = box_points(rv3_samples::scan_line_rounded_box(A, R, n, gap, 3, rho_even));
  CGAL::Random rnd(19);  // Gaussian noise of `noise` rho_even along the normals
  for (PN& x : pts) {
    const double u1 = rnd.get_double(1e-12, 1.), u2 = rnd.get_double(0., 1.);
    x.first = x.first + (noise * rho_even * std::sqrt(-2. * std::log(u1)) * std::cos(2. * CGAL_PI * u2)) * x.second;
  }
  std::cout << "  scan lines " << gap << " rho_even apart: the mean distance to the 6 nearest points is "
            << spacing_of(pts) / rho_even << " rho_even" << std::endl;
  const std::string label = std::string(with_normals ? "scan-line rounded box" : "scan-line rounded box, estimated normals") +
                            (noise > 0. ? ", noise " + std::to_string(noise).substr(0, 3) + " rho_even" : std::string());
  // with noise, nodes within 1.5 rho_even: the noisy detection's points scatter across their line and
  // the smoothing cuts into the fillet (measured 1.05 at 0.2 rho_even; 0.4-0.55 clean)
  const double node_bound = (noise > 0. ? 1.5 : 1.) * rho_even;
  return check_rounded_box_lines(pts, A, R, rho_even,
                                 Box_line_bounds{node_bound, 2. * R, R / std::sqrt(2.), noise > 0. ? 0.7 : 0.9, 1.25}, label,
                                 with_normals);
}

// The normals that the package estimates on the scan-line box at 10^5 points, 2.5 rho_even apart,
// against the exact ones: the share of points off by more than 5 degrees (unoriented). Measured:
// 0.15 % with the widened neighbourhoods, 0.36 % with the 18 nearest points only (the osculating
// planes of the scan lines across the fillets; bench_detection_quality scan_box:100000:2.5,
// estimated normals, lines F1 0.88-0.92 -> 0.98-1.00); bound 0.25 %.
bool test_scan_line_normals()
{
  const double R = 0.1, A[3] = {1. - R, 0.75 - R, 0.5 - R};
  double rho_even = 0.;
  const rv3_samples::Rounded_box_sample sample = rv3_samples::scan_line_rounded_box(A, R, 100000, 2.5, 3, rho_even);
  RV::internal::Point_cloud cloud;
  for (const auto& p : sample.points) cloud.points.push_back(RV::internal::Dpoint(p[0], p[1], p[2]));
  RV::internal::build_search_structure<CGAL::Parallel_if_available_tag>(cloud, 0.);
  RV::internal::estimate_normals<CGAL::Parallel_if_available_tag>(cloud, 3. * cloud.spacing);
  std::size_t off = 0;
  for (std::size_t k = 0; k < sample.points.size(); ++k) {
    const auto& v = sample.normals[k];
    const double c = std::abs(cloud.normals[k].x() * v[0] + cloud.normals[k].y() * v[1] + cloud.normals[k].z() * v[2]);
    off += c < std::cos(5. * CGAL_PI / 180.) ? 1 : 0;
  }
  const double share = double(off) / double(sample.points.size());
  std::cout << "  scan-line box, " << sample.points.size() << " points: estimated normals off by more than 5 degrees at "
            << 100. * share << " % of the points" << std::endl;
  CHECK(share < 0.0025);
  return true;
}

// Issue 6: the order of the feature points does not matter. The rounded box's feature points,
// permuted, give the same lines: same count, and every node of each line within 1e-6 rho of a node of
// the corresponding line (the line whose middle node is nearest), same type and node count.
bool test_feature_order()
{
  const double A[3] = {0.6, 0.45, 0.35}, s = 0.03;
  const double rho = spacing_of(rounded_box(A, 0.05, s, 5));
  const std::vector<PN> pts = rounded_box(A, 2. * rho, s, 5);
  std::vector<RV::Feature_point<Sc> > features = detect(pts);
  std::vector<RV::Feature_line<Sc> > a, b;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(a), RV_np::average_spacing(rho));
  std::mt19937 gen(99);
  std::shuffle(features.begin(), features.end(), gen);
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(b), RV_np::average_spacing(rho));
  CHECK(!a.empty() && a.size() == b.size());
  double worst = 0.;
  for (const auto& la : a) {
    const Point mid = la.nodes[la.nodes.size() / 2].position;
    const RV::Feature_line<Sc>* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const auto& lb : b)
      for (const auto& nd : lb.nodes) {
        const double d = CGAL::squared_distance(nd.position, mid);
        if (d < best_d) { best_d = d; best = &lb; }
      }
    CHECK(best != nullptr && best->type == la.type && best->nodes.size() == la.nodes.size());
    for (const auto& nd : la.nodes) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& other : best->nodes) d = (std::min)(d, CGAL::squared_distance(nd.position, other.position));
      worst = (std::max)(worst, std::sqrt(d));
    }
  }
  std::cout << "  feature order: " << a.size() << " lines before and after a permutation, largest node offset "
            << worst / rho << " rho" << std::endl;
  CHECK(worst <= 1e-6 * rho);
  return true;
}

// ------------------------------------------------------------------------------------------------

// The augmented cloud P' = P u Pf: sizes add up, flags and types are right, the original points keep
// their positions and normals bit for bit, and a junction shared by several lines is inserted once.
bool test_augmented_cloud()
{
  typedef CGAL::Point_set_3<Point, Vector> Point_set;
  Point_set ps;
  ps.add_normal_map();
  CGAL::Random rnd(5);
  for (int i = 0; i < 100; ++i)
    ps.insert(Point(rnd.get_double(), rnd.get_double(), 0.), Vector(0., 0., 1.));
  const Point_set before = ps;
  std::vector<RV::Feature_point<Sc> > features(10);
  for (std::size_t i = 0; i < features.size(); ++i) {
    features[i].position = Point(0.1 * double(i), 0.5, 0.01);
    features[i].normal = Vector(0., 0., 1.);
    features[i].type = i < 4 ? RV::Feature_type::RIDGE : RV::Feature_type::VALLEY;
  }
  CHECK(RV::augment_point_set(ps, features) == 10);
  CHECK(ps.size() == 110);
  auto is_feature = ps.property_map<bool>("is_feature").first;
  auto feature_type = ps.property_map<int>("feature_type").first;
  int ridges = 0, valleys = 0, flagged = 0;
  for (auto i : ps) {
    flagged += is_feature[i];
    ridges += feature_type[i] == 1;
    valleys += feature_type[i] == -1;
  }
  CHECK(flagged == 10 && ridges == 4 && valleys == 6);
  std::size_t k = 0;
  for (auto i : before) {  // the original points come first, unchanged
    const auto j = *(ps.begin() + std::ptrdiff_t(k++));
    CHECK(ps.point(j) == before.point(i) && ps.normal(j) == before.normal(i) && !is_feature[j]);
  }
  // two lines sharing their first node (a junction): 3 + 3 nodes, 5 distinct points
  std::vector<RV::Feature_line<Sc> > lines(2);
  for (int l = 0; l < 2; ++l)
    for (int n = 0; n < 3; ++n) {
      RV::Feature_line_node<Sc> node;
      node.position = Point(l == 0 ? 0.1 * n : 0., l == 0 ? 0. : 0.1 * n, 0.);
      node.normal = Vector(0., 0., 1.);
      lines[l].nodes.push_back(node);
    }
  Point_set ps2 = before;
  CHECK(RV::augment_point_set(ps2, lines) == 5);
  CHECK(ps2.size() == 105);
  // twofold normals: each feature point, or distinct node, as two points with its two side normals
  const Vector s0(-0.6, 0., 0.8), s1(0.6, 0., 0.8);
  for (auto& f : features) f.side_normals = {{s0, s1}};
  for (auto& l : lines)
    for (auto& nd : l.nodes) nd.side_normals = {{s0, s1}};
  Point_set ps3 = before, ps4 = before;
  CHECK(RV::augment_point_set(ps3, features, RV_np::twofold_normals(true)) == 20);
  CHECK(RV::augment_point_set(ps4, lines, RV_np::twofold_normals(true)) == 10);
  for (const Point_set* s : {&ps3, &ps4}) {
    for (std::size_t k = before.size(); k < s->size(); k += 2) {
      const auto a = *(s->begin() + std::ptrdiff_t(k)), b = *(s->begin() + std::ptrdiff_t(k + 1));
      CHECK(s->point(a) == s->point(b) && s->normal(a) == s0 && s->normal(b) == s1);
    }
    std::size_t j = 0;
    for (auto i : before) {  // the original points unchanged
      const auto m = *(s->begin() + std::ptrdiff_t(j++));
      CHECK(s->point(m) == before.point(i) && s->normal(m) == before.normal(i));
    }
  }
  return true;
}

// ------------------------------------------------------------------------------------------------
// (4) Segmentation by the lines

/// the face of a rounded-box point by its analytic normal: the axis of the largest component and its
/// sign (0..5); a fillet splits at its 45 degree crest line, a corner octant into three
int box_face(const Vector& n)
{
  int axis = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(n[c]) > std::abs(n[axis])) axis = c;
  return 2 * axis + (n[axis] > 0. ? 1 : 0);
}

/*
  The random rounded box of test_random_rounded_box() cut by its detected lines: 6 patches, one per
  face, each fillet split at its crest line. Each patch's majority face is a different face, and the
  Rand index against the analytic labelling is at least 1 - 2 f, f = L rho / S: the lines lie
  within rho of the crest lines (check_rounded_box_lines()), so at most the points of a strip rho
  wide along the 12 edges (total length L, box area S) change sides, and each changed point spoils
  fewer than 2 f of the pairs (at 2 10^4 points the bound is 0.939).
*/
bool test_segmented_rounded_box(std::size_t n)
{
  const double R = 0.1, A[3] = {1. - R, 0.75 - R, 0.5 - R};
  const std::vector<PN> pts = box_points(rv3_samples::random_rounded_box(A, R, n, 3));
  const double rho = spacing_of(pts);
  std::vector<RV::Feature_line<Sc> > lines;
  CGAL::extract_ridge_valley_lines(detect(pts), std::back_inserter(lines));
  std::vector<std::size_t> index(pts.size()), patch(pts.size());
  std::vector<Point> points;
  for (std::size_t i = 0; i < pts.size(); ++i) { index[i] = i; points.push_back(pts[i].first); }
  const std::size_t patches =
    CGAL::segment_by_feature_lines(index, lines, CGAL::make_property_map(patch), RV_np::point_map(CGAL::make_property_map(points)));
  std::vector<int> face;
  for (const PN& p : pts) face.push_back(box_face(p.second));
  // majority face of each patch
  std::map<std::size_t, std::map<int, std::size_t> > votes;
  for (std::size_t i = 0; i < pts.size(); ++i) ++votes[patch[i]][face[i]];
  std::set<int> majority;
  for (const auto& v : votes)
    majority.insert(std::max_element(v.second.begin(), v.second.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; })->first);
  double edges = 0.;
  for (int c = 0; c < 3; ++c) edges += 4. * 2. * A[c];
  const double area = rv3_samples::rounded_box_area(A, R), bound = 1. - 2. * edges * rho / area;
  const double rand = rv3_samples::rand_index(patch, face);
  std::cout << "  segmented rounded box, " << n << " points: " << lines.size() << " lines, " << patches
            << " patches on " << majority.size() << " distinct faces, Rand index " << rand << " (bound " << bound << ")"
            << std::endl;
  CHECK(patches == 6);
  CHECK(majority.size() == 6);
  CHECK(rand >= bound);
  return true;
}

/*
  A crease that fades out inside a face does not split it (segment_by_feature_lines()): the plane
  z = 0 sampled on the unit grid over [0, 40]^2 (rho = 1.14, the gap closing reaches 8 rho = 9.1), a
  hand-made line along x = 20 from the border y = 0 to y = 34, 6 short of the far border. With a
  crease angle of 40 degrees all along, its free end is extended to the border and the face is cut in
  two. When the angle falls from 40 degrees at y = 24 to 4 at y = 34, the nodes below the segmentation's
  20 degrees (y > 29.6) bound nothing and the end is not extended: 11 from the border, the face stays
  one patch, as the mesh segmentation of a CAD part keeps the faces on both sides of a crease that fades.
*/
bool test_fading_crease_segmentation()
{
  std::vector<Point> points;
  std::vector<std::size_t> index;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) { index.push_back(points.size()); points.push_back(Point(i, j, 0.)); }
  auto patches_of = [&](bool fading, std::vector<std::size_t>& patch) {
    RV::Feature_line<Sc> line = hand_line<Sc>(segment_points(20, 0, 20, 34, 34), 40., RV::Feature_line<Sc>::no_junction,
                                              RV::Feature_line<Sc>::no_junction);
    for (RV::Feature_line_node<Sc>& node : line.nodes) {
      const double y = CGAL::to_double(node.position.y());
      if (!fading || y <= 24.) continue;
      const double h = 0.5 * (40. - 3.6 * (y - 24.)) * PI / 180.;  // half the crease angle; t = +y
      node.side_normals[0] = Vector(std::sin(h), 0., std::cos(h));
      node.side_normals[1] = Vector(-std::sin(h), 0., std::cos(h));
      node.sharpness = 2. * h;
    }
    patch.assign(points.size(), 0);
    return CGAL::segment_by_feature_lines(index, std::vector<RV::Feature_line<Sc> >(1, line),
                                          CGAL::make_property_map(patch),
                                          RV_np::point_map(CGAL::make_property_map(points)));
  };
  std::vector<std::size_t> constant_patch, fading_patch;
  const std::size_t constant = patches_of(false, constant_patch), fading = patches_of(true, fading_patch);
  const std::size_t left = 10 * 41 + 10, right = 30 * 41 + 10;  // the points (10, 10) and (30, 10)
  std::cout << "  crease along x = 20: " << constant << " patches at 40 degrees, " << fading << " when it fades"
            << std::endl;
  CHECK(constant == 2);
  CHECK(constant_patch[left] != constant_patch[right]);
  CHECK(fading == 1);
  return true;
}

int main()
{
  bool ok = true;
  ok = test_synthetic() && ok;
  ok = test::report("measures, Simple_cartesian<double>", test_synthetic_measures<Sc>("Simple_cartesian<double>")) && ok;
  ok = test::report("measures, Epick", test_synthetic_measures<Epick>("Epick")) && ok;
  ok = test::report("measures, Epeck", test_synthetic_measures<Epeck>("Epeck")) && ok;
  ok = test_sine_surface() && ok;
  // "slightly rounded" edges: fillet radii from 1 to 3 rho (at 3 rho the quarter-cylinder is 4.7 rho
  // wide, the curvature profile a plateau, the crest still found within rho)
  for (double fillet : {1., 1.5, 2., 3.}) ok = test_rounded_box(fillet) && ok;
  for (std::size_t n : {20000, 100000}) ok = test_random_rounded_box(n) && ok;
  for (bool with_normals : {true, false}) ok = test_scan_line_rounded_box(20000, 2.5, with_normals) && ok;
  ok = test_scan_line_rounded_box(20000, 2., false, 0.2) && ok;
  ok = test_scan_line_normals() && ok;
  ok = test_feature_order() && ok;
  ok = test::report("augmented cloud", test_augmented_cloud()) && ok;
  ok = test::report("segmentation of the rounded box", test_segmented_rounded_box(20000)) && ok;
  ok = test::report("segmentation, a fading crease", test_fading_crease_segmentation()) && ok;
  ok = test::report("significance rule, Simple_cartesian<double>", test_significance_rule<Sc>()) && ok;
  ok = test::report("significance rule, Epick", test_significance_rule<Epick>()) && ok;
  ok = test::report("significance rule, Epeck", test_significance_rule<Epeck>()) && ok;
  ok = test::report("kept lines joined, Simple_cartesian<double>", test_kept_line_joining<Sc>()) && ok;
  ok = test::report("kept lines joined, Epick", test_kept_line_joining<Epick>()) && ok;
  ok = test::report("kept lines joined, Epeck", test_kept_line_joining<Epeck>()) && ok;
  ok = test::report("significance rule, roof with waves", test_significance_on_roof()) && ok;
  std::cout << (ok ? "OK" : "FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
