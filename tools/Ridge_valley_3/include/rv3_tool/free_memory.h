// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef RV3_TOOL_FREE_MEMORY_H
#define RV3_TOOL_FREE_MEMORY_H

#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#endif

#include <cstdlib>
#include <cstring>
#include <string>

namespace rv3_tool {

/// Hands the memory that a finished step freed back to the system. glibc keeps the freed blocks of
/// its heaps, and of the arenas of the worker threads, resident; without this, the peak resident
/// set of each later step would count them on top of what that step allocates.
inline void return_free_memory()
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

/// Blocks of 256 KiB and more (the per-point arrays of every step) get their own mapping, given back
/// to the system when freed. glibc's default raises that threshold to 32 MiB after the first large
/// free, and the arrays of a step then stay in its heaps: measured with the whole program at 10^6
/// points, the finest scale of the detection peaked 50 MiB higher.
inline void map_large_blocks()
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 256 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024);
#endif
}

/// With blocks mapped as they are allocated (map_large_blocks()), each step's arrays start on fresh
/// pages: at 10^6 points the program took 7 % longer (36.4 s against 34.0 s for `all`) for the page
/// faults, and 3 % less than that (33.1 s) with glibc's transparent huge pages for those blocks.
/// glibc reads that setting (the tunable glibc.malloc.hugetlb, glibc 2.35 and later) at start only,
/// so the program starts itself again once with it; the exec failing, it goes on without.
inline void restart_with_huge_pages(char** argv)
{
#if defined(__GLIBC__) && defined(__linux__)
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr) return;
  const std::string value = (tunables != nullptr && *tunables ? std::string(tunables) + ":" : std::string()) +
                            "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
#else
  (void)argv;
#endif
}

} // namespace rv3_tool

#endif // RV3_TOOL_FREE_MEMORY_H
