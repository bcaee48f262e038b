// hotbed tutorial t17 — gas / DEM sub-stepping: how many DEM steps per gas step, and what a larger
// gas step costs in accuracy, saves in CPU time, and where it is refused.
//
// What it shows
//   The DEM step is set by the contacts: a contact force crosses a particle as a Rayleigh wave, and
//   the DEM refuses dt_dem > 0.2 t_R (for the paper's soft particles t_R = 1.02e-4 s, so the paper
//   takes 1e-5 s). The gas has no such limit; it needs only to carry the gas less than a cell per
//   step (CFL). hotbed therefore advances n = dt_gas / dt_dem DEM steps per gas step (a whole
//   number, checked before the run), with the coupling forces of the gas step held over all n
//   (docs/coupling.md: the drag impulse J of the step, integrated exactly for the particle, is
//   applied as the constant force J / dt_gas). The paper's n is 20. This tutorial varies n by
//   growing dt_gas at the paper's dt_dem, in two small cases:
//    1. one sphere settling in a still liquid (no contacts): its terminal velocity against the drag
//       law's own prediction (a closed form: the slip at which the law's drag carries the buoyant
//       weight), and its start from rest against the equation of motion m dv/dt = weight - drag,
//       integrated here independently (RK4). The exact relaxation keeps every n stable; what the
//       gas step loses is the start, once it is no longer small against the particle's response
//       time tau_p = m / c;
//    2. a small bubbling bed of the paper's particles (2,326, contacts on): the pressure drop
//       against the weight of the bed (an independent value: the particle count and the box), the
//       CPU time of the run and the wall time of the gas, the DEM and the coupling stages, and the
//       limits as `hotbed run --explain` prints them (sim::stability_limits): the largest n its
//       estimate of the gas CFL in the bed allows, the runs the gas solver's own every-step check
//       stops or refuses, what time.allow_unstable_dt = true then does, and the DEM step the
//       Rayleigh limit refuses.
//   Builds on: t04 (the gas step), t06 (the DEM step), t16 (drag in a bed). Next: t08 (the coupling).
//
// Sample runs
//   t17_substepping                                     both parts (about 20 s of CPU)
//   t17_substepping --check                             what CTest runs: the same, exit 1 on a failed check
//   t17_substepping --set boundary.z_min.velocity=0.7   more gas through the bed: the CFL refuses a smaller n
//   t17_substepping --bed-substeps 10,20,40             fewer bed runs
//   t17_substepping --settling-substeps 1,10,100,1000   the settling sphere at other n
//
// Equations
//   sub-steps              n = dt_gas / dt_dem, a whole number
//   Rayleigh time          t_R = pi R sqrt(rho_p / G) / (0.1631 nu + 0.8766),  G = Y / (2 (1 + nu));  dt_dem <= 0.2 t_R
//   gas CFL in the bed     dt_gas <= h eps / U   (gas at U / eps through cells of h)
//   drag over a gas step   J = G (u - v) + K,  G = m (1 - e^-a),  a = c dt_gas / m  (exact for held u, c)
//   settling               m dv/dt = (m - rho_f V) g - c(v) v,  c = 3 pi mu d eps F(eps, rho_f d eps v / mu)
//   response time          tau_p = m / c
//   a fluidized bed        (dp - gas column) / (N m g / (W D)) -> 1
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "closures/drag.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "lib/sim/check.h"
#include "lib/sim/diagnostics.h"
#include "lib/sim/simulation.h"
#include "lib/sim/stability.h"
#include "tutorials/common/scene_cli.h"
#include "verification/coupling/coupled_run.h"

using namespace hotbed;

namespace {

// The CPU time of this process [s]: the cost measure of a machine shared with other jobs (the
// wall time depends on them). One thread: export HOTBED_THREADS=1 to compare like with like. A
// run's cost is the CPU time of building its Simulation and of its steps: the tutorial's own
// diagnostics between the steps (pressure drop, bed voidage, the reference solution) are left out.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string margin3(double x) {  // a margin as the table prints it
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", x);
  return b;
}

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// time.end must be a whole number of outer steps (the scene check refuses it otherwise): a run at
// another gas step ends at the first whole step at or after the scene's end.
std::string whole_end(double end, double dt_gas) {
  return "time.end=" + num(std::ceil(end / dt_gas - 1e-9) * dt_gas);
}

// A scene, its pipeline and its Simulation, kept together (the Simulation refers to the other two),
// as in t09. check_scene refuses, before anything runs, what it can see is wrong: time steps that
// are not a whole number of DEM steps, a DEM step above its Rayleigh limit, a gas step above the
// gas solver's limit on the initial field. The limits that depend on the flow the bed will have
// (the CFL in the bed) are enforced by the gas solver at every step.
struct Run {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<sim::Pipeline> pipeline;
  std::unique_ptr<sim::Simulation> sim;
};

Run set_up(const std::string& file, const std::vector<std::string>& sets) {
  Run r;
  r.scene = std::make_unique<Scene>(Scene::from_file(file, sets));
  r.pipeline = std::make_unique<sim::Pipeline>(sim::check_scene(*r.scene));
  r.sim = std::make_unique<sim::Simulation>(*r.scene, *r.pipeline, nullptr);
  return r;
}

// The tightest enforced limit on the gas step, as --explain lists it (name and margin = limit / step).
sim::StabilityLimit tightest_gas_limit(const Run& r) {
  sim::StabilityLimit best;
  best.margin = INFINITY;
  for (const auto& l : sim::stability_limits(*r.scene, *r.pipeline))
    if (l.enforced && l.step_key == "time.dt_gas" && l.margin < best.margin) best = l;
  return best;
}

// ---- Part 1: one settling sphere ---------------------------------------------------------------------
// The independent reference of the start: the equation of motion of the sphere in still fluid, with
// the law's drag at its porosity, integrated by RK4 with a step 1e-3 of the response time (its own
// error is far below anything compared here). The law is the registry's, evaluated directly.
struct Settling {
  long n = 0;
  double dt_gas = 0.0, tau_p = 0.0;
  double v_terminal = 0.0, v_law = 0.0, e_terminal = 0.0;  ///< m/s, m/s, relative
  double e_start = 0.0;                                    ///< max |v - v_ode| / v_law over the start
  double cpu = 0.0;                                        ///< s
  std::vector<double> t, v, v_ref;                         ///< the start, at every gas step: hotbed, the equation of motion
};

Settling settle(const std::string& file, const std::vector<std::string>& sets, long n, double t_start) {
  Settling out;
  out.n = n;
  const Scene probe = Scene::from_file(file, sets);
  const double dt_dem = probe.real("time.dt_dem");
  out.dt_gas = n * dt_dem;
  double c0 = cpu_seconds();
  Run r = set_up(file, with(sets, {"time.dt_gas=" + num(out.dt_gas), whole_end(probe.real("time.end"), out.dt_gas)}));
  out.cpu = cpu_seconds() - c0;
  const Scene& s = *r.scene;
  const double d = s.real("particles.diameter"), rho_p = s.real("particles.density"), rho_f = s.real("gas.density"),
               mu = s.real("gas.viscosity"), g = std::fabs(s.reals("physics.gravity")[2]);
  const double V = std::numbers::pi * d * d * d / 6.0, m = rho_p * V, weight = (rho_p - rho_f) * V * g;
  const auto& st = r.sim->state();
  const auto& ps = st.particles->dem->particles();
  const double end = s.real("time.end");
  // Run: record the start, then average the velocity and the porosity at the particle over the rest
  // (several cells' worth of fall: the particle's own wake depends on where in its cell it is).
  double sv = 0.0, se = 0.0, eps0 = NAN;
  long count = 0;
  while (r.sim->time() < end - 0.5 * r.sim->dt()) {
    c0 = cpu_seconds();
    r.sim->step();
    out.cpu += cpu_seconds() - c0;
    if (std::isnan(eps0)) eps0 = st.x.eps[0];
    if (r.sim->time() <= t_start + 1e-12) {
      out.t.push_back(r.sim->time());
      out.v.push_back(-ps.velocity[0].z);
    } else {
      sv += -ps.velocity[0].z, se += st.x.eps[0], ++count;
    }
  }
  out.v_terminal = sv / count;
  out.v_law = hotbed::verification::coupling_cases::terminal_slip(s.string("closures.drag"), weight, d, mu, rho_f, se / count);
  out.e_terminal = out.v_terminal / out.v_law - 1.0;
  // The reference start: dv/dt = (weight - c(v) v) / m from v = 0, at the porosity of the first step.
  const auto law = Registry<closures::DragClosure>::instance().create(s.string("closures.drag"));
  auto c_of = [&](double v) { return 3.0 * std::numbers::pi * mu * d * eps0 * law->F(eps0, rho_f * d * eps0 * v / mu); };
  auto rhs = [&](double v) { return (weight - c_of(v) * v) / m; };
  out.tau_p = m / c_of(out.v_law);
  const double h = 1e-3 * out.tau_p;
  double t = 0.0, v = 0.0;
  for (std::size_t k = 0; k < out.t.size(); ++k) {
    while (t < out.t[k] - 1e-15) {
      const double step = std::min(h, out.t[k] - t);
      const double k1 = rhs(v), k2 = rhs(v + 0.5 * step * k1), k3 = rhs(v + 0.5 * step * k2), k4 = rhs(v + step * k3);
      v += step * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
      t += step;
    }
    out.v_ref.push_back(v);
    out.e_start = std::max(out.e_start, std::fabs(out.v[k] - v) / out.v_law);
  }
  return out;
}

// ---- Part 2: a small bubbling bed ----------------------------------------------------------------
// One run per n: the pressure drop less the gas column's weight, against the bed weight per
// cross-section, averaged over the scene's statistics window; the CPU time of the run, and the
// wall time the Simulation spent in the gas flow and in the DEM sub-steps (Simulation::stage_seconds).
// A run the scene check or the gas solver refuses is recorded with the message: that is a result.
struct BedRun {
  long n = 0;
  double dt_gas = 0.0;
  bool allow_unstable = false;
  std::string refused;          ///< the refusal's message; empty: it ran
  bool before_run = false;      ///< refused by the scene check or the Simulation's build, before any step
  std::string limit_name;       ///< the tightest enforced gas-step limit and its margin (--explain)
  double margin = NAN;
  double ratio = NAN, voidage = NAN, cpu = NAN, simulated = 0.0;
  double gas_s = 0.0, dem_s = 0.0, coupling_s = 0.0;  ///< wall [s]: gas flow, DEM sub-steps, every other stage
};

BedRun bed_run(const std::string& file, const std::vector<std::string>& sets, long n, double dt_dem, bool allow_unstable) {
  BedRun out;
  out.n = n;
  out.dt_gas = n * dt_dem;
  out.allow_unstable = allow_unstable;
  std::vector<std::string> mine{"time.dt_gas=" + num(out.dt_gas),
                                whole_end(Scene::from_file(file, sets).real("time.end"), out.dt_gas)};
  if (allow_unstable) mine.push_back("time.allow_unstable_dt=true");
  double c0 = cpu_seconds();
  out.cpu = 0.0;
  try {
    Run r = set_up(file, with(sets, mine));
    out.cpu += cpu_seconds() - c0;
    const sim::StabilityLimit lim = tightest_gas_limit(r);
    out.limit_name = lim.name;
    out.margin = lim.margin;
    const auto& st = r.sim->state();
    const auto& g = st.gas->grid;
    double mass = 0.0;
    for (double mp : st.particles->dem->particles().mass) mass += mp;
    const double w_bed = mass * std::fabs(st.gas->gravity[2]) / (g.nx() * g.dx() * g.ny() * g.dy());
    const auto window = r.scene->reals("statistics.average_window");
    const double end = r.scene->real("time.end");
    double sum = 0.0, eps = 0.0;
    long count = 0;
    try {
      while (r.sim->time() < end - 0.5 * r.sim->dt()) {
        c0 = cpu_seconds();
        r.sim->step();
        out.cpu += cpu_seconds() - c0;
        out.simulated = r.sim->time();
        if (r.sim->time() < window[0] - 1e-12 || r.sim->time() > window[1] + 1e-12) continue;
        sum += (sim::pressure_drop(st) - sim::gas_column_weight(st)) / w_bed;
        eps += sim::bed_voidage(st);
        ++count;
      }
    } catch (const Error& e) {  // refused or stopped at a step: keep how far it got
      out.cpu += cpu_seconds() - c0;
      out.refused = e.what();
    }
    // The wall time per stage: the gas flow, the DEM sub-steps, and the rest, once per gas step
    // (mapping the particles onto the grid, the drag sources, the coupling forces).
    for (const auto& [effect, stages] : r.sim->stage_seconds())
      for (int k = 0; k < sim::kStageCount; ++k) {
        if (effect == "gas_flow" && k == static_cast<int>(sim::Stage::gas_flow)) out.gas_s += stages[k];
        else if (k == static_cast<int>(sim::Stage::dem_substeps)) out.dem_s += stages[k];
        else out.coupling_s += stages[k];
      }
    if (out.refused.empty()) out.ratio = sum / count, out.voidage = eps / count;
  } catch (const InputError& e) {  // refused before the first step
    out.cpu += cpu_seconds() - c0;
    out.refused = e.what();
    out.before_run = true;
  }
  return out;
}

// The first line of a message, at most `width` characters: for the tables.
std::string headline(const std::string& s, std::size_t width) {
  std::string h = s.substr(0, s.find('\n'));
  return h.size() > width ? h.substr(0, width - 3) + "..." : h;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options ------------------------------------------------------------------------------
    // The shared command line (tutorials/common/scene_cli.h) is the bed's: its scene file, --set,
    // --output, --check. The settling sphere has its own scene file and --settling-set.
    CLI::App app{"t17: gas / DEM sub-stepping: error, CPU time and stability limits against DEM steps per gas step"};
    tutorials::SceneCli cli;
    std::string settling_file = T17_SETTLING_FILE;
    std::vector<std::string> settling_sets;
    std::vector<long> settling_n{4, 20, 100, 400, 1000};
    std::vector<long> bed_n{5, 10, 20, 40, 80, 120, 160, 240};
    tutorials::add_scene_options(app, cli, T17_SCENE_FILE,
                                 "exit 1 unless every n gives the settling sphere's terminal velocity within 1 % of the "
                                 "law's, its start within 0.5 % of the equation of motion for dt_gas <= tau_p / 10, the bed "
                                 "carried within 10 % up to twice the scene's n, every run that stops stopped by the gas "
                                 "limit, and the first n past --explain's estimate and a DEM step of 2.5 dt_dem refused");
    app.add_option("--settling-scene", settling_file, "scene of the settling sphere (default: " + settling_file + ")");
    app.add_option("--settling-set", settling_sets, "override a key of the settling scene, key=value (repeatable)")
        ->allow_extra_args(false);
    app.add_option("--settling-substeps", settling_n, "DEM steps per gas step of the settling runs")->delimiter(',');
    app.add_option("--bed-substeps", bed_n, "DEM steps per gas step of the bed runs (the program adds the first refused)")
        ->delimiter(',');
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t17", {});
    std::string output = cli.output;
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    if (output.empty()) output = scene.string("output.directory");
    make_directories(output);
    WallTimer wall;
    const double cpu0 = cpu_seconds();

    // ---- 1. The settling sphere ---------------------------------------------------------------
    // The start is compared over the first 0.03 s (about six response times); the terminal
    // velocity is the mean over the rest of the run.
    std::printf("\n1. one sphere settling (%s)\n"
                "     n    dt_gas [s]  dt_gas/tau_p   v_t [m/s]   the law [m/s]  v_t error   start error   CPU [s]\n",
                settling_file.c_str());
    std::vector<Settling> settling;
    for (long n : settling_n) {
      settling.push_back(settle(settling_file, settling_sets, n, 0.03));
      const Settling& r = settling.back();
      std::printf("  %5ld   %.2e     %7.4f     %.6f    %.6f       %+.2e   %.2e      %.2f\n", r.n, r.dt_gas, r.dt_gas / r.tau_p,
                  r.v_terminal, r.v_law, r.e_terminal, r.e_start, r.cpu);
    }

    // ---- 2. The small bed ---------------------------------------------------------------------
    // First the DEM step: the scene's against 0.2 t_R (enforced), and one of 2.5 x the scene's,
    // which the scene check refuses before anything runs.
    const double dt_dem = scene.real("time.dt_dem");
    {
      const sim::Pipeline p = sim::check_scene(scene);
      for (const auto& l : sim::stability_limits(scene, p))
        std::printf("%s  %-28s step %.3e s  limit %.3e s  margin %6.2f  %s\n", l.name == "dem_rayleigh" ? "\n2. the small bed\n" : "",
                    l.name.c_str(), l.step, l.limit, l.margin, l.enforced ? "enforced" : "advisory");
    }
    std::string dem_refusal;
    try {
      set_up(cli.scene_file, with(cli.sets, {"time.dt_dem=" + num(2.5 * dt_dem), "time.dt_gas=" + num(8 * 2.5 * dt_dem)}));
    } catch (const StabilityError& e) {
      dem_refusal = e.what();
    }
    std::printf("a DEM step of %.2e s: %s\n", 2.5 * dt_dem, dem_refusal.empty() ? "NOT refused" : headline(dem_refusal, 150).c_str());

    // Then the gas step. --explain estimates the largest gas step from the inlet velocity and the
    // lattice's voidage (gas_cfl_bed: dt_gas <= h eps / U); the gas solver itself checks, at every
    // step, the actual flow against its convective and viscous limits combined, so a bubble that
    // speeds the gas up can stop a run that started well. The program adds the first n past the
    // estimate (refused) and twice that with time.allow_unstable_dt = true: what the check prevents.
    std::printf("\n     n   dt_gas [s]   tightest gas limit  margin  (dp-col)/weight  bed voidage  CPU [s]  wall [s]: gas   DEM  "
                "coupling\n");
    std::vector<BedRun> bed;
    auto print = [](const BedRun& b) {
      if (b.refused.empty())
        std::printf("  %4ld   %.2e     %-18s  %6.3f   %.4f           %.4f       %6.2f          %5.2f  %5.2f  %5.2f%s\n", b.n,
                    b.dt_gas, b.limit_name.c_str(), b.margin, b.ratio, b.voidage, b.cpu, b.gas_s, b.dem_s, b.coupling_s,
                    b.allow_unstable ? "  (allow_unstable_dt)" : "");
      else
        std::printf("  %4ld   %.2e     %-18s  %6s   %s%s:\n         %s\n", b.n, b.dt_gas,
                    b.before_run ? "-" : b.limit_name.c_str(), b.before_run ? "-" : margin3(b.margin).c_str(),
                    b.before_run ? "refused before the run"
                    : b.simulated > 0 ? ("stopped at t = " + std::to_string(b.simulated).substr(0, 6) + " s").c_str()
                                      : "refused at the first step",
                    b.allow_unstable ? " (allow_unstable_dt)" : "", headline(b.refused, 160).c_str());
    };
    for (long n : bed_n) {
      bed.push_back(bed_run(cli.scene_file, cli.sets, n, dt_dem, false));
      print(bed.back());
    }
    // The first n past the estimate: from the margin of the scene's own gas step, n_max = floor(n margin).
    const long n_scene = std::lround(scene.real("time.dt_gas") / dt_dem);
    double margin_scene = INFINITY;
    for (const auto& b : bed)
      if (b.n == n_scene) margin_scene = b.margin;
    if (!std::isfinite(margin_scene)) margin_scene = bed_run(cli.scene_file, cli.sets, n_scene, dt_dem, false).margin;
    const long n_limit = static_cast<long>(std::floor(n_scene * margin_scene * (1.0 + 1e-12)));
    const long n_over = n_limit + 1;
    long n_ran = 0;
    for (const auto& b : bed)
      if (b.refused.empty()) n_ran = std::max(n_ran, b.n);
    std::printf("  --explain's estimate allows n <= %ld (dt_gas <= %.3e s); the largest n that ran to the end: %ld; past the "
                "estimate:\n",
                n_limit, n_limit * dt_dem, n_ran);
    bed.push_back(bed_run(cli.scene_file, cli.sets, n_over, dt_dem, false));
    print(bed.back());
    const BedRun over = bed.back();
    bed.push_back(bed_run(cli.scene_file, cli.sets, 2 * n_over, dt_dem, true));
    print(bed.back());
    const BedRun unstable = bed.back();

    // ---- Output ---------------------------------------------------------------------------------
    std::string csv = "# t17: sub-stepping; n = dt_gas / dt_dem\ncase,n,dt_gas_s,error,second_error,cpu_s,refused\n";
    char line[300];
    for (const auto& r : settling) {
      std::snprintf(line, sizeof line, "settling,%ld,%.6e,%.6e,%.6e,%.3f,\n", r.n, r.dt_gas, std::fabs(r.e_terminal), r.e_start, r.cpu);
      csv += line;
    }
    for (const auto& b : bed) {
      std::snprintf(line, sizeof line, "bed%s,%ld,%.6e,%.6e,%.6e,%.3f,%s\n", b.allow_unstable ? "_allow_unstable" : "", b.n,
                    b.dt_gas, std::fabs(b.ratio - 1.0), b.voidage, b.cpu, b.refused.empty() ? "" : "yes");
      csv += line;
    }
    write_file_atomic(output + "/substepping.csv", csv);
    // Left: the errors against n; right: the CPU time against n, the limit marked.
    Figure e, c;
    e.title = "error against DEM steps per gas step";
    c.title = "CPU time against DEM steps per gas step";
    e.xlabel = c.xlabel = "n = dt_gas / dt_dem";
    e.ylabel = "relative error [-]";
    c.ylabel = "CPU time of the run [s]";
    e.logx = e.logy = c.logx = c.logy = true;
    e.key_position = "bottom right";
    c.key_position = "top right";
    Series s_start{"settling: start vs equation of motion", {}, {}, "linespoints"}, s_term{"settling: |v_t / law - 1|", {}, {}, "linespoints"},
        s_cpu{"settling sphere (1 particle, 1,024 cells)", {}, {}, "linespoints"};
    for (const auto& r : settling) {
      s_start.x.push_back(r.n), s_start.y.push_back(r.e_start);
      s_term.x.push_back(r.n), s_term.y.push_back(std::max(std::fabs(r.e_terminal), 1e-6));
      s_cpu.x.push_back(r.n), s_cpu.y.push_back(r.cpu);
    }
    Series b_err{"bed: |(dp - gas column) / weight - 1|", {}, {}, "linespoints"},
        b_cpu{"bed (2,326 particles, 768 cells)", {}, {}, "linespoints"},
        b_stop{"bed: stopped or refused by the gas limit", {}, {}, "points", 0, 7};
    for (const auto& b : bed)
      if (b.refused.empty() && !b.allow_unstable) {
        b_err.x.push_back(b.n), b_err.y.push_back(std::fabs(b.ratio - 1.0));
        b_cpu.x.push_back(b.n), b_cpu.y.push_back(b.cpu);
      } else if (!b.allow_unstable) {
        b_stop.x.push_back(b.n), b_stop.y.push_back(0.3);
      }
    const double nmin = std::min(settling_n.front(), bed_n.front()), nmax = std::max(settling_n.back(), unstable.n);
    e.series = {s_start, s_term, b_err, b_stop};
    c.series = {s_cpu, b_cpu};
    for (Figure* f : {&e, &c}) {
      const double lo = f == &e ? 1e-5 : 0.005, hi = f == &e ? 1.0 : 100.0;
      char lbl[100];
      std::snprintf(lbl, sizeof lbl, "bed: --explain's gas_cfl_bed, n = %ld", n_limit);
      f->series.push_back({lbl, {static_cast<double>(n_limit), static_cast<double>(n_limit)}, {lo, hi}, "lines", 2, 7});
      f->series.push_back({"the paper: n = 20", {20.0, 20.0}, {lo, hi}, "lines", 3, 8});
      f->xrange = {0.7 * nmin, 1.5 * nmax};
      f->yrange = {lo, hi};
    }
    render_png_multiplot({e, c}, 1, 2, output + "/substepping.png", 1300, 560);
    // The settling sphere's start at the smallest and the largest n, against the equation of motion.
    Figure st;
    st.title = "settling sphere: the start from rest";
    st.xlabel = "time [s]";
    st.ylabel = "downward velocity [m/s]";
    st.key_position = "bottom right";
    for (const auto& r : settling) {
      char lbl[80];
      std::snprintf(lbl, sizeof lbl, "hotbed, n = %ld (dt_gas = %.0e s = %.2g tau_p)", r.n, r.dt_gas, r.dt_gas / r.tau_p);
      Series sr{lbl, {0.0}, {0.0}, r.t.size() > 200 ? "lines" : "linespoints"};  // from rest at t = 0
      sr.x.insert(sr.x.end(), r.t.begin(), r.t.end());
      sr.y.insert(sr.y.end(), r.v.begin(), r.v.end());
      st.series.push_back(sr);
    }
    if (!settling.empty()) {  // the reference at the finest run's steps
      Series ref{"equation of motion m dv/dt = weight - c(v) v (RK4)", {0.0}, {0.0}, "lines", 2, 8};
      ref.x.insert(ref.x.end(), settling.front().t.begin(), settling.front().t.end());
      ref.y.insert(ref.y.end(), settling.front().v_ref.begin(), settling.front().v_ref.end());
      st.series.push_back(ref);
    }
    render_png(st, output + "/settling_start.png");

    // ---- Check ----------------------------------------------------------------------------------
    // 1. Terminal velocity at every n within 1 % of the law's (t08's tolerance at 16 d): the exact
    //    relaxation makes it a fixed point of the step, whatever dt_gas.
    // 2. The start within 0.5 % of the equation of motion for every run with dt_gas <= tau_p / 10
    //    (what is left at small steps is the point-particle model's 0.1 %, as in the terminal velocity).
    // 3. Every bed run up to twice the paper's n runs to the end and carries the bed within 10 % (a
    //    0.1 s window of a small bubbling bed: its pressure drop swings by several % as bubbles
    //    pass); every bed run that does not run to the end was stopped by the gas step's limit.
    // 4. The first n past --explain's estimate is refused naming the gas limit; a DEM step of
    //    2.5 x 1e-5 s is refused naming the Rayleigh time.
    bool c1 = true, c2 = true, c3 = true;
    for (const auto& r : settling) {
      c1 = c1 && std::fabs(r.e_terminal) <= 0.01;
      if (r.dt_gas <= 0.1 * r.tau_p) c2 = c2 && r.e_start <= 0.005;
    }
    const std::string gas_limit = "exceeds the gas";  // the gas solver's refusal (lib/gas/gas_solver.cpp)
    for (const auto& b : bed) {
      if (b.allow_unstable) continue;
      if (b.n <= 2 * n_scene) c3 = c3 && b.refused.empty() && std::fabs(b.ratio - 1.0) <= 0.10;
      if (!b.refused.empty()) c3 = c3 && b.refused.find(gas_limit) != std::string::npos;
    }
    const bool c4 = over.refused.find(gas_limit) != std::string::npos && dem_refusal.find("Rayleigh") != std::string::npos;
    std::printf("\n%.1f s wall, %.1f s CPU; files in %s/ (substepping.png, settling_start.png, substepping.csv)\n", wall.seconds(),
                cpu_seconds() - cpu0, output.c_str());
    std::printf("check: settling v_t within 1 %% at every n %s; start within 0.5 %% for dt_gas <= tau_p/10 %s; bed carried within "
                "10 %% for n <= %ld, the rest stopped by the gas limit %s; n = %ld refused and dt_dem %.1e refused, limits "
                "named %s\n",
                c1 ? "ok" : "FAIL", c2 ? "ok" : "FAIL", 2 * n_scene, c3 ? "ok" : "FAIL", n_over, 2.5 * dt_dem, c4 ? "ok" : "FAIL");
    return cli.check && !(c1 && c2 && c3 && c4) ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t17_substepping: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t17_substepping: internal error: " << e.what() << "\n";
    return 3;
  }
}
