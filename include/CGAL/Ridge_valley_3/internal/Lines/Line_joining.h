// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_JOINING_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_JOINING_H

#include <CGAL/Ridge_valley_3/Feature_types.h>
#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>
#include <CGAL/Ridge_valley_3/internal/Lines/Line_extraction.h>
#include <CGAL/Ridge_valley_3/internal/Lines/Line_measures.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  The lines that the significance rule keeps, rejoined where it dropped lines. A line is split
  wherever another one meets it; on a dense sample of a tessellated CAD part the creases between
  facets meet every edge every few rho, so once they are dropped an edge would stay cut in as many
  pieces as creases met it. Two kept lines that are the only kept ones at a junction, and continue
  each other there (turning by at most 50 degrees, the limit of a sharp turn of the extraction,
  measured three nodes away), become one line; ends facing each other across a short gap are joined
  too (bridge_gaps()). An end at a junction where no other kept line ends keeps the junction's index
  (the segmentation does not extend it: letting it extend, as a free end, cut one more patch on blurred
  fandisk, Rand index 0.957 -> 0.940).
*/
template <typename GeomTraits>
class Kept_line_joining
{
  typedef Feature_line<GeomTraits> Line;
  typedef Feature_line_node<GeomTraits> Node;
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Vector_3 Vector_3;
  typedef std::size_t Index;
  typedef std::pair<Index, int> End;  // a kept line and its end (0: front, 1: back)
  static constexpr Index none = (std::numeric_limits<Index>::max)();

public:
  /// `keep[i]`: whether `lines[i]` is kept
  Kept_line_joining(const std::vector<Line>& lines, const std::vector<char>& keep)
  {
    for (Index i = 0; i < lines.size(); ++i)
      if (keep[i]) m_kept.push_back(&lines[i]);
    find_links();
    bridge_gaps();
  }

  /// the kept lines, joined, in the order of their first piece
  std::vector<Line> joined() const
  {
    std::vector<Line> out;
    std::vector<char> done(m_kept.size(), 0);
    for (Index k = 0; k < m_kept.size(); ++k) {
      if (done[k]) continue;
      // walk back from k's front to the first piece of its chain: an end that continues into no
      // other, or k again (a loop of pieces, started at k)
      End e(k, 0);
      for (;;) {
        const End previous = m_link[e.first][std::size_t(e.second)];
        if (previous.first == none || previous.first == k) break;
        e = End(previous.first, 1 - previous.second);
      }
      if (m_link[e.first][std::size_t(e.second)].first == k) e = End(k, 0);
      const Index start = e.first;
      const int from = e.second;
      out.push_back(chain_from(start, from, done));
    }
    return out;
  }

private:
  std::vector<const Line*> m_kept;
  std::vector<std::array<End, 2> > m_link;             // per kept line and end: the end it continues into
  std::vector<std::array<char, 2> > m_bridge;          // whether that link spans a gap (no shared node)
  std::map<Index, std::vector<End> > m_ends;           // per junction, the kept lines' ends there

  const Line& kept(Index k) const { return *m_kept[k]; }

  static Index junction_at(const Line& l, int end) { return end == 0 ? l.start_junction : l.end_junction; }

  static Dpoint position(const Node& n) { return to_double_point(n.position); }

  // the unit direction from an end of a line into it, to the node three nodes away
  static Dvector inward(const Line& l, int end)
  {
    const std::size_t n = l.nodes.size(), steps = (std::min<std::size_t>)(3, n - 1);
    const Dpoint a = position(end == 0 ? l.nodes.front() : l.nodes.back());
    const Dpoint b = position(end == 0 ? l.nodes[steps] : l.nodes[n - 1 - steps]);
    return unit_or(b - a, CGAL::NULL_VECTOR);
  }

  void find_links()
  {
    m_link.assign(m_kept.size(), {{End(none, 0), End(none, 0)}});
    m_bridge.assign(m_kept.size(), {{0, 0}});
    for (Index k = 0; k < m_kept.size(); ++k)
      for (int e = 0; e < 2; ++e)
        if (!kept(k).is_closed && junction_at(kept(k), e) != Line::no_junction)
          m_ends[junction_at(kept(k), e)].push_back(End(k, e));
    const double cos_sharp = std::cos(50. * 3.14159265358979323846 / 180.);
    for (const auto& j : m_ends) {
      if (j.second.size() != 2) continue;
      const End a = j.second[0], b = j.second[1];
      // the turn: between the direction into the junction along one line and out of it along the other
      const double c = -(inward(kept(a.first), a.second) * inward(kept(b.first), b.second));
      if (!(c >= cos_sharp)) continue;
      m_link[a.first][std::size_t(a.second)] = b;
      m_link[b.first][std::size_t(b.second)] = a;
    }
  }

  // the ends that may be bridged, of open kept lines: at no junction, or at one where no other kept
  // line ends
  bool is_free(End e) const
  {
    const Index j = junction_at(kept(e.first), e.second);
    return !kept(e.first).is_closed && m_link[e.first][std::size_t(e.second)].first == none &&
           (j == Line::no_junction || m_ends.at(j).size() == 1);
  }

  /*
    Free ends that face each other across a gap: the detection misses a few points along an edge here
    and there (5 to 16 node spacings on CAD meshes sampled at 10^5 to 3 10^5 points), and the
    extraction bridges up to 1.5 link lengths only. Each end's direction within 30 degrees of the gap,
    the gap at most 16 median node spacings of the kept lines; the shortest gaps first, each end once.
  */
  void bridge_gaps()
  {
    std::vector<double> steps;
    for (const Line* l : m_kept)
      for (std::size_t i = 0; i + 1 < l->nodes.size(); ++i)
        steps.push_back(std::sqrt(CGAL::squared_distance(position(l->nodes[i]), position(l->nodes[i + 1]))));
    if (steps.empty()) return;
    std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
    const double reach = 16. * steps[steps.size() / 2], cos_cone = std::cos(30. * 3.14159265358979323846 / 180.);
    std::vector<End> ends;
    for (Index k = 0; k < m_kept.size(); ++k)
      for (int e = 0; e < 2; ++e)
        if (is_free(End(k, e))) ends.push_back(End(k, e));
    std::vector<std::tuple<double, std::size_t, std::size_t> > gaps;
    for (std::size_t a = 0; a < ends.size(); ++a)
      for (std::size_t b = a + 1; b < ends.size(); ++b) {
        const Line& la = kept(ends[a].first);
        const Line& lb = kept(ends[b].first);
        if (la.type != lb.type) continue;
        const Dvector g = position(end_node(lb, ends[b].second)) - position(end_node(la, ends[a].second));
        const double l = std::sqrt(g.squared_length());
        if (!(l > 0.) || l > reach) continue;
        // facing: each end's outward direction (against `inward`) towards the other end
        if (-(inward(la, ends[a].second) * g) < cos_cone * l || inward(lb, ends[b].second) * g < cos_cone * l) continue;
        gaps.emplace_back(l, a, b);
      }
    std::sort(gaps.begin(), gaps.end());
    for (const auto& gap : gaps) {
      const End a = ends[std::get<1>(gap)], b = ends[std::get<2>(gap)];
      if (!is_free(a) || !is_free(b)) continue;
      m_link[a.first][std::size_t(a.second)] = b;
      m_link[b.first][std::size_t(b.second)] = a;
      m_bridge[a.first][std::size_t(a.second)] = m_bridge[b.first][std::size_t(b.second)] = 1;
    }
  }

  static const Node& end_node(const Line& l, int end) { return end == 0 ? l.nodes.front() : l.nodes.back(); }

  // appends the nodes of line l to `out`, entering it at end `from` (reversed when that is its back);
  // `shared`: its first node is the last one of `out` (a junction), appended once
  static void append(const Line& l, int from, bool shared, Line& out)
  {
    const std::size_t n = l.nodes.size();
    for (std::size_t s = shared ? 1 : 0; s < n; ++s) {
      Node node = l.nodes[from == 0 ? s : n - 1 - s];
      if (from == 1) {  // reversed: the tangent turns, and with it normal x tangent, so the sides swap
        node.tangent = Vector_3(-node.tangent.x(), -node.tangent.y(), -node.tangent.z());  // traits need no unary minus
        std::swap(node.side_normals[0], node.side_normals[1]);
      }
      out.nodes.push_back(node);
    }
  }

  Line chain_from(Index k, int from, std::vector<char>& done) const
  {
    if (m_link[k][0].first == none && m_link[k][1].first == none) {  // a piece on its own
      done[k] = 1;
      return kept(k);
    }
    Line out;
    out.type = kept(k).type;
    out.start_junction = junction_at(kept(k), from);
    std::vector<std::size_t> joints;  // the nodes where two pieces meet, or either side of a gap
    bool shared = false;
    for (;;) {
      done[k] = 1;
      if (!out.nodes.empty()) {
        joints.push_back(out.nodes.size() - 1);
        if (!shared) joints.push_back(out.nodes.size());
      }
      append(kept(k), from, shared, out);
      const End next = m_link[k][std::size_t(1 - from)];
      shared = !m_bridge[k][std::size_t(1 - from)];
      if (next.first == none) {
        out.end_junction = junction_at(kept(k), 1 - from);
        break;
      }
      if (done[next.first]) {  // back at the first piece: a loop
        out.is_closed = true;
        if (shared) out.nodes.pop_back();  // its first node came again last
        else joints.push_back(out.nodes.size() - 1);
        joints.push_back(0);
        break;
      }
      k = next.first;
      from = next.second;
    }
    if (out.is_closed) out.start_junction = out.end_junction = Line::no_junction;
    finish(joints, out);
    return out;
  }

  // the tangents and normals at the joints (central difference), the arc lengths and the measures
  static void finish(const std::vector<std::size_t>& joints, Line& out)
  {
    const std::size_t n = out.nodes.size();
    std::vector<Dpoint> p;
    for (const Node& node : out.nodes) p.push_back(position(node));
    for (std::size_t i : joints) {
      const Dvector t = unit_or(p[(i + 1) % n] - p[i == 0 ? n - 1 : i - 1], CGAL::NULL_VECTOR);
      if (t == CGAL::NULL_VECTOR) continue;
      const Dvector nn = to_double_vector(out.nodes[i].normal), m = unit_or(nn - (nn * t) * t, nn);
      out.nodes[i].tangent = Vector_3(FT(t.x()), FT(t.y()), FT(t.z()));
      out.nodes[i].normal = Vector_3(FT(m.x()), FT(m.y()), FT(m.z()));
    }
    Line_node_values values;
    double s = 0.;
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) s += std::sqrt(CGAL::squared_distance(p[i - 1], p[i]));
      out.nodes[i].arc_length = FT(s);
      values.strength.push_back(CGAL::to_double(out.nodes[i].strength));
      values.sharpness.push_back(CGAL::to_double(out.nodes[i].sharpness));
      values.width.push_back(CGAL::to_double(out.nodes[i].width));
      values.contrast.push_back(CGAL::to_double(out.nodes[i].contrast));
    }
    const Line_measures m = measure_line(p, values, out.is_closed);
    out.length = FT(m.length);
    out.strength = FT(m.strength);
    out.sharpness = FT(m.sharpness);
    out.width = FT(m.width);
    out.contrast = FT(m.contrast);
  }
};

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_JOINING_H
