// What dropgrid's process needs set before it starts: settings that libraries read only when the
// process begins, so prepare_process() re-executes the program once with them in its
// environment (the command line does not for small models: small_input()).
//
// Transparent huge pages. A first touch of fresh memory costs one page fault per 4 KiB page; on
// virtual machines that is ~10 µs, so touching 1 GiB costs seconds. glibc backs its large
// allocations with 2 MiB transparent huge pages when started with
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (glibc >= 2.35, kernel THP in "madvise" or "always"
// mode), which makes a first touch ~30x cheaper. Not under a sanitizer, not where the kernel
// has THP disabled, not when DROPGRID_NO_HUGEPAGES is set.
//
// OpenMP threads that wait. libgomp's threads spin for 300,000 turns (GOMP_SPINCOUNT) after a
// parallel region before they sleep; on a machine whose cores other programs use, those turns
// take the cores the work needs, and a 100 x 100 drop took 56 s instead of 14 s single-threaded
// (README, "Threads on a busy machine"). GOMP_SPINCOUNT=1000 keeps the short wait that pays
// between the drop's back-to-back regions and sleeps soon after. Left alone when the user set
// OMP_WAIT_POLICY or GOMP_SPINCOUNT.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace dropgrid {

/// The variables prepare_process() sets, for an environment read through `get` (nullptr when
/// unset), with the kernel's THP offer and the build's sanitizer given.
std::vector<std::pair<std::string, std::string>> process_environment(const std::function<const char*(const char*)>& get,
                                                                     bool kernel_offers_thp, bool sanitized);

/// Whether the command line names files and each is smaller than kSmallInputBytes: a run of a
/// model that small takes milliseconds, and a second start of the process (about 15 ms: the
/// libraries loaded and initialised again) would be most of it.
inline constexpr long kSmallInputBytes = 64 * 1024;
bool small_input(int argc, char** argv);

/// Call first thing in main(); may replace the process image (execv) and not return. With
/// `unless_small_input`, a command line whose files are all small (small_input) starts as it is.
void prepare_process(int argc, char** argv, bool unless_small_input = false);

}  // namespace dropgrid
