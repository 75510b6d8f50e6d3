// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Baselines of bench_detection_quality (see detection_quality_baselines.h and ../README.md,
// section "Detection quality"). Orientation convention: every Monge form is made to comply with the
// INWARD analytic normal, so that CGAL's principal curvatures (positive where the surface bends towards
// the normal) are positive on convex crests, as the package's mean curvature is with outward normals.
// The analytic normals are used for that sign only; curvatures, directions and meshes come from the
// (noisy) points.

#include "detection_quality_baselines.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Ridges.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>
#include <CGAL/vcm_estimate_edges.h>
#include <CGAL/vcm_estimate_normals.h>

#include <boost/iterator/counting_iterator.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace quality {
namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor Vertex;

// 99th percentile of |v| over the points outside the border band (the open border of a height field
// has the largest jet curvatures and VCM ratios: a percentile over all points would be set by it)
double interior_q99(const Case& c, const Cloud& cloud, const std::vector<double>& v)
{
  std::vector<double> a;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P3 p = {cloud.samples[i].p[0], cloud.samples[i].p[1], cloud.samples[i].p[2]};
    if (!in_band(c, p)) a.push_back(std::abs(v[i]));
  }
  return quantile(a, 0.99);
}

std::string fmt(double v, const char* f = "%.3g")
{
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Per-point Monge fields: principal curvatures (k1 >= k2), extremalities b0, b3 and principal directions.
struct Monge_fields
{
  std::vector<double> k1, k2, b0, b3;
  std::vector<Vector> d1, d2;
};

Monge_fields monge_fields(const std::vector<Point>& pts, const std::vector<Vector>& inward, std::size_t k)
{
  typedef CGAL::Search_traits_3<K> Base;
  typedef CGAL::Pointer_property_map<Point>::const_type Ppmap;
  typedef CGAL::Search_traits_adapter<std::size_t, Ppmap, Base> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  const Ppmap ppmap = CGAL::make_property_map(pts);
  Knn::Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(pts.size()),
                 Knn::Tree::Splitter(), Traits(ppmap));
  tree.build();
  const Knn::Distance distance(ppmap);
  const std::size_t n = pts.size();
  Monge_fields m;
  m.k1.resize(n); m.k2.resize(n); m.b0.resize(n); m.b3.resize(n); m.d1.resize(n); m.d2.resize(n);
  CGAL::Monge_via_jet_fitting<K> fitter;
  std::vector<Point> nb;
  for (std::size_t i = 0; i < n; ++i) {
    nb.clear();
    nb.push_back(pts[i]);  // the Monge form is expanded at the first point
    Knn search(tree, pts[i], unsigned(k + 1), 0, true, distance);
    for (auto it = search.begin(); it != search.end() && nb.size() < k; ++it)
      if (it->first != i) nb.push_back(pts[it->first]);
    CGAL::Monge_via_jet_fitting<K>::Monge_form f = fitter(nb.begin(), nb.end(), 4, 3);
    f.comply_wrt_given_normal(inward[i]);
    m.k1[i] = f.principal_curvatures(0);
    m.k2[i] = f.principal_curvatures(1);
    m.b0[i] = f.third_order_coefficients(0);
    m.b3[i] = f.third_order_coefficients(3);
    m.d1[i] = f.maximal_principal_direction();
    m.d2[i] = f.minimal_principal_direction();
  }
  return m;
}

// Thresholding: every point whose curvature value v has |v| >= t x (99th percentile of |v|) is
// detected, as a ridge if v > 0 (convex), a valley otherwise.
void threshold_rows(const Case& c, const Cloud& cloud, const std::vector<double>& v, const std::string& method,
                    const std::vector<double>& ts, double seconds, std::vector<Row>& rows)
{
  std::vector<double> a(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) a[i] = std::abs(v[i]);
  const double q99 = interior_q99(c, cloud, v);
  for (double t : ts) {
    std::vector<Detection> det;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (a[i] >= t * q99) {
        Detection d;
        for (int k = 0; k < 3; ++k) d.p[std::size_t(k)] = cloud.samples[i].p[k];
        d.type = v[i] > 0. ? RIDGE : VALLEY;
        det.push_back(d);
      }
    Row r{c.name, cloud.noise, method, fmt(t, "%.2f") + "xQ99", score(c, det, true), seconds,
          "T=" + fmt(t * q99)};
    print_row(r);
    rows.push_back(r);
  }
}

// The triangulation Ridges_3 runs on: the parameter grid of a height field, or CGAL's advancing-front
// reconstruction of a closed cloud. vsrc[v] = index of the point that vertex v carries.
bool build_mesh(const Case& c, const std::vector<Point>& pts, Mesh& mesh, std::vector<std::size_t>& vsrc, std::string& note)
{
  const std::size_t n = pts.size();
  if (c.nx > 0) {
    for (std::size_t i = 0; i < n; ++i) { mesh.add_vertex(pts[i]); vsrc.push_back(i); }
    auto v = [&](int i, int j) { return Vertex(Mesh::size_type(i * (c.ny + 1) + j)); };
    for (int i = 0; i < c.nx; ++i)
      for (int j = 0; j < c.ny; ++j) {  // counterclockwise in (x, y): upward normals
        mesh.add_face(v(i, j), v(i + 1, j), v(i + 1, j + 1));
        mesh.add_face(v(i, j), v(i + 1, j + 1), v(i, j + 1));
      }
    note = "grid triangulation";
    return true;
  }
  std::vector<std::array<std::size_t, 3> > facets;
  CGAL::advancing_front_surface_reconstruction(pts.begin(), pts.end(), std::back_inserter(facets));
  std::vector<Point> soup(pts);
  std::vector<std::vector<std::size_t> > polygons;
  for (const auto& f : facets) polygons.push_back(std::vector<std::size_t>(f.begin(), f.end()));
  CGAL::Polygon_mesh_processing::orient_polygon_soup(soup, polygons);  // may duplicate non-manifold points (appended)
  std::map<Point, std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i) index_of.emplace(pts[i], i);
  for (std::size_t i = 0; i < soup.size(); ++i) {
    mesh.add_vertex(soup[i]);
    vsrc.push_back(i < n ? i : index_of[soup[i]]);
  }
  std::size_t failed = 0;
  for (const auto& p : polygons)
    if (mesh.add_face(Vertex(Mesh::size_type(p[0])), Vertex(Mesh::size_type(p[1])), Vertex(Mesh::size_type(p[2]))) ==
        Mesh::null_face())
      ++failed;
  note = "advancing-front mesh: " + std::to_string(mesh.number_of_faces()) + " faces";
  if (failed) note += " (" + std::to_string(failed) + " non-manifold faces dropped)";
  return mesh.number_of_faces() > 0;
}

void ridges_rows(const Case& c, const Cloud& cloud, const std::vector<Point>& pts, const Monge_fields& m,
                 const std::string& method, const std::vector<double>& strengths, double monge_seconds,
                 std::vector<Row>& rows)
{
  CGAL::Real_timer timer;
  timer.start();
  Mesh mesh;
  std::vector<std::size_t> vsrc;
  std::string mesh_note;
  if (!build_mesh(c, pts, mesh, vsrc, mesh_note)) {
    std::printf("# %s %s %s: no mesh\n", c.name.c_str(), cloud.noise.c_str(), method.c_str());
    return;
  }
  auto k1 = mesh.add_property_map<Vertex, double>("v:k1", 0.).first;
  auto k2 = mesh.add_property_map<Vertex, double>("v:k2", 0.).first;
  auto b0 = mesh.add_property_map<Vertex, double>("v:b0", 0.).first;
  auto b3 = mesh.add_property_map<Vertex, double>("v:b3", 0.).first;
  auto P1 = mesh.add_property_map<Vertex, double>("v:P1", 0.).first;  // unused with Ridge_order_3
  auto P2 = mesh.add_property_map<Vertex, double>("v:P2", 0.).first;
  auto d1 = mesh.add_property_map<Vertex, Vector>("v:d1", Vector(0., 0., 0.)).first;
  auto d2 = mesh.add_property_map<Vertex, Vector>("v:d2", Vector(0., 0., 0.)).first;
  std::vector<double> kmax(pts.size(), 0.);
  for (std::size_t i = 0; i < pts.size(); ++i) kmax[i] = (std::max)(std::abs(m.k1[i]), std::abs(m.k2[i]));
  for (Vertex v : mesh.vertices()) {
    const std::size_t s = vsrc[v.idx()];
    put(k1, v, m.k1[s]); put(k2, v, m.k2[s]); put(b0, v, m.b0[s]); put(b3, v, m.b3[s]);
    put(d1, v, m.d1[s]); put(d2, v, m.d2[s]);
  }
  typedef CGAL::Ridge_line<Mesh> Ridge_line;
  std::vector<Ridge_line*> lines;
  CGAL::compute_max_ridges(mesh, k1, k2, b0, b3, d1, d2, P1, P2, std::back_inserter(lines), CGAL::Ridge_order_3);
  CGAL::compute_min_ridges(mesh, k1, k2, b0, b3, d1, d2, P1, P2, std::back_inserter(lines), CGAL::Ridge_order_3);
  timer.stop();
  const double q99 = interior_q99(c, cloud, kmax);

  // Each kept line: its crossing points, type and strength. A convex crest is a maximum of k1 > 0
  // (MAX_ELLIPTIC_RIDGE), a concave valley a minimum of k2 < 0 (MIN_ELLIPTIC_RIDGE); hyperbolic ridges
  // (k1 minimal, k2 maximal along the curvature line: between features) and crest ridges are dropped.
  struct Kept { std::vector<P3> pts; int type; double strength; };
  std::vector<Kept> kept;
  std::size_t hyperbolic = 0, wrong_sign = 0;
  for (Ridge_line* l : lines) {
    const CGAL::Ridge_type t = l->line_type();
    const bool max_line = t == CGAL::MAX_ELLIPTIC_RIDGE || t == CGAL::MAX_HYPERBOLIC_RIDGE || t == CGAL::MAX_CREST_RIDGE;
    if (t != CGAL::MAX_ELLIPTIC_RIDGE && t != CGAL::MIN_ELLIPTIC_RIDGE) { ++hyperbolic; continue; }
    Kept k;
    k.type = max_line ? RIDGE : VALLEY;
    k.strength = l->strength();
    double ksum = 0.;
    for (const auto& hc : *l->line()) {
      const Vertex p = source(hc.first, mesh), q = target(hc.first, mesh);
      const double w = hc.second;
      const Point a = mesh.point(p), b = mesh.point(q);
      k.pts.push_back(P3{w * a.x() + (1. - w) * b.x(), w * a.y() + (1. - w) * b.y(), w * a.z() + (1. - w) * b.z()});
      ksum += max_line ? w * get(k1, p) + (1. - w) * get(k1, q) : w * get(k2, p) + (1. - w) * get(k2, q);
    }
    if (k.pts.empty() || (max_line ? ksum <= 0. : ksum >= 0.)) { ++wrong_sign; continue; }
    kept.push_back(k);
  }
  for (Ridge_line* l : lines) delete l;
  const std::string note = mesh_note + "; " + std::to_string(lines.size()) + " lines, " + std::to_string(hyperbolic) +
                           " hyperbolic/crest and " + std::to_string(wrong_sign) + " of the wrong curvature sign dropped";
  for (double s : strengths) {
    std::vector<Detection> det;
    std::size_t count = 0;
    for (const Kept& k : kept) {
      if (k.strength < s * c.rho * q99) continue;
      ++count;
      for (std::size_t i = 0; i + 1 < k.pts.size() || (i == 0 && k.pts.size() == 1); ++i) {  // every rho/2
        const P3& a = k.pts[i];
        const P3& b = k.pts.size() > 1 ? k.pts[i + 1] : a;
        const int steps = (std::max)(1, int(std::ceil(std::sqrt(dist2(a, b)) / (0.5 * c.rho))));
        for (int j = 0; j < steps || (j == steps && i + 2 >= k.pts.size()); ++j) {
          const double u = double(j) / steps;
          Detection d;
          for (int x = 0; x < 3; ++x) d.p[std::size_t(x)] = (1. - u) * a[std::size_t(x)] + u * b[std::size_t(x)];
          d.type = k.type;
          det.push_back(d);
        }
      }
    }
    Row r{c.name, cloud.noise, method, "S>=" + fmt(s, "%.0f") + "xrhoQ99", score(c, det, true),
          monge_seconds + timer.time(), std::to_string(count) + " lines kept; " + note};
    print_row(r);
    rows.push_back(r);
  }
}

} // namespace

std::vector<Row> run_baselines(const Case& c, const Cloud& cloud, const Baseline_options& opt)
{
  std::vector<Row> rows;
  std::vector<Point> pts;
  std::vector<Vector> inward;
  for (const bench::Sample& s : cloud.samples) {
    pts.push_back(Point(s.p[0], s.p[1], s.p[2]));
    inward.push_back(Vector(-s.n[0], -s.n[1], -s.n[2]));
  }
  if (opt.jet || opt.ridges)
    for (std::size_t k : opt.jet_k) {
      CGAL::Real_timer timer;
      timer.start();
      const Monge_fields m = monge_fields(pts, inward, k);
      timer.stop();
      const std::string ks = "k=" + std::to_string(k);
      if (opt.jet) {
        std::vector<double> kmax(pts.size()), mean(pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i) {
          kmax[i] = std::abs(m.k1[i]) >= std::abs(m.k2[i]) ? m.k1[i] : m.k2[i];
          mean[i] = 0.5 * (m.k1[i] + m.k2[i]);
        }
        threshold_rows(c, cloud, kmax, "jet_kmax_" + ks, opt.thresholds, timer.time(), rows);
        threshold_rows(c, cloud, mean, "jet_H_" + ks, opt.thresholds, timer.time(), rows);
      }
      if (opt.ridges) ridges_rows(c, cloud, pts, m, "ridges3_" + ks, opt.ridge_strengths, timer.time(), rows);
    }
  if (opt.vcm) {
    CGAL::Real_timer timer;
    timer.start();
    std::vector<std::array<double, 6> > cov;
    CGAL::compute_vcm(pts, cov, opt.vcm_offset * c.rho, opt.vcm_convolution * c.rho, CGAL::parameters::geom_traits(K()));
    timer.stop();
    // the ratio the test compares, for the percentile thresholds (same diagonalisation as the test)
    std::vector<double> ratio(pts.size(), 0.);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      std::array<double, 3> ev;
      std::array<double, 6> m = cov[i];
      if (CGAL::Default_diagonalize_traits<double, 3>::diagonalize_selfadjoint_covariance_matrix(m, ev))
        ratio[i] = ev[1] / (ev[0] + ev[1] + ev[2]);
    }
    const double q99 = interior_q99(c, cloud, ratio);
    std::vector<std::pair<std::string, double> > ts = {{"0.16", 0.16}};
    for (double t : opt.vcm_thresholds) ts.push_back({fmt(t, "%.2f") + "xQ99", t * q99});
    const std::string method = "vcm_R" + fmt(opt.vcm_offset) + "_r" + fmt(opt.vcm_convolution);
    for (const auto& t : ts) {
      std::vector<Detection> det;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        std::array<double, 6> m = cov[i];
        if (CGAL::vcm_is_on_feature_edge(m, t.second)) {
          Detection d;
          d.p = P3{pts[i].x(), pts[i].y(), pts[i].z()};
          det.push_back(d);  // type-blind
        }
      }
      Row r{c.name, cloud.noise, method, t.first, score(c, det, false), timer.time(),
            "T=" + fmt(t.second) + ", type-blind"};
      print_row(r);
      rows.push_back(r);
    }
  }
  return rows;
}

} // namespace quality
