// Why: a long take touches more than a gigabyte of fresh memory, and on 4 KB pages the page
// faults alone were a fifth of the run (the 60-minute take: 21.0 s, of which parsing 3.7 s and
// the features 2.9 s; on 2 MB pages 17.5 s, 2.3 s and 1.2 s, the same cuts and peak memory;
// docs/scale.md). Short takes do not notice either way (one exec, about a millisecond).
#include "huge_pages.h"

#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace motionseg::cli {

void preferHugePages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("GLIBC_TUNABLES")) return;  // the user's choice, or this is the second start
  if (::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES");  // the exec failed: carry on as before
#else
  (void)argv;
#endif
}

}  // namespace motionseg::cli
