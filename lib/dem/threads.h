// hotbed DEM — how many threads the parallel loops use (OpenMP; docs/performance.md).
//
// One process-wide setting: `--threads N` on run, bench, paper and study, or the environment
// variable HOTBED_THREADS, or by default the cores there are (omp_get_num_procs). Results do not
// depend on it: the DEM sums every force in a fixed order whatever the thread count (docs/dem.md,
// "Threads"). Built without OpenMP, the count is always 1.
//
//     hotbed::dem::set_thread_count(hotbed::dem::threads_from_option(opt, "--threads"));
#pragma once

#include <ostream>
#include <string>

namespace hotbed::dem {

/// Threads the parallel loops use now (>= 1): 1 until set_thread_count (a command calls
/// apply_thread_count at its start, so a command's default is the cores there are).
int thread_count();
/// Use n threads (1 <= n <= max_threads(); throws InputError otherwise).
void set_thread_count(int n);
/// The cores this process may use (>= 1; 1 without OpenMP).
int available_cores();
/// The largest accepted thread count (64 with OpenMP, 1 without).
int max_threads();
/// The thread count a command should use: `requested` if > 0 (given as `--threads`), else
/// HOTBED_THREADS if set, else available_cores(). A bad HOTBED_THREADS (not an integer in
/// 1..max_threads()) throws InputError naming the variable, its value and the range.
int resolve_thread_count(int requested);
/// resolve_thread_count, then set_thread_count; returns the count.
int apply_thread_count(int requested);

}  // namespace hotbed::dem

namespace hotbed::dem {

/// For a command that starts `jobs` child runs side by side (hotbed study, hotbed paper): the
/// threads of each child, `requested` if > 0, else HOTBED_THREADS if set, else
/// max(1, available_cores() / jobs), so that threads x jobs does not exceed the cores. Exported to
/// the children as HOTBED_THREADS; a warning on `warn` when threads x jobs exceeds the cores.
int share_threads_with_children(int requested, int jobs, std::ostream& warn);

}  // namespace hotbed::dem
