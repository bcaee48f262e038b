#include "lib/study/child.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "lib/core/error.h"
#include "lib/core/timer.h"

namespace hotbed::study {

std::string self_executable(const std::string& fallback) {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return fallback;
  buf[n] = '\0';
  return buf;
}

namespace {

pid_t start(const ChildJob& job) {
  std::vector<char*> args;
  for (const auto& a : job.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw Error(std::string("study: cannot start a run (fork): ") + std::strerror(errno));
  if (pid == 0) {
    const int out = ::open(job.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(job.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) ::_exit(126);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::close(out);
    ::close(err);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace

std::vector<ChildResult> run_jobs(const std::vector<ChildJob>& jobs, int parallel,
                                  const std::function<void(size_t, const ChildResult&)>& done) {
  if (parallel < 1) parallel = 1;
  std::vector<ChildResult> results(jobs.size());
  std::map<pid_t, std::pair<size_t, WallTimer>> running;
  size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const pid_t pid = start(jobs[next]);
      running.emplace(pid, std::make_pair(next, WallTimer()));
      ++next;
    }
    int status = 0;
    struct rusage ru {};
    const pid_t pid = ::wait4(-1, &status, 0, &ru);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw Error(std::string("study: waiting for a run failed: ") + std::strerror(errno));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    ChildResult r;
    r.wall_s = it->second.second.seconds();
    r.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : (WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1);
    const size_t i = it->second.first;
    running.erase(it);
    results[i] = r;
    if (done) done(i, r);
  }
  return results;
}

std::string last_line(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream os;
  os << in.rdbuf();
  const std::string s = os.str();
  size_t end = s.find_last_not_of("\r\n \t");
  if (end == std::string::npos) return "";
  const size_t start = s.find_last_of("\r\n", end);
  std::string line = s.substr(start == std::string::npos ? 0 : start + 1, end + 1 - (start == std::string::npos ? 0 : start + 1));
  if (line.size() > 300) line = line.substr(0, 297) + "...";
  return line;
}

}  // namespace hotbed::study
