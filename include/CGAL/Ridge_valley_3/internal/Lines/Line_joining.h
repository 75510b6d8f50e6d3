// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_JOINING_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_LINE_JOINING_H

#include <CGAL/Ridge_valley_3/Feature_types.h>
#include <CGAL/Ridge_valley_3/internal/Lines/Line_measures.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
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
  measured three nodes away), become one line; a junction where one kept line ends is a free end.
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
  std::map<Index, std::vector<End> > m_ends;           // per junction, the kept lines' ends there

  const Line& kept(Index k) const { return *m_kept[k]; }

  static Index junction_at(const Line& l, int end) { return end == 0 ? l.start_junction : l.end_junction; }

  static Dvector to_dvector(const Vector_3& v) { return Dvector(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())); }

  static Dpoint position(const Node& n)
  {
    return Dpoint(CGAL::to_double(n.position.x()), CGAL::to_double(n.position.y()), CGAL::to_double(n.position.z()));
  }

  // the unit direction from an end of a line into it, to the node three nodes away
  static Dvector inward(const Line& l, int end)
  {
    const std::size_t n = l.nodes.size(), steps = (std::min<std::size_t>)(3, n - 1);
    const Dpoint a = position(end == 0 ? l.nodes.front() : l.nodes.back());
    const Dpoint b = position(end == 0 ? l.nodes[steps] : l.nodes[n - 1 - steps]);
    const Dvector d = b - a;
    const double len = std::sqrt(d.squared_length());
    return len > 0. ? d / len : CGAL::NULL_VECTOR;
  }

  void find_links()
  {
    m_link.assign(m_kept.size(), {{End(none, 0), End(none, 0)}});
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

  // appends the nodes of line l to `out`, entering it at end `from` (reversed when that is its back)
  static void append(const Line& l, int from, Line& out)
  {
    const std::size_t n = l.nodes.size();
    for (std::size_t s = out.nodes.empty() ? 0 : 1; s < n; ++s) {  // the shared junction node once
      Node node = l.nodes[from == 0 ? s : n - 1 - s];
      if (from == 1) {  // reversed: the tangent turns, and with it normal x tangent, so the sides swap
        node.tangent = -node.tangent;
        std::swap(node.side_normals[0], node.side_normals[1]);
      }
      out.nodes.push_back(node);
    }
  }

  // a junction where this line alone ends is a free end
  void free_lonely_ends(Line& l) const
  {
    for (std::size_t* j : {&l.start_junction, &l.end_junction})
      if (*j != Line::no_junction && m_ends.at(*j).size() == 1) *j = Line::no_junction;
  }

  Line chain_from(Index k, int from, std::vector<char>& done) const
  {
    if (m_link[k][0].first == none && m_link[k][1].first == none) {  // a piece on its own
      done[k] = 1;
      Line single = kept(k);
      free_lonely_ends(single);
      return single;
    }
    Line out;
    out.type = kept(k).type;
    out.start_junction = junction_at(kept(k), from);
    std::vector<std::size_t> joints;  // the nodes where two pieces meet
    for (;;) {
      done[k] = 1;
      if (!out.nodes.empty()) joints.push_back(out.nodes.size() - 1);
      append(kept(k), from, out);
      const End next = m_link[k][std::size_t(1 - from)];
      if (next.first == none) {
        out.end_junction = junction_at(kept(k), 1 - from);
        break;
      }
      if (done[next.first]) {  // back at the first piece: a loop, whose first node came again last
        out.is_closed = true;
        out.nodes.pop_back();
        joints.push_back(0);
        break;
      }
      k = next.first;
      from = next.second;
    }
    if (out.is_closed) out.start_junction = out.end_junction = Line::no_junction;
    free_lonely_ends(out);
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
      const Dvector d = p[(i + 1) % n] - p[i == 0 ? n - 1 : i - 1];
      const double len = std::sqrt(d.squared_length());
      if (!(len > 0.)) continue;
      const Dvector t = d / len, nn = to_dvector(out.nodes[i].normal);
      const Dvector m = nn - (nn * t) * t;
      const double ml = std::sqrt(m.squared_length());
      out.nodes[i].tangent = Vector_3(FT(t.x()), FT(t.y()), FT(t.z()));
      if (ml > 0.) out.nodes[i].normal = Vector_3(FT(m.x() / ml), FT(m.y() / ml), FT(m.z() / ml));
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
