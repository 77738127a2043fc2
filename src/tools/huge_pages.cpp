// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "huge_pages.h"

#include <sys/auxv.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {

namespace {
constexpr char tunable[] = "glibc.malloc.hugetlb";
// With huge pages, a block malloc maps and unmaps on its own is a fresh
// huge page zeroed by the kernel each time (clear_page was 5.8% of a fresh
// bunny00 Loop 1 run's samples, perf): blocks up to 32 MiB come from the
// heap instead, and the heap is not trimmed, so that what a stage frees
// serves the next (4.48 -> 4.32 s and 4.58 -> 4.31 s end to end,
// alternating, 6 and 5 runs; bench/RESULTS.md). The process then keeps
// what it freed until it exits, in each thread's arena (measured on 2
// cores: peak memory within its spread). Each is set only where neither it
// nor its MALLOC_ variable is.
struct Heap_tunable {
  const char* tunable;
  const char* variable;
  const char* value;
};
constexpr Heap_tunable heap_tunables[] = {
    {"glibc.malloc.mmap_threshold", "MALLOC_MMAP_THRESHOLD_", "33554432"},
    {"glibc.malloc.trim_threshold", "MALLOC_TRIM_THRESHOLD_", "1073741824"}};
}  // namespace

void restart_with_huge_pages(char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string set = tunables ? tunables : "";
  if (set.find(tunable) != std::string::npos || std::getenv("CAR3_NO_HUGE_PAGES")) return;
  // glibc drops the tunables of a set-user-ID program: it would restart forever
  if (getauxval(AT_SECURE)) return;
  // "always [madvise] never": malloc's advice helps unless they are off
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  if (mode.empty() || mode.find("[never]") != std::string::npos) return;
  std::error_code error;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).string();
  // run as `ld.so PROGRAM`, the kernel's program is the loader, not this one
  if (error || self.find("/ld-linux") != std::string::npos) return;
  std::string value = (set.empty() ? "" : set + ":") + tunable + "=1";
  for (const Heap_tunable& heap : heap_tunables)
    if (set.find(heap.tunable) == std::string::npos && !std::getenv(heap.variable))
      value += std::string(":") + heap.tunable + "=" + heap.value;
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv(self.c_str(), argv);
  // not restarted: go on as started
  if (tunables) setenv("GLIBC_TUNABLES", set.c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
}

bool malloc_asks_for_huge_pages() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (!tunables) return false;
  const std::string set = tunables;
  const std::string assignment = std::string(tunable) + "=";
  const std::size_t at = set.rfind(assignment);  // glibc takes the last
  if (at == std::string::npos) return false;
  const std::size_t from = at + assignment.size();
  const std::string value = set.substr(from, set.find(':', from) - from);
  return !value.empty() && value != "0";
}

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL
