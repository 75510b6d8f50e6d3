// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Enhancement quality benchmark (README "Enhancement quality"): the three modes of
// CGAL::enhance_features() (CONFORMAL, SHARPEN, CAD; after detect_ridge_valley_points ->
// extract_ridge_valley_lines -> augment_point_set) against CGAL's edge-aware point processing,
// bilateral_smooth_point_set (k = 18, sharpness angle 25 degrees; 1, 3 and 5 iterations) and
// edge_aware_upsample_point_set (sharpness 25, edge sensitivity 0, default radius, 2 x points), on inputs
// whose ground truth does not come from the package:
//   box:     bench::rounded_box() (half sides 1, 0.7, 0.5, fillet radius 3 steps, about 100k points);
//            truth = the sharp box [-(A + R), A + R] and its 12 edges;
//   fandisk: CGAL's fandisk.off sampled and blurred over 3 rho by rv3_samples::sample_blurred_mesh()
//            (80k points); truth = the mesh (AABB tree) and its sharp edges (dihedral angle > 30 degrees);
//   mesh:NAME: RV3_CGAL_DATA_DIR/NAME.off sampled at random by area (--mesh-n points, default 20k) and moved
//            onto the mesh blurred by a Gaussian of --blur rho (default 2) by rv3_samples::random_blurred_sample(),
//            with the exact normals of the blurred surface (the clouds of bench_detection_quality's
//            mesh:NAME cases); truth as for fandisk;
// each clean and with isotropic Gaussian noise of 0.1 rho per coordinate (normals then re-estimated by
// CGAL::jet_estimate_normals, k = 18, oriented like the true normal of each sample).
// Measures, the same for every method, on the whole output cloud (rho: spacing of the clean sample):
//   rms_all      RMS distance of all output points to the true surface, in rho;
//   rms_band     the same over the "band": output points within 3 rho of a true sharp edge;
//   rms_rest     the same over the other output points;
//   normal_band  mean angle (degrees) between the output normal and the normal of the nearest true face,
//                over the band;
//   coverage     fraction of the true sharp-edge length (sampled every 0.1 rho) that has an output point
//                within 0.5 rho;
//   points, seconds (wall clock from the input; for the package's modes detection + lines + augment +
//   enhancement, the enhancement alone in enhance_seconds).
// Not a test: nothing is checked, every number is printed.
//
//   bench_enhancement_quality [--inputs box,fandisk,mesh:NAME] [--noise clean,0.1] [--methods input,conformal,sharpen,cad,bilateral,upsample]
//                             [--box-n N] [--fandisk-n N] [--mesh-n N] [--blur S] [--upsample-n N] [--fandisk FILE] [--threads T] [--seed S]
//                             [--conformal-amplitude A] [--noisy-detection-radius R]
// --conformal-amplitude: CONFORMAL's enhancement_amplitude in rho (default 1); --noisy-detection-radius:
// the detection's neighbor_radius in rho on the noisy inputs (default: not given, so the package chooses:
// 3 rho on clean input, widened with the estimated noise; 6 is the paper's value for noisy data).
// --upsample-n N runs edge_aware_upsample_point_set on a separate, smaller instance of the same input (N
// points; its own rho) when the input is larger than N.
//
// Lines: quality_enh, input, noise, method, points, rms_all_rho, band_points, rms_band_rho,
//        rms_outside_band_rho, normal_band_deg, edge_coverage, seconds, enhance_seconds   (then a Markdown table)
// RV3_BENCH_DUMP=DIR writes DIR/<method>.csv for each mode of the package, a line per output point: input
// position, output position, distance to the true surface and of the input position to the true sharp
// edges (both in rho), 1 for an inserted node; and DIR/lines.csv (line, node position, 1 for a ridge); and
// every method's output cloud as DIR/INPUT_NOISE_METHOD.ply (the pictures of Paper/make_paper_figures.sh).
// Method "augmented": the input plus the line nodes (augment_point_set), not enhanced: a control for what
// the inserted nodes alone contribute to the measures of the three modes.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/edge_aware_upsample_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/enhance_features.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bench_surfaces.h"
#include <rv3_samples/blurred_mesh_sample.h>
#include <rv3_samples/blurred_surface.h>

namespace {

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef std::pair<Point, Vector> PN;
typedef CGAL::First_of_pair_property_map<PN> Pmap;
typedef CGAL::Second_of_pair_property_map<PN> Nmap;
typedef CGAL::Point_set_3<Point> Point_set;
typedef CGAL::Parallel_if_available_tag Concurrency_tag;
namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
const double PI = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------------
// ground truth

/// the truth of an input: distance to the surface (and the normal of the nearest face), distance to
/// the sharp edges, and the sharp edges as segments
struct Truth
{
  virtual ~Truth() {}
  virtual double distance(const Point& p, Vector* face_normal) const = 0;
  virtual double distance_to_edges(const Point& p) const = 0;
  std::vector<std::pair<Point, Point> > edges;
};

/// the sharp box [-B, B]
struct Box_truth : Truth
{
  double B[3];
  Box_truth(const double* A, double R)
  {
    for (int c = 0; c < 3; ++c) B[c] = A[c] + R;
    for (int c = 0; c < 3; ++c) {
      const int u = (c + 1) % 3, v = (c + 2) % 3;
      for (int su = -1; su <= 1; su += 2)
        for (int sv = -1; sv <= 1; sv += 2) {
          double a[3], b[3];
          a[c] = -B[c]; b[c] = B[c];
          a[u] = b[u] = su * B[u];
          a[v] = b[v] = sv * B[v];
          edges.push_back(std::make_pair(Point(a[0], a[1], a[2]), Point(b[0], b[1], b[2])));
        }
    }
  }
  double distance(const Point& p, Vector* face_normal) const override
  {
    const double x[3] = {p.x(), p.y(), p.z()};
    double outside = 0., inside = 1e300;
    bool in = true;
    int best = 0;
    double best_e = -1e300;
    for (int c = 0; c < 3; ++c) {
      const double e = std::abs(x[c]) - B[c];
      if (e > 0.) { outside += e * e; in = false; }
      inside = (std::min)(inside, -e);
      if (e > best_e) { best_e = e; best = c; }  // the face nearest to p (inside), farthest out (outside)
    }
    if (face_normal) {
      double n[3] = {0., 0., 0.};
      n[best] = x[best] < 0. ? -1. : 1.;
      *face_normal = Vector(n[0], n[1], n[2]);
    }
    return in ? inside : std::sqrt(outside);
  }
  double distance_to_edges(const Point& p) const override
  {
    const double x[3] = {p.x(), p.y(), p.z()};
    double best = 1e300;
    for (int c = 0; c < 3; ++c) {  // the nearest of the 4 edges along axis c
      const int u = (c + 1) % 3, v = (c + 2) % 3;
      const double t = (std::max)(-B[c], (std::min)(B[c], x[c])) - x[c];
      const double du = std::abs(x[u]) - B[u], dv = std::abs(x[v]) - B[v];
      best = (std::min)(best, t * t + du * du + dv * dv);
    }
    return std::sqrt(best);
  }
};

Point pt(const rv3_samples::Vec3& v) { return Point(v[0], v[1], v[2]); }
rv3_samples::Vec3 v3(const Point& p) { return rv3_samples::Vec3{{p.x(), p.y(), p.z()}}; }
Vector vec(const rv3_samples::Vec3& v) { return Vector(v[0], v[1], v[2]); }

struct Mesh_truth : Truth
{
  std::unique_ptr<rv3_samples::Reference_mesh> mesh;
  explicit Mesh_truth(const std::string& file) : mesh(new rv3_samples::Reference_mesh(file, 30.))
  {
    for (const rv3_samples::Sharp_edge& e : mesh->sharp_edges()) edges.push_back(std::make_pair(pt(e.pa), pt(e.pb)));
  }
  double distance(const Point& p, Vector* face_normal) const override
  {
    rv3_samples::Vec3 fn;
    const double d = mesh->distance(v3(p), &fn);
    if (face_normal) *face_normal = vec(fn);
    return d;
  }
  double distance_to_edges(const Point& p) const override { return mesh->distance_to_sharp_edges(v3(p)); }
};

// ------------------------------------------------------------------------------------------------
// inputs

struct Input
{
  std::string name, noise_name;
  std::vector<PN> points;           // positions and normals given to every method
  std::shared_ptr<const Truth> truth;
  double rho = 0.;                  // spacing of the clean sample
  double noise = 0.;                // in rho
};

double reference_spacing(const std::vector<PN>& pts)
{
  typedef CGAL::Search_traits_3<Kernel> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  std::vector<Point> p;
  for (const PN& x : pts) p.push_back(x.first);
  Knn::Tree tree(p.begin(), p.end());
  double sum = 0.;
  for (const Point& q : p) {
    Knn search(tree, q, 7);  // the point itself first, at distance 0
    for (auto it = search.begin(); it != search.end(); ++it) sum += std::sqrt(it->second);
  }
  return sum / (6. * double(p.size()));
}

/// Gaussian noise of `sigma` per coordinate, then jet normals (k = 18) oriented like `reference`
void add_noise(std::vector<PN>& pts, const std::vector<Vector>& reference, double sigma, unsigned int seed)
{
  CGAL::Random rnd(seed);
  for (PN& p : pts) {
    double g[3];
    for (int c = 0; c < 3; ++c) {
      const double u1 = (std::max)(rnd.get_double(0., 1.), 1e-300), u2 = rnd.get_double(0., 1.);
      g[c] = sigma * std::sqrt(-2. * std::log(u1)) * std::cos(2. * PI * u2);
    }
    p.first = p.first + Vector(g[0], g[1], g[2]);
  }
  CGAL::jet_estimate_normals<Concurrency_tag>(pts, 18, CGAL::parameters::point_map(Pmap()).normal_map(Nmap()));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    Vector& n = pts[i].second;
    n = n / std::sqrt(n.squared_length());
    if (n * reference[i] < 0.) n = -n;
  }
}

const double half_sides[3] = {1., 0.7, 0.5};

Input make_box(std::size_t n_target, double noise, unsigned int seed)
{
  const double area = 8. * (half_sides[0] * half_sides[1] + half_sides[1] * half_sides[2] + half_sides[2] * half_sides[0]);
  const double step = std::sqrt(area / double(n_target)), R = 3. * step;
  CGAL::Random rnd(7);
  const std::vector<bench::Sample> samples = bench::rounded_box(half_sides, R, step, 0.1, rnd);
  Input in;
  in.name = "box";
  std::vector<Vector> exact;
  for (const bench::Sample& s : samples) {
    in.points.push_back(PN(Point(s.p[0], s.p[1], s.p[2]), Vector(s.n[0], s.n[1], s.n[2])));
    exact.push_back(in.points.back().second);
  }
  in.rho = reference_spacing(in.points);
  in.truth = std::make_shared<Box_truth>(half_sides, R);
  in.noise = noise;
  if (noise > 0.) add_noise(in.points, exact, noise * in.rho, seed);
  std::printf("# box: %zu points, step %.5g, fillet radius %.5g (%.2f rho), rho %.5g\n", in.points.size(), step, R, R / in.rho,
              in.rho);
  return in;
}

/// an input of a mesh: the given positions and normals, the mesh as truth, noise oriented like `reference`
Input mesh_input(const std::string& name, const std::vector<rv3_samples::Vec3>& points, const std::vector<rv3_samples::Vec3>& normals,
                 const std::vector<rv3_samples::Vec3>& reference, double rho, std::shared_ptr<Mesh_truth> truth, double noise,
                 unsigned int seed)
{
  Input in;
  in.name = name;
  std::vector<Vector> ref;
  for (std::size_t i = 0; i < points.size(); ++i) {
    in.points.push_back(PN(pt(points[i]), vec(normals[i])));
    ref.push_back(vec(reference[i]));
  }
  in.rho = rho;
  in.truth = truth;
  in.noise = noise;
  if (noise > 0.) add_noise(in.points, ref, noise * in.rho, seed);
  return in;
}

Input make_fandisk(const std::string& file, std::size_t n, double noise, unsigned int seed)
{
  std::shared_ptr<Mesh_truth> truth = std::make_shared<Mesh_truth>(file);
  const rv3_samples::Blurred_sample s = rv3_samples::sample_blurred_mesh(*truth->mesh, n, 3., 1);
  Input in = mesh_input("fandisk", s.points, s.normals, s.face_normals, s.spacing, truth, noise, seed);
  std::printf("# fandisk: %zu points, rho %.5g, blur radius 3 rho; %zu sharp edges, length %.4g\n", in.points.size(), in.rho,
              truth->mesh->sharp_edges().size(), truth->mesh->sharp_edge_length());
  return in;
}

Input make_random_mesh(const std::string& name, std::size_t n, double blur, double noise, unsigned int seed)
{
  std::shared_ptr<Mesh_truth> truth = std::make_shared<Mesh_truth>(std::string(RV3_CGAL_DATA_DIR) + "/" + name + ".off");
  const rv3_samples::Random_blurred_sample s = rv3_samples::random_blurred_sample(*truth->mesh, n, blur, 1);
  Input in = mesh_input("mesh:" + name, s.points, s.normals, s.normals, s.spacing, truth, noise, seed);
  std::printf("# %s: %zu random points (%zu left out: thin parts), rho %.5g, Gaussian blur %.3g rho; %zu sharp edges, length %.4g\n",
              in.name.c_str(), in.points.size(), s.left_out, in.rho, blur, truth->mesh->sharp_edges().size(),
              truth->mesh->sharp_edge_length());
  return in;
}

// ------------------------------------------------------------------------------------------------
// measures

struct Scores
{
  std::size_t points = 0, band = 0;
  double rms_all = 0., rms_band = 0., rms_rest = 0., normal_band = 0., coverage = 0.;
  // diagnosis of rms_rest: points 3-6 rho from a true sharp edge (reachable from a line on the edge) and
  // farther (only a line off the true edges moves them)
  std::size_t ring = 0, far = 0;
  double rms_ring = 0., rms_far = 0.;
  // diagnosis of rms_band: band points with another true feature within near_feature_radius (a narrow step,
  // a fin's end, a corner: other_feature_distance()) and the others
  std::size_t band_near = 0;
  double rms_band_near = 0., rms_band_isolated = 0.;
  // output points farther than stray_distance from the true surface, and the largest distance
  std::size_t stray = 0;
  double worst = 0.;
};

const double band_radius = 3.;      // rho
const double cover_radius = 0.5;    // rho
const double edge_step = 0.1;       // rho
const double ring_radius = 6.;      // rho (diagnosis only)
const double stray_distance = 2.;   // rho (diagnosis only)
const double near_feature_radius = 6.;  // rho (diagnosis only)

/// the nearest point of segment [a, b] to p
Point nearest_on_segment(const Point& p, const Point& a, const Point& b)
{
  const Vector ab = b - a;
  const double l2 = ab.squared_length();
  const double u = l2 > 0. ? (std::max)(0., (std::min)(1., ((p - a) * ab) / l2)) : 0.;
  return a + u * ab;
}

/// the distance from p to the nearest point of the true sharp edges that belongs to another feature than
/// the nearest edge: one more than 2 rho from the nearest edge point q1, in a direction from q1 more than
/// 60 degrees off that edge (so not the same edge, nor the chain it continues); infinity if there is none
double other_feature_distance(const std::vector<std::pair<Point, Point> >& edges, const Point& p, double rho)
{
  if (edges.empty()) return 1e300;
  std::vector<Point> nearest(edges.size());  // the nearest point of each edge to p
  std::size_t e1 = 0;
  for (std::size_t j = 0; j < edges.size(); ++j) {
    nearest[j] = nearest_on_segment(p, edges[j].first, edges[j].second);
    if (CGAL::squared_distance(p, nearest[j]) < CGAL::squared_distance(p, nearest[e1])) e1 = j;
  }
  Vector t = edges[e1].second - edges[e1].first;
  t = t / std::sqrt(t.squared_length());
  double other = 1e300;
  for (const Point& q : nearest) {
    const Vector v = q - nearest[e1];
    const double lv = std::sqrt(v.squared_length());
    if (lv > 2. * rho && std::abs(v * t) < 0.5 * lv) other = (std::min)(other, std::sqrt(CGAL::squared_distance(p, q)));
  }
  return other;
}

Scores score(const Input& in, const std::vector<PN>& out)
{
  const Truth& t = *in.truth;
  const double rho = in.rho;
  Scores s;
  s.points = out.size();
  double sa = 0., sb = 0., sr = 0., ang = 0.;
  for (const PN& p : out) {
    Vector fn;
    const double d = t.distance(p.first, &fn);
    sa += d * d;
    if (d > stray_distance * rho) ++s.stray;
    s.worst = (std::max)(s.worst, d / rho);
    if (t.distance_to_edges(p.first) < band_radius * rho) {
      sb += d * d;
      ++s.band;
      const double l = std::sqrt(p.second.squared_length());
      const double c = l > 0. ? (p.second * fn) / l : -1.;
      ang += std::acos((std::max)(-1., (std::min)(1., c))) * 180. / PI;
      if (other_feature_distance(t.edges, p.first, rho) < near_feature_radius * rho) { s.rms_band_near += d * d; ++s.band_near; }
      else s.rms_band_isolated += d * d;
    } else {
      sr += d * d;
      if (t.distance_to_edges(p.first) < ring_radius * rho) { s.rms_ring += d * d; ++s.ring; }
      else { s.rms_far += d * d; ++s.far; }
    }
  }
  s.rms_ring = s.ring > 0 ? std::sqrt(s.rms_ring / double(s.ring)) / rho : 0.;
  s.rms_far = s.far > 0 ? std::sqrt(s.rms_far / double(s.far)) / rho : 0.;
  s.rms_band_near = s.band_near > 0 ? std::sqrt(s.rms_band_near / double(s.band_near)) / rho : 0.;
  s.rms_band_isolated = s.band > s.band_near ? std::sqrt(s.rms_band_isolated / double(s.band - s.band_near)) / rho : 0.;
  s.rms_all = std::sqrt(sa / double(out.size())) / rho;
  s.rms_band = s.band > 0 ? std::sqrt(sb / double(s.band)) / rho : 0.;
  s.rms_rest = s.band < out.size() ? std::sqrt(sr / double(out.size() - s.band)) / rho : 0.;
  s.normal_band = s.band > 0 ? ang / double(s.band) : 0.;
  // edge coverage: the length of the true sharp edges (each segment cut into pieces of at most 0.1 rho,
  // tested at their middles) within 0.5 rho of an output point
  typedef CGAL::Search_traits_3<Kernel> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  std::vector<Point> p;
  p.reserve(out.size());
  for (const PN& q : out) p.push_back(q.first);
  Knn::Tree tree(p.begin(), p.end());
  double total = 0., covered = 0.;
  for (const auto& e : t.edges) {
    const Vector u = e.second - e.first;
    const double L = std::sqrt(u.squared_length());
    const std::size_t k = (std::max)(std::size_t(1), std::size_t(std::ceil(L / (edge_step * rho))));
    for (std::size_t j = 0; j < k; ++j) {
      const Point q = e.first + ((double(j) + 0.5) / double(k)) * u;
      Knn search(tree, q, 1);
      total += L / double(k);
      if (std::sqrt(search.begin()->second) < cover_radius * rho) covered += L / double(k);
    }
  }
  s.coverage = total > 0. ? covered / total : 0.;
  return s;
}

struct Row
{
  std::string input, noise, method;
  Scores s;
  double seconds = 0., enhance_seconds = -1.;
  std::string note;
};

std::vector<Row> rows;

// with RV3_BENCH_DUMP=DIR, every scored output as DIR/INPUT_NOISE_METHOD.ply (ASCII, x y z nx ny nz), for the
// pictures of make_paper_figures.sh
void dump_output(const Input& in, const std::string& method, const std::vector<PN>& out)
{
  const char* dir = std::getenv("RV3_BENCH_DUMP");
  if (!dir) return;
  std::ofstream f(std::string(dir) + "/" + in.name + "_" + in.noise_name + "_" + method + ".ply");
  f << "ply\nformat ascii 1.0\nelement vertex " << out.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nproperty double nx\nproperty double ny\nproperty double nz\n"
       "end_header\n";
  f.precision(9);
  for (const PN& p : out)
    f << p.first.x() << ' ' << p.first.y() << ' ' << p.first.z() << ' ' << p.second.x() << ' ' << p.second.y() << ' '
      << p.second.z() << '\n';
}

void report(const Input& in, const std::string& method, const std::vector<PN>& out, double seconds, double enhance_seconds = -1.,
            const std::string& note = std::string())
{
  dump_output(in, method, out);
  Row r;
  r.input = in.name;
  r.noise = in.noise_name;
  r.method = method;
  r.s = score(in, out);
  r.seconds = seconds;
  r.enhance_seconds = enhance_seconds;
  r.note = note;
  std::printf("quality_enh, %s, %s, %s, %zu, %.4f, %zu, %.4f, %.4f, %.3f, %.4f, %.3f, %.3f\n", r.input.c_str(), r.noise.c_str(),
              method.c_str(), r.s.points, r.s.rms_all, r.s.band, r.s.rms_band, r.s.rms_rest, r.s.normal_band, r.s.coverage, seconds,
              enhance_seconds);
  std::printf("# diag %s %s %s: outside the band, 3-%.0f rho from a true edge %zu points RMS %.4f rho, farther %zu points RMS %.4f rho; "
              "%zu points farther than %.0f rho from the true surface, the farthest %.3g rho; in the band, with another "
              "true feature within %.0f rho %zu points RMS %.4f rho, the others %zu points RMS %.4f rho\n",
              r.input.c_str(), r.noise.c_str(), method.c_str(), ring_radius, r.s.ring, r.s.rms_ring, r.s.far, r.s.rms_far,
              r.s.stray, stray_distance, r.s.worst, near_feature_radius, r.s.band_near, r.s.rms_band_near,
              r.s.band - r.s.band_near, r.s.rms_band_isolated);
  std::fflush(stdout);
  rows.push_back(r);
}

// ------------------------------------------------------------------------------------------------
// methods

bool wanted(const std::vector<std::string>& list, const std::string& name)
{
  return std::find(list.begin(), list.end(), name) != list.end();
}

void run_package(const Input& in, const std::vector<std::string>& methods, double conformal_amplitude, double noisy_radius)
{
  const bool any = wanted(methods, "conformal") || wanted(methods, "sharpen") || wanted(methods, "cad");
  if (!any) return;
  const double rho = in.rho;
  // detection radius: the package's default (0: not given), or --noisy-detection-radius on the noisy inputs
  const double radius = (in.noise > 0. ? noisy_radius : 0.) * rho;
  Point_set ps;
  ps.add_normal_map();
  for (const PN& p : in.points) ps.insert(p.first, p.second);
  CGAL::Real_timer timer;
  timer.start();
  std::vector<RV::Feature_point<Kernel> > features;
  CGAL::detect_ridge_valley_points<Concurrency_tag>(
    ps, std::back_inserter(features),
    RV_np::point_map(ps.point_map()).normal_map(ps.normal_map()).average_spacing(rho).neighbor_radius(radius));
  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines), RV_np::average_spacing(rho));
  const std::size_t inserted = RV::augment_point_set(ps, lines);
  timer.stop();
  const double t_detect = timer.time();
  std::size_t nodes = 0, false_nodes = 0;
  std::vector<Point> off_nodes;  // nodes farther than 3 rho from every true sharp edge
  for (const auto& l : lines)
    for (const auto& nd : l.nodes) {
      ++nodes;
      if (!(in.truth->distance_to_edges(nd.position) < 3. * rho)) { ++false_nodes; off_nodes.push_back(nd.position); }
    }
  typedef CGAL::Search_traits_3<Kernel> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  Knn::Tree off_tree(off_nodes.begin(), off_nodes.end());
  std::printf("# %s %s: detection radius %.0f rho, %zu feature points, %zu lines, %zu nodes (%zu inserted; %.1f %% farther than "
              "3 rho from every true sharp edge), %.3f s\n",
              in.name.c_str(), in.noise_name.c_str(), radius / rho, features.size(), lines.size(), nodes, inserted,
              100. * double(false_nodes) / double((std::max)(nodes, std::size_t(1))), t_detect);
  {
    std::vector<PN> out;
    for (Point_set::Index i : ps) out.push_back(PN(ps.point(i), ps.normal(i)));
    report(in, "augmented", out, t_detect);
  }
  struct Mode { const char* name; RV::Enhancement_mode mode; };
  const Mode modes[3] = {{"conformal", RV::Enhancement_mode::CONFORMAL},
                         {"sharpen", RV::Enhancement_mode::SHARPEN},
                         {"cad", RV::Enhancement_mode::CAD}};
  for (const Mode& m : modes) {
    if (!wanted(methods, m.name)) continue;
    Point_set copy = ps;
    CGAL::Real_timer t;
    t.start();
    RV::Enhancement_result<Kernel> result;
    if (m.mode == RV::Enhancement_mode::CONFORMAL)
      result = CGAL::enhance_features<Concurrency_tag>(
        copy, lines, RV_np::point_map(copy.point_map()).normal_map(copy.normal_map()).average_spacing(rho)
                       .enhancement_mode(m.mode).enhancement_amplitude(conformal_amplitude * rho));
    else
      result = CGAL::enhance_features<Concurrency_tag>(
        copy, lines, RV_np::point_map(copy.point_map()).normal_map(copy.normal_map()).average_spacing(rho)
                       .enhancement_mode(m.mode));
    t.stop();
    std::printf("# %s %s %s: %s; %zu enhanced, %zu unknowns, mean amplitude %.3f rho\n", in.name.c_str(),
                in.noise_name.c_str(), m.name, result.message.c_str(), result.enhanced_points, result.unknowns,
                result.mean_amplitude / rho);
    std::vector<PN> out;
    out.reserve(copy.size());
    for (Point_set::Index i : copy) out.push_back(PN(copy.point(i), copy.normal(i)));
    const std::string name = m.mode == RV::Enhancement_mode::CONFORMAL
                               ? std::string("conformal_") + [&] { std::ostringstream o; o << conformal_amplitude; return o.str(); }() + "rho"
                               : std::string(m.name);
    report(in, name, out, t_detect + t.time(), t.time(), result.success() ? "" : "failed");
    if (const char* dir = std::getenv("RV3_BENCH_DUMP")) {  // per output point: input x y z, output x y z, distances (see the header)
      std::ofstream f(std::string(dir) + "/" + name + ".csv");
      f.precision(9);
      for (std::size_t i = 0; i < out.size(); ++i) {
        const Point p0 = i < in.points.size() ? in.points[i].first : ps.point(Point_set::Index(i));
        f << p0.x() << ',' << p0.y() << ',' << p0.z() << ',' << out[i].first.x() << ',' << out[i].first.y() << ','
          << out[i].first.z() << ',' << in.truth->distance(out[i].first, nullptr) / rho << ','
          << in.truth->distance_to_edges(p0) / rho << ',' << (i < in.points.size() ? 0 : 1) << '\n';
      }
      std::ofstream g(std::string(dir) + "/lines.csv");
      for (std::size_t k = 0; k < lines.size(); ++k)
        for (const auto& nd : lines[k].nodes)
          g << k << ',' << nd.position.x() << ',' << nd.position.y() << ',' << nd.position.z() << ',' << int(lines[k].type == RV::Feature_type::RIDGE) << '\n';
    }
    // diagnosis: the input points farther than 6 rho from every true sharp edge that the mode moved, and
    // how many of them lie within 8.33 rho (the default maintain radius) of a node off the true edges
    std::size_t far_moved = 0, far_moved_near_off = 0;
    double far_sq = 0., far_sq_near_off = 0.;
    for (std::size_t i = 0; i < in.points.size(); ++i) {
      const Point& p0 = in.points[i].first;
      if (in.truth->distance_to_edges(p0) < ring_radius * rho || out[i].first == p0) continue;
      const double d = in.truth->distance(out[i].first, nullptr) / rho;
      ++far_moved;
      far_sq += d * d;
      bool near_off = false;
      if (!off_nodes.empty()) {
        Knn search(off_tree, p0, 1);
        near_off = std::sqrt(search.begin()->second) < 25. / 3. * rho;
      }
      if (near_off) { ++far_moved_near_off; far_sq_near_off += d * d; }
    }
    std::printf("# diag %s %s %s: %zu input points farther than %.0f rho from every true edge moved (RMS to the truth after "
                "%.4f rho); %zu of them within 25/3 rho of a node off the true edges (RMS %.4f rho)\n",
                in.name.c_str(), in.noise_name.c_str(), name.c_str(), far_moved, ring_radius,
                far_moved ? std::sqrt(far_sq / double(far_moved)) : 0., far_moved_near_off,
                far_moved_near_off ? std::sqrt(far_sq_near_off / double(far_moved_near_off)) : 0.);
  }
}

void run_bilateral(const Input& in)
{
  std::vector<PN> pts = in.points;
  CGAL::Real_timer t;
  for (int it = 1; it <= 5; ++it) {
    t.start();
    CGAL::bilateral_smooth_point_set<Concurrency_tag>(
      pts, 18, CGAL::parameters::point_map(Pmap()).normal_map(Nmap()).sharpness_angle(25.));
    t.stop();
    if (it == 1 || it == 3 || it == 5) report(in, "bilateral_x" + std::to_string(it), pts, t.time());
  }
}

void run_upsample(const Input& in, const std::string& method_name)
{
  std::vector<PN> pts = in.points;
  CGAL::Real_timer t;
  t.start();
  // CGAL's example values (sharpness 25, edge sensitivity 0); neighbor_radius not given: the function
  // then uses 3 times CGAL's average spacing (6 neighbours); twice the input's points
  CGAL::edge_aware_upsample_point_set<Concurrency_tag>(
    in.points, std::back_inserter(pts),
    CGAL::parameters::point_map(Pmap()).normal_map(Nmap()).sharpness_angle(25.).edge_sensitivity(0.)
      .number_of_output_points(2 * in.points.size()));
  t.stop();
  report(in, method_name, pts, t.time());
}

std::string fixed(double v, int digits)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> inputs = {"box", "fandisk"}, noises = {"clean", "0.1"},
                           methods = {"input", "conformal", "sharpen", "cad", "bilateral", "upsample"};
  std::size_t box_n = 100000, fandisk_n = 80000, mesh_n = 20000, upsample_n = 0;
  double blur = 2.;                 // rho, for the mesh:NAME inputs
  std::string fandisk_file = RV3_CGAL_DATA_DIR "/fandisk.off";
  unsigned int seed = 23;
  int threads = 0;
  double conformal_amplitude = 1.;  // rho
  double noisy_radius = 0.;         // rho; 0: the package's default, as on the clean inputs
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--inputs" && more) inputs = bench::split_list(argv[++i]);
    else if (a == "--noise" && more) noises = bench::split_list(argv[++i]);
    else if (a == "--methods" && more) methods = bench::split_list(argv[++i]);
    else if (a == "--box-n" && more) box_n = std::size_t(std::atof(argv[++i]));
    else if (a == "--fandisk-n" && more) fandisk_n = std::size_t(std::atof(argv[++i]));
    else if (a == "--mesh-n" && more) mesh_n = std::size_t(std::atof(argv[++i]));
    else if (a == "--blur" && more) blur = std::atof(argv[++i]);
    else if (a == "--upsample-n" && more) upsample_n = std::size_t(std::atof(argv[++i]));
    else if (a == "--fandisk" && more) fandisk_file = argv[++i];
    else if (a == "--conformal-amplitude" && more) conformal_amplitude = std::atof(argv[++i]);
    else if (a == "--noisy-detection-radius" && more) noisy_radius = std::atof(argv[++i]);
    else if (a == "--seed" && more) seed = unsigned(std::atoi(argv[++i]));
    else if (a == "--threads" && more) threads = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: bench_enhancement_quality [--inputs box,fandisk,mesh:NAME] [--noise clean,0.1] "
                   "[--methods input,conformal,sharpen,cad,bilateral,upsample] [--box-n N] [--fandisk-n N] [--mesh-n N] [--blur S] [--upsample-n N] "
                   "[--fandisk FILE] [--conformal-amplitude A] [--noisy-detection-radius R] [--seed S] [--threads T]\n");
      return EXIT_FAILURE;
    }
  }
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> control;
  if (threads > 0) control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  const int used = threads > 0 ? threads : int(tbb::this_task_arena::max_concurrency());
#else
  const int used = 1;
#endif
  std::printf("# threads %d; band: output points within %.0f rho of a true sharp edge; coverage: edge length within %.1f rho "
              "of an output point (edges sampled every %.1f rho)\n",
              used, band_radius, cover_radius, edge_step);
  std::printf("# quality_enh, input, noise, method, points, rms_all_rho, band_points, rms_band_rho, rms_outside_band_rho, "
              "normal_band_deg, edge_coverage, seconds, enhance_seconds\n");
  CGAL::Real_timer total;
  total.start();
  for (const std::string& name : inputs)
    for (const std::string& noise_name : noises) {
      const double noise = noise_name == "clean" ? 0. : std::atof(noise_name.c_str());
      auto make = [&](std::size_t n) {
        Input in = name == "box"                 ? make_box(n, noise, seed)
                   : name.compare(0, 5, "mesh:") == 0 ? make_random_mesh(name.substr(5), n, blur, noise, seed)
                                                      : make_fandisk(fandisk_file, n, noise, seed);
        in.noise_name = noise > 0. ? noise_name + "rho" : "clean";
        return in;
      };
      const bool random_mesh = name.compare(0, 5, "mesh:") == 0;
      if (name != "box" && name != "fandisk" && !random_mesh) {
        std::fprintf(stderr, "unknown input '%s'\n", name.c_str());
        return EXIT_FAILURE;
      }
      Input in;
      try {
        in = make(name == "box" ? box_n : random_mesh ? mesh_n : fandisk_n);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
        return EXIT_FAILURE;
      }
      if (wanted(methods, "input")) report(in, "input", in.points, 0.);
      run_package(in, methods, conformal_amplitude, noisy_radius);
      if (wanted(methods, "bilateral")) run_bilateral(in);
      if (wanted(methods, "upsample")) {
        if (upsample_n > 0 && upsample_n < in.points.size()) {
          Input small = make(upsample_n);
          report(small, "input_at_" + std::to_string(small.points.size()), small.points, 0.);
          run_upsample(small, "edge_aware_upsample_at_" + std::to_string(small.points.size()));
        } else {
          run_upsample(in, "edge_aware_upsample");
        }
      }
    }
  total.stop();
  std::printf("# total %.1f s\n", total.time());

  std::printf("\n| input | noise | method | points | RMS all (ρ) | band points | RMS band (ρ) | RMS outside band (ρ) | normal error band (°) | edge coverage | time s |\n");
  std::printf("| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const Row& r : rows) {
    std::string time = r.method == "input" || r.method.rfind("input_at", 0) == 0 ? "–" : fixed(r.seconds, 2);
    if (r.enhance_seconds >= 0.) time += " (" + fixed(r.enhance_seconds, 2) + ")";
    std::printf("| %s | %s | %s%s | %zu | %s | %zu | %s | %s | %s | %s | %s |\n", r.input.c_str(), r.noise.c_str(), r.method.c_str(),
                r.note.empty() ? "" : (" (" + r.note + ")").c_str(), r.s.points, fixed(r.s.rms_all, 3).c_str(), r.s.band,
                fixed(r.s.rms_band, 3).c_str(), fixed(r.s.rms_rest, 3).c_str(), fixed(r.s.normal_band, 1).c_str(), fixed(r.s.coverage, 3).c_str(), time.c_str());
  }
  return EXIT_SUCCESS;
}
