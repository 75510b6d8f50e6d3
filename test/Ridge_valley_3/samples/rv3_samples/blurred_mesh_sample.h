// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A blurred CAD point cloud made from a triangle mesh, and the mesh as its ground truth. Used by the
// enhancement tests (fandisk of CGAL's data set) and by the command-line tool for its demo input.
// Independent of the package: only CGAL (kd-tree, AABB tree, jet normals) and the mesh itself.
//
//  - Reference_mesh reads an OFF triangle mesh and knows its sharp edges (dihedral angle between the
//    face normals above a threshold, 30 degrees by default), their corners (junctions, open ends,
//    turns) and the chains between corners, and gives distances to the surface, to the sharp edges
//    and to the corners (AABB trees).
//  - sample_blurred_mesh() samples the surface evenly (area-uniform random samples thinned to the
//    requested count by weighted sample elimination, Yuksel 2015, so that the sampling has no clumps
//    or holes, like a scan), with the exact face normals; blurs the sharp features by Gaussian
//    averaging of the positions of neighbours; and re-estimates the normals by jet fitting, oriented
//    like the face normal of each sample.

#ifndef RV3_SAMPLES_BLURRED_MESH_SAMPLE_H
#define RV3_SAMPLES_BLURRED_MESH_SAMPLE_H

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Random.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Fuzzy_iso_box.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/property_map.h>
#include <CGAL/jet_estimate_normals.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rv3_samples {

typedef std::array<double, 3> Vec3;

namespace blurred_mesh_internal {

typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;

inline Point to_point(const Vec3& v) { return Point(v[0], v[1], v[2]); }
inline Vec3 to_vec(const Point& p) { return Vec3{{p.x(), p.y(), p.z()}}; }
inline Vec3 to_vec(const Vector& v) { return Vec3{{v.x(), v.y(), v.z()}}; }

// a kd-tree over indices into a point vector (k nearest, points within a radius)
class Index_tree
{
  typedef CGAL::Search_traits_3<K> Base;
  typedef CGAL::Pointer_property_map<Point>::const_type Map;
  typedef CGAL::Search_traits_adapter<std::size_t, Map, Base> Traits;
  typedef CGAL::Sliding_midpoint<Traits> Splitter;
  typedef CGAL::Kd_tree<Traits, Splitter, CGAL::Tag_true, CGAL::Tag_true> Tree;
  typedef CGAL::Distance_adapter<std::size_t, Map, CGAL::Euclidean_distance<Base> > Distance;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits, Distance, Splitter, Tree> Knn;
  Map m_map;
  Tree m_tree;

public:
  explicit Index_tree(const std::vector<Point>& p)
    : m_map(CGAL::make_property_map(p)),
      m_tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(p.size()), Splitter(),
             Traits(m_map))
  {
    m_tree.build();
  }
  void in_radius(const Point& q, double r, std::vector<std::size_t>& out) const
  {
    out.clear();
    m_tree.search(std::back_inserter(out), CGAL::Fuzzy_sphere<Traits>(q, r, 0., m_tree.traits()));
  }
  void in_box(const Point& lo, const Point& hi, std::vector<std::size_t>& out) const
  {
    out.clear();
    m_tree.search(std::back_inserter(out), CGAL::Fuzzy_iso_box<Traits>(lo, hi, 0., m_tree.traits()));
  }
  // distances to the k nearest points (the query itself first when it is a data point)
  void k_nearest(const Point& q, unsigned int k, std::vector<double>& dist) const
  {
    dist.clear();
    Knn search(m_tree, q, k, 0, true, Distance(m_map));
    for (auto it = search.begin(); it != search.end(); ++it) dist.push_back(std::sqrt(it->second));
  }
};

} // namespace blurred_mesh_internal

/// An edge of the mesh whose faces meet at more than the sharp angle.
struct Sharp_edge
{
  std::size_t a = 0, b = 0;   ///< vertex indices
  std::size_t f0 = 0, f1 = 0; ///< the two faces (indices into `Reference_mesh::faces()`)
  Vec3 pa{{0., 0., 0.}}, pb{{0., 0., 0.}};
  double angle = 0.;          ///< angle between the two face normals, in degrees
  bool convex = true;         ///< a ridge (convex) or a valley (concave), for outward face normals
  std::size_t chain = 0;      ///< the chain of sharp edges between corners that holds the edge
};

/*
  A closed (or open) triangle mesh read from an OFF file, as ground truth: its surface, its sharp
  edges (dihedral angle between face normals > sharp_angle degrees; edges with other than two faces are
  not considered), the corners of the sharp-edge graph (vertices of degree other than 2, and vertices
  of degree 2 where the edge direction turns by more than 45 degrees) and the chains of sharp edges
  between corners (closed loops without corner count as one chain each).
  Not copyable (it holds AABB trees over its own vectors).
*/
class Reference_mesh
{
  typedef blurred_mesh_internal::K K;
  typedef K::Point_3 Point;
  typedef K::Vector_3 Vector;
  typedef K::Triangle_3 Triangle;
  typedef K::Segment_3 Segment;
  typedef std::vector<Triangle>::const_iterator Triangle_iterator;
  typedef std::vector<Segment>::const_iterator Segment_iterator;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Triangle_iterator> > > Triangle_tree;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, Segment_iterator> > > Segment_tree;

  std::vector<Point> m_vertices;
  std::vector<std::array<std::size_t, 3> > m_faces;
  std::vector<Triangle> m_triangles;
  std::vector<Vector> m_face_normals;
  double m_area = 0.;
  std::vector<Sharp_edge> m_sharp;
  std::vector<Segment> m_segments;
  std::vector<Vec3> m_corners;
  std::size_t m_chains = 0;
  std::unique_ptr<Triangle_tree> m_tree;
  std::unique_ptr<Segment_tree> m_edge_tree;

public:
  /// reads `off_file`; throws `std::runtime_error` if it cannot be read, is empty or has a face that is
  /// not a (non-degenerate) triangle
  explicit Reference_mesh(const std::string& off_file, double sharp_angle = 30.)
  {
    std::vector<Point> pts;
    std::vector<std::vector<std::size_t> > polys;
    if (!CGAL::IO::read_OFF(off_file, pts, polys) || pts.empty() || polys.empty())
      throw std::runtime_error("cannot read a polygon mesh from the OFF file '" + off_file + "'");
    m_vertices = pts;
    for (const auto& f : polys) {
      if (f.size() != 3)
        throw std::runtime_error("'" + off_file + "' is not a triangle mesh (a face has " + std::to_string(f.size()) +
                                 " vertices)");
      for (std::size_t v : f)
        if (v >= pts.size()) throw std::runtime_error("'" + off_file + "': a face refers to a missing vertex");
      const Triangle t(pts[f[0]], pts[f[1]], pts[f[2]]);
      const Vector n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
      const double l = std::sqrt(n.squared_length());
      if (!(l > 0.)) continue;  // degenerate face: no area, no normal
      m_faces.push_back({{f[0], f[1], f[2]}});
      m_triangles.push_back(t);
      m_face_normals.push_back(n / l);
      m_area += 0.5 * l;
    }
    if (m_triangles.empty()) throw std::runtime_error("'" + off_file + "' has no non-degenerate triangle");
    find_sharp_edges(sharp_angle);
    m_tree.reset(new Triangle_tree(m_triangles.begin(), m_triangles.end()));
    m_tree->accelerate_distance_queries();
    if (!m_segments.empty()) {
      m_edge_tree.reset(new Segment_tree(m_segments.begin(), m_segments.end()));
      m_edge_tree->accelerate_distance_queries();
    }
  }
  Reference_mesh(const Reference_mesh&) = delete;
  Reference_mesh& operator=(const Reference_mesh&) = delete;

  std::size_t number_of_faces() const { return m_triangles.size(); }
  double area() const { return m_area; }
  const std::vector<Sharp_edge>& sharp_edges() const { return m_sharp; }
  const std::vector<Vec3>& corners() const { return m_corners; }
  /// the number of chains of sharp edges between corners
  std::size_t number_of_sharp_chains() const { return m_chains; }
  double sharp_edge_length() const
  {
    double l = 0.;
    for (const Segment& s : m_segments) l += std::sqrt(s.squared_length());
    return l;
  }

  /// face `f` as three points, and its unit normal (orientation of the file)
  const std::vector<std::array<std::size_t, 3> >& faces() const { return m_faces; }
  Vec3 vertex(std::size_t v) const { return blurred_mesh_internal::to_vec(m_vertices[v]); }
  Vec3 face_normal(std::size_t f) const { return blurred_mesh_internal::to_vec(m_face_normals[f]); }
  double face_area(std::size_t f) const { return std::sqrt(m_triangles[f].squared_area()); }

  /// distance from `p` to the surface; `face_normal` receives the unit normal of the nearest face
  double distance(const Vec3& p, Vec3* face_normal = nullptr, Vec3* closest = nullptr) const
  {
    const Point q = blurred_mesh_internal::to_point(p);
    const auto pp = m_tree->closest_point_and_primitive(q);
    if (face_normal) *face_normal = blurred_mesh_internal::to_vec(m_face_normals[std::size_t(pp.second - m_triangles.begin())]);
    if (closest) *closest = blurred_mesh_internal::to_vec(pp.first);
    return std::sqrt(CGAL::squared_distance(q, pp.first));
  }
  /// distance from `p` to the nearest sharp edge (infinity if there is none)
  double distance_to_sharp_edges(const Vec3& p) const
  {
    if (!m_edge_tree) return std::numeric_limits<double>::infinity();
    return std::sqrt(m_edge_tree->squared_distance(blurred_mesh_internal::to_point(p)));
  }
  /// distance from `p` to the nearest corner of the sharp-edge graph (infinity if there is none)
  double distance_to_corners(const Vec3& p) const
  {
    double d2 = std::numeric_limits<double>::infinity();
    for (const Vec3& c : m_corners) {
      const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
      d2 = (std::min)(d2, dx * dx + dy * dy + dz * dz);
    }
    return std::sqrt(d2);
  }

private:
  void find_sharp_edges(double sharp_angle)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > edge_faces;
    for (std::size_t f = 0; f < m_faces.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::size_t a = m_faces[f][k], b = m_faces[f][(k + 1) % 3];
        edge_faces[std::make_pair((std::min)(a, b), (std::max)(a, b))].push_back(f);
      }
    const double cos_sharp = std::cos(sharp_angle * CGAL_PI / 180.);
    std::vector<std::vector<std::size_t> > adj(m_vertices.size());  // sharp-edge graph
    for (const auto& ef : edge_faces) {
      if (ef.second.size() != 2) continue;
      const std::size_t f0 = ef.second[0], f1 = ef.second[1];
      const double c = m_face_normals[f0] * m_face_normals[f1];
      if (!(c < cos_sharp)) continue;
      Sharp_edge e;
      e.a = ef.first.first;
      e.b = ef.first.second;
      e.f0 = f0;
      e.f1 = f1;
      e.pa = blurred_mesh_internal::to_vec(m_vertices[e.a]);
      e.pb = blurred_mesh_internal::to_vec(m_vertices[e.b]);
      e.angle = std::acos((std::max)(-1., (std::min)(1., c))) * 180. / CGAL_PI;
      std::size_t opposite = m_faces[f1][0];  // the vertex of f1 off the edge: below f0's plane if convex
      for (std::size_t v : m_faces[f1])
        if (v != e.a && v != e.b) opposite = v;
      e.convex = (m_vertices[opposite] - m_vertices[e.a]) * m_face_normals[f0] < 0.;
      adj[e.a].push_back(e.b);
      adj[e.b].push_back(e.a);
      m_sharp.push_back(e);
      m_segments.push_back(Segment(m_vertices[e.a], m_vertices[e.b]));
    }
    // corners: degree other than 2, or a turn of more than 45 degrees
    std::vector<bool> corner(m_vertices.size(), false);
    for (std::size_t v = 0; v < m_vertices.size(); ++v) {
      if (adj[v].empty()) continue;
      if (adj[v].size() != 2) {
        corner[v] = true;
      } else {
        const Vector d1 = m_vertices[v] - m_vertices[adj[v][0]], d2 = m_vertices[adj[v][1]] - m_vertices[v];
        corner[v] = d1 * d2 < std::cos(CGAL_PI / 4.) * std::sqrt(d1.squared_length() * d2.squared_length());
      }
      if (corner[v]) m_corners.push_back(blurred_mesh_internal::to_vec(m_vertices[v]));
    }
    // chains: walk from every corner along each of its edges to the next corner; then closed loops
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> edge_index;  // (a < b) -> index in m_sharp
    for (std::size_t i = 0; i < m_sharp.size(); ++i) edge_index[std::make_pair(m_sharp[i].a, m_sharp[i].b)] = i;
    std::vector<bool> used(m_sharp.size(), false);
    auto take = [&](std::size_t a, std::size_t b) {  // marks edge ab as part of the current chain
      const std::size_t e = edge_index[std::make_pair((std::min)(a, b), (std::max)(a, b))];
      if (used[e]) return false;
      used[e] = true;
      m_sharp[e].chain = m_chains;
      return true;
    };
    auto walk = [&](std::size_t from, std::size_t to) {
      std::size_t prev = from, cur = to;
      while (!corner[cur]) {
        std::size_t next = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
        if (!take(cur, next)) break;  // back at the start of a loop
        prev = cur;
        cur = next;
      }
    };
    for (std::size_t v = 0; v < m_vertices.size(); ++v)
      if (corner[v])
        for (std::size_t w : adj[v])
          if (take(v, w)) { walk(v, w); ++m_chains; }
    for (std::size_t v = 0; v < m_vertices.size(); ++v)
      for (std::size_t w : adj[v])
        if (take(v, w)) { walk(v, w); ++m_chains; }
  }
};

/// The blurred sample of a mesh.
struct Blurred_sample
{
  std::vector<Vec3> points;         ///< blurred positions
  std::vector<Vec3> normals;        ///< their normals, estimated (jet fitting), unit, oriented like the faces
  std::vector<Vec3> sharp_points;   ///< the same samples before blurring (on the mesh)
  std::vector<Vec3> face_normals;   ///< exact normal of the face each sample was drawn on
  double spacing = 0.;              ///< rho of the sample before blurring: mean distance to the 6 nearest others
  double blur_radius = 0.;          ///< the blur radius, in the unit of the coordinates
};

/*
  Samples `mesh` with `n_points` points and blurs its sharp features over r_b =
  `blur_radius_in_spacings` times the spacing rho:
  - sampling: 5 n area-uniform random samples (CGAL::Random(seed)), thinned to n by weighted sample
    elimination (Yuksel, "Sample elimination for generating Poisson disk sample sets", 2015): the
    most crowded sample is removed until n are left, which gives an even (blue-noise) sampling;
  - blur: 3 passes of p_i <- sum_j w_ij p_j / sum_j w_ij over the samples j within r_b / sqrt(3) of
    sample i in the unblurred sample, w_ij = exp(-d_ij^2 / (2 (r_b / (2 sqrt 3))^2));
    samples whose face normals make more than 120 degrees with that of i are left out (opposite sides
    of a thin part must not merge). The three passes make one Gaussian of standard deviation r_b / 2.
    On a plane the averaging leaves the points on the plane; across a sharp edge it rounds the edge
    (on fandisk with r_b = 3 rho: 0.43 rho RMS from the mesh within rho / 2 of the edges, 0.02 rho
    beyond r_b, the level of the curved faces, which shrink by about r_b^2 / (8 R) for a curvature
    radius R);
  - normals: jet fitting on the 18 nearest blurred points (CGAL::jet_estimate_normals), oriented
    like the face normal of each sample.
  Deterministic for a given seed.
*/
inline Blurred_sample sample_blurred_mesh(const Reference_mesh& mesh, std::size_t n_points, double blur_radius_in_spacings,
                                          unsigned int seed = 1)
{
  namespace I = blurred_mesh_internal;
  typedef I::Point Point;
  typedef I::Vector Vector;
  if (n_points < 10) throw std::runtime_error("sample_blurred_mesh(): at least 10 points are needed");
  if (!(blur_radius_in_spacings >= 0.)) throw std::runtime_error("sample_blurred_mesh(): the blur radius must be >= 0");
  const std::vector<std::array<std::size_t, 3> >& faces = mesh.faces();

  // ---- area-uniform random samples, 5 times too many
  std::vector<double> cdf(faces.size());
  double acc = 0.;
  for (std::size_t f = 0; f < faces.size(); ++f) cdf[f] = (acc += mesh.face_area(f));
  CGAL::Random rnd(seed);
  const std::size_t M = 5 * n_points;
  std::vector<Point> cand(M);
  std::vector<std::size_t> cand_face(M);
  for (std::size_t i = 0; i < M; ++i) {
    const double u = rnd.get_double(0., acc);
    const std::size_t f = (std::min)(faces.size() - 1, std::size_t(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()));
    double r1 = std::sqrt(rnd.get_double(0., 1.)), r2 = rnd.get_double(0., 1.);
    const Vec3 a = mesh.vertex(faces[f][0]), b = mesh.vertex(faces[f][1]), c = mesh.vertex(faces[f][2]);
    const double wa = 1. - r1, wb = r1 * (1. - r2), wc = r1 * r2;
    cand[i] = Point(wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1], wa * a[2] + wb * b[2] + wc * c[2]);
    cand_face[i] = f;
  }

  // ---- weighted sample elimination down to n_points (Yuksel 2015, alpha = 8, 2D r_max): the weight
  // of a sample sums (1 - d / 2 r_max)^8 over the other samples within 2 r_max (a uniform grid of
  // that cell size finds them); the heaviest sample is removed and its neighbours' weights decrease
  const double r_max = std::sqrt(acc / (2. * std::sqrt(3.) * double(n_points))), d_max = 2. * r_max;
  std::vector<std::size_t> keep;
  {
    std::vector<std::vector<std::pair<std::size_t, double> > > nb(M);
    std::vector<double> weight(M, 0.);
    {
      double lo[3] = {cand[0].x(), cand[0].y(), cand[0].z()};
      for (const Point& q : cand)
        for (int c = 0; c < 3; ++c) lo[c] = (std::min)(lo[c], q[c]);
      auto cell = [&](const Point& q, int c) { return static_cast<long long>(std::floor((q[c] - lo[c]) / d_max)); };
      auto key = [](long long x, long long y, long long z) { return (x * 1048576LL + y) * 1048576LL + z; };
      std::unordered_map<long long, std::vector<std::size_t> > grid;
      for (std::size_t i = 0; i < M; ++i) grid[key(cell(cand[i], 0), cell(cand[i], 1), cell(cand[i], 2))].push_back(i);
      for (std::size_t i = 0; i < M; ++i) {
        const long long cx = cell(cand[i], 0), cy = cell(cand[i], 1), cz = cell(cand[i], 2);
        nb[i].reserve(32);
        for (long long dx = -1; dx <= 1; ++dx)
          for (long long dy = -1; dy <= 1; ++dy)
            for (long long dz = -1; dz <= 1; ++dz) {
              const auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
              if (it == grid.end()) continue;
              for (std::size_t j : it->second) {
                if (j == i) continue;
                const double d2 = CGAL::squared_distance(cand[i], cand[j]);
                if (!(d2 < d_max * d_max)) continue;
                const double w1 = 1. - std::sqrt(d2) / d_max, w2 = w1 * w1, w4 = w2 * w2;
                nb[i].push_back(std::make_pair(j, w4 * w4));
              }
            }
        std::sort(nb[i].begin(), nb[i].end());  // summation order independent of the hash table
        for (const auto& jw : nb[i]) weight[i] += jw.second;
      }
    }
    // indexed max-heap on the weights (they only decrease: sift down)
    std::vector<std::size_t> heap(M), pos(M);
    for (std::size_t i = 0; i < M; ++i) heap[i] = pos[i] = i;
    std::size_t size = M;
    auto heavier = [&](std::size_t a, std::size_t b) {  // ties: larger index first (deterministic)
      return weight[a] > weight[b] || (weight[a] == weight[b] && a > b);
    };
    auto swap_at = [&](std::size_t x, std::size_t y) {
      std::swap(heap[x], heap[y]);
      pos[heap[x]] = x;
      pos[heap[y]] = y;
    };
    auto sift_down = [&](std::size_t x) {
      for (;;) {
        std::size_t best = x;
        const std::size_t l = 2 * x + 1, r = 2 * x + 2;
        if (l < size && heavier(heap[l], heap[best])) best = l;
        if (r < size && heavier(heap[r], heap[best])) best = r;
        if (best == x) return;
        swap_at(x, best);
        x = best;
      }
    };
    for (std::size_t x = M / 2 + 1; x-- > 0;) sift_down(x);
    std::vector<bool> removed(M, false);
    while (size > n_points) {
      const std::size_t i = heap[0];
      removed[i] = true;
      swap_at(0, size - 1);
      --size;
      sift_down(0);
      for (const auto& jw : nb[i])
        if (!removed[jw.first]) {
          weight[jw.first] -= jw.second;
          sift_down(pos[jw.first]);
        }
    }
    for (std::size_t i = 0; i < M; ++i)
      if (!removed[i]) keep.push_back(i);
  }
  const std::size_t N = keep.size();
  std::vector<Point> p0(N);
  std::vector<Vector> fn(N);
  for (std::size_t k = 0; k < N; ++k) {
    p0[k] = cand[keep[k]];
    const Vec3 n = mesh.face_normal(cand_face[keep[k]]);
    fn[k] = Vector(n[0], n[1], n[2]);
  }

  // ---- spacing (as the package defines it: mean distance to the 6 nearest other points)
  const I::Index_tree tree(p0);
  double sum = 0.;
  std::vector<double> dist;
  for (const Point& q : p0) {
    tree.k_nearest(q, 7, dist);
    for (double d : dist) sum += d;  // the point itself adds 0
  }
  Blurred_sample out;
  out.spacing = sum / (6. * double(N));
  out.blur_radius = blur_radius_in_spacings * out.spacing;

  // ---- blur: 3 passes of Gaussian averaging over the neighbourhoods of the unblurred sample
  std::vector<Point> p = p0;
  const int passes = 3;
  const double r_pass = out.blur_radius / std::sqrt(double(passes)), sigma = 0.5 * r_pass;
  if (r_pass > 0.) {
    std::vector<std::vector<std::pair<std::size_t, double> > > nb(N);
    std::vector<std::size_t> found;
    for (std::size_t i = 0; i < N; ++i) {
      tree.in_radius(p0[i], r_pass, found);
      std::sort(found.begin(), found.end());
      for (std::size_t j : found) {
        if (fn[i] * fn[j] < -0.5) continue;
        const double d2 = CGAL::squared_distance(p0[i], p0[j]);
        nb[i].push_back(std::make_pair(j, std::exp(-d2 / (2. * sigma * sigma))));
      }
    }
    for (int pass = 0; pass < passes; ++pass) {
      std::vector<Point> q(N);
      for (std::size_t i = 0; i < N; ++i) {
        double w = 0., x = 0., y = 0., z = 0.;
        for (const auto& jw : nb[i]) {
          w += jw.second;
          x += jw.second * p[jw.first].x();
          y += jw.second * p[jw.first].y();
          z += jw.second * p[jw.first].z();
        }
        q[i] = w > 0. ? Point(x / w, y / w, z / w) : p[i];
      }
      p.swap(q);
    }
  }

  // ---- normals: jet fitting on the blurred points, oriented like the faces
  typedef std::pair<Point, Vector> PN;
  std::vector<PN> pn(N);
  for (std::size_t i = 0; i < N; ++i) pn[i] = PN(p[i], fn[i]);
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(
    pn, 18, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PN>())
              .normal_map(CGAL::Second_of_pair_property_map<PN>()));
  out.points.resize(N);
  out.normals.resize(N);
  out.sharp_points.resize(N);
  out.face_normals.resize(N);
  for (std::size_t i = 0; i < N; ++i) {
    Vector n = pn[i].second;
    const double l = std::sqrt(n.squared_length());
    n = l > 0. ? n / l : fn[i];
    if (n * fn[i] < 0.) n = -n;
    out.points[i] = I::to_vec(p[i]);
    out.normals[i] = I::to_vec(n);
    out.sharp_points[i] = I::to_vec(p0[i]);
    out.face_normals[i] = I::to_vec(fn[i]);
  }
  return out;
}

/// reads the OFF triangle mesh `off_file` (throws `std::runtime_error` with a clear message if it cannot
/// be read or is not a triangle mesh) and samples it as above
inline Blurred_sample sample_blurred_mesh(const std::string& off_file, std::size_t n_points, double blur_radius_in_spacings,
                                          unsigned int seed = 1)
{
  const Reference_mesh mesh(off_file);
  return sample_blurred_mesh(mesh, n_points, blur_radius_in_spacings, seed);
}

} // namespace rv3_samples

#endif // RV3_SAMPLES_BLURRED_MESH_SAMPLE_H
