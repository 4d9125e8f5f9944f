// Transparent huge pages for dropgrid's large arrays.
//
// A first touch of fresh memory costs one page fault per 4 KiB page; on virtual machines that is
// ~10 µs, so touching 1 GiB costs seconds. glibc backs its large allocations with 2 MiB
// transparent huge pages when started with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (glibc >= 2.35,
// kernel THP in "madvise" or "always" mode), which makes a first touch ~30x cheaper. A tunable
// is read only at process start, so enable_huge_pages() re-executes the program once with it
// set. It returns (doing nothing) when the tunable is already set, when DROPGRID_NO_HUGEPAGES
// is set, under a sanitizer, or when the kernel has THP disabled.
#pragma once

namespace dropgrid {

/// Call first thing in main(); may replace the process image (execv) and not return.
void enable_huge_pages(int argc, char** argv);

}  // namespace dropgrid
