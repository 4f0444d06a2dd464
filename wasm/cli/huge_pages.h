// Large allocations on 2 MB pages, where the C library can be asked for them.
#pragma once

namespace motionseg::cli {

// On Linux with glibc, when GLIBC_TUNABLES is unset: runs this program again (same arguments,
// same open files) with glibc.malloc.hugetlb=1, so that malloc marks its large blocks for
// transparent huge pages. glibc reads its tunables only as a process starts, hence the exec.
// Returns when there is nothing to do or the exec fails (the run goes on with 4 KB pages).
// An empty GLIBC_TUNABLES turns it off.
void preferHugePages(char** argv);

}  // namespace motionseg::cli
