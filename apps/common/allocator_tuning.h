// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Large runs spent a fifth of their time in page faults: the triangulations
// take hundreds of megabytes in small blocks, a 4 KB page at a time, and
// glibc hands freed arrays back to the kernel, which zeroes them again when
// they are asked for anew. glibc's malloc tunables cure both (transparent
// huge pages for the heap; a heap that keeps what is freed), but glibc reads
// them only at start-up, so an app re-executes itself once with them set.
// 300k ellipsoid, one thread: 4.75 s and 124k faults -> 3.7-3.9 s and 2.6k
// (README "Benchmark"). Nothing else changes: outputs are byte-identical.
//
// Skipped where it cannot apply (not Linux with glibc, no /proc) and where
// the user has set glibc.malloc.hugetlb in GLIBC_TUNABLES already;
// POWERCRUST_ALLOCATOR_TUNING=0 turns it off. The re-executed app puts the
// environment back as the user had it, for what it starts (the browser of
// --snapshot).

namespace powercrust::app {

// Call first in main(), before anything reads stdin or opens a file. Returns
// (untuned) only when the re-execution is skipped or fails.
void tune_memory_allocator(char** argv);

}  // namespace powercrust::app
