// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_QUERY_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_QUERY_H

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <boost/iterator/counting_iterator.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_sort.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// whether the concurrency tag asks for several threads (also for the building of search structures)
template <typename ConcurrencyTag>
constexpr bool is_parallel() { return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value; }

/// std::sort, or TBB's parallel sort when `parallel` (the same result for a strict total order)
template <typename Iterator, typename Less>
void sort_maybe_parallel(bool parallel, Iterator begin, Iterator end, const Less& less)
{
#ifdef CGAL_LINKED_WITH_TBB
  if (parallel) { tbb::parallel_sort(begin, end, less); return; }
#else
  (void)parallel;
#endif
  std::sort(begin, end, less);
}

/// the root of `i` in the union-find forest `parent` (paths halved on the way)
template <typename Index>
Index find_root(std::vector<Index>& parent, Index i)
{
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

typedef CGAL::Simple_cartesian<double> Dk;   // all numerics of the package run in double
typedef Dk::Point_3 Dpoint;
typedef Dk::Vector_3 Dvector;

/// what the queries return for points at exactly the same position
enum class Coincident_points
{
  ALL,  ///< every one of them (for small sets whose members all matter: line nodes, peaks)
  ONCE  ///< the first of them in input order only (for the cloud: a repeated point is no new evidence)
};

/*
  One kd-tree over the (recentred, double) points of a call, built once and shared read-only by
  every step and thread. Keys are indices into the point vector, so results map straight back to
  the user's range.

  The tree holds each distinct position once: CGAL's kd-tree cannot split a set of identical points
  (it peels them off one per level, whatever the splitter), which overflows the stack at some 10^4
  copies of a scanner's (0,0,0). With Coincident_points::ONCE the queries also return each position
  once, so that 10^5 copies cost a fit no more than one, and merged overlapping scans give the
  results of the merged surface.
*/
class Neighbor_query
{
  typedef CGAL::Search_traits_3<Dk> Base_traits;
  typedef CGAL::Pointer_property_map<Dpoint>::const_type Index_to_point_map;
  typedef CGAL::Search_traits_adapter<std::size_t, Index_to_point_map, Base_traits> Traits;
  typedef CGAL::Sliding_midpoint<Traits> Splitter;
  typedef CGAL::Kd_tree<Traits, Splitter, CGAL::Tag_true, CGAL::Tag_true> Tree;
  typedef CGAL::Distance_adapter<std::size_t, Index_to_point_map, CGAL::Euclidean_distance<Base_traits> > Distance;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits, Distance, Splitter, Tree> Knn;
  typedef CGAL::Fuzzy_sphere<Traits> Sphere;

  const std::vector<Dpoint>& m_points;
  const Coincident_points m_report;
  // only when some points coincide: the distinct positions (the tree's keys index them) and their
  // members, m_members[m_first[g] .. m_first[g + 1]) in input order
  std::vector<Dpoint> m_distinct;
  std::vector<std::size_t> m_first, m_members;
  const bool m_grouped;
  Index_to_point_map m_map;
  Tree m_tree;
  const bool m_parallel;  // build with several threads

  /*
    Optional uniform grid for the fixed-radius queries (build_grid()): on surface samples, visiting
    the cells around q is about twice as fast as descending the kd-tree. Cells of side m_cell are
    grouped in columns along z; a column (kx, ky) is found by hashing, its cells are sorted by kz,
    and the keyed points are stored in cell order (coordinates copied, 3 per point), so the points
    of the consecutive cells of one column are one contiguous run.
  */
  double m_cell = 0.;                           // 0: no grid
  double m_grid_request = -1.;                  // the cell of the last build_grid() (-1: none yet)
  double m_lo[3] = {0., 0., 0.};                // grid origin
  std::int64_t m_dim[3] = {0, 0, 0};            // cells per axis
  std::vector<std::uint64_t> m_slot_column;     // hash table: kx * m_dim[1] + ky + 1 (0: empty)
  std::vector<std::uint32_t> m_slot_index;      // column number of the slot
  std::vector<std::uint32_t> m_column_first;    // cells of column c: [m_column_first[c], m_column_first[c + 1])
  std::vector<std::int64_t> m_cell_kz;          // kz of each cell
  std::vector<std::size_t> m_cell_first;        // points of cell j: [m_cell_first[j], m_cell_first[j + 1])
  std::vector<double> m_grid_xyz;               // coordinates in cell order, 3 per point
  std::vector<std::size_t> m_grid_key;          // tree key (index into keyed_points()) in cell order

  static std::uint64_t hash_slot(std::uint64_t column, std::size_t mask)
  {
    return std::size_t((column * 0x9E3779B97F4A7C15ull) >> 20) & mask;
  }

  /// the cell index of coordinate x along `axis`, clamped to [-1, m_dim] (NaN: -1) before the
  /// conversion, which would be undefined for values beyond the range of std::int64_t
  std::int64_t cell_of(double x, int axis) const
  {
    const double c = std::floor((x - m_lo[axis]) / m_cell);
    if (!(c > -1.)) return -1;
    if (c > double(m_dim[axis])) return m_dim[axis];
    return std::int64_t(c);
  }

  /// the keys of the points strictly within `radius` of `q`, from the grid (appended to `keys`)
  void grid_search(const Dpoint& q, double radius, std::vector<std::size_t>& keys) const
  {
    std::int64_t k0[3], k1[3];
    for (int a = 0; a < 3; ++a) {
      k0[a] = (std::max<std::int64_t>)(0, cell_of(q[a] - radius, a));
      k1[a] = (std::min<std::int64_t>)(m_dim[a] - 1, cell_of(q[a] + radius, a));
      if (k0[a] > k1[a]) return;
    }
    const double r2 = radius * radius;
    const double qx = q.x(), qy = q.y(), qz = q.z();
    const std::size_t mask = m_slot_column.size() - 1;
    for (std::int64_t kx = k0[0]; kx <= k1[0]; ++kx)
      for (std::int64_t ky = k0[1]; ky <= k1[1]; ++ky) {
        const std::uint64_t column = std::uint64_t(kx * m_dim[1] + ky) + 1;
        std::size_t slot = hash_slot(column, mask);
        while (m_slot_column[slot] != 0 && m_slot_column[slot] != column) slot = (slot + 1) & mask;
        if (m_slot_column[slot] == 0) continue;
        const std::uint32_t c = m_slot_index[slot];
        const auto begin = m_cell_kz.begin() + m_column_first[c], end = m_cell_kz.begin() + m_column_first[c + 1];
        const auto first = std::lower_bound(begin, end, k0[2]);
        const auto last = std::upper_bound(first, end, k1[2]);
        if (first == last) continue;
        const std::size_t p0 = m_cell_first[std::size_t(first - m_cell_kz.begin())];
        const std::size_t p1 = m_cell_first[std::size_t(last - m_cell_kz.begin())];
        // branch-free: every key is written, and kept when its point is inside (about half are)
        std::size_t count = keys.size();
        keys.resize(count + (p1 - p0));
        std::size_t* out = keys.data();
        const double* xyz = m_grid_xyz.data();
        const std::size_t* key = m_grid_key.data();
        for (std::size_t p = p0; p < p1; ++p) {
          // as CGAL::Fuzzy_sphere: strictly inside, squares summed in x, y, z order
          const double dx = qx - xyz[3 * p], dy = qy - xyz[3 * p + 1], dz = qz - xyz[3 * p + 2];
          out[count] = key[p];
          count += (dx * dx + dy * dy + dz * dz < r2) ? 1 : 0;
        }
        keys.resize(count);
      }
  }

  /// tree keys of the points within `radius` of `q`, in `keys` (cleared first)
  void search_in_radius(const Dpoint& q, double radius, std::vector<std::size_t>& keys) const
  {
    keys.clear();
    // cells much larger than the radius would test many far points: the kd-tree then
    if (m_cell > 0. && radius >= 0.5 * m_cell) grid_search(q, radius, keys);
    else m_tree.search(std::back_inserter(keys), Sphere(q, radius, 0., m_tree.traits()));
  }

  /// fills the groups when two points coincide or some are excluded (`excluded[i]` non-zero; null or
  /// empty: none); returns whether it did
  bool group_coincident_points(const std::vector<char>* excluded)
  {
    std::vector<std::size_t> order;
    order.reserve(m_points.size());
    for (std::size_t i = 0; i < m_points.size(); ++i)
      if (excluded == nullptr || excluded->empty() || !(*excluded)[i]) order.push_back(i);
    std::sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) {
      return m_points[a] < m_points[b] || (m_points[a] == m_points[b] && a < b);
    });
    bool any = order.size() != m_points.size();
    for (std::size_t j = 1; j < order.size() && !any; ++j) any = m_points[order[j]] == m_points[order[j - 1]];
    if (!any) return false;
    m_first.reserve(order.size() + 1);  // at most one group per point, without growth's doubled capacity
    m_distinct.reserve(order.size());
    for (std::size_t j = 0; j < order.size(); ++j)
      if (j == 0 || m_points[order[j]] != m_points[order[j - 1]]) {
        m_first.push_back(j);
        m_distinct.push_back(m_points[order[j]]);
      }
    m_first.push_back(order.size());
    m_members.swap(order);
    return true;
  }

  const std::vector<Dpoint>& keyed_points() const { return m_grouped ? m_distinct : m_points; }

  /// tree keys (`keys`, overwritten) to point indices in `out`, at most `limit` of them
  void to_points(std::vector<std::size_t>& keys, std::vector<std::size_t>& out,
                 std::size_t limit = (std::numeric_limits<std::size_t>::max)()) const
  {
    if (m_report == Coincident_points::ONCE) {
      for (std::size_t& g : keys) g = m_members[m_first[g]];
      out.swap(keys);
    } else {
      out.clear();
      for (std::size_t g : keys) {
        if (out.size() >= limit) break;
        const std::size_t count = (std::min)(m_first[g + 1] - m_first[g], limit - out.size());
        out.insert(out.end(), m_members.begin() + m_first[g], m_members.begin() + m_first[g] + count);
      }
    }
    if (out.size() > limit) out.resize(limit);
  }

  void search_k_nearest(const Dpoint& q, std::size_t k, std::vector<std::size_t>& out) const
  {
    out.clear();
    Knn search(m_tree, q, static_cast<unsigned int>(k), 0, true, Distance(m_map));
    for (typename Knn::iterator it = search.begin(); it != search.end(); ++it)
      out.push_back(it->first);
  }

public:
  /// `parallel`: the kd-tree and the grid are built by several threads (same structures: the
  /// splits and the sorts are deterministic); needs TBB, ignored without it. `excluded` (optional,
  /// one flag per point): the points never returned by any query (stray points)
  explicit Neighbor_query(const std::vector<Dpoint>& points, Coincident_points report = Coincident_points::ALL,
                          bool parallel = false, const std::vector<char>* excluded = nullptr)
    : m_points(points)
    , m_report(report)
    , m_grouped(group_coincident_points(excluded))
    , m_map(CGAL::make_property_map(keyed_points()))
    , m_tree(boost::counting_iterator<std::size_t>(0),
             boost::counting_iterator<std::size_t>(keyed_points().size()),
             Splitter(), Traits(m_map))
    , m_parallel(parallel)
  {
    // build now: concurrent queries on a lazily built tree would race
#ifdef CGAL_LINKED_WITH_TBB
    if (m_parallel) { m_tree.template build<CGAL::Parallel_tag>(); return; }
#endif
    m_tree.build();
  }

  /// the distinct positions among the points (the points themselves when none coincide), without
  /// the excluded ones
  const std::vector<Dpoint>& distinct_points() const { return keyed_points(); }

  /// the index in distinct_points() of point `i`'s position (`i` not excluded)
  std::size_t position_of(std::size_t i) const
  {
    if (!m_grouped) return i;
    // the groups are in the lexicographic order of their positions
    return std::size_t(std::lower_bound(m_distinct.begin(), m_distinct.end(), m_points[i]) - m_distinct.begin());
  }

  const std::vector<Dpoint>& points() const { return m_points; }
  std::size_t size() const { return m_points.size(); }
  const Dpoint& point(std::size_t i) const { return m_points[i]; }

  /// indices of the `k` nearest neighbours of `q` (the query point itself included when it is a data
  /// point; with Coincident_points::ONCE, one point per position)
  void k_nearest(const Dpoint& q, std::size_t k, std::vector<std::size_t>& out) const
  {
    if (!m_grouped) { search_k_nearest(q, k, out); return; }
    thread_local std::vector<std::size_t> keys;  // k positions hold at least k points, in order of distance; reused: no allocation per query
    search_k_nearest(q, k, keys);
    to_points(keys, out, k);
  }

  /// indices of the points within `radius` of `q` (with Coincident_points::ONCE, one per position)
  void in_radius(const Dpoint& q, double radius, std::vector<std::size_t>& out) const
  {
    if (!m_grouped) { search_in_radius(q, radius, out); return; }
    thread_local std::vector<std::size_t> keys;  // reused: no allocation per query
    search_in_radius(q, radius, keys);
    to_points(keys, out);
  }

  /*
    Builds the grid of cell side `cell` that serves in_radius() for radii of at least cell / 2 (the
    kd-tree serves the others and the nearest-neighbour queries). Best with the radius of the
    queries as the cell. Not built (the kd-tree serves all) for a non-positive or non-finite cell,
    or when the grid would have too many cells per axis (far outliers). Not thread-safe: call
    before any query.
  */
  void build_grid(double cell)
  {
    m_grid_request = cell;
    m_cell = 0.;
    const std::vector<Dpoint>& pts = keyed_points();
    if (!(cell > 0.) || !std::isfinite(cell) || pts.empty() || pts.size() >= (std::size_t(1) << 32)) return;
    double hi[3];
    for (int a = 0; a < 3; ++a) { m_lo[a] = pts[0][a]; hi[a] = pts[0][a]; }
    for (const Dpoint& p : pts)
      for (int a = 0; a < 3; ++a) { m_lo[a] = (std::min)(m_lo[a], p[a]); hi[a] = (std::max)(hi[a], p[a]); }
    for (int a = 0; a < 3; ++a) {
      const double extent = (hi[a] - m_lo[a]) / cell;
      if (!(extent < 1e9)) return;
      m_dim[a] = std::int64_t(extent) + 1;
    }
    m_cell = cell;
    // points sorted by (column, kz, index)
    struct Item { std::uint64_t column; std::int64_t kz; std::size_t key; };
    std::vector<Item> items(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::int64_t kx = (std::min)(m_dim[0] - 1, cell_of(pts[i].x(), 0));
      const std::int64_t ky = (std::min)(m_dim[1] - 1, cell_of(pts[i].y(), 1));
      const std::int64_t kz = (std::min)(m_dim[2] - 1, cell_of(pts[i].z(), 2));
      items[i] = Item{std::uint64_t(kx * m_dim[1] + ky) + 1, kz, i};
    }
    auto before = [](const Item& a, const Item& b) {
      return a.column < b.column || (a.column == b.column && (a.kz < b.kz || (a.kz == b.kz && a.key < b.key)));
    };
    sort_maybe_parallel(m_parallel, items.begin(), items.end(), before);
    m_grid_xyz.resize(3 * items.size());
    m_grid_key.resize(items.size());
    m_column_first.clear(); m_cell_kz.clear(); m_cell_first.clear();
    std::vector<std::uint64_t> columns;
    for (std::size_t p = 0; p < items.size(); ++p) {
      const Item& it = items[p];
      for (int a = 0; a < 3; ++a) m_grid_xyz[3 * p + std::size_t(a)] = pts[it.key][a];
      m_grid_key[p] = it.key;
      const bool new_column = p == 0 || it.column != items[p - 1].column;
      if (new_column) { columns.push_back(it.column); m_column_first.push_back(std::uint32_t(m_cell_kz.size())); }
      if (new_column || it.kz != items[p - 1].kz) { m_cell_kz.push_back(it.kz); m_cell_first.push_back(p); }
    }
    m_column_first.push_back(std::uint32_t(m_cell_kz.size()));
    m_cell_first.push_back(items.size());
    std::size_t slots = 16;
    while (slots < 2 * columns.size()) slots *= 2;
    m_slot_column.assign(slots, 0);
    m_slot_index.assign(slots, 0);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::size_t slot = hash_slot(columns[c], slots - 1);
      while (m_slot_column[slot] != 0) slot = (slot + 1) & (slots - 1);
      m_slot_column[slot] = columns[c];
      m_slot_index[slot] = std::uint32_t(c);
    }
  }

  /// the grid of cell side `cell`, built unless it is the one built last (a call on a prepared
  /// cloud asks for its own grid: the same structures as when it builds the tree itself)
  void use_grid(double cell)
  {
    if (cell != m_grid_request) build_grid(cell);
  }

  /*
    Neighbourhood used by every local fit: the points within `radius`; when fewer than `min_count`
    lie there (sparse regions), the `min_count` nearest points instead. Returns the radius that the
    neighbourhood really spans.
  */
  double neighborhood(const Dpoint& q, double radius, std::size_t min_count,
                      std::vector<std::size_t>& out) const
  {
    in_radius(q, radius, out);
    if (out.size() >= min_count)
      return radius;
    k_nearest(q, (std::min)(min_count, m_report == Coincident_points::ONCE ? keyed_points().size() : m_points.size()), out);
    double r2 = 0.;
    for (std::size_t i : out)
      r2 = (std::max)(r2, CGAL::squared_distance(q, m_points[i]));
    return (std::max)(radius, std::sqrt(r2));
  }
};

/*
  The points within a closed ball (distance <= radius), in increasing index order, on the kd-tree of
  Neighbor_query: for the small point sets of the line extraction, whose steps visit neighbours in
  index order so that their results depend neither on the search structure nor on the threads.
*/
class Closed_ball_query
{
  const std::vector<Dpoint>& m_points;
  const Neighbor_query m_query;

public:
  explicit Closed_ball_query(const std::vector<Dpoint>& points) : m_points(points), m_query(points) {}

  void query(const Dpoint& q, double radius, std::vector<std::size_t>& out) const
  {
    // the kd-tree's sphere is open: a slightly larger one, then the closed test
    m_query.in_radius(q, radius * (1. + 1e-9) + (std::numeric_limits<double>::min)(), out);
    const double r2 = radius * radius;
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](std::size_t i) { return CGAL::squared_distance(q, m_points[i]) > r2; }),
              out.end());
    std::sort(out.begin(), out.end());
  }
};

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_NEIGHBOR_QUERY_H
