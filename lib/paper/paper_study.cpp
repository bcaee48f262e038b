#include "lib/paper/paper_study.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <functional>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "lib/io/csv_table.h"
#include "lib/io/gnuplot.h"
#include "lib/sim/check.h"
#include "verification/equilibrium/table5.h"

namespace hotbed::paper {
namespace fs = std::filesystem;
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using Table = CsvTable;

Table read_csv(const std::string& path) { return read_csv_table(path, "the case's run did not write it"); }

/// A curve from two columns of a table (empty if either column is missing).
Series table_series(const Table& t, const std::string& xcol, const std::string& ycol, const std::string& title,
                    const std::string& style) {
  return csv_series(t, xcol, ycol, title, style);
}

double json_number(const Json& j, const std::string& path, double fallback = NAN) {
  const Json* v = j.at_path(path);
  return v && v->type() == Json::Type::number ? v->number() : fallback;
}

/// The scene text a run writes into its output directory, without its first (comment) line.
std::string scene_body(const std::string& text) {
  const size_t nl = text.find('\n');
  return nl == std::string::npos ? std::string() : text.substr(nl + 1);
}

double last_progress_time(const std::string& log) {
  const std::string t = read_text(log);
  const size_t p = t.rfind("t = ");
  return p == std::string::npos ? 0.0 : std::strtod(t.c_str() + p + 4, nullptr);
}

// -------------------------------------------------------------------------------------------
// Results of one case, read back from its output directory.

struct Result {
  Case c;
  std::string dir;
  bool ok = false;
  std::string problem;
  double end = 0.0, wall = 0.0;
  long steps = 0;
  Json summary;
  double eps_mean = NAN, eps_std = NAN;
  double sigma_T = NAN, T_mean = NAN;  // window means of the T_p spread and mean (timeseries)
  double theta_mean = NAN, above1 = NAN, below0 = NAN;
  double energy_residual = NAN, produced = NAN, boundary_in = NAN, accumulated = NAN;
  double avg_from = 0, avg_to = 0, pdf_from = 0, pdf_to = 0, avg_scale = 1, pdf_scale = 1;
  double Tg_bed = NAN, Tp_all = NAN, Tp_active = NAN, Tp_inactive = NAN;
  double tau_thermal = NAN;  // bed heat capacity / (rho_g c_pg u0 A) [s]
  Table ts, pdf, vel;
  std::vector<std::pair<std::string, double>> snaps;  // label, time
};

/// theta-weighted mean of a PDF (bin centres) counting only what falls inside [0, 1].
double pdf_mean(const Table& pdf, const std::string& col) {
  const auto* th = pdf.col("theta");
  const auto* d = pdf.col(col);
  if (!th || !d || th->empty()) return NAN;
  double s = 0.0, w = 0.0;
  for (size_t k = 0; k < th->size(); ++k) {
    s += (*th)[k] * (*d)[k];
    w += (*d)[k];
  }
  return w > 0 ? s / w : NAN;
}

Result read_result(const Case& c, const std::string& dir, const Scene& scene) {
  Result r;
  r.c = c;
  r.dir = dir;
  const std::string sj = dir + "/summary.json";
  if (!fs::exists(sj)) {
    r.problem = "no summary.json (not run, or the run failed: see " + dir + "/run.log)";
    return r;
  }
  r.summary = Json::parse(read_text(sj), sj);
  const Json& s = r.summary;
  r.end = json_number(s, "end_time_s");
  r.wall = json_number(s, "wall_s");
  r.steps = static_cast<long>(json_number(s, "steps", 0));
  r.eps_mean = json_number(s, "statistics.bed_voidage.mean");
  r.eps_std = json_number(s, "statistics.bed_voidage.std_of_series");
  r.avg_from = json_number(s, "statistics.average_window.from_s");
  r.avg_to = json_number(s, "statistics.average_window.to_s");
  r.avg_scale = json_number(s, "statistics.average_window.scale", 1.0);
  r.pdf_from = json_number(s, "statistics.pdf_window.from_s");
  r.pdf_to = json_number(s, "statistics.pdf_window.to_s");
  r.pdf_scale = json_number(s, "statistics.pdf_window.scale", 1.0);
  r.Tg_bed = json_number(s, "statistics.temperature.T_g_upper_bed_window_mean_K");
  r.Tp_all = json_number(s, "statistics.temperature.T_p_window_mean_K.all");
  r.Tp_active = json_number(s, "statistics.temperature.T_p_window_mean_K.active");
  r.Tp_inactive = json_number(s, "statistics.temperature.T_p_window_mean_K.inactive");
  r.energy_residual = json_number(s, "energy_balance.relative_residual");
  r.produced = json_number(s, "energy_balance.production_J");
  r.boundary_in = json_number(s, "energy_balance.boundary_in_J");
  r.accumulated = json_number(s, "energy_balance.heat_content_J") - json_number(s, "energy_balance.heat_content_initial_J");
  if (const Json* sn = s.find("snapshots"))
    for (const auto& e : sn->items())
      if (const Json* l = e.find("label")) r.snaps.emplace_back(l->str(), json_number(e, "time_s"));
  r.ts = read_csv(dir + "/timeseries.csv");
  r.pdf = read_csv(dir + "/temperature_pdf.csv");
  r.vel = read_csv(dir + "/particle_velocity_profile.csv");
  // window means of the particle temperature spread and mean from the time series
  if (const auto* t = r.ts.col("time_s")) {
    const auto* sd = r.ts.col("T_p_std_K");
    const auto* m = r.ts.col("T_p_mean_K");
    double a = 0, b = 0;
    long n = 0;
    for (size_t k = 0; k < t->size(); ++k)
      if ((*t)[k] >= r.avg_from - 1e-12 && (*t)[k] <= r.avg_to + 1e-12 && sd && m) {
        a += (*sd)[k];
        b += (*m)[k];
        ++n;
      }
    if (n) {
      r.sigma_T = a / n;
      r.T_mean = b / n;
    }
  }
  r.theta_mean = pdf_mean(r.pdf, "density_all");
  const Json* pa = s.at_path("statistics.temperature.pdf.all");
  if (pa) {
    const double tot = json_number(*pa, "total");
    if (tot > 0) {
      r.above1 = json_number(*pa, "above_1") / tot;
      r.below0 = json_number(*pa, "below_0") / tot;
    }
  }
  const double Vp = M_PI * std::pow(scene.real("particles.diameter"), 3) / 6.0;
  const auto size = scene.reals("domain.size");
  r.tau_thermal = static_cast<double>(c.particles) * Vp * scene.real("particles.density") * scene.real("particles.heat_capacity") /
                  (scene.real("gas.density") * scene.real("gas.heat_capacity") * c.u0 * size[0] * size[1]);
  r.ok = true;
  return r;
}

// -------------------------------------------------------------------------------------------
// Child runs

struct Child {
  pid_t pid = -1;
  size_t index = 0;
  WallTimer timer;
};

pid_t spawn_run(const std::string& exe, const Case& c, double end, const std::string& dir) {
  fs::create_directories(dir);
  std::vector<std::string> args = {exe, "run", c.file, "--end-time", fmt("%.17g", end), "--output", dir, "--format", "json"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out = dir + "/run.json.partial", err = dir + "/run.log";
  // fork + exec rather than posix_spawn: the child asks to be stopped if this process dies
  // (PR_SET_PDEATHSIG), so no run outlives an interrupted study.
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw Error("cannot start '" + exe + "' for case " + c.name + ": " + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0) ::_exit(127);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

std::string last_line(const std::string& path) {
  std::string t = read_text(path);
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  const size_t nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// -------------------------------------------------------------------------------------------
// Figures

std::string ar_label(double a) { return fmt("%g", a); }

bool newer_than_all(const std::string& png, const std::vector<std::string>& inputs) {
  std::error_code ec;
  if (!fs::exists(png, ec)) return false;
  const auto t = fs::last_write_time(png, ec);
  for (const auto& f : inputs) {
    std::error_code e2;
    if (!fs::exists(f, e2) || fs::last_write_time(f, e2) > t) return false;
  }
  return true;
}

struct FigureSet {
  std::string dir;
  std::vector<std::pair<std::string, std::string>> made;  // file, caption
  std::vector<std::string> skipped;
  bool gnuplot = true;
  template <class Draw>
  void draw(const std::string& file, const std::string& caption, const std::vector<std::string>& inputs, Draw&& f) {
    const std::string png = dir + "/" + file;
    if (newer_than_all(png, inputs)) {
      made.emplace_back(file, caption);
      return;
    }
    if (f(png)) made.emplace_back(file, caption);
    else {
      gnuplot = false;
      skipped.push_back(file);
    }
  }
};

/// The snapshot of a case closest to the end of its run (the end snapshot is always written).
std::string end_snapshot(const Result& r, const std::string& kind) { return r.dir + "/snapshot_end_" + kind + ".csv"; }

MapFigure voidage_map(const Result& r) {
  const Table g = read_csv(end_snapshot(r, "gas"));
  MapFigure m;
  m.kind = MapFigure::Kind::image;
  m.title = "H0/W = " + ar_label(r.c.H0_over_W) + ", u0 = " + fmt("%g", r.c.u0) + " m/s, t = " + fmt("%.2f", r.end) + " s";
  m.cblabel = "eps_g";
  m.palette = "voidage";
  m.cbrange = {0.35, 1.0};
  if (g.col("x_m")) {
    m.x = *g.col("x_m");
    m.y = *g.col("z_m");
    m.v = *g.col("eps_g");
  }
  return m;
}

MapFigure gas_temperature_map(const Result& r, double lo, double hi) {
  const Table g = read_csv(end_snapshot(r, "gas"));
  MapFigure m;
  m.kind = MapFigure::Kind::image;
  m.title = "H0/W = " + ar_label(r.c.H0_over_W) + ", u0 = " + fmt("%g", r.c.u0) + " m/s, t = " + fmt("%.2f", r.end) + " s";
  m.cblabel = "T_g [K]";
  m.cbrange = {lo, hi};
  if (g.col("x_m")) {
    m.x = *g.col("x_m");
    m.y = *g.col("z_m");
    m.v = *g.col("T_g_K");
  }
  return m;
}

/// Particles coloured by temperature; with `only_class` >= 0 only that class; active particles
/// marked with open circles when `mark_class` >= 0.
MapFigure particle_map(const Result& r, double lo, double hi, int only_class, int mark_class, const std::string& title_extra) {
  const Table p = read_csv(end_snapshot(r, "particles"));
  MapFigure m;
  m.kind = MapFigure::Kind::points;
  m.title = "H0/W = " + ar_label(r.c.H0_over_W) + ", u0 = " + fmt("%g", r.c.u0) + " m/s" + title_extra;
  m.cblabel = "T_p [K]";
  m.cbrange = {lo, hi};
  m.point_size = r.c.particles > 100000 ? 0.12 : r.c.particles > 50000 ? 0.18 : 0.25;
  const auto* x = p.col("x_m");
  const auto* z = p.col("z_m");
  const auto* T = p.col("T_K");
  const auto* cl = p.col("class");
  if (!x || !z || !T || !cl) return m;
  for (size_t k = 0; k < x->size(); ++k) {
    const int c = static_cast<int>((*cl)[k]);
    if (only_class >= 0 && c != only_class) continue;
    m.x.push_back((*x)[k]);
    m.y.push_back((*z)[k]);
    m.v.push_back((*T)[k]);
    if (mark_class >= 0 && c == mark_class) {
      m.mark_x.push_back((*x)[k]);
      m.mark_y.push_back((*z)[k]);
    }
  }
  if (mark_class >= 0) {
    m.mark_title = "active particles";
    m.point_size *= 1.0;
  }
  return m;
}

int class_index_of(const Scene& s, const std::string& name) {
  const auto names = s.children("classes");
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

/// Sort key for the layout: aspect ratios as rows, velocities as columns.
std::vector<double> distinct(const std::vector<Result>& rs, bool aspect) {
  std::set<double> v;
  for (const auto& r : rs) v.insert(aspect ? r.c.H0_over_W : r.c.u0);
  return {v.begin(), v.end()};
}

const Result* find(const std::vector<Result>& rs, double a, double u) {
  for (const auto& r : rs)
    if (std::fabs(r.c.H0_over_W - a) < 1e-9 && std::fabs(r.c.u0 - u) < 1e-9) return &r;
  return nullptr;
}

std::vector<std::string> inputs_of(const std::vector<Result>& rs) {
  std::vector<std::string> v;
  for (const auto& r : rs) v.push_back(r.dir + "/summary.json");
  return v;
}

/// A grid of map panels: rows aspect ratios, columns velocities.
bool draw_map_grid(const std::vector<Result>& rs, const std::string& png, const std::function<MapFigure(const Result&)>& make) {
  const auto A = distinct(rs, true), U = distinct(rs, false);
  std::vector<MapFigure> panels;
  for (double a : A)
    for (double u : U) {
      const Result* r = find(rs, a, u);
      if (r) panels.push_back(make(*r));
      else {
        MapFigure m;
        m.title = "H0/W = " + ar_label(a) + ", u0 = " + fmt("%g", u) + ": not run";
        panels.push_back(m);
      }
    }
  double top = 0.0;
  for (const auto& r : rs)
    if (const auto* h = r.ts.col("bed_height_99_m"))
      if (!h->empty()) top = std::max(top, h->back());
  double domain = 0.0, width = 0.0;
  for (const auto& r : rs) {
    const auto size = Scene::from_file(r.c.file).reals("domain.size");
    domain = std::max(domain, size[2]);
    width = std::max(width, size[0]);
  }
  if (top > 0)
    for (auto& p : panels) {
      p.yrange = {0.0, std::min(domain, 1.6 * top)};
      p.xrange = {0.0, width};
    }
  const int cols = static_cast<int>(U.size()), rows = static_cast<int>(A.size());
  const int w = 420 * cols, h = std::max(380, static_cast<int>(520 * rows));
  return render_maps_png(panels, rows, cols, png, w, h);
}

}  // namespace

// -------------------------------------------------------------------------------------------

std::vector<Case> discover_cases(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": the study's scene directory does not exist (--scenes DIR)");
  std::vector<Case> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().extension() != ".toml") continue;
    const std::string file = e.path().string();
    const Scene s = Scene::from_file(file);
    sim::check_scene(s);
    Case c;
    c.name = e.path().stem().string();
    c.file = file;
    const auto size = s.reals("domain.size");
    if (!s.has("statistics.profile_height"))
      throw s.error("statistics.profile_height", "a study case must state its initial bed height H0", "H0 in m, e.g. 0.04");
    if (s.string("boundary.z_min.type") != "velocity_inlet")
      throw s.error("boundary.z_min.type", "a study case must be fluidized from below", "velocity_inlet");
    c.H0 = s.real("statistics.profile_height");
    c.H0_over_W = std::round(c.H0 / size[0] * 1000.0) / 1000.0;
    c.u0 = s.real("boundary.z_min.velocity");
    c.active = !s.children("classes").empty();
    c.scene_end = s.real("time.end");
    c.particles = s.integer("arrangement.count");
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) {
    return std::tie(a.active, a.H0_over_W, a.u0, a.name) < std::tie(b.active, b.H0_over_W, b.u0, b.name);
  });
  if (out.empty()) throw InputError(dir + ": no *.toml case scenes in the study's scene directory");
  return out;
}

Json run_study(const Options& opt, std::string& text, bool* failed) {
  std::ostream* log = opt.log;
  const std::vector<Case> all = discover_cases(opt.scenes_dir);
  std::vector<Case> cases;
  if (opt.cases.empty()) cases = all;
  for (const auto& want : opt.cases) {
    auto it = std::find_if(all.begin(), all.end(), [&](const Case& c) { return c.name == want; });
    if (it == all.end()) {
      std::string names;
      for (const auto& c : all) names += (names.empty() ? "" : ", ") + c.name;
      throw InputError::at("command line", 0, "--cases", want, "is not a case of " + opt.scenes_dir, names);
    }
    cases.push_back(*it);
  }
  const bool shortened_study = opt.end_time >= 0.0;
  if (shortened_study)
    for (const auto& c : cases) {
      const Scene s = Scene::from_file(c.file);
      sim::check_scene(s, opt.end_time, "--end-time");
    }
  require_output_directory(opt.output_dir, "--output");
  const std::string report = opt.report_dir.empty() ? opt.output_dir + "/report" : opt.report_dir;
  require_output_directory(report, "--report");

  // 1. Run what is not up to date.
  struct Job {
    Case c;
    double end;
    std::string dir;
    bool needed;
  };
  std::vector<Job> jobs;
  for (const auto& c : cases) {
    Job j{c, shortened_study ? opt.end_time : c.scene_end, opt.output_dir + "/cases/" + safe_file_stem(c.name), true};
    const std::string sj = j.dir + "/summary.json", st = j.dir + "/scene.toml";
    if (!opt.force && fs::exists(sj) && fs::exists(st)) {
      const Scene s = Scene::from_file(c.file);
      const Json summ = Json::parse(read_text(sj), sj);
      const bool same_scene = scene_body(read_text(st)) == s.to_toml() + "\n";
      const bool same_end = std::fabs(json_number(summ, "end_time_s", -1) - j.end) < 1e-9 * std::max(1.0, j.end);
      j.needed = !(same_scene && same_end);
    }
    jobs.push_back(j);
  }
  std::vector<size_t> pending;
  for (size_t i = 0; i < jobs.size(); ++i)
    if (jobs[i].needed) pending.push_back(i);
  if (log) {
    *log << "hotbed paper: " << cases.size() << " case(s), "
         << (opt.run ? std::to_string(pending.size()) + " to run, " + std::to_string(cases.size() - pending.size()) + " up to date"
                     : std::string("report only (nothing is run)")) << (shortened_study ? "; SHORTENED study: end time " + fmt("%g", opt.end_time) + " s" : "") << "\n";
  }
  std::map<size_t, int> exit_codes;
  std::map<size_t, double> run_wall;
  if (opt.run && !pending.empty()) {
    std::vector<Child> running;
    size_t next = 0, done = 0;
    WallTimer since_print;
    double last_print = -1e9;
    while (next < pending.size() || !running.empty()) {
      while (running.size() < static_cast<size_t>(std::max(1, opt.jobs)) && next < pending.size()) {
        const size_t i = pending[next++];
        if (log) *log << "  start " << jobs[i].c.name << " (" << jobs[i].c.particles << " particles, " << jobs[i].end << " s)\n";
        Child ch;
        ch.pid = spawn_run(opt.exe, jobs[i].c, jobs[i].end, jobs[i].dir);
        ch.index = i;
        running.push_back(ch);
      }
      for (auto it = running.begin(); it != running.end();) {
        int status = 0;
        const pid_t w = ::waitpid(it->pid, &status, WNOHANG);
        if (w == it->pid) {
          const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
          const Job& j = jobs[it->index];
          exit_codes[it->index] = code;
          run_wall[it->index] = it->timer.seconds();
          std::error_code ec;
          if (code == 0) fs::rename(j.dir + "/run.json.partial", j.dir + "/run.json", ec);
          else fs::remove(j.dir + "/run.json.partial", ec);
          ++done;
          if (log)
            *log << "  " << (code == 0 ? "done " : "FAILED ") << j.c.name << " in " << fmt("%.0f", it->timer.seconds()) << " s"
                 << (code == 0 ? "" : " (exit " + std::to_string(code) + "): " + last_line(j.dir + "/run.log")) << "  [" << done
                 << "/" << pending.size() << "]\n";
          it = running.erase(it);
        } else {
          ++it;
        }
      }
      if (log && since_print.seconds() - last_print >= 15.0 && !running.empty()) {
        last_print = since_print.seconds();
        for (const auto& ch : running) {
          const Job& j = jobs[ch.index];
          const double t = last_progress_time(j.dir + "/run.log"), w = ch.timer.seconds();
          const double eta = t > 0 ? w * (j.end - t) / t : NAN;
          *log << "  " << j.c.name << ": t = " << fmt("%.3f", t) << " / " << fmt("%g", j.end) << " s, wall " << fmt("%.0f", w)
               << " s, ETA " << (std::isfinite(eta) ? fmt("%.0f", eta) + " s" : std::string("(starting)")) << "\n";
        }
      }
      if (!running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }

  // 2. Read every case back.
  std::vector<Result> results;
  for (size_t i = 0; i < jobs.size(); ++i) {
    const Scene s = Scene::from_file(jobs[i].c.file);
    Result r = read_result(jobs[i].c, jobs[i].dir, s);
    if (r.ok && opt.run && std::fabs(r.end - jobs[i].end) > 1e-9 * std::max(1.0, jobs[i].end)) {
      r.ok = false;
      r.problem = "its output is of a run to " + fmt("%g", r.end) + " s, not " + fmt("%g", jobs[i].end) + " s";
    }
    if (r.ok && !opt.run && fs::exists(jobs[i].dir + "/scene.toml") &&
        scene_body(read_text(jobs[i].dir + "/scene.toml")) != s.to_toml() + "\n") {
      r.ok = false;
      r.problem = "its output is of a different scene than " + jobs[i].c.file + " is now (rerun without --report-only)";
    }
    if (exit_codes.count(i) && exit_codes[i] != 0) {
      r.ok = false;
      r.problem = "run failed (exit " + std::to_string(exit_codes[i]) + "): " + last_line(jobs[i].dir + "/run.log");
    }
    results.push_back(std::move(r));
  }

  // 3. Checks per case: energy balance within 1 %, bed voidage fluctuating.
  const CaseChecks chk;
  Json out = Json::object();
  out["study"] = "Mu et al., Sections 4-5: pseudo-2D bed, H0/W x u0, uniform and active/inactive heating";
  out["shortened"] = shortened_study;
  if (shortened_study) out["end_time_s"] = opt.end_time;
  out["output_directory"] = opt.output_dir;
  out["report_directory"] = report;
  Json jcases = Json::array();
  bool all_ok = true;
  std::ostringstream tx;
  bool short_runs = false;
  for (const auto& r : results) short_runs = short_runs || (r.ok && r.end < r.c.scene_end * (1.0 - 1e-12));
  tx << "hotbed paper: "
     << (shortened_study ? "SHORTENED study (end time " + fmt("%g", opt.end_time) + " s)"
                         : short_runs ? std::string("SHORTENED runs (simulated times below)") : std::string("full study"))
     << "\n";
  for (const auto& r : results) {
    Json j = Json::object();
    j["name"] = r.c.name;
    j["H0_over_W"] = r.c.H0_over_W;
    j["u0_m_per_s"] = r.c.u0;
    j["heating"] = r.c.active ? "active/inactive" : "uniform";
    j["particles"] = r.c.particles;
    j["ok"] = r.ok;
    if (!r.ok) {
      j["problem"] = r.problem;
      all_ok = false;
      tx << "  " << r.c.name << ": " << r.problem << "\n";
      jcases.push_back(j);
      continue;
    }
    j["simulated_s"] = r.end;
    j["wall_s"] = r.wall;
    j["average_window_s"] = std::vector<double>{r.avg_from, r.avg_to};
    j["pdf_window_s"] = std::vector<double>{r.pdf_from, r.pdf_to};
    j["bed_voidage_mean"] = r.eps_mean;
    j["bed_voidage_std"] = r.eps_std;
    j["T_p_mean_K"] = r.T_mean;
    j["T_p_std_K"] = r.sigma_T;
    j["theta_mean"] = r.theta_mean;
    j["theta_above_1_fraction"] = r.above1;
    j["energy_residual_relative"] = r.energy_residual;
    j["thermal_time_constant_s"] = r.tau_thermal;
    if (r.c.active) {
      j["T_p_active_K"] = r.Tp_active;
      j["T_p_inactive_K"] = r.Tp_inactive;
    }
    j["T_g_upper_bed_K"] = r.Tg_bed;
    const bool e_ok = std::isfinite(r.energy_residual) && std::fabs(r.energy_residual) <= chk.energy_tol;
    const bool f_ok = std::isfinite(r.eps_std) && r.eps_std >= chk.fluct_min;
    Json c = Json::object();
    c["energy_balance_within_1_percent"] = e_ok;
    c["bed_voidage_fluctuates"] = f_ok;
    j["checks"] = c;
    all_ok = all_ok && e_ok && f_ok;
    jcases.push_back(j);
    tx << "  " << r.c.name << ": " << fmt("%.2f", r.end) << " s in " << fmt("%.0f", r.wall) << " s wall; bed voidage "
       << fmt("%.4f", r.eps_mean) << " (series std " << fmt("%.4f", r.eps_std) << (f_ok ? ": fluctuates" : ": does NOT fluctuate")
       << "); T_p " << fmt("%.2f", r.T_mean) << " K, sigma " << fmt("%.3f", r.sigma_T) << " K; energy residual "
       << fmt("%.2e", r.energy_residual) << (e_ok ? " (within 1 %)" : " (NOT within 1 %)") << "\n";
  }
  out["cases"] = jcases;

  // 4. Figures and the results page.
  make_directories(report + "/figures");
  FigureSet figs{report + "/figures", {}, {}, true};
  std::vector<Result> uni, act;
  for (const auto& r : results)
    if (r.ok) (r.c.active ? act : uni).push_back(r);
  auto trange = [](const std::vector<Result>& rs, bool gas) {
    double lo = 1e300, hi = -1e300;
    for (const auto& r : rs) {
      const Table t = read_csv(end_snapshot(r, gas ? "gas" : "particles"));
      if (const auto* T = t.col(gas ? "T_g_K" : "T_K"))
        for (double v : *T)
          if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
    }
    if (!(hi > lo)) {
      lo = 330;
      hi = 350;
    }
    return std::pair<double, double>(lo, hi);
  };
  auto line_vs_u0 = [&](const std::vector<Result>& rs, const std::string& title, const std::string& ylabel,
                        const std::function<double(const Result&)>& y) {
    Figure f;
    f.title = title;
    f.xlabel = "superficial gas velocity u0 [m/s]";
    f.ylabel = ylabel;
    for (double a : distinct(rs, true)) {
      Series s;
      s.title = "H0/W = " + ar_label(a);
      s.style = "linespoints";
      for (double u : distinct(rs, false))
        if (const Result* r = find(rs, a, u)) {
          s.x.push_back(u);
          s.y.push_back(y(*r));
        }
      f.series.push_back(s);
    }
    return f;
  };
  bool any_short = false;
  for (const auto& r : results) any_short = any_short || (r.ok && r.end < r.c.scene_end * (1.0 - 1e-12));
  const std::string tag = shortened_study ? " (shortened: " + fmt("%g", opt.end_time) + " s)" : any_short ? " (shortened runs)" : "";
  out["shortened"] = shortened_study || any_short;
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<Result>& rs = pass == 0 ? uni : act;
    if (rs.empty()) continue;
    const std::string sfx = pass == 0 ? "" : "_active";
    const std::string mode = pass == 0 ? "uniform heating" : "active/inactive";
    const auto inputs = inputs_of(rs);
    figs.draw("fig04_voidage_snapshots" + sfx + ".png", "Fig. 4: gas porosity at the end of each run (" + mode + ")" + tag, inputs,
              [&](const std::string& png) { return draw_map_grid(rs, png, voidage_map); });
    figs.draw("fig05_mean_voidage" + sfx + ".png", "Fig. 5: time- and space-averaged bed voidage against u0 (" + mode + ")" + tag, inputs,
              [&](const std::string& png) {
                Figure f = line_vs_u0(rs, "mean bed voidage" + tag, "bed voidage (cells below the 99 % bed height) [-]",
                                      [](const Result& r) { return r.eps_mean; });
                return render_png(f, png);
              });
    figs.draw("fig06_velocity_profiles" + sfx + ".png", "Fig. 6: time-averaged vertical particle velocity at z = H0 (" + mode + ")" + tag,
              inputs, [&](const std::string& png) {
                std::vector<Figure> panels;
                for (double a : distinct(rs, true)) {
                  Figure f;
                  f.title = "H0/W = " + ar_label(a) + tag;
                  f.xlabel = "x [m]";
                  f.ylabel = "mean vertical particle velocity [m/s]";
                  for (double u : distinct(rs, false))
                    if (const Result* r = find(rs, a, u))
                      f.series.push_back(table_series(r->vel, "x_m", "vz_mean_m_per_s", "u0 = " + fmt("%g", u) + " m/s", "linespoints"));
                  panels.push_back(f);
                }
                return render_png_multiplot(panels, 1, static_cast<int>(panels.size()), png, 520 * static_cast<int>(panels.size()), 420);
              });
    const auto tp = trange(rs, false);
    figs.draw("fig07_particle_temperature" + sfx + ".png", "Fig. 7: particles coloured by temperature at the end of each run (" + mode + ")" + tag,
              inputs, [&](const std::string& png) {
                return draw_map_grid(rs, png, [&](const Result& r) {
                  const int mark = pass == 1 ? class_index_of(Scene::from_file(r.c.file), "active") : -1;
                  return particle_map(r, tp.first, tp.second, -1, mark, ", t = " + fmt("%.2f", r.end) + " s");
                });
              });
    figs.draw("fig08_temperature_std" + sfx + ".png", "Fig. 8: particle temperature standard deviation (Eq. 14), window mean and over time (" + mode + ")" + tag,
              inputs, [&](const std::string& png) {
                Figure a = line_vs_u0(rs, "sigma_T over the averaging window" + tag, "sigma of T_p [K]",
                                      [](const Result& r) { return r.sigma_T; });
                Figure b;
                b.title = "sigma_T(t)" + tag;
                b.xlabel = "time [s]";
                b.ylabel = "sigma of T_p [K]";
                for (const auto& r : rs) {
                  Series s;
                  s.title = "H0/W = " + ar_label(r.c.H0_over_W) + ", u0 = " + fmt("%g", r.c.u0);
                  s.style = "lines";
                  if (r.ts.col("T_p_std_K")) {
                    s.x = *r.ts.col("time_s");
                    s.y = *r.ts.col("T_p_std_K");
                  }
                  b.series.push_back(s);
                }
                return render_png_multiplot({a, b}, 1, 2, png, 1100, 430);
              });
    figs.draw("fig09_temperature_pdf" + sfx + ".png", "Fig. 9: PDF of the dimensionless particle temperature (" + mode + ")" + tag, inputs,
              [&](const std::string& png) {
                std::vector<Figure> panels;
                for (double a : distinct(rs, true)) {
                  Figure f;
                  f.title = "H0/W = " + ar_label(a) + tag;
                  f.xlabel = "(T_p - T_g0) / (T_m - T_g0) [-]";
                  f.ylabel = "probability density [-]";
                  f.xrange = {0.0, 1.0};
                  for (double u : distinct(rs, false))
                    if (const Result* r = find(rs, a, u))
                      f.series.push_back(table_series(r->pdf, "theta", "density_all",
                                                      "u0 = " + fmt("%g", u) + " m/s (window " + fmt("%g", r->pdf_from) + "-" +
                                                          fmt("%g", r->pdf_to) + " s)",
                                                      "linespoints"));
                  panels.push_back(f);
                }
                return render_png_multiplot(panels, static_cast<int>(panels.size()), 1, png, 800, 380 * static_cast<int>(panels.size()));
              });
    if (pass == 1) {
      const auto tg = trange(rs, true);
      figs.draw("fig10_gas_temperature.png", "Fig. 10: gas temperature at the end of each run (active/inactive)" + tag, inputs,
                [&](const std::string& png) {
                  return draw_map_grid(rs, png, [&](const Result& r) { return gas_temperature_map(r, tg.first, tg.second); });
                });
      figs.draw("fig11_two_classes.png", "Fig. 11: inactive (left) and active (right) particles coloured by temperature" + tag, inputs,
                [&](const std::string& png) {
                  std::vector<MapFigure> panels;
                  for (const auto& r : rs) {
                    const Scene s = Scene::from_file(r.c.file);
                    panels.push_back(particle_map(r, tp.first, tp.second, class_index_of(s, "inactive"), -1, ": inactive"));
                    panels.push_back(particle_map(r, tp.first, tp.second, class_index_of(s, "active"), -1, ": active"));
                  }
                  const int rows = static_cast<int>(rs.size());
                  return render_maps_png(panels, rows, 2, png, 900, 420 * rows);
                });
      const auto t5 = equilibrium::table5_compute(equilibrium::table5_default_setup());
      figs.draw("fig12_class_pdfs.png", "Fig. 12: PDFs of all, inactive and active particles with the ideal-mixing equilibrium marked" + tag,
                inputs, [&](const std::string& png) {
                  std::vector<Figure> panels;
                  for (const auto& r : rs) {
                    const double Tm = 380.0, Tg0 = 330.0;
                    for (const char* cls : {"all", "inactive", "active"}) {
                      Figure f;
                      f.title = "H0/W = " + ar_label(r.c.H0_over_W) + ", u0 = " + fmt("%g", r.c.u0) + ": " + cls;
                      f.xlabel = "(T_p - T_g0) / (T_m - T_g0) [-]";
                      f.ylabel = "probability density [-]";
                      f.xrange = {0.0, 1.0};
                      Series s;
                      s.title = std::string("hotbed, ") + fmt("%g", r.pdf_from) + "-" + fmt("%g", r.pdf_to) + " s";
                      s.style = "linespoints";
                      if (r.pdf.col("theta") && r.pdf.col(std::string("density_") + cls)) {
                        s.x = *r.pdf.col("theta");
                        s.y = *r.pdf.col(std::string("density_") + cls);
                      }
                      f.series.push_back(s);
                      for (const auto& row : t5)
                        if (std::fabs(row.row.H0_over_W - r.c.H0_over_W) < 1e-9 && std::fabs(row.row.u0 - r.c.u0) < 1e-9) {
                          double ymax = 1.0;
                          for (double v : s.y) ymax = std::max(ymax, v);
                          auto vline = [&](double T, const std::string& name, int dash) {
                            Series v;
                            v.title = name + " " + fmt("%.1f", T) + " K";
                            v.style = "lines";
                            v.dash = dash;
                            const double th = (T - Tg0) / (Tm - Tg0);
                            v.x = {th, th};
                            v.y = {0.0, ymax};
                            f.series.push_back(v);
                          };
                          if (std::string(cls) != "active") vline(row.row.T_p1, "equilibrium T_p1 (inactive)", 2);
                          if (std::string(cls) != "inactive") vline(row.row.T_p2, "equilibrium T_p2 (active)", 3);
                        }
                      panels.push_back(f);
                    }
                  }
                  const int rows = static_cast<int>(rs.size());
                  return render_png_multiplot(panels, rows, 3, png, 1350, 360 * rows);
                });
    }
  }
  // Time series of every case: mean temperature, voidage, energy residual.
  {
    std::vector<Result> okr;
    for (const auto& r : results)
      if (r.ok) okr.push_back(r);
    if (!okr.empty())
      figs.draw("timeseries.png", "Mean particle temperature, bed voidage, pressure drop and energy-balance residual over time" + tag,
                inputs_of(okr), [&](const std::string& png) {
                  auto panel = [&](const std::string& title, const std::string& yl, const std::string& col, bool logy) {
                    Figure f;
                    f.title = title + tag;
                    f.xlabel = "time [s]";
                    f.ylabel = yl;
                    f.logy = logy;
                    for (const auto& r : okr) {
                      Series s;
                      s.title = r.c.name;
                      s.style = "lines";
                      if (r.ts.col(col)) {
                        s.x = *r.ts.col("time_s");
                        s.y = *r.ts.col(col);
                        if (logy)
                          for (double& v : s.y) v = std::fabs(v);
                      }
                      f.series.push_back(s);
                    }
                    return f;
                  };
                  return render_png_multiplot({panel("mean particle temperature", "T_p [K]", "T_p_mean_K", false),
                                               panel("bed voidage", "eps_g [-]", "bed_voidage", false),
                                               panel("pressure drop", "p(bottom) - p(top) [Pa]", "pressure_drop_Pa", false),
                                               panel("energy balance residual", "|residual| / heat content [-]", "energy_residual_relative", true)},
                                              2, 2, png, 1300, 900);
                });
  }

  // Trends the paper states, measured here.
  Json trends = Json::array();
  // The value of a time-series column at time t (linear between the samples; NaN outside).
  auto at_time = [](const Result& r, const std::string& col, double t) {
    const auto* ts = r.ts.col("time_s");
    const auto* v = r.ts.col(col);
    if (!ts || !v || ts->empty() || t < ts->front() - 1e-12 || t > ts->back() + 1e-12) return static_cast<double>(NAN);
    const auto it = std::lower_bound(ts->begin(), ts->end(), t);
    const std::size_t k = static_cast<std::size_t>(it - ts->begin());
    if (k == 0) return (*v)[0];
    if (k >= ts->size()) return v->back();
    const double t0 = (*ts)[k - 1], t1 = (*ts)[k];
    const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
    return (1.0 - w) * (*v)[k - 1] + w * (*v)[k];
  };
  // series_col: where the runs of a group differ in length, compare that time-series column at
  // the end of the shortest run instead (equal simulated time), saying so.
  auto trend = [&](const std::string& claim, const std::vector<Result>& rs, const std::function<double(const Result&)>& y, int sign,
                   bool over_u0, const std::string& series_col = std::string()) {
    Json t = Json::object();
    t["paper"] = claim;
    std::string measured;
    int agree = 0, disagree = 0;
    const auto outer = distinct(rs, over_u0), inner = distinct(rs, !over_u0);
    for (double o : outer) {
      std::vector<double> ys;
      std::string row = over_u0 ? "H0/W = " + ar_label(o) + ": " : "u0 = " + fmt("%g", o) + ": ";
      double len = -1.0;
      bool same_length = true;
      for (double i : inner) {
        const Result* r = over_u0 ? find(rs, o, i) : find(rs, i, o);
        if (!r) continue;
        if (len >= 0.0 && std::fabs(r->end - len) > 1e-9) same_length = false;
        len = r->end;
        ys.push_back(y(*r));
        row += (ys.size() > 1 ? " -> " : "") + fmt("%.5g", ys.back());
      }
      if (ys.size() < 2) continue;
      if (!same_length && !series_col.empty()) {
        double tc = INFINITY;
        for (double i : inner)
          if (const Result* r = over_u0 ? find(rs, o, i) : find(rs, i, o)) tc = std::min(tc, r->end);
        ys.clear();
        row = (over_u0 ? "H0/W = " + ar_label(o) : "u0 = " + fmt("%g", o)) + ", at t = " + fmt("%g", tc) + " s (the shortest run's end): ";
        for (double i : inner) {
          const Result* r = over_u0 ? find(rs, o, i) : find(rs, i, o);
          if (!r) continue;
          ys.push_back(at_time(*r, series_col, tc));
          row += (ys.size() > 1 ? " -> " : "") + fmt("%.5g", ys.back());
        }
        same_length = true;
        for (double v : ys) same_length = same_length && std::isfinite(v);
      }
      if (!same_length) {
        measured += (measured.empty() ? "" : "; ") + row + " (runs of different length: not compared)";
        continue;
      }
      bool mono = true;
      for (size_t k = 1; k < ys.size(); ++k) mono = mono && (sign > 0 ? ys[k] > ys[k - 1] : ys[k] < ys[k - 1]);
      (mono ? agree : disagree)++;
      measured += (measured.empty() ? "" : "; ") + row;
    }
    t["hotbed"] = measured.empty() ? "not enough cases to tell" : measured;
    t["verdict"] = agree + disagree == 0 ? "not measured" : disagree == 0 ? "agrees" : agree == 0 ? "disagrees" : "partly";
    trends.push_back(t);
  };
  trend("mean bed voidage rises (about linearly) with u0", uni, [](const Result& r) { return r.eps_mean; }, +1, true);
  trend("particle temperature standard deviation falls with u0", uni, [](const Result& r) { return r.sigma_T; }, -1, true);
  trend("particle temperature standard deviation falls with H0/W", uni, [](const Result& r) { return r.sigma_T; }, -1, false,
        "T_p_std_K");
  trend("mean particle temperature falls with u0", uni, [](const Result& r) { return r.T_mean; }, -1, true);
  trend("mean particle temperature rises with H0/W", uni, [](const Result& r) { return r.T_mean; }, +1, false, "T_p_mean_K");
  {
    Json t = Json::object();
    t["paper"] = "dimensionless temperature exceeds 1 at H0/W = 2";
    std::string m;
    for (const auto& r : uni)
      if (std::fabs(r.c.H0_over_W - 2.0) < 1e-9) m += (m.empty() ? "" : "; ") + ("u0 = " + fmt("%g", r.c.u0) + ": fraction above 1 = " + fmt("%.3g", r.above1));
    t["hotbed"] = m.empty() ? "H0/W = 2 not run" : m;
    t["verdict"] = m.empty() ? "not measured" : "see numbers";
    trends.push_back(t);
  }
  out["trends"] = trends;

  // Table 5: measured against the ideal-mixing calculator and the paper.
  Json t5j = Json::array();
  const auto t5 = equilibrium::table5_compute(equilibrium::table5_default_setup());
  const auto& t5p = equilibrium::table5_paper();
  for (const auto& r : results) {
    if (!r.ok) continue;
    for (size_t k = 0; k < t5.size(); ++k) {
      const auto& row = t5[k].row;
      if (std::fabs(row.H0_over_W - r.c.H0_over_W) > 1e-9 || std::fabs(row.u0 - r.c.u0) > 1e-9) continue;
      Json j = Json::object();
      j["case"] = r.c.name;
      j["window_s"] = std::vector<double>{r.avg_from, r.avg_to};
      const equilibrium::Table5Row* pr = nullptr;
      for (const auto& p : t5p)
        if (std::fabs(p.H0_over_W - row.H0_over_W) < 1e-9 && std::fabs(p.u0 - row.u0) < 1e-9) pr = &p;
      if (r.c.active) {
        j["T_g"] = std::vector<double>{pr ? pr->T_g : NAN, row.T_g, r.Tg_bed};
        j["T_p1_inactive"] = std::vector<double>{pr ? pr->T_p1 : NAN, row.T_p1, r.Tp_inactive};
        j["T_p2_active"] = std::vector<double>{pr ? pr->T_p2 : NAN, row.T_p2, r.Tp_active};
      } else {
        j["T_g"] = std::vector<double>{pr ? pr->T_g_uniform : NAN, row.T_g_uniform, r.Tg_bed};
        j["T_p"] = std::vector<double>{pr ? pr->T_p_uniform : NAN, row.T_p_uniform, r.Tp_all};
      }
      j["columns"] = "paper Table 5, ideal-mixing calculator, hotbed window mean";
      t5j.push_back(j);
    }
  }
  out["table5"] = t5j;

  // The page.
  std::ostringstream md;
  md << "# The paper's fluidized-bed study, run by hotbed\n\n";
  md << "Generated by `hotbed paper` (lib/paper/paper_study.cpp) from the runs in `" << opt.output_dir
     << "`; docs/paper_study.md describes the study, its choices and what the numbers mean. Paper: Mu, Buist, Kuipers, Deen, "
        "\"Hydrodynamic and Heat Transfer Study of a Fluidized Bed by Discrete Particle Simulations\", Processes 2020, 8, 463.\n\n";
  if (shortened_study || any_short)
    md << "**Shortened study:** " << (shortened_study ? "every run ends at " + fmt("%g", opt.end_time) + " s" : std::string("the runs end at the times listed"))
       << " instead of the paper's 10 s (20 s for the active/inactive cases); averaging windows that do not fit are scaled by "
          "end / time.end (listed per case). The bed's thermal time constant (heat capacity over rho_g c_pg u0 A) is given per "
          "case: a run much shorter than it shows the start-up, not the steady state.\n\n";
  md << "## Cases\n\n| case | H0/W | u0 [m/s] | heating | particles | simulated [s] | wall [s] | averaging window [s] | PDF window [s] | "
        "bed voidage (std of series) | T_p mean [K] | sigma_T [K] | mean theta | energy residual | thermal time constant [s] |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    if (!r.ok) {
      md << "| " << r.c.name << " | " << ar_label(r.c.H0_over_W) << " | " << fmt("%g", r.c.u0) << " | "
         << (r.c.active ? "active/inactive" : "uniform") << " | " << r.c.particles << " | not available: " << r.problem
         << " | | | | | | | | | |\n";
      continue;
    }
    md << "| " << r.c.name << " | " << ar_label(r.c.H0_over_W) << " | " << fmt("%g", r.c.u0) << " | "
       << (r.c.active ? "active/inactive" : "uniform") << " | " << r.c.particles << " | " << fmt("%.3g", r.end) << " | "
       << fmt("%.0f", r.wall) << " | " << fmt("%g", r.avg_from) << "-" << fmt("%g", r.avg_to)
       << (r.avg_scale < 1 ? " (scaled)" : "") << " | " << fmt("%g", r.pdf_from) << "-" << fmt("%g", r.pdf_to)
       << (r.pdf_scale < 1 ? " (scaled)" : "") << " | " << fmt("%.4f", r.eps_mean) << " (" << fmt("%.4f", r.eps_std) << ") | "
       << fmt("%.2f", r.T_mean) << " | " << fmt("%.3f", r.sigma_T) << " | " << fmt("%.3f", r.theta_mean) << " | "
       << fmt("%.1e", r.energy_residual) << " | " << fmt("%.1f", r.tau_thermal) << " |\n";
  }
  md << "\n## The paper's trends beside hotbed's\n\n| the paper says | hotbed measured | verdict |\n|---|---|---|\n";
  for (const auto& t : trends.items())
    md << "| " << t.find("paper")->str() << " | " << t.find("hotbed")->str() << " | " << t.find("verdict")->str() << " |\n";
  md << "\n## Table 5: equilibrium temperatures\n\nEach cell: paper Table 5 / ideal-mixing calculator (`hotbed equilibrium --table5`) / "
        "hotbed's window mean (gas: cells between half the bed height and the bed surface). The calculator assumes a steady, "
        "ideally mixed bed; a run shorter than the thermal time constant has not reached it.\n\n";
  md << "| case | window [s] | T_g [K] | T_p (uniform) or T_p1 inactive [K] | T_p2 active [K] |\n|---|---|---|---|---|\n";
  for (const auto& j : t5j.items()) {
    auto cell = [&](const char* k) {
      const Json* v = j.find(k);
      if (!v) return std::string("-");
      const auto& it = v->items();
      return fmt("%.2f", it[0].number()) + " / " + fmt("%.2f", it[1].number()) + " / " + fmt("%.2f", it[2].number());
    };
    const auto& w = j.find("window_s")->items();
    md << "| " << j.find("case")->str() << " | " << fmt("%g", w[0].number()) << "-" << fmt("%g", w[1].number()) << " | "
       << cell("T_g") << " | " << (j.find("T_p") ? cell("T_p") : cell("T_p1_inactive")) << " | "
       << (j.find("T_p2_active") ? cell("T_p2_active") : std::string("-")) << " |\n";
  }
  md << "\n## Figures\n\n";
  for (const auto& [file, caption] : figs.made) md << "**" << caption << "**\n\n![" << caption << "](figures/" << file << ")\n\n";
  if (!figs.skipped.empty()) {
    md << "Not drawn (gnuplot not available):";
    for (const auto& f : figs.skipped) md << " " << f;
    md << "\n";
  }
  write_file_atomic(report + "/paper.md", md.str());
  out["results_page"] = report + "/paper.md";
  Json fj = Json::array();
  for (const auto& [file, caption] : figs.made) fj.push_back(report + "/figures/" + file);
  out["figures"] = fj;
  out["trends_summary"] = trends;
  out["pass"] = all_ok;
  write_file_atomic(report + "/paper.json", out.dump(2) + "\n");
  tx << "results page: " << report << "/paper.md (" << figs.made.size() << " figures)\n";
  if (!figs.skipped.empty()) tx << "warning: gnuplot not available; figures not drawn\n";
  tx << (all_ok ? "all checks passed\n" : "SOME CHECKS FAILED\n");
  text = tx.str();
  if (failed) *failed = !all_ok;
  return out;
}

}  // namespace hotbed::paper
