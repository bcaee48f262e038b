// hotbed — `hotbed study`: sweep scene values and see what accuracy costs (docs/study.md).
//
//   hotbed study SCENE --vary key=v1,v2,... [--vary ...] [--metric PATH] [--exact VALUE]
//   hotbed study --verify NAME [--verify NAME ...]
//
// A scene study runs `hotbed run SCENE --set key=value ... --output DIR/run_NNN` once per
// combination of the varied values, as child processes of the same executable (`jobs` at a
// time), reads the quantity of interest from each run's summary.json and compares it with the
// reference: the exact value if given, else the finest run (the last value of every --vary list:
// values are listed coarse to fine). Everything is validated before the first run starts.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "lib/core/json.h"
#include "lib/study/study_table.h"

namespace hotbed::study {

struct SceneStudyOptions {
  std::string scene_file;
  std::vector<std::string> vary;  ///< "key=v1,v2,..." each
  std::vector<std::string> sets;  ///< "key=value" given to every run
  double end_time = -1.0;         ///< [s]; < 0: the scene's time.end
  std::string metric;             ///< summary path; empty: default_metric()
  bool has_exact = false;
  double exact = 0.0;             ///< the exact value of the metric (with has_exact)
  std::string output_dir = "hotbed-study";
  int jobs = 2;
  bool cost_cpu = false;          ///< Pareto front and figure against CPU time (a loaded machine)
  std::string executable;         ///< the hotbed to run; empty: this executable
  std::ostream* progress = nullptr;
};

/// The quantities tried, in order, when no --metric is given: the first present in the summary.
const std::vector<std::string>& default_metrics();

/// Validate everything (keys, every combination through the scene check, the metric), run the
/// study, write DIR/study.csv, DIR/study.json and DIR/study.png. Throws InputError before any run
/// on bad input. `files` receives the files written.
StudyTable run_scene_study(const SceneStudyOptions& options, std::vector<std::string>& files);

/// The table of every convergence study (ConvergenceStudy JSON: name, primary_norm, levels with
/// h, errors, wall_s) found anywhere in a verification result. Each level is one row with keys
/// "study" and "h"; the metric is the error norm `norm` (empty: each study's primary norm), the
/// reference its exact solution (error 0). Throws InputError if no study or norm is found.
StudyTable table_from_verification(const std::vector<std::pair<std::string, Json>>& results, const std::string& norm);

/// Write DIR/study.csv, DIR/study.json and (with gnuplot) DIR/study.png; returns the files.
std::vector<std::string> write_outputs(const StudyTable& table, const std::string& dir, const Json& extra);

}  // namespace hotbed::study
