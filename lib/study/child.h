// hotbed — child processes run side by side (the runs of a study).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace hotbed::study {

struct ChildJob {
  std::vector<std::string> argv;  ///< argv[0] is the executable path
  std::string stdout_path, stderr_path;  ///< the child's output goes to these files
};

struct ChildResult {
  int exit_code = -1;   ///< the child's exit status; 128 + signal if it was killed
  double wall_s = 0.0;  ///< from start to exit [s]
  double cpu_s = 0.0;   ///< user + system CPU of the child [s]
};

/// The path of the running executable (/proc/self/exe), or `fallback` if it cannot be read.
std::string self_executable(const std::string& fallback = "hotbed");

/// Run every job, at most `parallel` at a time, in order of the list; `done(i, result)` is called
/// as each finishes. Throws Error if a process cannot be started.
std::vector<ChildResult> run_jobs(const std::vector<ChildJob>& jobs, int parallel,
                                  const std::function<void(size_t, const ChildResult&)>& done);

/// The last non-empty line of a text file ('\r' counts as a line end), at most 300 characters.
std::string last_line(const std::string& path);

}  // namespace hotbed::study
