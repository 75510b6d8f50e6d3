// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Time and memory of the benchmarks. peak_rss_mib() is getrusage(RUSAGE_SELF).ru_maxrss; before each
// measurement, freed heap is returned to the system (malloc_trim) and the kernel's peak counter is reset
// through /proc/self/clear_refs (Linux >= 4.0), so that each peak is that of one measurement. Where the
// reset fails, a comment says so and the peak is monotone over the process (run one N per process).

#ifndef RV3_BENCH_MEMORY_H
#define RV3_BENCH_MEMORY_H

#include <sys/resource.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <cstdio>
#include <fstream>

namespace bench {

inline bool& peak_reset_works()
{
  static bool works = true;
  return works;
}

/// resets the peak-RSS counter that ru_maxrss reports; false where the kernel does not allow it
inline bool reset_peak_rss()
{
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.close();
  return !f.fail();
}

inline double peak_rss_mib()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.;  // ru_maxrss is in KiB on Linux
}

/// user + system CPU seconds of the whole process (all threads)
inline double cpu_seconds()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

inline double current_rss_mib()
{
  std::ifstream f("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  f >> pages_total >> pages_resident;
  return double(pages_resident) * double(sysconf(_SC_PAGESIZE)) / (1024. * 1024.);
}

/// returns the resident memory before the measurement, after trimming the heap and resetting the peak
inline double start_memory_measurement()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  if (peak_reset_works() && !reset_peak_rss()) {
    peak_reset_works() = false;
    std::printf("# /proc/self/clear_refs unavailable: peak_rss_MiB is monotone over the process\n");
  }
  return current_rss_mib();
}

} // namespace bench

#endif // RV3_BENCH_MEMORY_H
