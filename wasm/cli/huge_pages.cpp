// Why: a long take touches more than a gigabyte of fresh memory, and on 4 KB pages the page
// faults were a fifth of the run (docs/scale.md: the 60-minute take 21-22 s on 4 KB pages, 17-18 s
// on 2 MB pages, with the same cuts). A short take does not notice the exec.
#include "huge_pages.h"

#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <sys/auxv.h>
#include <unistd.h>
#endif

namespace motionseg::cli {

void preferHugePages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("GLIBC_TUNABLES")) return;  // the user's choice, or this is the second start
  // Not when set-user-ID or the like (glibc may drop GLIBC_TUNABLES there, and each start would
  // exec again), nor when started through the dynamic loader (/proc/self/exe is then ld.so).
  if (getauxval(AT_SECURE) != 0 || getauxval(AT_BASE) == 0) return;
  if (::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES");  // the exec failed: carry on as before
#else
  (void)argv;
#endif
}

}  // namespace motionseg::cli
