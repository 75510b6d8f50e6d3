// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef RV3_TOOL_FREE_MEMORY_H
#define RV3_TOOL_FREE_MEMORY_H

#if defined(__GLIBC__)
#include <malloc.h>
#endif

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

} // namespace rv3_tool

#endif // RV3_TOOL_FREE_MEMORY_H
