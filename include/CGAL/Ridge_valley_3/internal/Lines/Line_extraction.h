// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_EXTRACTION_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_EXTRACTION_H

#include <CGAL/Ridge_valley_3/internal/Search/Neighbor_query.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// A feature point as the line extraction sees it (double, any frame).
struct Line_input_point
{
  Dpoint p;
  Dvector n, t;
  int type = 0;  // +1 ridge, -1 valley
  // the twofold normal: side[0] on the side of -(n x t), side[1] on that of n x t (null: unknown)
  Dvector side[2] = {CGAL::NULL_VECTOR, CGAL::NULL_VECTOR};
  double k_max = 0.;  // |k_max| at the point
  double width = 0.;  // the feature's width across the line at the point
  double contrast = 0.;  // the fall of the fitted curvature profile within r, in [0, 1]
};

struct Line_settings
{
  double spacing = 1.;          // rho
  double merge_distance = 0.;   // feature points closer than this (same type) become one node
  double link_length = 0.;      // longest edge of the spanning trees
  double spur_length = 0.;      // branches shorter than this, ending free at a junction, are pruned
  double min_line_length = 0.;  // connected pieces shorter than this are dropped
  unsigned int iterations = 10; // Taubin smoothing steps of the node positions
};

/// One extracted polyline: positions, unit tangents and normals, arc lengths, in the frame of the input.
struct Line_result
{
  int type = 0;
  std::vector<Dpoint> p;
  std::vector<Dvector> t, n;
  std::vector<std::array<Dvector, 2> > side;  // the twofold normal of each node, sides as in Line_input_point
  std::vector<double> k_max, width, contrast;  // means over the feature points merged into each node
  std::vector<double> s;
  std::size_t start_junction = (std::numeric_limits<std::size_t>::max)();
  std::size_t end_junction = (std::numeric_limits<std::size_t>::max)();
  bool closed = false;
};

inline Dvector unit_or(const Dvector& v, const Dvector& fallback)
{
  const double l = std::sqrt(v.squared_length());
  return (l > 0. && std::isfinite(l)) ? v / l : fallback;
}

/*
  The graph part of extract_ridge_valley_lines(): merge near-duplicates, minimum spanning forest
  per type, spur pruning, removal of short pieces, split at junctions, junction placement,
  Taubin smoothing, attributes. Everything is deterministic (input order, then index order).
*/
class Feature_graph
{
  struct Node
  {
    Dpoint p;
    Dvector n, t;
    Dvector side[2];  // sides of -(n x t) and n x t
    double k_max = 0., width = 0., contrast = 0.;  // means of the merged feature points'
    int type;
    std::vector<std::size_t> adj;
    bool alive = true;
  };
  std::vector<Node> m_nodes;
  std::vector<char> m_corner;  // degree-2 nodes where the line turns sharply: junctions as well
  std::vector<char> m_attached;  // free ends that attach_ends() joined to another line
  Line_settings m_s;

  bool stops(std::size_t v) const { return m_nodes[v].adj.size() != 2 || (!m_corner.empty() && m_corner[v]); }

  void remove_edge(std::size_t a, std::size_t b)
  {
    auto& la = m_nodes[a].adj;
    la.erase(std::remove(la.begin(), la.end(), b), la.end());
    auto& lb = m_nodes[b].adj;
    lb.erase(std::remove(lb.begin(), lb.end(), a), lb.end());
  }

  /*
    Iterative refinement of the feature points before the graph (the thinning of the paper's
    reference [10]): each point moves onto the principal line of the points of its type within
    2 rho (weighted PCA), three times, where that neighbourhood is clearly linear (largest eigenvalue
    above 80 % of the trace: not at junctions). Detections from both sides of a sharp crest form two
    rows a fraction of rho apart; this collapses them into one, so that the trees do not make ladders.
  */
  static void refine_points(std::vector<Line_input_point>& pts, double rho)
  {
    const double h = 2. * rho;
    std::vector<Dpoint> pos(pts.size());
    std::vector<std::size_t> near;
    for (int it = 0; it < 3; ++it) {
      for (std::size_t i = 0; i < pts.size(); ++i) pos[i] = pts[i].p;
      const Closed_ball_query balls(pos);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        balls.query(pos[i], h, near);
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        double wsum = 0.;
        for (std::size_t j : near) {
          if (pts[j].type != pts[i].type) continue;
          const double w = std::exp(-CGAL::squared_distance(pos[i], pos[j]) / (rho * rho));
          c += w * Eigen::Vector3d(pos[j].x(), pos[j].y(), pos[j].z());
          wsum += w;
        }
        c /= wsum;
        Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
        int count = 0;
        for (std::size_t j : near) {
          if (pts[j].type != pts[i].type) continue;
          const double w = std::exp(-CGAL::squared_distance(pos[i], pos[j]) / (rho * rho));
          const Eigen::Vector3d d = Eigen::Vector3d(pos[j].x(), pos[j].y(), pos[j].z()) - c;
          C += w * d * d.transpose();
          ++count;
        }
        if (count < 4) continue;
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
        const Eigen::Vector3d ev = eig.eigenvalues();  // increasing
        if (!(ev(2) > 0.8 * ev.sum())) continue;
        const Eigen::Vector3d d = eig.eigenvectors().col(2);
        const Eigen::Vector3d q(pos[i].x(), pos[i].y(), pos[i].z());
        const Eigen::Vector3d on = c + d * d.dot(q - c);
        pts[i].p = Dpoint(on(0), on(1), on(2));
      }
    }
  }

  void merge(const std::vector<Line_input_point>& in)
  {
    std::vector<Dpoint> pts;
    for (const Line_input_point& q : in) pts.push_back(q.p);
    const Closed_ball_query balls(pts);
    std::vector<char> used(in.size(), 0);
    std::vector<std::size_t> near;
    for (std::size_t i = 0; i < in.size(); ++i) {
      if (used[i]) continue;
      balls.query(in[i].p, m_s.merge_distance, near);
      Dvector sp = CGAL::NULL_VECTOR, sn = CGAL::NULL_VECTOR, st = CGAL::NULL_VECTOR;
      Dvector ss[2] = {CGAL::NULL_VECTOR, CGAL::NULL_VECTOR};
      double sk = 0., sw = 0., sc = 0.;
      const Dvector across = CGAL::cross_product(in[i].n, in[i].t);
      double count = 0.;
      for (std::size_t j : near) {
        if (used[j] || in[j].type != in[i].type) continue;
        used[j] = 1;
        sp = sp + (in[j].p - CGAL::ORIGIN);
        const bool flip_n = (in[j].n * in[i].n) < 0.;
        sn = sn + (flip_n ? -in[j].n : in[j].n);
        st = st + ((in[j].t * in[i].t) < 0. ? -in[j].t : in[j].t);
        // j's sides in i's frame: swapped when j's n x t points the other way
        const bool swap = (CGAL::cross_product(in[j].n, in[j].t) * across) < 0.;
        for (int k = 0; k < 2; ++k) {
          const Dvector& v = in[j].side[swap ? 1 - k : k];
          ss[k] = ss[k] + (flip_n ? -v : v);
        }
        sk += in[j].k_max;
        sw += in[j].width;
        sc += in[j].contrast;
        count += 1.;
      }
      Node node;
      node.p = CGAL::ORIGIN + sp / count;
      node.n = unit_or(sn, in[i].n);
      node.t = unit_or(st, in[i].t);
      // the frame of the sides is i's, and the node's tangent and normal follow i's
      for (int k = 0; k < 2; ++k) node.side[k] = unit_or(ss[k], node.n);
      node.k_max = sk / count;
      node.width = sw / count;
      node.contrast = sc / count;
      node.type = in[i].type;
      m_nodes.push_back(node);
    }
  }

  // Kruskal on the edges shorter than the link length; an edge across the tangents costs more
  void spanning_forest()
  {
    std::vector<Dpoint> pts;
    for (const Node& v : m_nodes) pts.push_back(v.p);
    const Closed_ball_query balls(pts);
    typedef std::tuple<double, std::size_t, std::size_t> Edge;
    std::vector<Edge> edges;
    std::vector<std::size_t> near;
    for (std::size_t i = 0; i < m_nodes.size(); ++i) {
      balls.query(m_nodes[i].p, m_s.link_length, near);
      for (std::size_t j : near) {
        if (j <= i || m_nodes[j].type != m_nodes[i].type) continue;  // ridges and valleys never joined
        const Dvector d = m_nodes[j].p - m_nodes[i].p;
        const double l = std::sqrt(d.squared_length());
        if (!(l > 0.)) { edges.emplace_back(0., i, j); continue; }
        const double align = (std::max)(std::abs(d * m_nodes[i].t), std::abs(d * m_nodes[j].t)) / l;
        edges.emplace_back(l * (2. - align), i, j);
      }
    }
    std::sort(edges.begin(), edges.end());
    std::vector<std::size_t> parent(m_nodes.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    for (const Edge& e : edges) {
      const std::size_t a = find_root(parent, std::get<1>(e)), b = find_root(parent, std::get<2>(e));
      if (a == b) continue;
      parent[a] = b;
      m_nodes[std::get<1>(e)].adj.push_back(std::get<2>(e));
      m_nodes[std::get<2>(e)].adj.push_back(std::get<1>(e));
    }
  }

  // walks from `from` through `next` along nodes of degree 2; returns the path (from excluded)
  std::vector<std::size_t> walk(std::size_t from, std::size_t next, double& length) const
  {
    std::vector<std::size_t> path;
    length = 0.;
    std::size_t prev = from, cur = next;
    while (true) {
      length += std::sqrt(CGAL::squared_distance(m_nodes[prev].p, m_nodes[cur].p));
      path.push_back(cur);
      if (stops(cur) || cur == from) break;
      const std::size_t nxt = m_nodes[cur].adj[0] == prev ? m_nodes[cur].adj[1] : m_nodes[cur].adj[0];
      prev = cur;
      cur = nxt;
    }
    return path;
  }

  void prune_spurs()
  {
    for (int pass = 0; pass < 8; ++pass) {
      bool changed = false;
      for (std::size_t i = 0; i < m_nodes.size(); ++i) {
        if (!m_nodes[i].alive || m_nodes[i].adj.size() != 1) continue;
        double length;
        std::vector<std::size_t> path = walk(i, m_nodes[i].adj[0], length);
        const std::size_t end = path.back();
        if (m_nodes[end].adj.size() < 3 || !(length < m_s.spur_length)) continue;
        // delete i and the path up to (not including) the junction
        path.pop_back();
        path.insert(path.begin(), i);
        for (std::size_t k = 0; k + 1 < path.size(); ++k) remove_edge(path[k], path[k + 1]);
        remove_edge(path.back(), end);
        for (std::size_t v : path) m_nodes[v].alive = false;
        changed = true;
      }
      if (!changed) break;
    }
  }

  void drop_short_pieces()
  {
    std::vector<char> seen(m_nodes.size(), 0);
    std::vector<std::size_t> stack, comp;
    for (std::size_t i = 0; i < m_nodes.size(); ++i) {
      if (seen[i] || !m_nodes[i].alive) continue;
      comp.clear();
      stack.assign(1, i);
      seen[i] = 1;
      double length = 0.;
      while (!stack.empty()) {
        const std::size_t v = stack.back();
        stack.pop_back();
        comp.push_back(v);
        for (std::size_t w : m_nodes[v].adj) {
          if (w > v) length += std::sqrt(CGAL::squared_distance(m_nodes[v].p, m_nodes[w].p));
          if (!seen[w]) { seen[w] = 1; stack.push_back(w); }
        }
      }
      if (comp.size() < 2 || length < m_s.min_line_length)
        for (std::size_t v : comp) { m_nodes[v].alive = false; m_nodes[v].adj.clear(); }
    }
  }

  // a junction sits where the lines ending there meet best: least-squares intersection of their
  // end directions (within one link length of the tree node)
  Dpoint junction_position(std::size_t j, const std::vector<std::vector<std::size_t> >& ends) const
  {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (const std::vector<std::size_t>& path : ends) {  // path[0] is next to j
      const std::size_t k = (std::min<std::size_t>)(3, path.size()) - 1;
      const Dpoint q = m_nodes[path[k]].p;
      const Dvector d = unit_or(m_nodes[path[0]].p - q, CGAL::NULL_VECTOR);
      if (d == CGAL::NULL_VECTOR) continue;
      const Eigen::Vector3d dv(d.x(), d.y(), d.z()), qv(q.x(), q.y(), q.z());
      const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - dv * dv.transpose();
      A += P;
      b += P * qv;
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sv = svd.singularValues();
    if (!(sv(2) > 1e-3 * sv(0))) return m_nodes[j].p;  // (nearly) parallel lines: keep the node
    const Eigen::Vector3d x = svd.solve(b);
    const Dpoint X(x(0), x(1), x(2));
    if (!(CGAL::squared_distance(X, m_nodes[j].p) <= m_s.link_length * m_s.link_length)) return m_nodes[j].p;
    return X;
  }

  // the node reached `steps` edges away from v, leaving through its neighbour w, along degree-2 nodes
  std::size_t step_along(std::size_t v, std::size_t w, int steps) const
  {
    std::size_t prev = v, cur = w;
    for (int k = 1; k < steps && m_nodes[cur].adj.size() == 2; ++k) {
      const std::size_t nxt = m_nodes[cur].adj[0] == prev ? m_nodes[cur].adj[1] : m_nodes[cur].adj[0];
      if (nxt == v) break;
      prev = cur;
      cur = nxt;
    }
    return cur;
  }

  // sharp turns of a line (a CAD corner where two edges were joined): local maxima of the turning
  // angle, measured three nodes away on each side, above 50 degrees. An end that attach_ends() joined
  // is not one: its attachment may turn by up to 60 degrees where the detection faded short of the
  // line it meets, and a corner there would split the attachment off as a line of its own.
  void find_corners()
  {
    const std::size_t n = m_nodes.size();
    m_corner.assign(n, 0);
    std::vector<double> angle(n, 0.);
    for (std::size_t v = 0; v < n; ++v) {
      if (!m_nodes[v].alive || m_nodes[v].adj.size() != 2 || (!m_attached.empty() && m_attached[v])) continue;
      const Dvector d1 = unit_or(m_nodes[step_along(v, m_nodes[v].adj[0], 3)].p - m_nodes[v].p, CGAL::NULL_VECTOR);
      const Dvector d2 = unit_or(m_nodes[step_along(v, m_nodes[v].adj[1], 3)].p - m_nodes[v].p, CGAL::NULL_VECTOR);
      angle[v] = std::acos((std::max)(-1., (std::min)(1., -(d1 * d2))));
    }
    const double sharp = 50. * 3.14159265358979323846 / 180.;
    for (std::size_t v = 0; v < n; ++v) {
      if (!(angle[v] > sharp)) continue;
      bool peak = true;
      for (std::size_t w : m_nodes[v].adj)
        peak = peak && (angle[v] > angle[w] || (angle[v] == angle[w] && v < w));
      m_corner[v] = peak ? 1 : 0;
    }
  }

  // Free ends that stop short of another line (detections fade where CAD edges meet) are joined to
  // the nearest node within 1.5 link lengths ahead of them (a cone of 60 degrees around their
  // direction), junctions, corners and other ends first: this makes T and Y junctions.
  void attach_ends()
  {
    std::vector<Dpoint> pts;
    for (const Node& v : m_nodes) pts.push_back(v.p);
    const double reach = 1.5 * m_s.link_length;
    const Closed_ball_query balls(pts);
    m_attached.assign(m_nodes.size(), 0);
    std::vector<std::size_t> near, own;
    for (std::size_t e = 0; e < m_nodes.size(); ++e) {
      if (!m_nodes[e].alive || m_nodes[e].adj.size() != 1) continue;
      const Dvector out = unit_or(m_nodes[e].p - m_nodes[step_along(e, m_nodes[e].adj[0], 3)].p, CGAL::NULL_VECTOR);
      if (out == CGAL::NULL_VECTOR) continue;
      own.assign(1, e);  // the end's own line nearby is not a target
      {
        std::size_t prev = e, cur = m_nodes[e].adj[0];
        for (int k = 0; k < 8; ++k) {
          own.push_back(cur);
          if (m_nodes[cur].adj.size() != 2) break;
          const std::size_t nxt = m_nodes[cur].adj[0] == prev ? m_nodes[cur].adj[1] : m_nodes[cur].adj[0];
          prev = cur;
          cur = nxt;
        }
      }
      balls.query(m_nodes[e].p, reach, near);
      std::size_t best = m_nodes.size();
      std::pair<int, double> best_score(2, 0.);
      for (std::size_t x : near) {
        if (!m_nodes[x].alive || m_nodes[x].type != m_nodes[e].type || m_nodes[x].adj.empty()) continue;
        if (std::find(own.begin(), own.end(), x) != own.end()) continue;
        const Dvector d = m_nodes[x].p - m_nodes[e].p;
        const double l = std::sqrt(d.squared_length());
        if (!(l > 0.) || d * out < 0.5 * l) continue;
        const bool special = m_nodes[x].adj.size() != 2 || (!m_corner.empty() && m_corner[x]);
        const std::pair<int, double> score(special ? 0 : 1, l);
        if (score < best_score) { best_score = score; best = x; }
      }
      if (best == m_nodes.size()) continue;
      m_nodes[e].adj.push_back(best);
      m_nodes[best].adj.push_back(e);
      m_attached[e] = 1;
    }
  }

  // A branch between two junctions shorter than 2 rho, or between a sharp turn and a junction or
  // another turn shorter than the spur length, is an artefact of where the detections stop near a
  // corner: it is contracted, its far end merged into its near end.
  void contract_short_branches()
  {
    for (int pass = 0; pass < 8; ++pass) {
      bool changed = false;
      for (std::size_t a = 0; a < m_nodes.size(); ++a) {
        if (!m_nodes[a].alive || !stops(a) || m_nodes[a].adj.size() < 2) continue;
        for (std::size_t k = 0; k < m_nodes[a].adj.size(); ++k) {
          double length;
          const std::vector<std::size_t> path = walk(a, m_nodes[a].adj[k], length);
          const std::size_t b = path.back();
          if (b == a || m_nodes[b].adj.size() < 2 || !stops(b)) continue;
          const bool turn = m_corner[a] || m_corner[b];
          if (!(length < (turn ? m_s.spur_length : 2. * m_s.spacing))) continue;
          // remove the path, then give b's other branches to a
          std::size_t prev = a;
          for (std::size_t v : path) { remove_edge(prev, v); prev = v; }
          for (std::size_t k2 = 0; k2 + 1 < path.size(); ++k2) m_nodes[path[k2]].alive = false;
          const std::vector<std::size_t> others = m_nodes[b].adj;
          for (std::size_t w : others) {
            remove_edge(b, w);
            if (w != a && std::find(m_nodes[a].adj.begin(), m_nodes[a].adj.end(), w) == m_nodes[a].adj.end()) {
              m_nodes[a].adj.push_back(w);
              m_nodes[w].adj.push_back(a);
            }
          }
          m_nodes[b].alive = false;
          m_corner[a] = (m_corner[a] || m_corner[b]) && m_nodes[a].adj.size() == 2;
          m_corner[b] = 0;
          changed = true;
          break;
        }
      }
      if (!changed) break;
    }
  }

  static void smooth(std::vector<Dpoint>& p, bool closed, unsigned int iterations)
  {
    const std::size_t n = p.size();
    if (n < 3) return;
    std::vector<Dpoint> q(n);
    for (unsigned int it = 0; it < 2 * iterations; ++it) {
      const double f = (it % 2 == 0) ? 0.5 : -0.53;  // Taubin lambda | mu: no shrinkage
      for (std::size_t i = 0; i < n; ++i) {
        const bool end = !closed && (i == 0 || i + 1 == n);
        if (end) { q[i] = p[i]; continue; }
        const Dpoint& a = p[(i + n - 1) % n];
        const Dpoint& c = p[(i + 1) % n];
        const Dvector lap = 0.5 * ((a - p[i]) + (c - p[i]));
        q[i] = p[i] + f * lap;
      }
      p.swap(q);
    }
  }

public:
  Feature_graph(std::vector<Line_input_point> in, const Line_settings& s) : m_s(s)
  {
    refine_points(in, s.spacing);
    merge(in);
    spanning_forest();
    prune_spurs();
    drop_short_pieces();
    find_corners();
    attach_ends();
    find_corners();
    contract_short_branches();
    prune_spurs();  // ends left short by the attachments
  }

  std::size_t number_of_nodes() const { return m_nodes.size(); }

  /// splits the forest at its junctions into polylines; `junctions` receives the junction positions
  void extract(std::vector<Line_result>& lines, std::vector<Dpoint>& junctions)
  {
    lines.clear();
    junctions.clear();
    const std::size_t none = (std::numeric_limits<std::size_t>::max)();
    std::vector<std::size_t> junction_id(m_nodes.size(), none);
    for (std::size_t i = 0; i < m_nodes.size(); ++i)
      if (m_nodes[i].alive && (m_nodes[i].adj.size() >= 3 || m_corner[i])) {
        junction_id[i] = junctions.size();
        junctions.push_back(m_nodes[i].p);
      }
    // junction placement from the branches that leave it
    for (std::size_t i = 0; i < m_nodes.size(); ++i) {
      if (junction_id[i] == none) continue;
      std::vector<std::vector<std::size_t> > ends;
      for (std::size_t w : m_nodes[i].adj) {
        double length;
        ends.push_back(walk(i, w, length));
      }
      junctions[junction_id[i]] = junction_position(i, ends);
    }
    std::vector<std::vector<std::size_t> > paths;
    std::vector<char> closed_flags;
    std::vector<char> visited(m_nodes.size(), 0);
    // open paths: from every end or junction, along every branch not yet taken
    std::vector<std::pair<std::size_t, std::size_t> > taken;  // (end node, its neighbour) of the paths found
    for (std::size_t i = 0; i < m_nodes.size(); ++i) {
      if (!m_nodes[i].alive || m_nodes[i].adj.empty() || !stops(i)) continue;
      for (std::size_t w : m_nodes[i].adj) {
        if (std::find(taken.begin(), taken.end(), std::make_pair(i, w)) != taken.end()) continue;
        double length;
        std::vector<std::size_t> path = walk(i, w, length);
        path.insert(path.begin(), i);
        const std::size_t last = path.back(), before = path[path.size() - 2];
        taken.push_back(std::make_pair(i, w));
        taken.push_back(std::make_pair(last, before));
        for (std::size_t v : path) visited[v] = 1;
        paths.push_back(path);
        closed_flags.push_back(0);
      }
    }
    // closed loops of degree-2 nodes
    for (std::size_t i = 0; i < m_nodes.size(); ++i) {
      if (!m_nodes[i].alive || visited[i] || stops(i)) continue;
      double length;
      std::vector<std::size_t> path = walk(i, m_nodes[i].adj[0], length);
      path.insert(path.begin(), i);
      if (path.back() == i) path.pop_back();
      for (std::size_t v : path) visited[v] = 1;
      paths.push_back(path);
      closed_flags.push_back(1);
    }

    for (std::size_t k = 0; k < paths.size(); ++k) {
      const std::vector<std::size_t>& path = paths[k];
      Line_result line;
      line.type = m_nodes[path.front()].type;
      line.closed = closed_flags[k] != 0;
      for (std::size_t v : path) line.p.push_back(junction_id[v] != none ? junctions[junction_id[v]] : m_nodes[v].p);
      if (!line.closed) {
        line.start_junction = junction_id[path.front()];
        line.end_junction = junction_id[path.back()];
      }
      smooth(line.p, line.closed, m_s.iterations);
      const std::size_t n = line.p.size();
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t a = line.closed ? (i + n - 1) % n : (i == 0 ? 0 : i - 1);
        const std::size_t b = line.closed ? (i + 1) % n : (i + 1 == n ? n - 1 : i + 1);
        const Node& node = m_nodes[path[i]];
        const Dvector t = unit_or(line.p[b] - line.p[a], node.t);
        const Dvector nn = node.n;
        line.t.push_back(t);
        line.n.push_back(unit_or(nn - (nn * t) * t, nn));
        // the node's sides in the line's frame (its tangent runs from the first node to the last)
        const bool swap = (CGAL::cross_product(line.n.back(), t) * CGAL::cross_product(node.n, node.t)) < 0.;
        line.side.push_back({{node.side[swap ? 1 : 0], node.side[swap ? 0 : 1]}});
        line.k_max.push_back(node.k_max);
        line.width.push_back(node.width);
        line.contrast.push_back(node.contrast);
        line.s.push_back(i == 0 ? 0. : line.s.back() + std::sqrt(CGAL::squared_distance(line.p[i - 1], line.p[i])));
      }
      lines.push_back(line);
    }
  }
};

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_EXTRACTION_H
