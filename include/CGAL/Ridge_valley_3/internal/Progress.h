// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_PROGRESS_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_PROGRESS_H

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  Progress and cancellation through the `callback` named parameter. The callback receives the
  fraction of the whole call done so far (from 0 to 1) and returns false to stop. Calls are
  serialised and throttled (about a thousand per call); in parallel runs they come from worker threads.
  A call made of several stages gives each stage a share of [0, 1].
*/
class Progress
{
  const std::function<bool(double)> m_callback;  // a copy: the named parameter may be a temporary
  std::atomic<std::size_t> m_done{0};
  std::atomic<bool> m_interrupted{false};
  std::mutex m_mutex;
  std::size_t m_total = 1, m_stride = 1;
  double m_begin = 0., m_share = 1.;

public:
  explicit Progress(const std::function<bool(double)>& callback) : m_callback(callback) {}

  /// starts a stage of `total` steps that covers [begin, begin + share] of the call
  void start_stage(std::size_t total, double begin, double share)
  {
    m_done = 0;
    m_total = (std::max)(total, std::size_t(1));
    m_stride = (std::max)(m_total / 1000, std::size_t(1));
    m_begin = begin;
    m_share = share;
  }

  /// records one step; returns false once the callback asked to stop
  bool step()
  {
    if (!m_callback) return true;  // no shared counter to contend for
    const std::size_t done = ++m_done;
    if (m_interrupted) return false;
    if (done % m_stride == 0 || done == m_total) {
      std::unique_lock<std::mutex> lock(m_mutex, std::try_to_lock);
      if (lock.owns_lock() && !m_callback(m_begin + m_share * double(done) / double(m_total)))
        m_interrupted = true;
    }
    return !m_interrupted;
  }

  bool interrupted() const { return m_interrupted; }
};

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_PROGRESS_H
