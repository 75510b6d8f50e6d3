// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_EPD_RESULTS_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_EPD_RESULTS_H

#include <CGAL/Ridge_valley_3/internal/Detection/Epd_fit.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>

#include <CGAL/for_each.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// the record of a point not tested, its region sampled too sparsely for the scale
inline Epd_point undersampled_epd_point()
{
  Epd_point e;
  e.status = Epd_point::UNDERSAMPLED;
  return e;
}

/*
  The EPD records of the points of one scale. A record (Epd_point) takes 232 bytes, and the
  detection reads more than the status only of the peaks (PEAK): about a tenth to a third of the
  points at the finest scale (CGAL's fandisk, random samples: 31 % at 20000 points blurred by
  sigma = rho, about 10 % at 300000 points of the sharp mesh), fewer at the coarser ones. Every
  point keeps its status (one byte) and the index of its record among the peaks' (four bytes); the
  records of the other points are the same for all the points of one status. The records are
  computed in blocks of block_size points (in parallel within a block, stored in index order), so
  that no array of records for all the points is ever held. The peaks live in a deque: a pointer to
  one stays valid.
*/
class Epd_results
{
public:
  static constexpr std::size_t block_size = std::size_t(1) << 14;

  std::size_t size() const { return m_status.size(); }
  bool empty() const { return m_status.empty(); }

  const Epd_point& operator[](std::size_t i) const
  {
    const std::uint32_t slot = m_slot[i];
    return slot == no_slot ? default_record(m_status[i]) : m_peaks[slot];
  }

  /*
    The records of points 0 .. n - 1: `compute(i)` gives point i's (from several threads at once).
    Returns false, the results left empty, if `progress` was interrupted (`compute` should then
    return early; the interruption is polled after every point).
  */
  template <typename ConcurrencyTag, typename Compute>
  bool fill(std::size_t n, const Compute& compute, Progress& progress)
  {
    clear();
    if (n >= std::size_t(no_slot)) throw std::length_error("Ridge_valley_3: too many points for one scale");
    m_status.reserve(n);
    m_slot.reserve(n);
    std::vector<Epd_point> block;
    for (std::size_t first = 0; first < n; first += block_size) {
      const std::size_t m = (std::min)(block_size, n - first);
      block.assign(m, Epd_point());
      CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, m), [&](std::size_t k) -> bool {
        block[k] = compute(first + k);
        return progress.step();
      });
      if (progress.interrupted()) { clear(); return false; }
      for (const Epd_point& e : block) {
        m_status.push_back(static_cast<unsigned char>(e.status));
        if (e.status == Epd_point::PEAK) {
          m_slot.push_back(std::uint32_t(m_peaks.size()));
          m_peaks.push_back(e);
        }
        else m_slot.push_back(no_slot);
      }
    }
    return true;
  }

  void clear()
  {
    m_status.clear();
    m_slot.clear();
    m_peaks.clear();
  }

private:
  static constexpr std::uint32_t no_slot = (std::numeric_limits<std::uint32_t>::max)();

  /// the record of a point that is not a peak: Epd_point() with its status
  static const Epd_point& default_record(unsigned char status)
  {
    static const std::vector<Epd_point> records = [] {
      std::vector<Epd_point> r(std::size_t(Epd_point::UNDERSAMPLED) + 1);
      for (std::size_t s = 0; s < r.size(); ++s) r[s].status = Epd_point::Status(s);
      return r;
    }();
    return records[status];
  }

  std::vector<unsigned char> m_status;
  std::vector<std::uint32_t> m_slot;
  std::deque<Epd_point> m_peaks;
};

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_EPD_RESULTS_H
