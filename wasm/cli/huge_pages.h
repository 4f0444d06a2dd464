// Large allocations on 2 MB pages, where the C library can be asked for them.
#pragma once

namespace motionseg::cli {

// On Linux with glibc, when GLIBC_TUNABLES is unset: runs this program again (same arguments,
// same open files) with glibc.malloc.hugetlb=1, so that malloc marks its large blocks for
// transparent huge pages. glibc reads its tunables only as a process starts, hence the exec.
// It takes effect with glibc 2.35 or later and the kernel's transparent huge pages in "madvise"
// mode ("always" gives them anyway, "never" not at all). Returns when there is
// nothing to do, when the exec fails (the run goes on with 4 KB pages), for a set-user-ID start
// and when started through the dynamic loader. An empty GLIBC_TUNABLES turns it off.
void preferHugePages(char** argv);

}  // namespace motionseg::cli
