// hotbed tutorial t06 — DEM collisions: does a contact law give back the restitution it was
// given, and what does the time step cost?
//
// What it shows
//   hotbed's DEM engine (lib/dem/system.h) on the smallest system there is: two of the paper's
//   particles (d = 0.995 mm, rho = 667 kg/m^3, E = 5e5 Pa, nu = 0.45) colliding head-on, or one
//   of them hitting a plane wall, without gravity. The program builds the DemParameters from the
//   scene (dem::dem_parameters_from_scene), puts two particles in a ParticleSet, builds a
//   DemSystem (dem::build_dem_system, which refuses a step above 0.2 of the Rayleigh time), steps
//   it through one contact and measures the restitution -v_n,after / v_n,before. For a sweep of
//   input restitutions e and both contact laws it does so (a) at the scene's DEM step (the paper's
//   1e-5 s) and (b) at 1000 steps per contact, and then follows the error as dt shrinks.
//   Builds on: t00 (scene files, --set). Next: t07 (a poured bed of thousands of such contacts).
//
// Sample runs
//   t06_dem                                         the sweep and the dt study, tables and figures in t06-out/
//   t06_dem --check                                 what CTest runs (the same, a second or two)
//   t06_dem --set t06.impact=wall                   one particle onto a wall (twice the effective mass and radius)
//   t06_dem --set t06.impact_speed=0.1              a slower impact: the Hertz contact lasts longer (t_c ~ v^-1/5)
//   t06_dem --set contact.characteristic_velocity=5 the linear law made stiffer: fewer steps per contact at 1e-5 s
//   t06_dem --set time.dt_dem=2.5e-5                above 0.2 t_Rayleigh: refused, exit 2
//
// Equations (docs/dem.md)
//   beta = ln e / sqrt(ln^2 e + pi^2)
//   Hertz:  F_n = 4/3 Y* sqrt(R* d) d + 2 sqrt(5/6) |beta| sqrt(2 Y* sqrt(R* d) m*) v_approach
//   Linear: F_n = k_n d + 2 |beta| sqrt(m* k_n) v_approach, k_n = 16/15 sqrt(R*) Y* (15 m* V_char^2 / (16 sqrt(R*) Y*))^(1/5)
//   (LIGGGHTS hooke). Pair: m* = m/2, R* = R/2; wall: m* = m, R* = R; Y* = 1 / (2 (1 - nu^2) / E).
//   Both laws give back e exactly for a contact resolved continuously in time (the linear law
//   analytically; the damped Hertz law numerically, verification/dem/hertz_reference.py): the
//   input e is the independent value. Velocity Verlet with the damping evaluated at the half-step
//   velocity (as LIGGGHTS does) makes the error first order in dt / t_contact.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/dem/contact.h"
#include "lib/dem/dem_scene.h"
#include "lib/dem/system.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "tutorials/common/scene_cli.h"

using namespace hotbed;
using dem::ContactModel;

// ---- The tutorial's own scene keys -------------------------------------------------------------
// Declared here as a hotbed component declares its own (HOTBED_SCENE_KEYS): checked before anything
// runs, like every key of the scene.
HOTBED_SCENE_KEYS({
    {.path = "t06.impact", .type = KeyType::string, .help = "particle: two equal spheres head-on; wall: one sphere onto a plane wall (material walls.*)", .default_toml = "\"particle\"", .allowed = {"particle", "wall"}, .section = "t06"},
    {.path = "t06.impact_speed", .type = KeyType::real, .unit = "m/s", .help = "relative normal speed before contact", .default_toml = "1.0", .range = Range::closed(0.01, 10.0), .section = "t06"},
    {.path = "t06.laws", .type = KeyType::string_array, .help = "contact laws to sweep", .default_toml = "[\"hertz_mindlin\", \"linear_spring_dashpot\"]", .allowed = {"hertz_mindlin", "linear_spring_dashpot"}, .section = "t06"},
    {.path = "t06.restitutions", .type = KeyType::real_array, .unit = "-", .help = "input restitution coefficients of the sweep", .default_toml = "[0.1, 0.6, 0.9]", .range = {0.0, 1.0, true, false}, .section = "t06"},
    {.path = "t06.fine_steps_per_contact", .type = KeyType::real, .unit = "-", .help = "t_ref / dt of the resolved run", .default_toml = "1000.0", .range = Range::closed(10.0, 1e5), .section = "t06"},
    {.path = "t06.convergence_restitution", .type = KeyType::real, .unit = "-", .help = "input e of the dt study", .default_toml = "0.1", .range = {0.0, 1.0, true, false}, .section = "t06"},
    {.path = "t06.convergence_steps", .type = KeyType::real_array, .unit = "-", .help = "t_ref / dt of each run of the dt study (increasing)", .default_toml = "[12.5, 25.0, 50.0, 100.0, 200.0, 400.0, 800.0]", .range = Range::closed(5.0, 1e5), .section = "t06"},
})

namespace {

const char* law_title(ContactModel m) { return m == ContactModel::hertz_mindlin ? "Hertz-Mindlin" : "linear spring-dashpot"; }

// ---- Set up ----------------------------------------------------------------------------------------
// The DemParameters of the scene: contact law, V_char, the particle and wall materials, gravity
// (zero here), the time step. The walls of the scene's box are not wanted: a pair collides in free
// space, a wall impact needs only the floor, a plane through the origin facing +z.
struct Impact {
  bool wall = false;
  double speed = 1.0, diameter = 0.0, density = 0.0;
};

dem::DemParameters collision_parameters(const Scene& scene, ContactModel law, double e, const Impact& imp) {
  dem::DemParameters p = dem::dem_parameters_from_scene(scene);
  p.model = law;
  for (dem::Material& m : p.class_materials) m.restitution = e;
  p.wall_material.restitution = e;
  p.walls.clear();
  if (imp.wall) p.walls.push_back(dem::Plane{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, "floor"});
  p.skin = 0.2 * imp.diameter;
  return p;
}

// How long a contact lasts, t_ref: the step is measured in steps per contact. The pair's
// effective mass and radius are m/2 and R/2, the wall's m and R. For Hertz the elastic duration
// 2.868 (m*^2 / (R* Y*^2 v))^(1/5) (the damped contact lasts a little longer); for the linear law
// the damped duration pi / (omega_0 sqrt(1 - zeta^2)), with the stiffness LinearLaw computes from V_char.
double reference_contact_time(const dem::DemParameters& p, const Impact& imp) {
  const double R = 0.5 * imp.diameter, m = imp.density * std::numbers::pi * std::pow(imp.diameter, 3) / 6.0;
  const double m_eff = imp.wall ? m : 0.5 * m, R_eff = imp.wall ? R : 0.5 * R;
  const dem::Material& a = p.class_materials.front();
  const dem::PairMaterial pm = dem::pair_material(a, imp.wall ? p.wall_material : a, a.restitution, 0.0);
  if (p.model == ContactModel::hertz_mindlin) return 2.86823 * std::pow(m_eff * m_eff / (R_eff * pm.Y_eff * pm.Y_eff * imp.speed), 0.2);
  const double k = dem::LinearLaw{p.characteristic_velocity}.stiffness(pm, R_eff, m_eff), zeta = -pm.beta;
  return std::numbers::pi / (std::sqrt(k / m_eff) * std::sqrt(1.0 - zeta * zeta));
}

// Two particles, or one: a ParticleSet holds positions, velocities, diameters and densities. They
// start a gap of 2.5 steps' travel apart, so that the first contact force falls inside a step.
dem::ParticleSet collision_particles(const Impact& imp, double dt) {
  const double R = 0.5 * imp.diameter, gap = 2.5 * imp.speed * dt;
  dem::ParticleSet ps;
  if (imp.wall) {
    ps.add({0.0, 0.0, R + gap}, imp.diameter, imp.density);
    ps.velocity[0] = {0.0, 0.0, -imp.speed};
  } else {
    ps.add({-R - 0.5 * gap, 0.0, 0.0}, imp.diameter, imp.density);
    ps.add({R + 0.5 * gap, 0.0, 0.0}, imp.diameter, imp.density);
    ps.velocity[0] = {0.5 * imp.speed, 0.0, 0.0};
    ps.velocity[1] = {-0.5 * imp.speed, 0.0, 0.0};
  }
  return ps;
}

// ---- Solve: one collision ----------------------------------------------------------------------------
// DemSystem::step() is one velocity-Verlet step of every particle (contacts, then kick-drift-kick).
// The overlap and the normal approach speed are read from the particles; the particle with id 0 is
// the left one (the system may reorder its arrays, the ids stay). The loop ends one step after the
// overlap has gone: no force acts any more, so the velocities are the final ones.
struct Collision {
  double restitution = 0.0, duration = 0.0, peak_overlap = 0.0, dt = 0.0, t_ref = 0.0;
  long steps = 0;
};

Collision collide(dem::DemSystem& sys, const Impact& imp, double t_ref) {
  const double R = 0.5 * imp.diameter, dt = sys.parameters().dt;
  auto overlap = [&]() {
    const dem::ParticleSet& q = sys.particles();
    if (imp.wall) return R - q.position[0].z;
    const double xa = q.position[q.id[0] == 0 ? 0 : 1].x, xb = q.position[q.id[0] == 0 ? 1 : 0].x;
    return 2.0 * R - (xb - xa);
  };
  auto approach_speed = [&]() {  // > 0 before, < 0 after
    const dem::ParticleSet& q = sys.particles();
    if (imp.wall) return -q.velocity[0].z;
    return q.velocity[q.id[0] == 0 ? 0 : 1].x - q.velocity[q.id[0] == 0 ? 1 : 0].x;
  };
  Collision c;
  c.dt = dt;
  c.t_ref = t_ref;
  const double v_before = approach_speed();
  double prev = overlap(), t_start = -1.0, t_end = -1.0;
  const long max_steps = static_cast<long>(20.0 * t_ref / dt) + 100;
  for (long k = 0; k < max_steps && t_end < 0.0; ++k) {
    sys.step();
    const double d = overlap(), t = sys.time();
    if (d > 0.0 && prev <= 0.0 && t_start < 0.0) t_start = t - dt * d / (d - prev);  // ends interpolated
    if (d > 0.0) c.peak_overlap = std::max(c.peak_overlap, d);
    if (d <= 0.0 && prev > 0.0 && t_start >= 0.0) t_end = t - dt * d / (d - prev);
    prev = d;
  }
  if (t_end < 0.0) throw std::runtime_error("t06: the collision did not end within " + std::to_string(max_steps) + " steps");
  sys.step();
  c.restitution = -approach_speed() / v_before;
  c.duration = t_end - t_start;
  c.steps = sys.step_count();
  return c;
}

// One collision at the scene's own step: build_dem_system checks dt against 0.2 of the Rayleigh
// time and refuses (exit 2, naming time.dt_dem) above it. And one at a given number of steps per
// contact, for the studies: there the step is the program's choice, so the DemSystem is built
// directly, allowed to be coarse (the dt study goes down to 12.5 steps per contact on purpose).
Collision at_scene_dt(const Scene& scene, ContactModel law, double e, const Impact& imp) {
  const dem::DemParameters p = collision_parameters(scene, law, e, imp);
  dem::DemSystem sys = dem::build_dem_system(scene, collision_particles(imp, p.dt), p);
  return collide(sys, imp, reference_contact_time(p, imp));
}

Collision at_steps_per_contact(const Scene& scene, ContactModel law, double e, const Impact& imp, double steps) {
  dem::DemParameters p = collision_parameters(scene, law, e, imp);
  const double t_ref = reference_contact_time(p, imp);
  p.dt = t_ref / steps;
  p.allow_unstable_dt = true;
  dem::DemSystem sys(collision_particles(imp, p.dt), p);
  return collide(sys, imp, t_ref);
}

// ---- Output --------------------------------------------------------------------------------------------
// The error itself, not measured against input e (a 0-1 parity plot would hide the 4-12 % losses
// of the damped contacts under the diagonal): e_measured / e_input - 1 in per cent, against e_input;
// and the dt study on log-log axes with a slope-1 line.
struct Sweep {
  ContactModel law;
  std::vector<double> e, scene_dt, fine, steps_scene_dt;
};

void write_outputs(const std::vector<Sweep>& sweeps, const std::vector<double>& N,
                   const std::vector<std::vector<double>>& study_err, const std::vector<ContactModel>& laws, double dt_scene, double fine_steps,
                   const std::string& impact, double speed, const std::string& dir) {
  std::string csv = "# t06: measured restitution; impact " + impact + ", " + std::to_string(speed) +
                    " m/s; e_scene_dt at time.dt_dem, e_fine at t06.fine_steps_per_contact\nlaw,e_in,steps_per_contact_scene_dt,e_scene_dt,e_fine\n";
  char line[200];
  for (const Sweep& s : sweeps)
    for (std::size_t k = 0; k < s.e.size(); ++k) {
      std::snprintf(line, sizeof line, "%s,%.4f,%.3f,%.8f,%.8f\n", dem::contact_model_name(s.law), s.e[k], s.steps_scene_dt[k],
                    s.scene_dt[k], s.fine[k]);
      csv += line;
    }
  write_file_atomic(dir + "/restitution.csv", csv);

  Figure f;
  f.title = "restitution error, " + impact + " impact at " + std::to_string(speed).substr(0, 4) + " m/s";
  f.xlabel = "input restitution e [-]";
  f.ylabel = "e_measured / e_input - 1 [%]";
  f.key_position = "bottom right";
  int colour = 1;
  for (const Sweep& s : sweeps) {
    char dt_label[64];
    std::snprintf(dt_label, sizeof dt_label, ", dt = %.3g s", dt_scene);
    Series a{std::string(law_title(s.law)) + dt_label, s.e, {}, "linespoints", 0, colour};
    char fine_label[64];
    std::snprintf(fine_label, sizeof fine_label, ", %.0f steps per contact", fine_steps);
    Series b{std::string(law_title(s.law)) + fine_label, s.e, {}, "linespoints", 2, colour + 1};
    for (std::size_t k = 0; k < s.e.size(); ++k) {
      a.y.push_back(100.0 * (s.scene_dt[k] / s.e[k] - 1.0));
      b.y.push_back(100.0 * (s.fine[k] / s.e[k] - 1.0));
    }
    f.series.push_back(a);
    f.series.push_back(b);
    colour += 2;
  }
  f.series.push_back({"no error", {0.0, 1.0}, {0.0, 0.0}, "lines", 0, 8});
  render_png(f, dir + "/restitution_error.png");

  Figure c;
  c.title = "restitution error against the time step";
  c.xlabel = "steps per contact, t_ref / dt [-]";
  c.ylabel = "|e_measured / e_input - 1| [-]";
  c.logx = c.logy = true;
  c.key_position = "top right";
  for (std::size_t m = 0; m < laws.size(); ++m) c.series.push_back({law_title(laws[m]), N, study_err[m], "linespoints", 0, 1 + 2 * static_cast<int>(m)});
  if (!study_err.empty())
    c.series.push_back({"slope -1 (first order)", {N.front(), N.back()}, {2.0 * study_err[0].front(), 2.0 * study_err[0].front() * N.front() / N.back()}, "lines", 2, 8});
  render_png(c, dir + "/dt_convergence.png");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options ----------------------------------------------------------------------------------
    CLI::App app{"t06: DEM binary collisions, measured restitution against input, and what the DEM step costs"};
    tutorials::SceneCli cli;
    tutorials::add_scene_options(app, cli, T06_SCENE_FILE,
                                 "exit 1 unless every resolved (fine-step) restitution with e >= 0.1 is within 0.5 % of its "
                                 "input and the dt study is first order (observed order 0.7-1.3)");
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t06", {});

    // ---- Set up: the scene -------------------------------------------------------------------------
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    for (const char* key : {"contact.model", "particles.restitution", "walls.restitution"})
      if (scene.has(key))
        throw scene.error(key, "t06 sets this itself, run by run", "leave it out; choose the laws with t06.laws and e with t06.restitutions");
    const std::string output = cli.output.empty() ? scene.string("output.directory") : cli.output;
    make_directories(output);
    Impact imp;
    imp.wall = scene.string("t06.impact") == "wall";
    imp.speed = scene.real("t06.impact_speed");
    imp.diameter = scene.real("particles.diameter");
    imp.density = scene.real("particles.density");
    std::vector<ContactModel> laws;
    for (const std::string& name : scene.strings("t06.laws")) laws.push_back(dem::contact_model_from_name(name));
    const std::vector<double> es = scene.reals("t06.restitutions"), N = scene.reals("t06.convergence_steps");
    const double fine_steps = scene.real("t06.fine_steps_per_contact"), e_study = scene.real("t06.convergence_restitution");
    const double dt_scene = scene.real("time.dt_dem");
    if (N.size() < 2 || !std::is_sorted(N.begin(), N.end()) || std::adjacent_find(N.begin(), N.end()) != N.end())
      throw scene.error("t06.convergence_steps", "the dt study needs two runs at least, in increasing order", "two or more increasing values");

    // The Rayleigh time bounds the DEM step (hotbed refuses dt > 0.2 t_R).
    const double t_R = dem::rayleigh_time(0.5 * imp.diameter, imp.density, scene.real("particles.young_modulus"),
                                          scene.real("particles.poisson_ratio"));
    std::printf("%s impact at %.3g m/s; Rayleigh time t_R = %.4e s; time.dt_dem = %.3g s is %.3f t_R (limit 0.2)\n",
                imp.wall ? "wall" : "particle-particle", imp.speed, t_R, dt_scene, dt_scene / t_R);

    // ---- Solve: the restitution sweep ----------------------------------------------------------------
    WallTimer wall;
    std::vector<Sweep> sweeps;
    double worst_fine = 0.0;
    for (ContactModel law : laws) {
      Sweep s{law, {}, {}, {}, {}};
      std::printf("\n%s: e_in, at dt = %.3g s (t_ref/dt, contact time), at %.0f steps per contact\n", law_title(law), dt_scene, fine_steps);
      for (double e : es) {
        const Collision a = at_scene_dt(scene, law, e, imp), b = at_steps_per_contact(scene, law, e, imp, fine_steps);
        s.e.push_back(e);
        s.scene_dt.push_back(a.restitution);
        s.fine.push_back(b.restitution);
        s.steps_scene_dt.push_back(a.t_ref / a.dt);
        if (e >= 0.1) worst_fine = std::max(worst_fine, std::fabs(b.restitution / e - 1.0));
        std::printf("  %5.3f   %.5f (%5.1f, %.3e s)  %+6.2f %%    %.5f  %+7.3f %%\n", e, a.restitution, a.t_ref / a.dt, a.duration,
                    100.0 * (a.restitution / e - 1.0), b.restitution, 100.0 * (b.restitution / e - 1.0));
      }
      sweeps.push_back(s);
    }

    // ---- Solve: what the step costs ------------------------------------------------------------------
    // The error of one e against the number of steps per contact, and its observed order
    // p = log(err_k / err_{k+1}) / log(N_{k+1} / N_k) at the finest pair.
    std::vector<std::vector<double>> study(laws.size());
    std::vector<double> order(laws.size());
    std::printf("\ndt study, e = %.3g: |e_measured/e - 1| against t_ref/dt\n  %-24s", e_study, "t_ref/dt");
    for (double n : N) std::printf(" %9.1f", n);
    std::printf("   order\n");
    for (std::size_t m = 0; m < laws.size(); ++m) {
      std::printf("  %-24s", law_title(laws[m]));
      for (double n : N) {
        study[m].push_back(std::fabs(at_steps_per_contact(scene, laws[m], e_study, imp, n).restitution / e_study - 1.0));
        std::printf(" %9.3e", study[m].back());
      }
      const std::size_t k = N.size() - 1;
      order[m] = std::log(study[m][k - 1] / study[m][k]) / std::log(N[k] / N[k - 1]);
      std::printf("   %.2f\n", order[m]);
    }
    const double wall_s = wall.seconds();

    // ---- Output and check ---------------------------------------------------------------------------
    write_outputs(sweeps, N, study, laws, dt_scene, fine_steps, imp.wall ? "wall" : "particle-particle", imp.speed, output);
    std::printf("\nwrote %s/restitution.csv, restitution_error.png, dt_convergence.png; %.2f s wall\n", output.c_str(), wall_s);
    bool ok_order = true;
    for (double p : order) ok_order = ok_order && p >= 0.7 && p <= 1.3;
    const bool ok_fine = worst_fine <= 5e-3;
    std::printf("check: largest resolved error |e_measured/e - 1| for e >= 0.1 = %.3e (<= 5e-3) %s; dt study order", worst_fine,
                ok_fine ? "ok" : "FAIL");
    for (double p : order) std::printf(" %.2f", p);
    std::printf(" (0.7-1.3) %s\n", ok_order ? "ok" : "FAIL");
    return cli.check && !(ok_fine && ok_order) ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t06_dem: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t06_dem: internal error: " << e.what() << "\n";
    return 3;
  }
}
