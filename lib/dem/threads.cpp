#include "lib/dem/threads.h"

#include <algorithm>
#include <cstdlib>
#include <ostream>
#include <string>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "lib/core/error.h"

namespace hotbed::dem {

namespace {
int g_threads = 0;  // 0: not set yet (available_cores())
}

int available_cores() {
#if defined(_OPENMP)
  const int n = omp_get_num_procs();
  return n < 1 ? 1 : (n > max_threads() ? max_threads() : n);
#else
  return 1;
#endif
}

int max_threads() {
#if defined(_OPENMP)
  return 64;
#else
  return 1;
#endif
}

// Until a command sets the count (apply_thread_count: --threads, HOTBED_THREADS, else the cores),
// one thread: library users and tests that run side by side (ctest -j) do not oversubscribe.
int thread_count() { return g_threads > 0 ? g_threads : 1; }

void set_thread_count(int n) {
  if (n < 1 || n > max_threads())
    throw InputError("thread count " + std::to_string(n) + " is out of range (allowed: 1 to " +
                     std::to_string(max_threads()) + (max_threads() == 1 ? ": built without OpenMP)" : ")"));
  g_threads = n;
#if defined(_OPENMP)
  omp_set_num_threads(n);
#endif
}

int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  if (const char* env = std::getenv("HOTBED_THREADS"); env != nullptr && *env != '\0') {
    const std::string s(env);
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0' || v < 1 || v > max_threads())
      throw InputError("environment variable HOTBED_THREADS = '" + s + "': must be an integer from 1 to " +
                       std::to_string(max_threads()));
    return static_cast<int>(v);
  }
  return available_cores();
}

int apply_thread_count(int requested) {
  const int n = resolve_thread_count(requested);
  set_thread_count(n);
  return n;
}

int share_threads_with_children(int requested, int jobs, std::ostream& warn) {
  const int cores = available_cores();
  const bool given = requested > 0 || (std::getenv("HOTBED_THREADS") != nullptr && *std::getenv("HOTBED_THREADS") != '\0');
  const int n = given ? resolve_thread_count(requested) : std::max(1, cores / std::max(1, jobs));
  if (n > max_threads()) set_thread_count(n);  // the range message
  if (static_cast<long>(n) * jobs > cores)
    warn << "warning: " << jobs << " runs side by side with " << n << " threads each use " << static_cast<long>(n) * jobs
         << " threads on " << cores << " cores: the runs compete for the cores (--threads 1, or fewer --jobs)\n";
  ::setenv("HOTBED_THREADS", std::to_string(n).c_str(), 1);
  return n;
}

}  // namespace hotbed::dem
