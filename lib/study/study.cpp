#include "lib/study/study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "lib/sim/check.h"
#include "lib/sim/simulation.h"
#include "lib/study/child.h"
#include "lib/study/derived.h"
#include "lib/study/json_read.h"
#include "lib/study/vary.h"

namespace hotbed::study {
namespace {

std::string run_name(size_t i) {
  char b[32];
  std::snprintf(b, sizeof b, "run_%03zu", i);
  return b;
}

std::string describe(const std::vector<std::pair<std::string, std::string>>& combo) {
  std::string s;
  for (const auto& [k, v] : combo) s += (s.empty() ? "" : ", ") + k + "=" + v;
  return s;
}

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, s < 10 ? "%.1f s" : "%.0f s", s);
  return b;
}

std::string join(const std::vector<std::string>& v, size_t max = 40) {
  std::string s;
  for (size_t i = 0; i < v.size() && i < max; ++i) s += (i ? ", " : "") + v[i];
  if (v.size() > max) s += ", ... (" + std::to_string(v.size() - max) + " more)";
  return s;
}

/// A numeric --vary key whose values are not monotone gets a warning: the reference is its last.
bool monotone(const std::vector<std::string>& values) {
  std::vector<double> x;
  for (const auto& v : values) {
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0') return true;  // not a plain number: nothing to say
    x.push_back(d);
  }
  bool up = true, down = true;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    up = up && x[i + 1] > x[i];
    down = down && x[i + 1] < x[i];
  }
  return up || down;
}

}  // namespace

const std::vector<std::string>& default_metrics() {
  static const std::vector<std::string> m{"T_p_mean_K", "final_gas.T_g_mean_K", "final_gas.pressure_drop_Pa",
                                          "final_particles.bed_height_m", "final_particles.kinetic_translational_J"};
  return m;
}

StudyTable run_scene_study(const SceneStudyOptions& o, std::vector<std::string>& files) {
  // 1. The options themselves.
  if (o.vary.empty())
    throw InputError::at("command line", 0, "--vary", "(none)", "hotbed study needs at least one --vary",
                         "--vary key=v1,v2,... with a scene key (see 'hotbed scene keys')");
  if (o.jobs < 1 || o.jobs > 64)
    throw InputError::at("command line", 0, "--jobs", std::to_string(o.jobs), "is out of range", "1..64");
  require_output_directory(o.output_dir, "--output");
  std::vector<Vary> vary;
  for (const auto& text : o.vary) {
    Vary v = parse_vary(text);
    if (!SceneSchema::instance().find(v.key)) {
      const auto hints = SceneSchema::instance().suggestions(v.key);
      throw InputError::at("command line", 0, "--vary " + v.key, join(v.values), "names an unknown scene key",
                           hints.empty() ? "a key from 'hotbed scene keys'" : "did you mean " + join(hints));
    }
    if (v.key == "output.directory" || v.key == "scene.base")
      throw InputError::at("command line", 0, "--vary " + v.key, join(v.values),
                           "cannot be varied (the study sets each run's output directory; a base is a file)",
                           "any other scene key");
    if (!monotone(v.values) && o.progress)
      *o.progress << "study: warning: the values of " << v.key
                  << " are not monotone; the finest run still takes its last value\n";
    vary.push_back(std::move(v));
  }
  const auto combos = combinations(vary);
  if (combos.size() > 1000)
    throw InputError::at("command line", 0, "--vary", std::to_string(combos.size()) + " runs", "is too large a grid",
                         "at most 1000 runs");

  // 2. Every combination through the same validation as `hotbed scene check` / `hotbed run`.
  Json dry;
  for (size_t i = 0; i < combos.size(); ++i) {
    std::vector<std::string> sets = o.sets;
    for (const auto& [k, v] : combos[i]) sets.push_back(k + "=" + v);
    try {
      Scene scene = Scene::from_file(o.scene_file, sets);
      const sim::Pipeline pipeline = sim::check_scene(scene, o.end_time, "--end-time");
      if (is_derived_metric(o.metric)) check_derived_metric(o.metric, scene, o.end_time);
      if (dry.type() == Json::Type::null) {
        // The summary's shape, from the first run that builds (not stepped): the metric is checked
        // before anything runs. A combination that stops in its setup (exit 1, e.g. a porosity out of
        // range) is left to fail in its own row.
        std::ostringstream sink;
        sim::RunOptions ro;
        ro.end_time = 0.0;
        ro.write_files = false;
        ro.log = &sink;
        try {
          dry = sim::run_scene(scene, pipeline, ro);
        } catch (const InputError&) {
          throw;
        } catch (const Error& e) {
          if (o.progress)
            *o.progress << "study: " << run_name(i) << " (" << describe(combos[i]) << ") stops before its first step: "
                        << e.what() << "\n";
        }
      }
    } catch (const InputError& e) {
      throw InputError("study: " + run_name(i) + " (" + describe(combos[i]) + ") is refused before any run starts: " +
                       e.what());
    }
  }
  const auto paths = numeric_paths(dry);
  std::string metric = o.metric;
  if (dry.type() == Json::Type::null) {
    // No combination builds: every run will fail and say why in its row.
    if (metric.empty()) metric = default_metrics().front();
  } else if (metric.empty()) {
    for (const auto& m : default_metrics())
      if (std::find(paths.begin(), paths.end(), m) != paths.end()) {
        metric = m;
        break;
      }
    if (metric.empty())
      throw InputError::at("command line", 0, "--metric", "(default)", "none of the default quantities (" +
                           join(default_metrics()) + ") is in this scene's summary", "one of: " + join(paths, 200));
  } else if (!is_derived_metric(metric)) {
    const Json* m = dry.at_path(metric);
    if (!m || m->type() != Json::Type::number)
      throw InputError::at("command line", 0, "--metric", metric, "is not a number in this scene's summary.json",
                           "one of: " + join(paths, 200));
  }

  // 3. Run.
  make_directories(o.output_dir);
  const std::string exe = o.executable.empty() ? self_executable() : o.executable;
  std::vector<ChildJob> jobs;
  for (size_t i = 0; i < combos.size(); ++i) {
    const std::string dir = o.output_dir + "/" + run_name(i);
    make_directories(dir);
    ChildJob j;
    j.argv = {exe, "run", o.scene_file};
    for (const auto& s : o.sets) j.argv.insert(j.argv.end(), {"--set", s});
    for (const auto& [k, v] : combos[i]) j.argv.insert(j.argv.end(), {"--set", k + "=" + v});
    if (o.end_time >= 0) {
      char b[64];
      std::snprintf(b, sizeof b, "%.17g", o.end_time);
      j.argv.insert(j.argv.end(), {"--end-time", b});
    }
    j.argv.insert(j.argv.end(), {"--output", dir, "--format", "json"});
    j.stdout_path = dir + "/stdout.txt";
    j.stderr_path = dir + "/stderr.txt";
    jobs.push_back(std::move(j));
  }
  WallTimer total;
  size_t finished = 0;
  double wall_sum = 0.0;
  if (o.progress)
    *o.progress << "study: " << combos.size() << " runs of " << o.scene_file << ", " << o.jobs
                << " at a time, metric " << metric << ", in " << o.output_dir << "\n";
  const auto results = run_jobs(jobs, o.jobs, [&](size_t i, const ChildResult& r) {
    ++finished;
    wall_sum += r.wall_s;
    if (!o.progress) return;
    const double eta = static_cast<double>(combos.size() - finished) * (wall_sum / static_cast<double>(finished)) /
                       static_cast<double>(std::min<size_t>(o.jobs, std::max<size_t>(1, combos.size() - finished)));
    *o.progress << "study: run " << finished << " of " << combos.size() << " done: " << run_name(i) << " ("
                << describe(combos[i]) << ") exit " << r.exit_code << " in " << seconds(r.wall_s) << "; elapsed "
                << seconds(total.seconds()) << ", ETA " << seconds(eta) << "\n";
  });

  // 4. The table.
  StudyTable t;
  t.name = "hotbed study " + o.scene_file;
  for (const auto& v : vary) t.keys.push_back(v.key);
  t.metric = metric;
  t.cost_is_cpu = o.cost_cpu;
  for (size_t i = 0; i < combos.size(); ++i) {
    StudyRow row;
    row.run = run_name(i);
    for (const auto& kv : combos[i]) row.values.push_back(kv.second);
    row.wall_s = results[i].wall_s;
    row.cpu_s = results[i].cpu_s;
    row.exit_code = results[i].exit_code;
    const std::string dir = o.output_dir + "/" + row.run;
    if (row.exit_code != 0) {
      row.message = last_line(jobs[i].stderr_path);
      if (row.message.empty()) row.message = "exit code " + std::to_string(row.exit_code) + ", no message";
    } else {
      try {
        if (is_derived_metric(metric)) {
          std::vector<std::string> sets = o.sets;
          for (const auto& [k, v] : combos[i]) sets.push_back(k + "=" + v);
          row.metric = derived_metric(metric, Scene::from_file(o.scene_file, sets), dir);
        } else {
          const Json summary = read_json_file(dir + "/summary.json");
          const Json* m = summary.at_path(metric);
          if (m && m->type() == Json::Type::number) row.metric = m->number();
          else row.message = "summary.json has no number at " + metric;
        }
      } catch (const Error& e) {
        row.message = e.what();
      }
    }
    t.rows.push_back(std::move(row));
  }
  if (o.has_exact) {
    t.reference = o.exact;
    t.reference_kind = "exact";
    t.reference_why = "the exact value given with --exact";
  } else {
    const StudyRow& fine = t.rows.back();
    t.reference_kind = "finest run";
    t.reference_run = fine.run;
    t.reference_why = fine.run + " (" + describe(combos.back()) +
                      ") is the finest run: it takes the last value of every --vary list, the values of each "
                      "key being listed coarse to fine (the refinement direction)";
    if (fine.exit_code == 0 && std::isfinite(fine.metric)) t.reference = fine.metric;
    else t.reference_why += "; it failed, so no error can be computed (give --exact or a finer run that works)";
  }
  evaluate(t);
  Json extra = Json::object();
  extra["scene"] = o.scene_file;
  extra["sets"] = o.sets;
  extra["jobs"] = o.jobs;
  extra["wall_s"] = total.seconds();
  files = write_outputs(t, o.output_dir, extra);
  return t;
}

std::vector<std::string> write_outputs(const StudyTable& t, const std::string& dir, const Json& extra) {
  make_directories(dir);
  std::vector<std::string> files;
  write_csv(t, dir + "/study.csv");
  files.push_back(dir + "/study.csv");
  Json j = to_json(t);
  for (const auto& [k, v] : extra.members()) j[k] = v;
  if (write_figure(t, dir + "/study.png")) files.push_back(dir + "/study.png");
  files.push_back(dir + "/study.json");
  j["files"] = files;
  write_file_atomic(dir + "/study.json", j.dump(2) + "\n");
  return files;
}

namespace {

void find_studies(const Json& j, std::vector<const Json*>& out) {
  if (j.type() == Json::Type::object) {
    const Json* levels = j.find("levels");
    if (levels && levels->type() == Json::Type::array && j.find("primary_norm") && j.find("name")) {
      out.push_back(&j);
      return;
    }
    for (const auto& [k, v] : j.members()) find_studies(v, out);
  } else if (j.type() == Json::Type::array) {
    for (const auto& v : j.items()) find_studies(v, out);
  }
}

std::string number_text(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

}  // namespace

StudyTable table_from_verification(const std::vector<std::pair<std::string, Json>>& results, const std::string& norm) {
  StudyTable t;
  t.keys = {"study", "h"};
  t.reference = 0.0;
  t.reference_kind = "exact solution of the case";
  std::string names, labels;
  std::vector<std::string> norms_seen;
  for (const auto& [case_name, result] : results) {
    std::vector<const Json*> studies;
    find_studies(result, studies);
    if (studies.empty())
      throw InputError::at("command line", 0, "--verify", case_name, "has no refinement study in its result",
                           "a case that reports levels (e.g. fixed_bed_vs_mol, mms_energy_steady, dem_restitution)");
    names += (names.empty() ? "" : ", ") + case_name;
    for (const Json* s : studies) {
      const std::string sname = s->find("name")->str();
      const std::string primary = s->find("primary_norm")->str();
      const std::string use = norm.empty() ? primary : norm;
      if (std::find(norms_seen.begin(), norms_seen.end(), use) == norms_seen.end()) norms_seen.push_back(use);
      if (const Json* hl = s->find("h_label")) labels += (labels.empty() ? "" : "; ") + sname + ": h = " + hl->str();
      size_t k = 0;
      for (const auto& L : s->find("levels")->items()) {
        const Json* errs = L.find("errors");
        const Json* e = errs ? errs->find(use) : nullptr;
        if (!e || e->type() != Json::Type::number) {
          std::vector<std::string> have;
          if (errs)
            for (const auto& m : errs->members()) have.push_back(m.first);
          throw InputError::at("command line", 0, "--metric", use, "is not an error norm of " + sname,
                               "one of: " + join(have));
        }
        StudyRow row;
        row.run = sname + "/level_" + std::to_string(k++);
        row.values = {sname, number_text(L.find("h") ? L.find("h")->number() : NAN)};
        row.metric = e->number();
        row.wall_s = L.find("wall_s") ? L.find("wall_s")->number() : NAN;
        t.rows.push_back(std::move(row));
      }
    }
  }
  t.name = "hotbed study --verify " + names;
  t.metric = join(norms_seen);
  t.reference_why = "each level's error against the case's exact solution, as the case computes it (" + labels + ")";
  evaluate(t);
  return t;
}

}  // namespace hotbed::study
