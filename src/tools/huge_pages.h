// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Transparent huge pages for the command-line tools' allocations.

#ifndef CAR3_TOOLS_HUGE_PAGES_H
#define CAR3_TOOLS_HUGE_PAGES_H

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {

/// Runs this program again, with the same arguments, under glibc's tunable
/// `glibc.malloc.hugetlb=1`, which makes malloc ask the kernel for
/// transparent huge pages, with blocks up to 32 MiB from a heap that is not
/// trimmed (unless those tunables are set); glibc reads its tunables only
/// at start-up.
/// A first touch of a 4 KiB page is what reading a cache and building the
/// solver's factors mostly cost on the benchmark machine (bench/RESULTS.md,
/// "Huge pages"). Returns, doing nothing, where that cannot help or has been
/// done: the tunable already set either way (so also in the restarted
/// program and its children), `CAR3_NO_HUGE_PAGES` set, a set-user-ID
/// program (whose tunables glibc drops), transparent huge pages off, or
/// this program run through the dynamic loader; and if the restart fails.
void restart_with_huge_pages(char** argv);

/// whether this program's malloc runs under `glibc.malloc.hugetlb` set to
/// a number other than 0 (for the timings)
bool malloc_asks_for_huge_pages();

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
