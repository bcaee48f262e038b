// hotbed study — what accuracy costs: sweep scene values, or the levels of verification cases.
//
//   hotbed study scenes/empty_column.toml --vary grid.cells=[4,1,10],[8,1,20],[16,1,40] --end-time 0.02
//   hotbed study scenes/paper/fixed_bed_section3.toml --vary time.dt_gas=8e-3,4e-3,2e-3 --metric T_p_mean_K
//   hotbed study SCENE --vary coupling.kernel=centroid,trilinear --vary grid.cells=... --jobs 2 --format json
//   hotbed study --verify fixed_bed_vs_mol
//   hotbed study --verify mms_energy_steady_upwind --verify mms_energy_steady --quick
//
// Each run of a scene study is `hotbed run SCENE --set key=value ... --output DIR/run_NNN`, a child
// process of this executable; the table (DIR/study.csv, --format json), the figure of error
// against wall time with its Pareto front (DIR/study.png) and the observed order are described in
// docs/study.md. Bad input (no --vary, an unknown key, a value the scene check refuses, an unknown
// metric) is refused with exit 2 before any run starts. Exit 1 if the reference run failed.
#include <cmath>
#include <iostream>

#include "app/command.h"
#include "lib/core/error.h"
#include "lib/dem/threads.h"
#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "lib/study/study.h"
#include "verification/common/case.h"

namespace hotbed::app {
namespace {

class StudyCommand : public Command {
 public:
  std::string description() const override {
    return "what accuracy costs: sweep scene values (--vary key=v1,v2,...) or verification levels (--verify NAME); "
           "error, wall time, Pareto front, observed order";
  }
  int order() const override { return 55; }
  void setup(CLI::App& sub) override {
    sub.add_option("scene", opt_.scene_file, "scene file (TOML) whose runs are swept");
    sub.add_option("--vary", opt_.vary,
                   "key=v1,v2,...: a scene key and its values, coarse to fine (repeatable: several make a grid of runs)");
    sub.add_option("--set", opt_.sets, "key=value given to every run (repeatable, validated)");
    sub.add_option("--end-time", opt_.end_time, "simulated end time of every run [s] (overrides time.end)")
        ->check(CLI::PositiveNumber);
    sub.add_option("--metric", metric_,
                   "quantity of interest: a dotted path into the run's summary.json (e.g. T_p_mean_K, "
                   "final_gas.pressure_drop_Pa); with --verify an error norm of the case");
    exact_opt_ = sub.add_option("--exact", opt_.exact, "exact value of the metric (in its unit); default: the finest run");
    sub.add_option("--jobs", opt_.jobs, "runs side by side (default 2)")->check(CLI::Range(1, 64));
    sub.add_option("--threads", threads_, "threads of each run (default: HOTBED_THREADS, else the cores / --jobs)")->check(CLI::Range(1, dem::max_threads()));
    sub.add_option("--cost", cost_, "what the Pareto front and the figure count as cost: wall (default) or cpu "
                                    "(user + system time of each run: fairer on a loaded machine; scene studies only)")
        ->check(CLI::IsMember({"wall", "cpu"}));
    sub.add_option("--output", opt_.output_dir, "directory for the runs, study.csv, study.json, study.png (default hotbed-study)");
    sub.add_option("--verify", verify_, "verification case(s) whose refinement levels make the rows (repeatable)");
    sub.add_option("--levels", levels_, "with --verify: refinement levels (0 = case default)")->check(CLI::Range(0, 12));
    sub.add_flag("--quick", quick_, "with --verify: the smallest meaningful version of each case");
    add_format_option(sub, format_);
  }

  int run(CLI::App& sub) override {
    dem::share_threads_with_children(threads_, opt_.jobs, std::cerr);
    std::ostream& log = format_ == Format::json ? std::cerr : std::cout;
    WallTimer wall;
    study::StudyTable table;
    std::vector<std::string> files;
    Json extra = Json::object();
    if (!verify_.empty()) {
      if (!opt_.scene_file.empty() || !opt_.vary.empty())
        throw InputError::at("command line", 0, "--verify", verify_[0], "cannot be combined with a scene or --vary",
                             "either hotbed study SCENE --vary ... or hotbed study --verify NAME");
      if (cost_ == "cpu")
        throw InputError::at("command line", 0, "--cost", cost_, "is measured only for the child runs of a scene study",
                             "--cost wall with --verify");
      require_output_directory(opt_.output_dir, "--output");
      auto& reg = Registry<verification::VerificationCase>::instance();
      std::vector<std::pair<std::string, Json>> results;
      for (const auto& n : verify_) {
        auto c = reg.create(n);  // throws InputError listing the valid names
        verification::VerifyOptions vo;
        vo.output_dir = opt_.output_dir + "/" + safe_file_stem(n);
        vo.levels = levels_;
        vo.quick = quick_;
        vo.write_files = false;
        std::cerr << "study: running verification case " << n << "\n";
        results.emplace_back(n, c->run(vo));
      }
      table = study::table_from_verification(results, metric_);
      extra["wall_s"] = wall.seconds();
      files = study::write_outputs(table, opt_.output_dir, extra);
    } else {
      if (opt_.scene_file.empty())
        throw InputError::at("command line", 0, "scene", "(none)", "hotbed study needs a scene file or --verify NAME",
                             "hotbed study SCENE --vary key=v1,v2,...");
      opt_.metric = metric_;
      opt_.has_exact = exact_opt_->count() > 0;
      if (opt_.has_exact && !std::isfinite(opt_.exact))
        throw InputError::at("command line", 0, "--exact", std::to_string(opt_.exact), "is not finite", "a finite number");
      opt_.progress = &std::cerr;
      opt_.cost_cpu = cost_ == "cpu";
      table = study::run_scene_study(opt_, files);
    }
    Json out = study::to_json(table);
    out["files"] = files;
    out["wall_s"] = wall.seconds();
    out["options"] = options_used(sub);
    if (format_ == Format::json) std::cout << out.dump(2) << std::endl;
    else {
      log << study::text(table) << "files:";
      for (const auto& f : files) log << " " << f;
      log << "\n";
    }
    const bool reference_ok = std::isfinite(table.reference);
    return reference_ok ? 0 : 1;
  }

 private:
  study::SceneStudyOptions opt_;
  std::string metric_, cost_ = "wall";
  std::vector<std::string> verify_;
  int levels_ = 0, threads_ = 0;
  bool quick_ = false;
  CLI::Option* exact_opt_ = nullptr;
  Format format_ = Format::text;
};

}  // namespace
}  // namespace hotbed::app

HOTBED_REGISTER(hotbed::app::Command, hotbed::app::StudyCommand, "study")
