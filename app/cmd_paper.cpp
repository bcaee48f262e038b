// hotbed paper — the paper's fluidized-bed study (Mu et al., Sections 4-5): runs the cases side by
// side, then draws Figs. 4-12, compares with Table 5 and writes a results page.
//
//   hotbed paper                                           every case of scenes/paper/cases/, full length
//   hotbed paper --end-time 2 --cases H0W0.5_u0.5,H0W0.5_u0.5_active
//   hotbed paper --end-time 0.2 --cases H0W0.5_u0.5       the CTest size (bubbles form, energy closes)
//   hotbed paper --report-only --end-time 2 --report docs/results    redraw from runs already made
//
// The logic is lib/paper/paper_study.h; docs/paper_study.md describes the study.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "app/command.h"
#include "lib/core/error.h"
#include "lib/dem/threads.h"
#include "lib/core/registry.h"
#include "lib/paper/paper_study.h"

namespace hotbed::app {
namespace {

std::string self_exe(const char* fallback) {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(fallback) : p.string();
}

class PaperCommand : public Command {
 public:
  std::string description() const override {
    return "the paper's study (Sections 4-5): run the cases side by side, draw Figs. 4-12, compare with Table 5, write a results page";
  }
  int order() const override { return 20; }
  void setup(CLI::App& sub) override {
    sub.add_option("--cases", cases_, "comma-separated case names (scene file stems in --scenes; default: all)")->delimiter(',');
    sub.add_option("--end-time", end_time_, "end every run at this simulated time [s]: a shortened study, labelled so in every output")
        ->check(CLI::PositiveNumber);
    sub.add_option("--scenes", scenes_, "directory of the case scenes (default: scenes/paper/cases, here or in the source tree)");
    sub.add_option("--output", output_, "directory of the runs (cases/NAME/ each)");
    sub.add_option("--report", report_, "directory of the results page (REPORT/paper.md) and REPORT/figures/ (default: OUTPUT/report)");
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    jobs_ = static_cast<int>(hw);
    sub.add_option("--jobs", jobs_, "runs side by side (default: the cores there are)")->check(CLI::Range(1, 64));
    sub.add_option("--threads", threads_, "threads of each run (default: HOTBED_THREADS, else the cores / --jobs)")->check(CLI::Range(1, dem::max_threads()));
    sub.add_flag("--force", force_, "rerun every selected case even if its output is up to date");
    sub.add_flag("--report-only", report_only_, "run nothing; analyse and draw what is in --output");
    add_format_option(sub, format_);
  }
  int run(CLI::App& sub) override {
    paper::Options o;
    o.exe = self_exe("hotbed");
    if (scenes_.empty()) {
      std::error_code ec;
      scenes_ = std::filesystem::is_directory("scenes/paper/cases", ec) ? "scenes/paper/cases"
                                                                          : std::string(HOTBED_SOURCE_DIR) + "/scenes/paper/cases";
    }
    if (output_.empty())
      throw InputError::at("", 0, "--output", "\"\"", "is empty (the output would go to the file-system root)", "a directory path, e.g. hotbed-out/paper");
    o.scenes_dir = scenes_;
    o.output_dir = output_;
    o.report_dir = report_;
    o.cases = cases_;
    o.end_time = end_time_;
    o.jobs = jobs_;
    dem::share_threads_with_children(threads_, jobs_, std::cerr);
    o.force = force_;
    o.run = !report_only_;
    o.log = &std::cerr;
    std::string text;
    bool failed = false;
    Json out = paper::run_study(o, text, &failed);
    out["options"] = options_used(sub);
    emit(format_, out, text);
    return failed ? 1 : 0;
  }

 private:
  std::vector<std::string> cases_;
  double end_time_ = -1.0;
  std::string scenes_, output_ = "hotbed-out/paper", report_;
  int jobs_ = 2, threads_ = 0;
  bool force_ = false, report_only_ = false;
  Format format_ = Format::text;
};

}  // namespace
}  // namespace hotbed::app

HOTBED_REGISTER(hotbed::app::Command, hotbed::app::PaperCommand, "paper")
