// hotbed run — simulate a scene: only the effects it names run.
//
//   hotbed run                                  the main job: the embedded scenes/default.toml, a small
//                                               heated bubbling bed (about two minutes), with figures
//                                               and a closing summary (app/run_report.h)
//   hotbed run --explain                        print the pipeline (what runs, what does not) and the
//                                               stability limits with the scene's margins, and stop
//   hotbed run my.toml --set time.end=0.5 --set arrangement.count=5000
//   hotbed run my.toml --end-time 0.02 --format json
//   hotbed run --resume hotbed-out              continue from hotbed-out/checkpoint.hbck to the end
//
// Everything is validated before anything runs or is written (exit 2 with file, line, key).
// SIGINT / SIGTERM write a checkpoint and the summary (status "interrupted") and exit 130 / 143.
#include <iostream>
#include <sstream>

#include "app/command.h"
#include "app/run_report.h"
#include "default_scene.h"
#include "lib/core/error.h"
#include "lib/dem/threads.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/sim/check.h"
#include "lib/sim/checkpoint.h"
#include "lib/sim/interrupt.h"
#include "lib/sim/simulation.h"
#include "lib/sim/stability.h"

namespace hotbed::app {
namespace {

/// The first line where two scene texts differ, for the message refusing a resume.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string la, lb, table;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(x, la)), gb = static_cast<bool>(std::getline(y, lb));
    if (!ga && !gb) return "";
    if (!ga) la = "(end)";
    if (!gb) lb = "(end)";
    if (la != lb)
      return "line " + std::to_string(line) + " of the scene as run" + (table.empty() ? "" : ", in " + table) + ": '" + lb +
             "' in the checkpoint, '" + la + "' now";
    if (!la.empty() && la[0] == '[') table = la;
  }
}

class RunCommand : public Command {
 public:
  std::string description() const override {
    return "run a scene (default: the main job, the embedded scenes/default.toml: a small heated bubbling bed); only the effects it names run";
  }
  int order() const override { return 10; }
  void setup(CLI::App& sub) override {
    sub.add_option("scene", file_, "scene file (TOML); omitted: the embedded default scene");
    sub.add_option("--set", sets_, "override a scene value: key.path=value (repeatable, validated)");
    sub.add_flag("--explain", explain_, "print the pipeline that will run and why, and every stability limit with the scene's margin, then stop");
    sub.add_flag("--dry-run", dry_run_, "validate and build everything, run nothing");
    sub.add_option("--end-time", end_time_, "simulated end time [s] (overrides time.end)")->check(positive_number());
    output_opt_ = sub.add_option("--output", output_, "output directory (overrides output.directory; not empty)");
    sub.add_flag("--no-files", no_files_, "write no output files");
    resume_opt_ = sub.add_option("--resume", resume_,
                                 "continue the run whose output directory is DIR from DIR/checkpoint.hbck to its end (the "
                                 "scene stored there, or SCENE if it is the same); output goes to DIR");
    resume_opt_->excludes(sub.get_option("--explain"))->excludes(sub.get_option("--dry-run"))
        ->excludes(sub.get_option("--no-files"))->excludes(output_opt_);
    sub.add_option("--threads", threads_, "threads of the DEM loops (default: HOTBED_THREADS, else the cores there are)")->check(CLI::Range(1, dem::max_threads()));
    add_format_option(sub, format_);
  }
  int run(CLI::App&) override {
    dem::apply_thread_count(threads_);
    if (resume_opt_->count()) return resume();
    Scene scene = file_.empty() ? Scene::from_string(kDefaultScene, "default scene (scenes/default.toml)", sets_)
                                : Scene::from_file(file_, sets_);
    // One validation path with `hotbed scene check`; --end-time gets the same step-count checks.
    const sim::Pipeline pipeline = sim::check_scene(scene, end_time_, "--end-time");
    if (output_opt_->count() && output_.empty())
      throw InputError::at("", 0, "--output", "\"\"", "is empty (the output would go to the file-system root)",
                           "a directory path, e.g. hotbed-out or . for the current directory; --no-files to write nothing");
    std::ostream& log = format_ == Format::json ? std::cerr : std::cout;
    log << "hotbed run: " << scene.string("scene.name") << " (" << scene.source_name() << ")\n";
    if (explain_) {
      log << pipeline.explain();
      const auto limits = sim::stability_limits(scene, pipeline);
      log << sim::explain_stability(limits, scene.boolean("time.allow_unstable_dt"));
      if (format_ == Format::json) {
        Json j = Json::object();
        j["scene"] = scene.source_name();
        j["pipeline"] = pipeline.to_json();
        j["stability_limits"] = sim::stability_json(limits);
        std::cout << j.dump(2) << std::endl;
      }
      return 0;
    }
    sim::RunOptions opt;
    opt.end_time = end_time_;
    opt.output_dir = output_;
    opt.write_files = !no_files_ && !dry_run_;
    opt.log = &log;
    if (dry_run_) opt.end_time = 0.0;
    return finish(scene, sim::run_scene(scene, pipeline, with_signals(opt)), file_.empty());
  }

 private:
  sim::RunOptions with_signals(sim::RunOptions opt) {
    opt.program_version = std::string("hotbed ") + HOTBED_VERSION;
    sim::install_interrupt_handlers();
    return opt;
  }

  /// Print the summary (JSON), or for a person the closing figures and report (app/run_report.h;
  /// programs that run hotbed with --format json, hotbed paper and hotbed study, draw their own);
  /// a stopped run gets no closing report, only where it stopped and how to continue. Returns 0,
  /// or 128 + the signal that stopped the run (130 SIGINT, 143 SIGTERM). A signal that came after
  /// the last step (while the end files were written) does not turn a completed run into an
  /// interrupted one.
  int finish(const Scene& scene, const Json& summary, bool default_scene) {
    const Json* status = summary.find("status");
    const bool interrupted = status && status->str() == "interrupted";
    if (format_ == Format::json) {
      std::cout << summary.dump(2) << std::endl;
    } else if (interrupted) {
      const Json* by = summary.find("interrupted_by");
      const Json* ck = summary.find("checkpoint");
      const Json* dir = summary.find("output_directory");
      std::cout << "\n== hotbed run: " << scene.string("scene.name") << " interrupted (" << (by ? by->str() : "?")
                << ") at t = " << summary.find("end_time_s")->number() << " s, step "
                << static_cast<long>(summary.find("steps")->number()) << " of "
                << static_cast<long>(summary.find("planned_steps")->number()) << " ==\n";
      if (ck && dir) std::cout << "checkpoint " << ck->str() << "; continue with: hotbed run --resume " << dir->str() << "\n";
    } else {
      RunFacts facts;
      const auto figures = draw_run_figures(scene, summary, &facts);
      print_run_report(std::cout, scene, summary, facts, figures, default_scene);
    }
    const int sig = sim::interrupt_requested();
    if (sig && interrupted) return 128 + sig;
    return 0;
  }

  /// hotbed run --resume DIR [SCENE] [--set ...] [--end-time T]
  int resume() {
    if (resume_.empty())
      throw InputError::at("", 0, "--resume", "\"\"", "is empty", "the output directory of the run to continue");
    const std::string path = resume_ + "/" + sim::kCheckpointFile;
    const sim::Checkpoint ck = sim::read_checkpoint(path);  // InputError: missing, foreign, truncated, damaged
    const sim::CheckpointHeader& h = ck.header;
    // The scene stored with the checkpoint, unless a scene file is given: then it must be the
    // same scene (after --set), else the run would continue with other physics than it started.
    Scene scene = file_.empty() ? Scene::from_string(h.scene_text, h.scene_source + " (as stored in " + path + ")", sets_)
                                : Scene::from_file(file_, sets_);
    const std::string text = scene.to_toml();
    if (text != h.scene_text)
      throw InputError("cannot resume from checkpoint '" + path + "': it was written by a run of another scene (" +
                       h.scene_source + "); " + first_difference(text, h.scene_text) +
                       ". Resume with the same scene and --set values, or without a scene to use the one stored");
    if (end_time_ >= 0.0 && end_time_ != h.end_time)
      throw InputError::at("", 0, "--end-time", std::to_string(end_time_) + " s",
                           "differs from the end time of the run in the checkpoint '" + path + "' (" + std::to_string(h.end_time) +
                               " s): a resumed run ends where it was going to",
                           "no --end-time, or the same value");
    if (h.time >= h.end_time * (1.0 - 1e-12))
      throw InputError("checkpoint '" + path + "' is at t = " + std::to_string(h.time) + " s, the end of its run (" +
                       std::to_string(h.end_time) + " s): nothing to resume");
    const bool shortened = h.end_time != scene.real("time.end");
    const sim::Pipeline pipeline = sim::check_scene(scene, shortened ? h.end_time : -1.0, "--end-time");
    std::ostream& log = format_ == Format::json ? std::cerr : std::cout;
    log << "hotbed run: " << scene.string("scene.name") << " (" << scene.source_name() << "), resuming from " << path
        << " at t = " << h.time << " s (step " << h.step << ")\n";
    sim::RunOptions opt;
    opt.output_dir = resume_;
    opt.write_files = true;
    opt.log = &log;
    opt.resume = &ck;
    return finish(scene, sim::run_scene(scene, pipeline, with_signals(opt)), false);
  }

 private:
  std::string file_, output_, resume_;
  std::vector<std::string> sets_;
  bool explain_ = false, dry_run_ = false, no_files_ = false;
  double end_time_ = -1.0;
  int threads_ = 0;  // 0: HOTBED_THREADS, else the cores there are
  CLI::Option* output_opt_ = nullptr;
  CLI::Option* resume_opt_ = nullptr;
  Format format_ = Format::text;
};

}  // namespace
}  // namespace hotbed::app

HOTBED_REGISTER(hotbed::app::Command, hotbed::app::RunCommand, "run")
