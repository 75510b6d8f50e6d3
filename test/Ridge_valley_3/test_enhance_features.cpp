// Tests of CGAL::enhance_features() against analytic ground truth:
//  (1) conformal enhancement of a Gaussian ridge along an analytic line: node displacement within
//      10 % of delta for several delta (and a negative one), maintain region and outside bitwise
//      unchanged, z-only keeps the tangential coordinates and opens no gap, achieved normals close to
//      the expected ones; free 3D slides laterally, z-only does not;
//      the plain (not augmented) cloud; adaptive regions on two close ridges;
//  (2) sharp recovery and CAD restoration on a box with rounded edges (fillet 2 and 3 rho), through
//      detection and line extraction: RMS distance to the true sharp box within the blurred band
//      (targets: 50 % less in SHARPEN, 70 % less in CAD mode), normals near the edges, no hole, faces
//      far from the edges bitwise unchanged, inserted nodes on the true edges; the same box with
//      noise and estimated normals, measured only; fandisk of CGAL's data set, blurred, sampled evenly
//      and at random by area (the random cloud: no point flung off the surface where the detected
//      line does not sit on one rounded edge);
//  (3) rotation optimisation on a curved (circular) ridge with noisy node normals: fewer folds;
//  (4) kernels, concurrency, Point_set_3, a user solver, cancellation, bad input.
// Ground truth comes from the surface equations only. Tolerances are stated where they are checked.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/enhance_features.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <random>
#include <functional>
#include <memory>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "test_utils.h"
#include <rv3_samples/blurred_mesh_sample.h>
#include <rv3_samples/blurred_surface.h>

namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
typedef CGAL::Simple_cartesian<double> Sc;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef Sc::Point_3 Point;
typedef Sc::Vector_3 Vector;
typedef std::pair<Point, Vector> PN;
typedef CGAL::First_of_pair_property_map<PN> Pmap;
typedef CGAL::Second_of_pair_property_map<PN> Nmap;

const double PI = 3.14159265358979323846;

Vector unit(const Vector& v) { return v / std::sqrt(v.squared_length()); }
double angle_deg(const Vector& a, const Vector& b)
{
  const double c = (a * b) / std::sqrt(a.squared_length() * b.squared_length());
  return std::acos((std::max)(-1., (std::min)(1., c))) * 180. / PI;
}

// rho as the package defines it (test_utils.h)
double spacing_of(const std::vector<PN>& pts)
{
  std::vector<Point> p;
  for (const PN& x : pts) p.push_back(x.first);
  return test::reference_spacing(p);
}

// ------------------------------------------------------------------------------------------------
// (1) Gaussian ridge z = A exp(-x^2 / (2 s^2)) along the y axis

struct Ridge_case
{
  std::vector<PN> pts;           // the cloud, nodes appended at the end (augmented cloud)
  std::size_t cloud_size = 0;    // points before the nodes
  std::vector<RV::Feature_line<Sc> > lines;
  double rho = 0., y_end = 0.;
};

const double GA = 0.5, GS = 0.4;
double gauss(double x) { return GA * std::exp(-x * x / (2. * GS * GS)); }
double gauss_dx(double x) { return -x / (GS * GS) * gauss(x); }

Ridge_case gaussian_ridge(double h, unsigned int seed, bool augment)
{
  CGAL::Random rnd(seed);
  Ridge_case rc;
  for (double x = -1.5; x <= 1.5 + 1e-9; x += h)
    for (double y = -1.2; y <= 1.2 + 1e-9; y += h) {
      const double px = x + 0.2 * h * rnd.get_double(-0.5, 0.5), py = y + 0.2 * h * rnd.get_double(-0.5, 0.5);
      rc.pts.push_back(PN(Point(px, py, gauss(px)), unit(Vector(-gauss_dx(px), 0., 1.))));
    }
  rc.cloud_size = rc.pts.size();
  rc.rho = spacing_of(rc.pts);
  rc.y_end = 0.8;
  RV::Feature_line<Sc> line;
  line.type = RV::Feature_type::RIDGE;
  for (double y = -rc.y_end; y <= rc.y_end + 1e-9; y += 0.5 * h) {
    RV::Feature_line_node<Sc> nd;
    nd.position = Point(0., y, GA);
    nd.tangent = Vector(0., 1., 0.);
    nd.normal = Vector(0., 0., 1.);
    nd.arc_length = y + rc.y_end;
    line.nodes.push_back(nd);
  }
  rc.lines.push_back(line);
  if (augment)
    for (const auto& nd : line.nodes) rc.pts.push_back(PN(nd.position, nd.normal));
  return rc;
}

double line_distance(const Point& p, double y_end)
{
  const double y = (std::max)(-y_end, (std::min)(y_end, p.y()));
  return std::sqrt(CGAL::squared_distance(p, Point(0., y, GA)));
}

// largest empty disc, in the xy projection, centred on a grid of the band |x| < w, |y| < y_end:
// the distance from each grid node to the nearest projected point (a hole in the sampling)
double largest_gap(const std::vector<PN>& pts, double w, double y_end, double h)
{
  typedef CGAL::Search_traits_3<Sc> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  std::vector<Point> flat;
  for (const PN& p : pts) flat.push_back(Point(p.first.x(), p.first.y(), 0.));
  Knn::Tree tree(flat.begin(), flat.end());
  double worst = 0.;
  for (double x = -w; x <= w; x += h / 4.)
    for (double y = -y_end; y <= y_end; y += h / 4.) {
      Knn search(tree, Point(x, y, 0.), 1);
      worst = (std::max)(worst, std::sqrt(search.begin()->second));
    }
  return worst;
}

bool test_conformal()
{
  const double h = 0.05;
  bool first = true;
  for (double factor : {2., 3., 4., -2.}) {
    Ridge_case rc = gaussian_ridge(h, 3, true);
    const double rho = rc.rho, delta = factor * rho, Re = 3. * std::abs(delta);
    const std::vector<PN> before = rc.pts;
    CGAL::Real_timer timer;
    timer.start();
    const auto res = CGAL::enhance_features(
      rc.pts, rc.lines,
      RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_amplitude(delta).average_spacing(rho)
        .rotation_optimization(false));
    timer.stop();
    CHECK_MSG(res.success(), res.message);
    // node displacement along the node normal (+z), nodes away from the line ends (the end caps
    // have half the support): within 10 % of delta
    double worst = 0., worst_end = 0.;
    for (std::size_t i = rc.cloud_size; i < rc.pts.size(); ++i) {
      const double dz = rc.pts[i].first.z() - before[i].first.z();
      const double err = std::abs(dz - delta) / std::abs(delta);
      if (std::abs(before[i].first.y()) < rc.y_end - Re) worst = (std::max)(worst, err);
      else worst_end = (std::max)(worst_end, err);
    }
    // maintain region and outside: bitwise unchanged; z-only, no rotation: x and y unchanged
    std::size_t changed_outside = 0, moved_xy = 0, enhanced = 0;
    std::vector<double> angles;
    for (std::size_t i = 0; i < rc.cloud_size; ++i) {
      const double d = line_distance(before[i].first, rc.y_end);
      const bool same = rc.pts[i].first == before[i].first && rc.pts[i].second == before[i].second;
      if (d >= Re * (1. + 1e-9)) changed_outside += same ? 0 : 1;
      if (rc.pts[i].first.x() != before[i].first.x() || rc.pts[i].first.y() != before[i].first.y()) ++moved_xy;
      if (d < Re * (1. - 1e-9)) {
        ++enhanced;
        angles.push_back(angle_deg(rc.pts[i].second, before[i].second));
      }
    }
    const test::Error_stats a = test::error_stats(angles);
    const double gap0 = largest_gap(std::vector<PN>(before.begin(), before.begin() + std::ptrdiff_t(rc.cloud_size)), Re, rc.y_end, h);
    const double gap1 = largest_gap(std::vector<PN>(rc.pts.begin(), rc.pts.begin() + std::ptrdiff_t(rc.cloud_size)), Re, rc.y_end, h);
    std::cout << "  conformal delta = " << factor << " rho: node displacement error max " << 100. * worst
              << " % (end caps " << 100. * worst_end << " %), " << res.enhanced_points << " enhanced, "
              << res.maintained_points << " maintained, " << res.unknowns << " unknowns, normal angle to expected mean "
              << a.mean << " deg, p90 " << a.p90 << ", max " << a.max << "; gap " << gap0 / rho << " -> " << gap1 / rho
              << " rho; " << timer.time() << " s" << std::endl;
    CHECK(worst <= 0.10);
    // achieved normals against the expected (input) normals: the conformal mode adds a displacement
    // falling from delta on the line to 0 at R_e = 3 delta, a slope of 1/3, i.e. atan(1/3) = 18.4
    // degrees at most on average across the region; sampling adds a few degrees to the PCA normals
    CHECK(a.mean <= 15.);
    CHECK(a.p90 <= 20.);
    CHECK(changed_outside == 0);
    CHECK(moved_xy == 0);
    CHECK(gap1 <= gap0);
    (void)first;
    first = false;
  }
  return true;
}

// ------------------------------------------------------------------------------------------------
// (2) A box with rounded edges (as in test_extract_ridge_valley_lines.cpp): the box [-A, A] grown by
// a sphere of radius R; its sharp counterpart is the box [-(A + R), A + R]. Each sample is tagged:
// 0 face, 1 fillet (quarter cylinder), 2 corner (sphere octant) (sampler in test_utils.h).

typedef test::Rounded_box Tagged;
using test::rounded_box;

// distance to the surface of the box [-B, B] (inside or outside) and the normal of the nearest face
double box_distance(const Point& p, const double* B, Vector* face_normal = nullptr)
{
  const double x[3] = {p.x(), p.y(), p.z()};
  double out2 = 0., inside = std::numeric_limits<double>::infinity();
  int best = 0;
  for (int c = 0; c < 3; ++c) {
    const double e = std::abs(x[c]) - B[c];
    if (e > 0.) out2 += e * e;
    if (-e < inside) { inside = -e; best = c; }
  }
  if (face_normal) {
    double n[3] = {0., 0., 0.};
    n[best] = x[best] >= 0. ? 1. : -1.;
    *face_normal = Vector(n[0], n[1], n[2]);
  }
  return out2 > 0. ? std::sqrt(out2) : (std::max)(0., inside);
}

struct Box_measure { double rms_edges = 0., rms_all = 0., normal_mean = 0., normal_p90 = 0., gap = 0., face_gap = 0.; };

// RMS distance to the sharp box of the blurred samples: fillet points away from the corners
// (|coordinate along the edge| < A - 5 rho), and all fillet and corner points; normal error of the
// fillet points away from the corners against the face nearest to them; largest hole along the true
// edges (distance from points of the sharp box within 2 rho of an edge, away from the corners, to the
// nearest sample), against the same measure on the faces
Box_measure measure_box(const Tagged& box, const std::vector<PN>& pts, const double* A, double R, double rho)
{
  const double B[3] = {A[0] + R, A[1] + R, A[2] + R};
  Box_measure m;
  double se = 0., sa = 0.;
  std::size_t ne = 0, na = 0;
  std::vector<double> ang;
  for (std::size_t i = 0; i < box.pts.size(); ++i) {
    if (box.tag[i] == 0) continue;
    const double d = box_distance(pts[i].first, B);
    sa += d * d; ++na;
    if (box.tag[i] == 1) {
      const double along = box.axis[i] == 0 ? box.pts[i].first.x() : (box.axis[i] == 1 ? box.pts[i].first.y() : box.pts[i].first.z());
      if (std::abs(along) < A[box.axis[i]] - 5. * rho) {
        se += d * d; ++ne;
        Vector fn;
        box_distance(pts[i].first, B, &fn);
        ang.push_back(angle_deg(pts[i].second, fn));
      }
    }
  }
  m.rms_edges = std::sqrt(se / double(ne));
  m.rms_all = std::sqrt(sa / double(na));
  const test::Error_stats e = test::error_stats(ang);
  m.normal_mean = e.mean;
  m.normal_p90 = e.p90;
  typedef CGAL::Search_traits_3<Sc> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  std::vector<Point> p;
  for (const PN& q : pts) p.push_back(q.first);
  Knn::Tree tree(p.begin(), p.end());
  auto hole = [&](const Point& q) { Knn search(tree, q, 1); return std::sqrt(search.begin()->second); };
  // the edge parallel to x at y = B1, z = B2: its two faces, within 2 rho of it
  for (double t = -A[0] + 5. * rho; t <= A[0] - 5. * rho; t += rho / 4.)
    for (double w = 0.; w <= 2. * rho; w += rho / 4.) {
      m.gap = (std::max)(m.gap, hole(Point(t, B[1] - w, B[2])));
      m.gap = (std::max)(m.gap, hole(Point(t, B[1], B[2] - w)));
      m.face_gap = (std::max)(m.face_gap, hole(Point(t, 0.5 * w, B[2])));  // middle of the top face
    }
  return m;
}

// `noise` > 0: Gaussian noise of that many rho on the positions, normals estimated (jet fitting,
// 18 neighbours, oriented by a minimum spanning tree) instead of exact; default parameters otherwise
bool test_box(RV::Enhancement_mode mode, double fillet, double rms_target, double noise = 0.)
{
  const double A[3] = {0.6, 0.45, 0.35}, s = 0.03;
  const double rho = spacing_of(rounded_box(A, 0.05, s, 5).pts);
  const double R = fillet * rho;
  const Tagged box = rounded_box(A, R, s, 5);
  std::vector<PN> pts = box.pts;
  if (noise > 0.) {
    CGAL::Random rnd(23);
    for (PN& p : pts) {
      double g[3];
      for (int c = 0; c < 3; ++c) {
        const double u1 = (std::max)(rnd.get_double(0., 1.), 1e-300), u2 = rnd.get_double(0., 1.);
        g[c] = noise * rho * std::sqrt(-2. * std::log(u1)) * std::cos(2. * PI * u2);
      }
      p.first = p.first + Vector(g[0], g[1], g[2]);
    }
    CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(pts, 18, CGAL::parameters::point_map(Pmap()).normal_map(Nmap()));
    CGAL::mst_orient_normals(pts, 18, CGAL::parameters::point_map(Pmap()).normal_map(Nmap()));
    for (PN& p : pts)  // outward: the box is convex
      if (p.second * (p.first - CGAL::ORIGIN) < 0.) p.second = -p.second;
  }
  std::vector<RV::Feature_point<Sc> > features;
  CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
    pts, std::back_inserter(features), RV_np::point_map(Pmap()).normal_map(Nmap()).average_spacing(rho));
  std::vector<RV::Feature_line<Sc> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines), RV_np::average_spacing(rho));
  const Box_measure m0 = measure_box(box, pts, A, R, rho);
  if (const char* dir = std::getenv("RV3_DUMP_DIR")) {  // for pictures: the lines' nodes, x y z line type
    std::ofstream f(std::string(dir) + "/enhance_box_lines_" + std::to_string(int(fillet)) + "_" +
                    std::to_string(int(100. * noise)) + ".txt");
    for (std::size_t l = 0; l < lines.size(); ++l)
      for (const auto& nd : lines[l].nodes) f << nd.position << " " << l << " " << int(lines[l].type) << "\n";
    std::ofstream g(std::string(dir) + "/enhance_box_features_" + std::to_string(int(fillet)) + "_" +
                    std::to_string(int(100. * noise)) + ".txt");
    for (const auto& fp : features) g << fp.position << " " << fp.spacing / rho << " " << int(fp.type) << " " << fp.strength << "\n";
  }
  // P' = P u Pf: the nodes are appended (after the tagged samples) and must end on the true edges
  const std::size_t cloud = pts.size();
  for (const auto& line : lines)
    for (const auto& nd : line.nodes) pts.push_back(PN(nd.position, nd.normal));
  const std::vector<PN> before = pts;
  // distance of a node to the nearest true edge of the sharp box: the two smallest of |B_c - |x_c||;
  // nodes within 5 rho of a corner (all three small) are left out
  auto edge_distance = [&](const Point& p, bool& near_corner) {
    const double B[3] = {A[0] + R, A[1] + R, A[2] + R}, x[3] = {p.x(), p.y(), p.z()};
    double e[3];
    for (int c = 0; c < 3; ++c) e[c] = std::abs(B[c] - std::abs(x[c]));
    std::sort(e, e + 3);
    near_corner = e[2] < 5. * rho;
    return std::sqrt(e[0] * e[0] + e[1] * e[1]);
  };
  CGAL::Real_timer timer;
  timer.start();
  const auto res = CGAL::enhance_features<CGAL::Parallel_if_available_tag>(
    pts, lines, RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_mode(mode).average_spacing(rho));
  timer.stop();
  CHECK_MSG(res.success(), res.message);
  const Box_measure m1 = measure_box(box, std::vector<PN>(pts.begin(), pts.begin() + std::ptrdiff_t(cloud)), A, R, rho);
  if (const char* dir = std::getenv("RV3_DUMP_DIR")) {  // for pictures: x y z nx ny nz tag, before and after
    const std::string name = std::string(dir) + "/enhance_box_" + (mode == RV::Enhancement_mode::CAD ? "cad" : "sharpen") +
                             "_" + std::to_string(int(fillet)) + ".txt";
    std::ofstream f(name);
    f.precision(10);
    for (std::size_t i = 0; i < cloud; ++i)
      f << box.pts[i].first << " " << pts[i].first << " " << pts[i].second << " " << box.tag[i] << "\n";
  }
  const double red = 1. - m1.rms_edges / m0.rms_edges, red_all = 1. - m1.rms_all / m0.rms_all;
  double node0 = 0., node1 = 0.;
  std::size_t nn = 0;
  for (std::size_t i = cloud; i < pts.size(); ++i) {
    bool corner = false;
    const double d0 = edge_distance(before[i].first, corner), d1 = edge_distance(pts[i].first, corner);
    if (corner) continue;
    node0 += d0 * d0; node1 += d1 * d1; ++nn;
  }
  node0 = std::sqrt(node0 / double(nn)); node1 = std::sqrt(node1 / double(nn));
  std::cout << "    nodes (P' = P u Pf) to the true edges, RMS away from corners: " << node0 / rho << " -> " << node1 / rho
            << " rho" << std::endl;
  CHECK(node1 < 0.25 * node0);
  std::cout << "  " << (mode == RV::Enhancement_mode::CAD ? "CAD" : "SHARPEN") << ", fillet " << fillet << " rho, noise "
            << noise << " rho, "
            << lines.size() << " lines: RMS to the sharp box near edges " << m0.rms_edges / rho << " -> "
            << m1.rms_edges / rho << " rho (" << 100. * red << " % less), whole band incl. corners "
            << m0.rms_all / rho << " -> " << m1.rms_all / rho << " rho (" << 100. * red_all
            << " % less); edge normals to face normals mean " << m0.normal_mean << " -> " << m1.normal_mean
            << " deg (p90 " << m1.normal_p90 << "); largest hole along edges " << m0.gap / rho << " -> " << m1.gap / rho
            << " rho (faces " << m1.face_gap / rho << "); amplitude " << res.mean_amplitude / rho << " rho; "
            << res.enhanced_points << " enhanced, " << res.unknowns << " unknowns, " << timer.time() << " s" << std::endl;
  // the same goals with noise (the detection widens its radius to about 6 rho on this noise and settles
  // the feature points on the crests: 12 lines; before the settling the widened radius split the edges
  // into 60 overlapping lines and the nodes stayed 1.3 rho from the edges in SHARPEN mode)
  CHECK(red >= rms_target);
  // the normals near the edges turn to the face normals (from about 30 degrees on the fillets: the
  // fillet normals sweep 0 to 90 degrees); no hole opens: the largest empty ball on the true faces
  // along the edges shrinks (the rounded input leaves the sharp edge itself empty) and, without noise,
  // stays within 1.5 times that of the middle of a face (the sampling itself). With noise the jet
  // normals of the faces themselves are off by a few degrees and the side planes are fitted to noisy
  // points: the mean error must fall at least threefold instead (measured 9.2x SHARPEN, 22x CAD).
  if (noise == 0.) CHECK(m1.normal_p90 <= 5. && m1.gap <= 1.5 * m1.face_gap);
  else CHECK(m1.normal_mean <= m0.normal_mean / 3.);
  CHECK(m1.gap <= m0.gap);
  // points outside the regions never move: the faces far from the edges are unchanged
  for (std::size_t i = 0; i < cloud; ++i)
    if (box.tag[i] == 0) {
      const Point& p = box.pts[i].first;
      const double B[3] = {A[0] + R, A[1] + R, A[2] + R}, x[3] = {p.x(), p.y(), p.z()};
      double to_edge = std::numeric_limits<double>::infinity();  // distance to the nearest fillet border
      for (int c = 0; c < 3; ++c)
        if (std::abs(std::abs(x[c]) - B[c]) > 1e-12) to_edge = (std::min)(to_edge, A[c] - std::abs(x[c]));
      if (to_edge > 10. * rho) CHECK(pts[i] == before[i]);
    }
  return true;
}

// ------------------------------------------------------------------------------------------------
// (2b) fandisk of CGAL's data set (scripts/fetch_cgal_data.sh puts it in RV3_CGAL_DATA_DIR), sampled
// evenly (blue noise) and blurred over 3 rho by rv3_samples::sample_blurred_mesh()
// (tools/Ridge_valley_3/include): the blurred CAD mesh of the issue, through detection, lines,
// P' = P u Pf and enhancement as for the box. Ground truth is the mesh itself: its surface (AABB tree)
// and its sharp edges, the edges whose face normals make more than 30 degrees (fandisk: 722 edges, 35
// chains; the next angles, 18-25 degrees, are the facets of its tessellated rounds, which are not
// features), with their corners (junctions, open ends, turns). Nothing of the package measures.
//  - blurred band: the samples whose unblurred position lies within the blur radius of a sharp edge
//    and farther than blur radius + 5 rho from every corner (as on the box, corners are reported, not
//    asserted); "incl. corners": all samples within the blur radius of a sharp edge;
//  - RMS distance of the band to the mesh, before and after: goals of the issue, 50 % less in SHARPEN
//    mode, 70 % less in CAD mode;
//  - normals of the band against the normal of the nearest mesh face: the mean angle at least halves
//    and the 90th percentile falls;
//  - no hole: probes on the mesh faces within 2 rho of the sharp edges (away from corners) and their
//    distance to the nearest point of the cloud. The largest must stay (a) within 1.5 times the largest
//    hole of the sampling itself (the input, on the faces farther than 8 rho from sharp edges), as on
//    the box, and (b) within sqrt 2 times the input's largest (along the edges or on the faces). The
//    box's other check, "the largest does not grow", fits its grid, where the rounded edges are
//    emptier than the faces; a blue-noise sample has holes of its own as large (here the largest along
//    the edges before enhancement is 0.92 times the faces'), and z-only sharpening adds no point:
//    moved along the bisector of a 90 degree round of radius R onto the faces, a point at angle t
//    lands at R (cos t - sin t) from the edge, which stretches the spacing across the edge by
//    sin t + cos t, up to sqrt 2 at the edge, without any point sliding away (Fig. 9(a): a band wider
//    than that opens).
//  - density: fandisk's narrowest faces between two parallel sharp edges (its steps) are 0.055 wide;
//    with the default regions (R_e = 5 rho, CAD planes fitted 3-5 rho from the line) they must be
//    about 10 rho wide for each line to see unblurred points of the face: 80000 points (rho = 0.0058,
//    9.5 rho). At 30000 (5.8 rho) the lines of a step see only each other's blurred points.

typedef rv3_samples::Vec3 Vec3;
Vec3 v3(const Point& p) { return Vec3{{p.x(), p.y(), p.z()}}; }
Vector vec(const Vec3& v) { return Vector(v[0], v[1], v[2]); }
Point pt(const Vec3& v) { return Point(v[0], v[1], v[2]); }

struct Fandisk_probes { std::vector<Point> edge, face; };

Fandisk_probes fandisk_probes(const rv3_samples::Reference_mesh& mesh, double rho, double corner_gap)
{
  Fandisk_probes pr;
  for (const rv3_samples::Sharp_edge& e : mesh.sharp_edges()) {
    const Vector u = vec(e.pb) - vec(e.pa);
    const double L = std::sqrt(u.squared_length());
    for (std::size_t f : {e.f0, e.f1}) {
      // the direction into the face, across the edge, in the face's plane
      Vector dir = unit(CGAL::cross_product(vec(mesh.face_normal(f)), u));
      for (std::size_t v : mesh.faces()[f])
        if (v != e.a && v != e.b && dir * (vec(mesh.vertex(v)) - vec(e.pa)) < 0.) dir = -dir;
      for (double t = 0.5 * rho / 4.; t < L; t += rho / 4.)
        for (double w = 0.; w <= 2. * rho + 1e-12; w += rho / 4.) {
          Vec3 q;
          mesh.distance(v3(pt(e.pa) + (t / L) * u + w * dir), nullptr, &q);  // back onto the mesh
          if (mesh.distance_to_corners(q) > corner_gap) pr.edge.push_back(pt(q));
        }
    }
  }
  CGAL::Random rnd(29);  // area-uniform probes, kept far from the sharp edges
  const auto& faces = mesh.faces();
  std::vector<double> cdf;
  double acc = 0.;
  for (std::size_t f = 0; f < faces.size(); ++f) cdf.push_back(acc += mesh.face_area(f));
  for (int k = 0; k < 100000; ++k) {
    const std::size_t f = (std::min)(faces.size() - 1, std::size_t(std::upper_bound(cdf.begin(), cdf.end(), rnd.get_double(0., acc)) - cdf.begin()));
    const double r1 = std::sqrt(rnd.get_double(0., 1.)), r2 = rnd.get_double(0., 1.);
    const Point q = CGAL::ORIGIN + (1. - r1) * vec(mesh.vertex(faces[f][0])) + r1 * (1. - r2) * vec(mesh.vertex(faces[f][1])) +
                    r1 * r2 * vec(mesh.vertex(faces[f][2]));
    if (mesh.distance_to_sharp_edges(v3(q)) > 8. * rho) pr.face.push_back(q);
  }
  return pr;
}

struct Fandisk_measure
{
  double rms_band = 0., rms_all = 0., normal_mean = 0., normal_p90 = 0., gap = 0., face_gap = 0.;
  std::size_t band = 0, all = 0;
  Point gap_at = CGAL::ORIGIN;  // the probe of the largest hole along the edges
};

// `pts`: the cloud (the samples, in the order of the sample, without appended nodes)
Fandisk_measure measure_fandisk(const rv3_samples::Reference_mesh& mesh, const rv3_samples::Blurred_sample& s,
                                const std::vector<PN>& pts, const Fandisk_probes& probes, double corner_gap)
{
  Fandisk_measure m;
  double sb = 0., sa = 0.;
  std::vector<double> ang;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (!(mesh.distance_to_sharp_edges(s.sharp_points[i]) < s.blur_radius)) continue;
    Vec3 fn;
    const double d = mesh.distance(v3(pts[i].first), &fn);
    sa += d * d;
    ++m.all;
    if (mesh.distance_to_corners(s.sharp_points[i]) > corner_gap) {
      sb += d * d;
      ++m.band;
      ang.push_back(angle_deg(pts[i].second, vec(fn)));
    }
  }
  m.rms_band = std::sqrt(sb / double(m.band));
  m.rms_all = std::sqrt(sa / double(m.all));
  const test::Error_stats e = test::error_stats(ang);
  m.normal_mean = e.mean;
  m.normal_p90 = e.p90;
  typedef CGAL::Search_traits_3<Sc> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  std::vector<Point> p;
  for (const PN& q : pts) p.push_back(q.first);
  Knn::Tree tree(p.begin(), p.end());
  auto hole = [&](const Point& q) { Knn search(tree, q, 1); return std::sqrt(search.begin()->second); };
  for (const Point& q : probes.edge) {
    const double h = hole(q);
    if (h > m.gap) { m.gap = h; m.gap_at = q; }
  }
  for (const Point& q : probes.face) m.face_gap = (std::max)(m.face_gap, hole(q));
  return m;
}

/// the path of CGAL's fandisk.off, or an empty string (and a message) if it is missing
std::string fandisk_file()
{
  const std::string file = std::string(RV3_CGAL_DATA_DIR) + "/fandisk.off";
  if (std::ifstream(file)) return file;
  std::cerr << "  " << file << " is missing: run scripts/fetch_cgal_data.sh (scripts/install_dependencies.sh and CI "
            << "run it) or set RIDGE_VALLEY_3_CGAL_DATA_DIR" << std::endl;
  return std::string();
}

bool test_fandisk(std::size_t n_points, double blur)
{
  const std::string file = fandisk_file();
  if (file.empty()) return false;
  CGAL::Real_timer timer;
  timer.start();
  std::unique_ptr<rv3_samples::Reference_mesh> mesh_ptr;
  rv3_samples::Blurred_sample s;
  try {
    mesh_ptr.reset(new rv3_samples::Reference_mesh(file, 30.));
    s = rv3_samples::sample_blurred_mesh(*mesh_ptr, n_points, blur, 1);
  } catch (const std::exception& e) {
    std::cerr << "  " << e.what() << std::endl;
    return false;
  }
  const rv3_samples::Reference_mesh& mesh = *mesh_ptr;
  const double rho = s.spacing, corner_gap = s.blur_radius + 5. * rho;
  const Fandisk_probes probes = fandisk_probes(mesh, rho, corner_gap);
  std::vector<PN> pts;
  for (std::size_t i = 0; i < s.points.size(); ++i) pts.push_back(PN(pt(s.points[i]), vec(s.normals[i])));
  const double t_sample = timer.time();

  std::vector<RV::Feature_point<Sc> > features;
  CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
    pts, std::back_inserter(features), RV_np::point_map(Pmap()).normal_map(Nmap()).average_spacing(rho).neighbor_radius(3. * rho));
  std::vector<RV::Feature_line<Sc> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines), RV_np::average_spacing(rho));
  const double t_detect = timer.time() - t_sample;

  // the lines against the true sharp edges: coverage of the edges away from corners (a true edge point
  // within 2 rho of a node), and nodes farther than 3 rho from every true sharp edge (false features)
  std::size_t ridges = 0, node_count = 0, false_nodes = 0, covered = 0, edge_points = 0;
  std::vector<Point> node_pos;
  for (const auto& line : lines) {
    ridges += line.type == RV::Feature_type::RIDGE ? 1 : 0;
    for (const auto& nd : line.nodes) {
      node_pos.push_back(nd.position);
      ++node_count;
      if (mesh.distance_to_sharp_edges(v3(nd.position)) > 3. * rho) ++false_nodes;
    }
  }
  std::size_t convex_edges = 0;
  {
    typedef CGAL::Search_traits_3<Sc> Traits;
    typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
    Knn::Tree tree(node_pos.begin(), node_pos.end());
    for (const rv3_samples::Sharp_edge& e : mesh.sharp_edges()) {
      convex_edges += e.convex ? 1 : 0;
      const Vector u = vec(e.pb) - vec(e.pa);
      const double L = std::sqrt(u.squared_length());
      for (double t = 0.5 * rho; t < L; t += rho) {
        const Point q = pt(e.pa) + (t / L) * u;
        if (mesh.distance_to_corners(v3(q)) <= corner_gap) continue;
        ++edge_points;
        if (!node_pos.empty()) {
          Knn search(tree, q, 1);
          if (std::sqrt(search.begin()->second) < 2. * rho) ++covered;
        }
      }
    }
  }
  std::cout << "  fandisk (" << mesh.number_of_faces() << " faces): " << s.points.size() << " points, rho " << rho
            << ", blur radius " << blur << " rho; true sharp edges: " << mesh.sharp_edges().size() << " (" << convex_edges
            << " convex), " << mesh.number_of_sharp_chains() << " chains, " << mesh.corners().size() << " corners, length "
            << mesh.sharp_edge_length() << std::endl;
  std::cout << "    detected " << features.size() << " feature points, " << lines.size() << " lines (" << ridges << " ridges, "
            << lines.size() - ridges << " valleys), " << node_count << " nodes; true edges away from corners covered (node within 2 rho) "
            << 100. * double(covered) / double(edge_points) << " %; nodes farther than 3 rho from a true edge "
            << 100. * double(false_nodes) / double(node_count) << " %; sampling " << t_sample << " s, detection and lines "
            << t_detect << " s" << std::endl;

  const Fandisk_measure m0 = measure_fandisk(mesh, s, pts, probes, corner_gap);
  const std::size_t cloud = pts.size();
  for (const auto& line : lines)
    for (const auto& nd : line.nodes) pts.push_back(PN(nd.position, nd.normal));
  const std::vector<PN> augmented = pts;
  bool ok = true;
  for (RV::Enhancement_mode mode : {RV::Enhancement_mode::SHARPEN, RV::Enhancement_mode::CAD}) {
    const bool cad = mode == RV::Enhancement_mode::CAD;
    const double target = cad ? 0.7 : 0.5;
    std::vector<PN> out = augmented;
    CGAL::Real_timer t;
    t.start();
    const auto res = CGAL::enhance_features<CGAL::Parallel_if_available_tag>(
      out, lines, RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_mode(mode).average_spacing(rho));
    t.stop();
    CHECK_MSG(res.success(), res.message);
    const std::vector<PN> result(out.begin(), out.begin() + std::ptrdiff_t(cloud));
    const Fandisk_measure m1 = measure_fandisk(mesh, s, result, probes, corner_gap);
    // the nodes (P' = P u Pf) of the true edges (within 3 rho of one, away from corners) to the true
    // edges (reported)
    double node0 = 0., node1 = 0.;
    std::size_t nn = 0;
    for (std::size_t i = cloud; i < out.size(); ++i) {
      if (mesh.distance_to_corners(v3(augmented[i].first)) <= corner_gap) continue;
      const double d0 = mesh.distance_to_sharp_edges(v3(augmented[i].first)), d1 = mesh.distance_to_sharp_edges(v3(out[i].first));
      if (!(d0 < 3. * rho)) continue;
      node0 += d0 * d0; node1 += d1 * d1; ++nn;
    }
    node0 = std::sqrt(node0 / double(nn)); node1 = std::sqrt(node1 / double(nn));
    const double red = 1. - m1.rms_band / m0.rms_band, red_all = 1. - m1.rms_all / m0.rms_all;
    std::cout << "  fandisk " << (cad ? "CAD" : "SHARPEN") << ": RMS to the mesh in the blurred band (" << m0.band << " points) "
              << m0.rms_band / rho << " -> " << m1.rms_band / rho << " rho (" << 100. * red << " % less, goal " << 100. * target
              << " %), incl. corners (" << m0.all << ") " << m0.rms_all / rho << " -> " << m1.rms_all / rho << " rho ("
              << 100. * red_all << " % less); normals to the nearest face normal mean " << m0.normal_mean << " -> "
              << m1.normal_mean << " deg, p90 " << m0.normal_p90 << " -> " << m1.normal_p90 << "; largest hole along the edges "
              << m0.gap / rho << " -> " << m1.gap / rho << " rho (faces " << m0.face_gap / rho << " -> " << m1.face_gap / rho
              << "); nodes of the true edges (" << nn << ") to them RMS "
              << node0 / rho << " -> " << node1 / rho << " rho; " << res.enhanced_points << " enhanced, " << t.time() << " s" << std::endl;
    if (const char* dir = std::getenv("RV3_DUMP_DIR")) {  // x0 y0 z0 (unblurred) x y z nx ny nz (input) x y z nx ny nz (result) band, distances to the mesh / rho before and after
      std::ofstream f(std::string(dir) + "/enhance_fandisk_" + (cad ? "cad" : "sharpen") + ".txt");
      f.precision(10);
      for (std::size_t i = 0; i < cloud; ++i)
        f << pt(s.sharp_points[i]) << " " << augmented[i].first << " " << augmented[i].second << " " << out[i].first << " "
          << out[i].second << " " << (mesh.distance_to_sharp_edges(s.sharp_points[i]) < s.blur_radius ? 1 : 0) << " "
          << mesh.distance(v3(augmented[i].first)) / rho << " " << mesh.distance(v3(out[i].first)) / rho << "\n";
      std::ofstream g(std::string(dir) + "/enhance_fandisk_lines.txt");
      for (std::size_t l = 0; l < lines.size(); ++l)
        for (const auto& nd : lines[l].nodes) g << l << " " << int(lines[l].type == RV::Feature_type::RIDGE) << " " << nd.position << "\n";
    }
    bool r = true;
    if (!(red >= target)) {
      std::cerr << "  fandisk: the RMS distance fell by " << 100. * red << " %, the goal is " << 100. * target << " %" << std::endl;
      r = false;
    }
    if (!(m1.normal_mean <= 0.5 * m0.normal_mean && m1.normal_p90 < m0.normal_p90)) {
      std::cerr << "  fandisk: the normals did not turn to the face normals" << std::endl;
      r = false;
    }
    const double hole_limit = (std::min)(1.5 * m0.face_gap, std::sqrt(2.) * (std::max)(m0.gap, m0.face_gap));
    if (!(m1.gap <= hole_limit)) {
      std::cerr << "  fandisk: a hole opened along the edges (" << m1.gap / rho << " rho at " << m1.gap_at << ", limit "
                << hole_limit / rho << " rho)" << std::endl;
      r = false;
    }
    ok = test::report(std::string("fandisk, ") + (cad ? "CAD" : "sharpen"), r) && ok;
  }
  return ok;
}

// (2c) fandisk sampled at random by area (20000 points) and moved onto the mesh blurred by a Gaussian of
// 2 rho (rv3_samples::random_blurred_sample(), exact normals of the blurred surface). Its narrow steps (two
// parallel sharp edges 2-3 rho apart) blur into one rounded bump whose side planes are nearly parallel
// and meet far away; there the restoration must leave the surface as it is rather than fling the points
// towards that far corner. Truth: the mesh. Bounds, for SHARPEN and CAD:
//  - no output point farther than 6 rho from the mesh: a point of a rounded edge lies at most
//    inner tan(phi / 4) from the corner of its two side planes (inner = the start of their fitting band,
//    3 rho in CAD), twice that for a rounding that is not circular, so at most 6 rho for any angle
//    (measured: 2.0 rho SHARPEN, 5.0 CAD; with targets beyond that bound allowed, 12 and 15 rho);
//  - the RMS distance of the points farther than 3 rho from every sharp edge at most twice the input's
//    (measured: 1.23x SHARPEN, 1.61x CAD; with far targets allowed, about 7x and 5x);
//  - the RMS distance within 3 rho of the sharp edges at least 30 % lower (measured: 43 %, 50 %).
bool test_fandisk_random()
{
  const std::string file = fandisk_file();
  if (file.empty()) return false;
  const rv3_samples::Reference_mesh mesh(file, 30.);
  const rv3_samples::Random_blurred_sample s = rv3_samples::random_blurred_sample(mesh, 20000, 2., 1);
  const double rho = s.spacing;
  std::vector<PN> pts;
  for (std::size_t i = 0; i < s.points.size(); ++i) pts.push_back(PN(pt(s.points[i]), vec(s.normals[i])));
  std::vector<RV::Feature_point<Sc> > features;
  CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
    pts, std::back_inserter(features), RV_np::point_map(Pmap()).normal_map(Nmap()).average_spacing(rho));
  std::vector<RV::Feature_line<Sc> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines), RV_np::average_spacing(rho));
  for (const auto& line : lines)
    for (const auto& nd : line.nodes) pts.push_back(PN(nd.position, nd.normal));
  // RMS distance to the mesh within and beyond 3 rho of the sharp edges, and the largest distance
  auto measure = [&](const std::vector<PN>& cloud, double& band, double& rest, double& worst) {
    double sb = 0., sr = 0.;
    std::size_t nb = 0, nr = 0;
    worst = 0.;
    for (const PN& p : cloud) {
      const double d = mesh.distance(v3(p.first));
      worst = (std::max)(worst, d);
      if (mesh.distance_to_sharp_edges(v3(p.first)) < 3. * rho) { sb += d * d; ++nb; } else { sr += d * d; ++nr; }
    }
    band = std::sqrt(sb / double((std::max)(nb, std::size_t(1))));
    rest = std::sqrt(sr / double((std::max)(nr, std::size_t(1))));
  };
  double band0, rest0, worst0;
  measure(pts, band0, rest0, worst0);
  std::cout << "  fandisk, random: " << s.points.size() << " points, rho " << rho << ", " << lines.size() << " lines; input: RMS "
            << band0 / rho << " rho within 3 rho of the sharp edges, " << rest0 / rho << " beyond, farthest " << worst0 / rho
            << " rho" << std::endl;
  bool ok = true;
  for (RV::Enhancement_mode mode : {RV::Enhancement_mode::SHARPEN, RV::Enhancement_mode::CAD}) {
    std::vector<PN> out = pts;
    const auto res = CGAL::enhance_features<CGAL::Parallel_if_available_tag>(
      out, lines, RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_mode(mode).average_spacing(rho));
    CHECK_MSG(res.success(), res.message);
    double band, rest, worst;
    measure(out, band, rest, worst);
    const bool r = worst <= 6. * rho && rest <= 2. * rest0 && band <= 0.7 * band0;
    std::cout << "    " << (mode == RV::Enhancement_mode::CAD ? "CAD" : "SHARPEN") << ": RMS " << band / rho
              << " rho within 3 rho (" << 100. * (1. - band / band0) << " % less, at least 30), " << rest / rho
              << " beyond (" << rest / rest0 << " x the input's, at most 2), farthest " << worst / rho << " rho (at most 6)"
              << (r ? "" : "  FAILED") << std::endl;
    ok = ok && r;
  }
  return ok;
}

// ------------------------------------------------------------------------------------------------
// (1b) free 3D versus z-only on the Gaussian ridge; the plain (not augmented) cloud

bool test_free_vs_z()
{
  const double h = 0.05;
  double lateral[2] = {0., 0.}, gaps[2] = {0., 0.}, gap0 = 0.;
  for (int mode = 0; mode < 2; ++mode) {
    Ridge_case rc = gaussian_ridge(h, 3, true);
    const double rho = rc.rho, delta = 3. * rho;
    const std::vector<PN> before = rc.pts;
    const auto res = CGAL::enhance_features(
      rc.pts, rc.lines,
      RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_amplitude(delta).average_spacing(rho)
        .enhancement_parameterization(mode == 0 ? RV::Enhancement_parameterization::Z_ONLY
                                                : RV::Enhancement_parameterization::FREE_3D));
    CHECK_MSG(res.success(), res.message);
    for (std::size_t i = 0; i < rc.cloud_size; ++i)
      lateral[mode] = (std::max)(lateral[mode], std::abs(rc.pts[i].first.x() - before[i].first.x()) / rho);
    const std::vector<PN> cloud0(before.begin(), before.begin() + std::ptrdiff_t(rc.cloud_size));
    const std::vector<PN> cloud1(rc.pts.begin(), rc.pts.begin() + std::ptrdiff_t(rc.cloud_size));
    gap0 = largest_gap(cloud0, 3. * delta, rc.y_end, h) / rho;
    gaps[mode] = largest_gap(cloud1, 3. * delta, rc.y_end, h) / rho;
    if (mode == 1) CHECK(res.unknowns > 2 * res.enhanced_points);  // three unknowns per point
  }
  std::cout << "  largest lateral (across the line) displacement: z-only " << lateral[0] << " rho, free 3D "
            << lateral[1] << " rho; largest hole in the projection " << gap0 << " rho -> z-only " << gaps[0]
            << ", free 3D " << gaps[1] << " rho" << std::endl;
  // z-only: the rotation optimisation of a straight symmetric ridge with exact normals leaves the
  // node normals at +z up to rounding, so x moves by rounding only
  CHECK(lateral[0] < 1e-6);
  CHECK(gaps[0] <= gap0 + 1e-9);
  // free 3D: the points slide across the line (Fig. 9(a) of the paper)
  CHECK(lateral[1] > 0.05);

  // the plain cloud (nodes not inserted): the points on the line rise by about delta as well
  Ridge_case rc = gaussian_ridge(h, 3, false);
  const double rho = rc.rho, delta = 3. * rho;
  const std::vector<PN> before = rc.pts;
  const auto res = CGAL::enhance_features(
    rc.pts, rc.lines, RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_amplitude(delta).average_spacing(rho));
  CHECK_MSG(res.success(), res.message);
  CHECK(res.inserted_nodes == rc.lines[0].nodes.size());
  double worst = 0.;
  for (std::size_t i = 0; i < rc.pts.size(); ++i)
    if (std::abs(before[i].first.x()) < 0.1 * h && std::abs(before[i].first.y()) < rc.y_end - 3. * delta)
      worst = (std::max)(worst, std::abs(rc.pts[i].first.z() - before[i].first.z() - delta) / delta);
  std::cout << "  plain cloud: displacement error of the points on the line max " << 100. * worst << " %" << std::endl;
  CHECK(worst <= 0.10);
  return true;
}

// ------------------------------------------------------------------------------------------------
// (3) rotation optimisation: a circular ridge z = A exp(-(r - R0)^2 / (2 s^2)), its line r = R0
// given with node normals turned about the tangent by random angles up to 15 degrees (noise)

// PCA normals of the points, k = 10 nearest
std::vector<Vector> pca_normals(const std::vector<PN>& pts, std::size_t k)
{
  typedef CGAL::Search_traits_3<Sc> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  std::vector<Point> p;
  for (const PN& q : pts) p.push_back(q.first);
  Knn::Tree tree(p.begin(), p.end());
  std::vector<Vector> out;
  for (const Point& q : p) {
    Knn search(tree, q, (unsigned int)k);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> nb;
    for (auto it = search.begin(); it != search.end(); ++it) nb.push_back(Eigen::Vector3d(it->first.x(), it->first.y(), it->first.z()));
    for (const auto& v : nb) mean += v;
    mean /= double(nb.size());
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (const auto& v : nb) c += (v - mean) * (v - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
    Vector n(es.eigenvectors()(0, 0), es.eigenvectors()(1, 0), es.eigenvectors()(2, 0));
    out.push_back(n.z() < 0. ? -n : n);
  }
  return out;
}

bool test_rotation(double noise_deg, double* fold)
{
  const double h = 0.04, R0 = 0.8, S = 0.25, AMP = 0.4;
  auto f = [&](double x, double y) { const double r = std::sqrt(x * x + y * y); return AMP * std::exp(-(r - R0) * (r - R0) / (2. * S * S)); };
  CGAL::Random rnd(11);
  std::vector<PN> pts;
  for (double x = -1.5; x <= 1.5 + 1e-9; x += h)
    for (double y = -1.5; y <= 1.5 + 1e-9; y += h) {
      const double px = x + 0.2 * h * rnd.get_double(-0.5, 0.5), py = y + 0.2 * h * rnd.get_double(-0.5, 0.5);
      const double r = std::sqrt(px * px + py * py), e = 1e-6;
      const double fr = (f(px + e, py) - f(px - e, py)) / (2. * e), fs = (f(px, py + e) - f(px, py - e)) / (2. * e);
      (void)r;
      pts.push_back(PN(Point(px, py, f(px, py)), unit(Vector(-fr, -fs, 1.))));
    }
  const double rho = spacing_of(pts), delta = 3. * rho;
  RV::Feature_line<Sc> line;
  line.is_closed = true;
  const int count = int(2. * PI * R0 / (0.5 * h));
  for (int k = 0; k < count; ++k) {
    const double a = 2. * PI * k / count, noise = noise_deg > 0. ? rnd.get_double(-noise_deg, noise_deg) * PI / 180. : 0.;
    RV::Feature_line_node<Sc> nd;
    nd.position = Point(R0 * std::cos(a), R0 * std::sin(a), AMP);
    nd.tangent = Vector(-std::sin(a), std::cos(a), 0.);
    const Vector b(std::cos(a), std::sin(a), 0.);  // across the line
    nd.normal = std::cos(noise) * Vector(0., 0., 1.) + std::sin(noise) * b;
    nd.arc_length = R0 * a;
    line.nodes.push_back(nd);
  }
  std::vector<RV::Feature_line<Sc> > lines(1, line);
  for (int rot = 0; rot < 2; ++rot) {
    std::vector<PN> out = pts;
    const auto res = CGAL::enhance_features(out, lines, RV_np::point_map(Pmap()).normal_map(Nmap())
                                                            .enhancement_amplitude(delta).average_spacing(rho)
                                                            .rotation_optimization(rot == 1));
    CHECK_MSG(res.success(), res.message);
    // fold measure: mean angle between the PCA normals (of the result) of neighbouring points of the
    // enhance region; folds between the strips of neighbouring nodes make them jump
    const std::vector<Vector> n = pca_normals(out, 10);
    typedef CGAL::Search_traits_3<Sc> Traits;
    typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
    std::vector<Point> p;
    for (const PN& q : out) p.push_back(q.first);
    Knn::Tree tree(p.begin(), p.end());
    std::map<Point, std::size_t> index;
    for (std::size_t i = 0; i < p.size(); ++i) index[p[i]] = i;
    double sum = 0.;
    std::size_t m = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double r = std::sqrt(pts[i].first.x() * pts[i].first.x() + pts[i].first.y() * pts[i].first.y());
      if (std::abs(r - R0) > 2. * delta) continue;
      Knn search(tree, p[i], 7);
      for (auto it = search.begin(); it != search.end(); ++it) {
        // index of the neighbour: the nearest input point (positions are unique)
        const std::size_t j = index.at(it->first);
        if (j == i) continue;
        sum += angle_deg(n[i], n[j]);
        ++m;
      }
    }
    fold[rot] = sum / double(m);
  }
  std::cout << "  circular ridge, node normals +-" << noise_deg << " deg noise, delta 3 rho: fold measure (mean normal jump between neighbours) "
            << "without rotation optimisation " << fold[0] << " deg, with " << fold[1] << " deg" << std::endl;
  return true;
}

// ------------------------------------------------------------------------------------------------
// (4) kernels, concurrency, Point_set_3, a user solver, cancellation, bad input

template <typename K>
bool test_kernel(const char* name, const std::vector<PN>& reference)
{
  typedef typename K::Point_3 KP;
  typedef typename K::Vector_3 KV;
  typedef std::pair<KP, KV> KPN;
  Ridge_case rc = gaussian_ridge(0.05, 3, true);
  std::vector<KPN> pts;
  for (const PN& p : rc.pts)
    pts.push_back(KPN(KP(p.first.x(), p.first.y(), p.first.z()), KV(p.second.x(), p.second.y(), p.second.z())));
  std::vector<RV::Feature_line<K> > lines(1);
  for (const auto& nd : rc.lines[0].nodes) {
    RV::Feature_line_node<K> n;
    n.position = KP(nd.position.x(), nd.position.y(), nd.position.z());
    n.tangent = KV(nd.tangent.x(), nd.tangent.y(), nd.tangent.z());
    n.normal = KV(nd.normal.x(), nd.normal.y(), nd.normal.z());
    n.arc_length = nd.arc_length;
    lines[0].nodes.push_back(n);
  }
  const auto res = CGAL::enhance_features(
    pts, lines,
    RV_np::point_map(CGAL::First_of_pair_property_map<KPN>()).normal_map(CGAL::Second_of_pair_property_map<KPN>())
      .enhancement_amplitude(3. * rc.rho).average_spacing(rc.rho));
  CHECK_MSG(res.success(), res.message);
  double worst = 0.;
  for (std::size_t i = 0; i < pts.size(); ++i)
    worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(
                                Point(CGAL::to_double(pts[i].first.x()), CGAL::to_double(pts[i].first.y()),
                                      CGAL::to_double(pts[i].first.z())), reference[i].first)));
  std::cout << "  " << name << ": largest difference to Simple_cartesian<double> " << worst << std::endl;
  CHECK(worst < 1e-9);  // the same double computation; only the final conversion differs
  return true;
}

// a user solver: Eigen's SparseLU through CGAL's traits, counting its calls
struct Counting_solver : CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType> >
{
  typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType> > Base;
  std::shared_ptr<int> calls = std::make_shared<int>(0);
  bool fail = false;
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    ++*calls;
    return !fail && Base::linear_solver(A, B, X, D);
  }
};

bool test_api()
{
  Ridge_case rc = gaussian_ridge(0.05, 3, true);
  const double rho = rc.rho, delta = 3. * rho;
  auto np = RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_amplitude(delta).average_spacing(rho);

  // reference, sequential
  std::vector<PN> ref = rc.pts;
  CHECK(CGAL::enhance_features<CGAL::Sequential_tag>(ref, rc.lines, np).success());
#ifdef CGAL_LINKED_WITH_TBB
  {
    std::vector<PN> par = rc.pts;
    CHECK(CGAL::enhance_features<CGAL::Parallel_tag>(par, rc.lines, np).success());
    CHECK(par == ref);  // the parallel part (affiliation) is exact per point
    std::cout << "  Parallel_tag: identical to Sequential_tag" << std::endl;
  }
#endif
  CHECK(test_kernel<Epick>("Epick", ref));
  CHECK(test_kernel<Epeck>("Epeck", ref));

  // a user-supplied solver gives the same result
  {
    std::vector<PN> p = rc.pts;
    Counting_solver solver;
    CHECK(CGAL::enhance_features(p, rc.lines, np.sparse_linear_solver(solver)).success());
    double worst = 0.;
    for (std::size_t i = 0; i < p.size(); ++i) worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(p[i].first, ref[i].first)));
    std::cout << "  user solver (SparseLU): " << *solver.calls << " solves, largest difference " << worst / rho << " rho" << std::endl;
    CHECK(*solver.calls == 2);  // rotation optimisation + enhancement
    CHECK(worst < 1e-8 * rho);
    // a failing solver: SOLVER_FAILED, nothing changed
    Counting_solver broken;
    broken.fail = true;
    std::vector<PN> q = rc.pts;
    CHECK(CGAL::enhance_features(q, rc.lines, np.sparse_linear_solver(broken)).status == RV::Enhancement_status::SOLVER_FAILED);
    CHECK(q == rc.pts);
  }

  // Point_set_3 through combine(), with the nodes inserted by augment_point_set()
  {
    typedef CGAL::Point_set_3<Point, Vector> Point_set;
    Point_set ps;
    ps.add_normal_map();
    for (std::size_t i = 0; i < rc.cloud_size; ++i) ps.insert(rc.pts[i].first, rc.pts[i].second);
    CHECK(RV::augment_point_set(ps, rc.lines) == rc.lines[0].nodes.size());
    const auto res = CGAL::enhance_features(ps, rc.lines, RV_np::combine(ps.parameters(),
                                            RV_np::enhancement_amplitude(delta).average_spacing(rho)));
    CHECK_MSG(res.success() && res.inserted_nodes == 0, res.message);
    std::size_t k = 0;
    double worst = 0.;
    for (Point_set::Index i : ps) worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(ps.point(i), ref[k++].first)));
    CHECK(worst < 1e-12);
    std::cout << "  Point_set_3 + combine(): same result" << std::endl;
  }

  // cancellation: at the first call and half-way; nothing changed
  for (double stop_at : {0., 0.6}) {
    std::vector<PN> p = rc.pts;
    int calls = 0;
    const std::function<bool(double)> cb = [&](double t) { ++calls; return t < stop_at; };
    const auto res = CGAL::enhance_features(p, rc.lines, np.callback(cb));
    CHECK(res.status == RV::Enhancement_status::CANCELLED);
    CHECK(p == rc.pts);
    CHECK(calls > 0);
  }
  {
    std::vector<PN> p = rc.pts;
    double last = -1.;
    bool increasing = true;
    const std::function<bool(double)> cb = [&](double t) { increasing = increasing && t >= last; last = t; return true; };
    CHECK(CGAL::enhance_features(p, rc.lines, np.callback(cb)).success());
    CHECK(increasing && last == 1.);
    CHECK(p == ref);
  }
  std::cout << "  cancellation: input unchanged" << std::endl;

  // bad input throws std::invalid_argument (the package's error policy), valid input without work
  // returns NOTHING_TO_ENHANCE; in both cases nothing changed
  auto expect = [&](const std::vector<RV::Feature_line<Sc> >& lines, const auto& params, RV::Enhancement_status st) {
    std::vector<PN> p = rc.pts;
    const auto res = CGAL::enhance_features(p, lines, params);
    if (res.status != st || !(p == rc.pts)) {
      std::cerr << "unexpected status " << int(res.status) << ": " << res.message << std::endl;
      return false;
    }
    return true;
  };
  // true when the call throws std::invalid_argument (and nothing else)
  auto throws = [](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument&) {
      return true;
    } catch (...) {
      return false;
    }
    return false;
  };
  auto rejected = [&](const std::vector<RV::Feature_line<Sc> >& lines, const auto& params) {
    std::vector<PN> p = rc.pts;
    const bool thrown = throws([&] { CGAL::enhance_features(p, lines, params); });
    if (!thrown || !(p == rc.pts)) {
      std::cerr << "bad input not rejected, or the points changed" << std::endl;
      return false;
    }
    return true;
  };
  const std::vector<RV::Feature_line<Sc> > none;
  std::vector<RV::Feature_line<Sc> > far = rc.lines;
  for (auto& nd : far[0].nodes) nd.position = nd.position + Vector(100., 0., 0.);
  std::vector<RV::Feature_line<Sc> > short_line = rc.lines;
  short_line[0].nodes.resize(1);
  std::vector<RV::Feature_line<Sc> > zero_normal = rc.lines;
  zero_normal[0].nodes[3].normal = Vector(0., 0., 0.);
  const RV::Enhancement_status NOTHING = RV::Enhancement_status::NOTHING_TO_ENHANCE;
  CHECK(expect(none, np, NOTHING));
  CHECK(expect(far, np, NOTHING));
  CHECK(rejected(short_line, np));
  CHECK(rejected(zero_normal, np));
  CHECK(rejected(rc.lines, np.enhancement_mode(RV::Enhancement_mode::SHARPEN).enhancement_amplitude(-delta)));
  CHECK(rejected(rc.lines, np.position_weight(0.)));
  CHECK(rejected(rc.lines, np.position_weight(1.5)));
  CHECK(rejected(rc.lines, np.position_weight(-0.1)));
  CHECK(rejected(rc.lines, RV_np::point_map(Pmap()).normal_map(Nmap())));  // conformal without amplitude
  CHECK(rejected(rc.lines, np.enhance_radius(0.3).maintain_radius(0.2)));
  CHECK(rejected(rc.lines, np.average_spacing(-1.)));
  {
    std::vector<PN> empty;
    CHECK(throws([&] { CGAL::enhance_features(empty, rc.lines, np); }));
    std::vector<PN> p = rc.pts;
    p[5].second = Vector(0., 0., 0.);
    const std::vector<PN> copy = p;
    CHECK(throws([&] { CGAL::enhance_features(p, rc.lines, np); }) && p == copy);
    std::vector<PN> q = rc.pts;
    q[5].first = Point(std::nan(""), 0., 0.);
    const std::vector<PN> q_copy = q;
    CHECK(throws([&] { CGAL::enhance_features(q, rc.lines, np); }) && q.size() == q_copy.size());
    for (std::size_t i = 0; i < q.size(); ++i)  // NaN != NaN: compare the bits
      CHECK(std::memcmp(&q[i], &q_copy[i], sizeof(PN)) == 0);
  }
  // lambda = 1 is allowed: only the positions count, the nodes reach delta exactly
  {
    std::vector<PN> p = rc.pts;
    CHECK(CGAL::enhance_features(p, rc.lines, np.position_weight(1.)).success());
    double worst = 0.;
    for (std::size_t i = rc.cloud_size; i < p.size(); ++i)
      worst = (std::max)(worst, std::abs(p[i].first.z() - rc.pts[i].first.z() - delta));
    CHECK(worst < 1e-6 * delta);
  }
  std::cout << "  bad input: std::invalid_argument or the documented status, input unchanged" << std::endl;
  return true;
}

// ------------------------------------------------------------------------------------------------
// (1c) dense lines: two parallel Gaussian ridges 0.4 apart (about 7 rho), adaptive regions

// Issue 6: geo-referenced offsets and unit changes. The ridge (points, line, amplitude, spacing)
// moved by t = (1e6, -2e6, 5e5) and scaled by s in {1e-3, 1, 1e3} must be enhanced to the same
// result, moved and scaled, in CONFORMAL and SHARPEN mode. Coordinates near 1e6 are rounded to about
// 1e6 * 1.1e-16 on input; relative to the spacing (rho * s) that is the precision any method can reach,
// and the bound allows 100 times it (the least-squares solve amplifies input perturbations by the
// system's condition, measured below 10 here). Without offset the results agree to rounding (1e-9 rho).
bool test_offset_and_scale()
{
  const Ridge_case rc = gaussian_ridge(0.05, 3, true);
  const double rho = rc.rho;
  for (const RV::Enhancement_mode mode : {RV::Enhancement_mode::CONFORMAL, RV::Enhancement_mode::SHARPEN}) {
    const double delta = mode == RV::Enhancement_mode::CONFORMAL ? 3. * rho : 0.;
    std::vector<PN> ref = rc.pts;
    CHECK(CGAL::enhance_features(ref, rc.lines, RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_mode(mode)
                                                  .enhancement_amplitude(delta).average_spacing(rho)).success());
    for (const double scale : {1e-3, 1., 1e3})
      for (const double offset : {0., 1e6}) {
        const Vector t = offset * Vector(1., -2., 0.5);
        std::vector<PN> pts = rc.pts;
        for (PN& p : pts) p.first = CGAL::ORIGIN + scale * (p.first - CGAL::ORIGIN) + t;
        std::vector<RV::Feature_line<Sc> > lines = rc.lines;
        for (auto& line : lines)
          for (auto& nd : line.nodes) {
            nd.position = CGAL::ORIGIN + scale * (nd.position - CGAL::ORIGIN) + t;
            nd.arc_length *= scale;
          }
        const auto res = CGAL::enhance_features(pts, lines, RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_mode(mode)
                                                              .enhancement_amplitude(delta * scale).average_spacing(rho * scale));
        CHECK_MSG(res.success(), res.message);
        double worst = 0.;
        std::vector<double> angles;
        for (std::size_t i = 0; i < pts.size(); ++i) {
          const Point back = CGAL::ORIGIN + (pts[i].first - t - CGAL::ORIGIN) / scale;
          worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(back, ref[i].first)) / rho);
          angles.push_back(angle_deg(pts[i].second, ref[i].second));
        }
        std::sort(angles.begin(), angles.end());
        const double input_rounding = offset * 1.1e-16 / (rho * scale);
        const double bound = offset > 0. ? 100. * input_rounding : 1e-9;
        const double p995 = angles[std::size_t(0.995 * double(angles.size() - 1))];
        std::cout << "  " << (mode == RV::Enhancement_mode::CONFORMAL ? "CONFORMAL" : "SHARPEN") << ", scale " << scale
                  << " offset " << offset << ": largest change " << worst << " rho (bound " << bound << "), normals p99.5 "
                  << p995 << " deg, max " << angles.back() << " deg" << std::endl;
        CHECK(worst <= bound);
        // A normal perturbed like the positions turns by about their relative change (rad; 100x allowed
        // as for the positions). The achieved normals also depend on which k nearest neighbours a point
        // has: the line nodes are equidistant by construction, and rounding decides such exact ties
        // differently, one neighbour swapped (measured: 2 of the 3054 normals turn by up to 2.2 deg).
        CHECK(p995 <= 57.3 * 100. * bound && angles.back() <= 5.);
      }
  }
  return true;
}

bool test_adaptive()
{
  const double h = 0.05, sep = 0.2, S = 0.08, AMP = 0.1;
  auto f = [&](double x) { return AMP * (std::exp(-(x - sep) * (x - sep) / (2. * S * S)) + std::exp(-(x + sep) * (x + sep) / (2. * S * S))); };
  auto fx = [&](double x) {
    return AMP * (-(x - sep) / (S * S) * std::exp(-(x - sep) * (x - sep) / (2. * S * S)) -
                  (x + sep) / (S * S) * std::exp(-(x + sep) * (x + sep) / (2. * S * S)));
  };
  CGAL::Random rnd(17);
  std::vector<PN> pts;
  for (double x = -1.; x <= 1. + 1e-9; x += h)
    for (double y = -1.; y <= 1. + 1e-9; y += h) {
      const double px = x + 0.2 * h * rnd.get_double(-0.5, 0.5), py = y + 0.2 * h * rnd.get_double(-0.5, 0.5);
      pts.push_back(PN(Point(px, py, f(px)), unit(Vector(-fx(px), 0., 1.))));
    }
  const std::size_t cloud = pts.size();
  const double rho = spacing_of(pts);
  std::vector<RV::Feature_line<Sc> > lines(2);
  for (int l = 0; l < 2; ++l) {
    const double x0 = l == 0 ? -sep : sep;
    for (double y = -0.6; y <= 0.6 + 1e-9; y += 0.5 * h) {
      RV::Feature_line_node<Sc> nd;
      nd.position = Point(x0, y, f(x0));
      nd.tangent = Vector(0., 1., 0.);
      nd.normal = Vector(0., 0., 1.);
      nd.arc_length = y + 0.6;
      lines[l].nodes.push_back(nd);
      pts.push_back(PN(nd.position, nd.normal));
    }
  }
  const std::vector<PN> before = pts;
  // the adaptive enhance radius r/3 is only about 1.2 rho here: with the default lambda = 0.5 the
  // normal rows of the few points between the nodes and the maintain region hold the nodes back
  // (17 % short on average); lambda = 0.95 brings them within 10 % on average (single nodes deviate
  // more: r, hence the amplitude, varies from node to node)
  for (double lambda : {0.5, 0.95}) {
  pts = before;
  const auto res = CGAL::enhance_features(pts, lines, RV_np::point_map(Pmap()).normal_map(Nmap()).adaptive_regions(true)
                                                        .enhancement_amplitude(1.).average_spacing(rho)
                                                        .position_weight(lambda));
  CHECK_MSG(res.success(), res.message);
  // the regions stop half-way: points near the middle line x = 0 (beyond r/3 of both lines) keep
  // their positions; the nodes rise by their own amplitude r/5 (mean_amplitude), within 10 %
  const double amp = res.mean_amplitude;
  std::size_t middle_moved = 0;
  for (std::size_t i = 0; i < cloud; ++i)
    if (std::abs(before[i].first.x()) < 0.5 * h && !(pts[i] == before[i])) ++middle_moved;
  // the amplitude varies from node to node (r does): compare the mean node displacement with the
  // mean amplitude, and report the largest deviation
  double worst = 0., mean = 0.;
  std::size_t m = 0;
  for (std::size_t i = cloud; i < pts.size(); ++i)
    if (std::abs(before[i].first.y()) < 0.4) {
      worst = (std::max)(worst, std::abs(pts[i].first.z() - before[i].first.z() - amp) / amp);
      mean += pts[i].first.z() - before[i].first.z();
      ++m;
    }
  mean /= double(m);
  std::cout << "    mean node displacement / mean amplitude " << mean / amp << std::endl;
  std::cout << "  adaptive regions, ridges " << 2. * sep / rho << " rho apart, lambda " << lambda
            << ": mean amplitude r/5 = " << amp / rho << " rho, node displacement error max " << 100. * worst
            << " %, moved points on the middle line " << middle_moved << std::endl;
  CHECK(middle_moved == 0);
  CHECK(amp > 0.3 * rho && amp < sep / 5. * 1.5);  // r is about the half distance between the lines
  if (lambda > 0.5) CHECK(std::abs(mean / amp - 1.) <= 0.10);
  }
  return true;
}

// Issue 16: a stray point far from the cloud changes neither the lines nor the enhancement. The
// rounded box (fillets 3 rho) with one point 10^3 bounding-box diagonals away, defaults throughout
// (no average_spacing: the one that the stray point would spoil): as many lines as without it, the
// stray point unchanged bit for bit, and the RMS distance to the sharp box near the edges within
// 0.01 rho of the run without it (the input's is 0.42 rho; the runs may differ a little: the box's
// bounding-box centre, the origin of the working copies, moves with the stray point and with it the
// grid of the coarser scales. Measured: identical).
/*
  Empty and degenerate results through every library entry (issue 16 item 4; the manual's table of
  bad input): on a plane the detection writes no feature point; the line extraction makes no line from
  no feature point, from one or from two; the enhancement with no line, or with a line far from the
  cloud, returns NOTHING_TO_ENHANCE (CAD mode: the default CONFORMAL mode asks for an amplitude
  first) and leaves the cloud bit for bit as it was; augment_point_set()
  adds nothing for no feature point and no line.
*/
bool test_empty_results()
{
  std::vector<PN> plane;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) plane.push_back(PN(Point(0.01 * i, 0.01 * j, 0.), Vector(0., 0., 1.)));
  std::vector<RV::Feature_point<Sc> > features;
  CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(plane, std::back_inserter(features),
                                                          RV_np::point_map(Pmap()).normal_map(Nmap()));
  CHECK(features.empty());
  RV::Feature_point<Sc> f;
  f.position = Point(0.1, 0.1, 0.);
  f.normal = Vector(0., 0., 1.);
  f.tangent = Vector(1., 0., 0.);
  std::size_t made[3];
  for (std::size_t n = 0; n < 3; ++n) {
    std::vector<RV::Feature_point<Sc> > few;
    for (std::size_t k = 0; k < n; ++k) {
      few.push_back(f);
      few.back().position = Point(0.1 + 0.01 * double(k), 0.1, 0.);
      few.back().source_index = k;
    }
    std::vector<RV::Feature_line<Sc> > lines;
    CGAL::extract_ridge_valley_lines(few, std::back_inserter(lines));
    made[n] = lines.size();
    CHECK(lines.empty());
  }
  RV::Feature_line<Sc> far_line;
  for (int k = 0; k < 2; ++k) {
    RV::Feature_line_node<Sc> nd;
    nd.position = Point(0.1 * k, 0., 100.);
    nd.tangent = Vector(1., 0., 0.);
    nd.normal = Vector(0., 0., 1.);
    nd.arc_length = 0.1 * k;
    far_line.nodes.push_back(nd);
  }
  const std::vector<RV::Feature_line<Sc> > no_line, far(1, far_line);
  RV::Enhancement_status status[2];
  bool unchanged = true;
  for (int k = 0; k < 2; ++k) {
    std::vector<PN> pts = plane;
    status[k] = CGAL::enhance_features<CGAL::Sequential_tag>(pts, k == 0 ? no_line : far,
                                                             RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_mode(RV::Enhancement_mode::CAD)).status;
    unchanged = unchanged && pts == plane;
    CHECK(status[k] == RV::Enhancement_status::NOTHING_TO_ENHANCE);
  }
  CHECK(unchanged);
  CGAL::Point_set_3<Point> ps;
  ps.add_normal_map();
  for (const PN& p : plane) ps.insert(p.first, p.second);
  const std::size_t added_points = CGAL::Ridge_valley_3::augment_point_set(ps, std::vector<RV::Feature_point<Sc> >());
  const std::size_t added_lines = CGAL::Ridge_valley_3::augment_point_set(ps, no_line);
  CHECK(added_points == 0 && added_lines == 0 && ps.size() == plane.size());
  std::cout << "  plane: " << features.size() << " feature points; lines from 0 / 1 / 2 feature points: " << made[0]
            << " / " << made[1] << " / " << made[2] << "; enhancement with no line / a far line: "
            << (status[0] == RV::Enhancement_status::NOTHING_TO_ENHANCE ? "NOTHING_TO_ENHANCE" : "OTHER") << " / "
            << (status[1] == RV::Enhancement_status::NOTHING_TO_ENHANCE ? "NOTHING_TO_ENHANCE" : "OTHER")
            << ", cloud " << (unchanged ? "unchanged" : "CHANGED") << "; augment_point_set() adds " << added_points
            << " / " << added_lines << " points" << std::endl;
  return true;
}

bool test_far_stray_point()
{
  const double A[3] = {0.6, 0.45, 0.35}, s = 0.03;
  const double rho = spacing_of(rounded_box(A, 0.05, s, 5).pts);
  const double R = 3. * rho;
  const Tagged box = rounded_box(A, R, s, 5);
  const double diag = 2. * std::sqrt((A[0] + R) * (A[0] + R) + (A[1] + R) * (A[1] + R) + (A[2] + R) * (A[2] + R));
  const PN stray(Point(0.1, 0.2, 1e3 * diag), Vector(0., 0., 1.));
  // 1 % uniform outliers in the bounding box, random normals; "far": farther than 3 rho from every
  // sample of the box (at least 2.5 rho from its surface), which internal/Input/Stray_points.h leaves out:
  // they must not move
  std::vector<PN> outliers;
  std::vector<char> far;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (std::size_t k = 0; k < box.pts.size() / 100; ++k) {
    const Point p(u(gen) * (A[0] + R), u(gen) * (A[1] + R), u(gen) * (A[2] + R));
    double d2 = std::numeric_limits<double>::infinity();
    for (const PN& q : box.pts) d2 = (std::min)(d2, CGAL::squared_distance(p, q.first));
    far.push_back(d2 > 9. * rho * rho);
    outliers.push_back(PN(p, Vector(u(gen), u(gen), 1.)));
  }
  std::size_t line_count[3] = {0, 0, 0}, far_moved = 0, far_count = 0;
  double rms[3] = {0., 0., 0.};
  bool stray_kept = true;
  for (int k = 0; k < 3; ++k) {
    std::vector<PN> pts = box.pts;
    if (k == 1) pts.push_back(stray);
    if (k == 2) pts.insert(pts.end(), outliers.begin(), outliers.end());
    std::vector<RV::Feature_point<Sc> > features;
    CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
      pts, std::back_inserter(features), RV_np::point_map(Pmap()).normal_map(Nmap()));
    std::vector<RV::Feature_line<Sc> > lines;
    CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));
    line_count[k] = lines.size();
    const auto res = CGAL::enhance_features<CGAL::Parallel_if_available_tag>(
      pts, lines, RV_np::point_map(Pmap()).normal_map(Nmap()).enhancement_mode(RV::Enhancement_mode::CAD));
    CHECK_MSG(res.success(), res.message);
    if (k == 1) stray_kept = pts.back() == stray;
    if (k == 2)
      for (std::size_t j = 0; j < outliers.size(); ++j)
        if (far[j]) { ++far_count; far_moved += pts[box.pts.size() + j] != outliers[j]; }
    rms[k] = measure_box(box, std::vector<PN>(pts.begin(), pts.begin() + std::ptrdiff_t(box.pts.size())), A, R, rho).rms_edges;
  }
  std::cout << "  stray point 10^3 diagonals away: lines " << line_count[0] << " -> " << line_count[1]
            << ", CAD RMS near the edges " << rms[0] / rho << " -> " << rms[1] / rho << " rho, stray point "
            << (stray_kept ? "unchanged" : "MOVED") << std::endl;
  std::cout << "  1 % uniform outliers (" << outliers.size() << ", " << far_count << " farther than 3 rho): lines "
            << line_count[0] << " -> " << line_count[2] << ", CAD RMS near the edges " << rms[0] / rho << " -> "
            << rms[2] / rho << " rho, far outliers moved: " << far_moved << std::endl;
  CHECK(line_count[1] == line_count[0]);
  CHECK(stray_kept);
  CHECK(std::abs(rms[1] - rms[0]) <= 0.01 * rho);
  CHECK(line_count[2] == line_count[0]);
  CHECK(far_moved == 0);
  // the outliers within about 1.5 rho of the surface are not told from noise of that size and enter
  // the fits: the CAD recovery must still reach the package's goal for the rounded box, 0.1 rho
  CHECK(rms[2] <= 0.1 * rho);
  return true;
}

int main(int argc, char** argv)
{
  // an argument runs only the cases whose name contains it (e.g. "noisy"), for diagnosis
  const std::string only = argc > 1 ? argv[1] : "";
  auto want = [&](const std::string& name) { return only.empty() || name.find(only) != std::string::npos; };
  bool ok = true;
  CGAL::Real_timer total;
  total.start();
  if (want("conformal")) ok = test::report("conformal", test_conformal()) && ok;
  if (want("free 3D vs z-only")) ok = test::report("free 3D vs z-only", test_free_vs_z()) && ok;
  if (want("adaptive regions")) ok = test::report("adaptive regions", test_adaptive()) && ok;
  if (want("kernels, solver, callback, bad input")) ok = test::report("kernels, solver, callback, bad input", test_api()) && ok;
  if (want("offset and scale")) ok = test::report("offset and scale", test_offset_and_scale()) && ok;
  if (want("far stray point")) ok = test::report("far stray point", test_far_stray_point()) && ok;
  if (want("empty results")) ok = test::report("empty results", test_empty_results()) && ok;
  if (want("rotation optimisation")) {
    // the fold measure of the noise-free line is the reference: noise adds folds, the rotation
    // optimisation must remove at least three quarters of that excess
    double clean[2] = {0., 0.}, noisy[2] = {0., 0.};
    bool r = test_rotation(0., clean) && test_rotation(15., noisy);
    const double excess_without = noisy[0] - clean[0], excess_with = noisy[1] - clean[0];
    std::cout << "  excess fold over the noise-free line: without rotation optimisation " << excess_without
              << " deg, with " << excess_with << " deg" << std::endl;
    r = r && excess_without > 0. && excess_with <= 0.25 * excess_without;
    ok = test::report("rotation optimisation", r) && ok;
  }
  if (want("sharpen, noisy")) ok = test::report("sharpen, noisy", test_box(RV::Enhancement_mode::SHARPEN, 3., 0.5, 0.1)) && ok;
  if (want("CAD, noisy")) ok = test::report("CAD, noisy", test_box(RV::Enhancement_mode::CAD, 3., 0.7, 0.1)) && ok;
  for (double fillet : {2., 3.}) {
    if (want("sharpen")) ok = test::report("sharpen", test_box(RV::Enhancement_mode::SHARPEN, fillet, 0.5)) && ok;
    if (want("CAD")) ok = test::report("CAD", test_box(RV::Enhancement_mode::CAD, fillet, 0.7)) && ok;
  }
  // fandisk: 80000 points (rho about 0.0058 for its 1 x 0.5 x 1 size, see (2b)), blurred over 3 rho
  if (want("fandisk (sharpen and CAD)")) ok = test::report("fandisk (sharpen and CAD)", test_fandisk(80000, 3.)) && ok;
  if (want("fandisk, random")) ok = test::report("fandisk, random", test_fandisk_random()) && ok;
  total.stop();
  std::cout << "total " << total.time() << " s" << std::endl;
  std::cout << (ok ? "OK" : "FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
