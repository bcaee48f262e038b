// hotbed tutorial t16 — a porous bed: the drag of a packed bed, its pressure gradient against the
// gas velocity, and the minimum fluidization velocity u_mf.
//
// What it shows
//   The bridge from the single-physics tutorials (t04 gas flow, t06-t07 DEM) to the coupled ones
//   (t08 onwards), with the one coupling a bed cannot do without: drag. A bed of the paper's
//   particles is held still (frozen: no particle_motion, so no DEM step at all) while the gas
//   flows through it. The gas then feels the particles only through the porosity and the drag, and
//   in the bed its steady momentum balance is the closed-form pressure drop of a packed bed:
//    1. the pressure gradient -dp/dz against the superficial velocity U, for the paper's drag law
//       (Beetstra, the scene's) and Ergun's (both created by name from the drag registry), beside
//       Ergun's equation written out here, independently of the library's Ergun closure;
//    2. u_mf: the U at which the pressure gradient equals the bed's weight less its buoyancy per
//       bed volume, (1 - eps)(rho_p - rho_g) g. From Ergun's equation it is the root of a
//       quadratic; from the simulation it is where the simulated curve crosses the weight (found by
//       the secant method on runs of the frozen bed);
//    3. how strongly u_mf depends on the voidage: the paper's lattice start (eps = 0.484) gives
//       Ergun's u_mf near 0.40 m/s, a poured bed (eps = 0.40) the paper's 0.262 m/s — the trap the
//       paper study meets (docs/paper_study.md): at u0 = 0.4 m/s the lattice bed barely lifts.
//   Builds on: t01 (drag closures), t04 (the gas solver), t07 (packing). Next: t17 (sub-stepping),
//   then t08 (the coupling, moving particles).
//
// Sample runs
//   t16_porous_bed                                   the whole tutorial (about 5 s of CPU)
//   t16_porous_bed --check                           what CTest runs: the same, exit 1 on a failed check
//   t16_porous_bed --set closures.drag=\"di_felice_1994\"   another law in place of the scene's Beetstra
//   t16_porous_bed --voidages 0.36,0.40,0.45,0.50          the u_mf(eps) points to simulate
//
// Equations (model A, paper Eqs. 1-4, frozen particles, no gravity on the gas)
//   gas momentum in the bed, steady:  0 = -eps dp/dz - beta u,  u = U / eps  =>  -dp/dz = beta U / eps^2
//   drag law:                         beta = 18 mu eps (1 - eps) F(eps, Re) / d^2,  Re = rho_g d U / mu
//   Ergun (1952):                     -dp/dz = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho_g (1-eps) U^2 / (eps^3 d)
//   force on the particles per bed volume: beta U / eps (drag) + (1 - eps)(-dp/dz) (pressure) = -dp/dz
//   fluidization:                     -dp/dz = (1 - eps)(rho_p - rho_g) g     =>  u_mf
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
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
#include "lib/dem/arrangement.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "lib/sim/check.h"
#include "lib/sim/diagnostics.h"
#include "lib/sim/simulation.h"
#include "tutorials/common/scene_cli.h"

using namespace hotbed;

namespace {

// ---- The independent values ----------------------------------------------------------------------
// Everything the simulation is judged against is computed here from the scene's numbers: the
// particle diameter d, the densities, the gas viscosity and gravity. Ergun's equation is written
// out, not taken from closures/ergun: a mistake in the library's Ergun closure (or in the way the
// coupling applies a closure) then shows up as a difference.
struct Material {
  double d = 0.0, rho_p = 0.0, rho_g = 0.0, mu = 0.0, g = 0.0;  // m, kg/m^3, kg/m^3, Pa s, m/s^2
};

Material material(const Scene& s) {
  const auto grav = s.reals("physics.gravity");
  return {s.real("particles.diameter"), s.real("particles.density"), s.real("gas.density"), s.real("gas.viscosity"),
          std::sqrt(grav[0] * grav[0] + grav[1] * grav[1] + grav[2] * grav[2])};
}

// Ergun's pressure gradient -dp/dz [Pa/m] at voidage eps and superficial velocity U [m/s]:
// a U + b U^2, the viscous (Blake-Kozeny) and the inertial (Burke-Plummer) parts.
double ergun_a(const Material& m, double eps) { return 150.0 * m.mu * (1 - eps) * (1 - eps) / (eps * eps * eps * m.d * m.d); }
double ergun_b(const Material& m, double eps) { return 1.75 * m.rho_g * (1 - eps) / (eps * eps * eps * m.d); }
double ergun_gradient(const Material& m, double eps, double U) { return ergun_a(m, eps) * U + ergun_b(m, eps) * U * U; }

// The weight of the particles less their buoyancy, per bed volume [Pa/m]: what the gas must carry.
double buoyant_weight(const Material& m, double eps) { return (1 - eps) * (m.rho_p - m.rho_g) * m.g; }

// Ergun's u_mf: the positive root of b U^2 + a U - w = 0, written so that it loses no digits when
// b U is small against a.
double ergun_umf(const Material& m, double eps) {
  const double a = ergun_a(m, eps), b = ergun_b(m, eps), w = buoyant_weight(m, eps);
  return 2.0 * w / (a + std::sqrt(a * a + 4.0 * b * w));
}

// A drag law's own u_mf: its pressure gradient 18 mu (1 - eps) F(eps, Re) U / (eps d^2) equal to
// the buoyant weight (bisection; the gradient grows with U). This uses the law from the registry,
// evaluated directly, not through the gas solver: it says what the simulation should give.
double law_gradient(const closures::DragClosure& law, const Material& m, double eps, double U) {
  return 18.0 * m.mu * (1 - eps) * law.F(eps, m.rho_g * m.d * U / m.mu) * U / (eps * m.d * m.d);
}
double law_umf(const closures::DragClosure& law, const Material& m, double eps) {
  double lo = 0.0, hi = 10.0;
  for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (law_gradient(law, m, eps, mid) < buoyant_weight(m, eps) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// ---- One run of the frozen bed --------------------------------------------------------------------
// A run is a scene (the file, the user's --set, then this run's drag law and inlet velocity), its
// pipeline and a Simulation, stepped to time.end. The pressure gradient is read from the plane
// averages of the pressure (GasSolver::pressure_profile) between two cell centres inside the bed,
// two cells away from its ends (the gas enters and leaves the bed through cells that are partly
// particles); the voidage is the mean porosity the coupling maps into those cells.
struct Measured {
  double eps = 0.0;       ///< mean porosity of the measured cells [-]
  double gradient = 0.0;  ///< -dp/dz between them [Pa/m]
  double change = 0.0;    ///< |relative change of the gradient over the last 10 gas steps| (steadiness)
  double top = 0.0;       ///< bed top: highest particle top [m]
};

Measured run_bed(const std::string& file, std::vector<std::string> sets) {
  const Scene scene = Scene::from_file(file, sets);
  const sim::Pipeline pipeline = sim::check_scene(scene);
  if (pipeline.has("particle_motion"))
    throw InputError("t16: the bed must be frozen (no particle_motion in physics.effects): it measures a packed bed");
  sim::Simulation sim(scene, pipeline, nullptr);
  const sim::State& s = sim.state();
  const auto& ps = s.particles->dem->particles();
  Measured r;
  for (std::size_t i = 0; i < ps.size(); ++i) r.top = std::max(r.top, ps.position[i].z + 0.5 * ps.diameter[i]);
  const auto& G = *s.gas;
  const int k0 = 2, k1 = static_cast<int>(r.top / G.grid.dz()) - 3;
  if (k1 <= k0) throw InputError("t16: the bed must be at least 6 cells tall (it is " + std::to_string(r.top) + " m)");
  auto gradient = [&] {
    const auto p = G.flow->pressure_profile(grid::Axis::z);
    return (p[k0] - p[k1]) / (G.grid.zc(k1) - G.grid.zc(k0));
  };
  const double end = scene.real("time.end");
  double before = 0.0;
  while (sim.time() < end - 0.5 * sim.dt()) {
    sim.step();
    if (sim.time() < end - 10.5 * sim.dt() && sim.time() >= end - 11.5 * sim.dt()) before = gradient();
  }
  r.gradient = gradient();
  r.change = std::fabs(r.gradient / before - 1.0);
  for (int k = k0; k <= k1; ++k)
    for (int j = 0; j < G.grid.ny(); ++j)
      for (int i = 0; i < G.grid.nx(); ++i) r.eps += G.eps(i, j, k);
  r.eps /= static_cast<double>((k1 - k0 + 1) * G.grid.nx() * G.grid.ny());
  return r;
}

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// ---- A denser bed ---------------------------------------------------------------------------------
// A simple cubic lattice cannot be denser than eps = 1 - pi/6 = 0.476 (its spheres touch at
// a = d). A body-centred cubic lattice (two spheres per cube of side a, one at a corner, one at the
// centre) holds 2 pi d^3 / (6 a^3) and touches at a = 2 d / sqrt(3), eps = 0.320: any voidage in
// between is a bcc lattice of a = d (pi / (3 (1 - eps)))^(1/3). The column is 2 a square (periodic),
// one cell of 2 a across and 2 a tall, so every cell of the bed holds the same part of the lattice
// and the mapped porosity is uniform; 24 cubes tall. The particles are written to a CSV file
// (dem::write_csv) that the scene reads (arrangement.type = "csv"): the --set lines are returned.
std::vector<std::string> bcc_bed(const Material& m, double eps, const std::string& csv) {
  const double a = m.d * std::cbrt(std::numbers::pi / (3.0 * (1.0 - eps)));
  if (std::sqrt(3.0) / 2.0 * a < m.d) throw InputError("t16: a voidage below 0.32 cannot be a bcc lattice of these spheres");
  dem::Arrangement bed;
  const int layers = 24;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        bed.position.push_back({(i + 0.25) * a, (j + 0.25) * a, (k + 0.5) * a});
        bed.position.push_back({(i + 0.75) * a, (j + 0.75) * a, (k + 1.0) * a});
      }
  bed.diameter.assign(bed.position.size(), m.d);
  dem::write_csv(bed, csv);
  const double h = 2.0 * a;
  const int nz = layers / 2 + 4;  // 4 cells of gas above the bed
  // arrangement.file is read relative to the scene file's folder: give it whole
  const std::string path = std::filesystem::absolute(csv).string();
  return {"arrangement.type=\"csv\"", "arrangement.file=\"" + path + "\"",
          "arrangement.count=" + std::to_string(bed.size()),
          // the spheres at the periodic faces reach across them (the mapping wraps their weights;
          // the file check admits it up to max_overlap); frozen, they need no wall there: only
          // the bottom and top faces stay walls
          "arrangement.max_overlap=" + num(0.5 * m.d), "dem.box_walls=[\"z_min\", \"z_max\"]",
          "domain.size=[" + num(h) + ", " + num(h) + ", " + num(nz * h) + "]", "grid.cells=[1, 1, " + std::to_string(nz) + "]"};
}

// ---- The curve, and where it crosses the weight ---------------------------------------------------
// A sweep runs the bed at each U; a crossing finds the U where the simulated gradient equals the
// buoyant weight at the voidage the run maps, by the secant method: each iterate is a run of the
// frozen bed, and the iteration stops when U changes by less than 1e-9 relative.
struct Bed {
  std::string label;               ///< "lattice" or "bcc"
  double eps_nominal = 0.0;        ///< 1 - N V_p / V of the bed's lattice
  std::vector<std::string> sets;   ///< what makes this bed from the scene file (on top of the user's)
};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct Crossing {
  double umf = NAN, eps = NAN;
  int runs = 0;
};

Crossing crossing(const std::string& file, const std::vector<std::string>& sets, const Material& m, double u0, double u1) {
  Crossing c;
  auto f = [&](double U) {
    const Measured r = run_bed(file, with(sets, {"boundary.z_min.velocity=" + num(U)}));
    ++c.runs;
    c.eps = r.eps;
    return r.gradient - buoyant_weight(m, r.eps);
  };
  double f0 = f(u0), f1 = f(u1);
  for (int it = 0; it < 20 && std::fabs(u1 - u0) > 1e-9 * u1; ++it) {
    const double u2 = u1 - f1 * (u1 - u0) / (f1 - f0);
    u0 = u1, f0 = f1;
    u1 = u2, f1 = f(u1);
  }
  c.umf = u1;
  return c;
}

// ---- The same bed, free --------------------------------------------------------------------------
// The scene's lattice bed with the particles free to move: the effects of the paper's cold flow
// (gravity on the particles and the gas, the pressure-gradient force, particle motion, contacts,
// rotation) and the inlet velocity ramped linearly from 0 (boundary.z_min.ramp_time). The walls are
// frictionless: in a column 5 particles wide, walls with friction would carry part of the weight
// (docs/coupling.md). Periodic gas sides, but the DEM keeps walls on every face (it does not wrap
// particles). The paper's jitter of 2 um lets the lattice break once it lifts. Every gas step the
// program records the pressure drop from the inlet face to the top cell less the gas column's own
// weight (lib/sim/diagnostics.h): what the particles weigh on the gas.
struct Ramp {
  std::vector<double> U, dp;   ///< m/s, Pa
  std::vector<double> H;       ///< bed height: the highest particle top [m]
  double weight = 0.0;         ///< N m_p g / A [Pa]
  double solid = 0.0;          ///< N V_p / A: the particles' volume per cross-section [m]
  double wall_s = 0.0;         ///< wall time of the run [s]
};

Ramp free_ramp(const std::string& file, const std::vector<std::string>& sets, double umax, double ramp) {
  // Twice the column's height, cells of the same size: room for the bed to expand (in a column 5
  // particles wide it rises as a plug, and the 10 mm above the frozen bed are gone by 0.59 m/s).
  const Scene probe = Scene::from_file(file, sets);
  const auto size = probe.reals("domain.size");
  const auto cells = probe.integers("grid.cells");
  const std::string taller = "domain.size=[" + num(size[0]) + ", " + num(size[1]) + ", " + num(2 * size[2]) + "]",
                    finer = "grid.cells=[" + std::to_string(cells[0]) + ", " + std::to_string(cells[1]) + ", " +
                            std::to_string(2 * cells[2]) + "]";
  const Scene scene = Scene::from_file(
      file, with({taller, finer, "physics.effects=[\"gas_flow\", \"gravity\", \"porosity\", \"drag\", \"pressure_gradient_force\", "
                  "\"particle_motion\", \"contacts\", \"rotation\"]",
                  "arrangement.jitter=2.0e-6", "walls.friction=0.0", "boundary.z_min.velocity=" + num(umax),
                  "boundary.z_min.ramp_time=" + num(ramp), "time.end=" + num(ramp), "time.dt_dem=1.0e-5"},
                 sets));
  const sim::Pipeline pipeline = sim::check_scene(scene);
  sim::Simulation sim(scene, pipeline, nullptr);
  const sim::State& s = sim.state();
  Ramp r;
  WallTimer wt;
  double mass = 0.0;
  for (double mp : s.particles->dem->particles().mass) mass += mp;
  const auto& g = s.gas->grid;
  const auto& ps = s.particles->dem->particles();
  const double area = g.nx() * g.dx() * g.ny() * g.dy();
  r.weight = mass * std::fabs(s.gas->gravity[2]) / area;
  for (std::size_t i = 0; i < ps.size(); ++i) r.solid += ps.volume(i) / area;
  while (sim.time() < ramp - 0.5 * sim.dt()) {
    sim.step();
    double top = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i) top = std::max(top, ps.position[i].z + 0.5 * ps.diameter[i]);
    r.U.push_back(umax * sim.time() / ramp);
    r.dp.push_back(sim::pressure_drop(s) - sim::gas_column_weight(s));
    r.H.push_back(top);
  }
  r.wall_s = wt.seconds();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options ------------------------------------------------------------------------------
    // The command line the tutorials share (tutorials/common/scene_cli.h): the scene file, --set,
    // --output, --check. Every run of this tutorial is cheap (a frozen bed takes no DEM step), so
    // --check runs all of it; what it adds is the exit code.
    CLI::App app{"t16: a frozen packed bed: pressure gradient against U for two drag laws, Ergun's equation, u_mf"};
    tutorials::SceneCli cli;
    std::vector<double> velocities{0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
    std::vector<double> voidages{0.36, 0.40, 0.45, 0.50, 0.55};
    double poured = 0.40, ramp_velocity = 0.6, ramp_time = 0.6;
    tutorials::add_scene_options(app, cli, T16_SCENE_FILE,
                                 "exit 1 unless the Ergun runs meet Ergun's equation within 1e-6 and their u_mf its "
                                 "root within 1e-6, every run its law within 1e-6, Ergun's u_mf at eps 0.40 is the "
                                 "paper's 0.262 m/s within 1 %, and the free bed follows the still bed's law within 3 %, "
                                 "lifts within 3 % of its u_mf and levels off within 5 % of its weight");
    app.add_option("--velocities", velocities, "superficial velocities of the curves [m/s]")->delimiter(',');
    app.add_option("--voidages", voidages, "voidages of the u_mf(eps) runs (bcc lattices, >= 0.33) [-]")->delimiter(',');
    app.add_option("--poured-eps", poured, "voidage of the dense bed of the second curve (the paper's poured bed) [-]")
        ->check(CLI::Range(0.33, 0.9));
    app.add_option("--ramp-velocity", ramp_velocity, "the free bed: inlet velocity at the end of the ramp [m/s]")
        ->check(CLI::Range(0.01, 2.0));
    app.add_option("--ramp-time", ramp_time, "the free bed: duration of the ramp from 0 [s] (0: skip the free bed)")
        ->check(CLI::Range(0.0, 10.0));
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t16", {});
    std::string output = cli.output;

    // ---- Set up -------------------------------------------------------------------------------
    // The scene, read once here for its numbers (the runs read it again, each with its own --set).
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    if (output.empty()) output = scene.string("output.directory");
    make_directories(output);
    const Material m = material(scene);
    const std::string scene_drag = scene.string("closures.drag");
    std::vector<std::string> drags{scene_drag};
    if (scene_drag != "ergun_1952") drags.push_back("ergun_1952");
    auto& registry = Registry<closures::DragClosure>::instance();
    std::printf("particles d = %.4g m, rho_p = %g kg/m^3; gas rho_g = %g kg/m^3, mu = %g Pa s; g = %g m/s^2\n", m.d, m.rho_p,
                m.rho_g, m.mu, m.g);
    WallTimer wall;

    // The two beds of the curves: the scene's own (the paper's simple cubic lattice) and a bcc
    // lattice at the poured bed's voidage. The lattice's nominal voidage comes from its spacing.
    const double a = scene.real("arrangement.spacing");
    std::vector<Bed> beds;
    if (scene.string("arrangement.type") == "lattice")
      beds.push_back({"simple cubic lattice (the scene)", 1.0 - std::numbers::pi * m.d * m.d * m.d / (6.0 * a * a * a), {}});
    else
      beds.push_back({"the scene's bed", NAN, {}});
    beds.push_back({"bcc lattice (a poured bed's voidage)", poured, bcc_bed(m, poured, output + "/bcc_bed.csv")});

    // ---- 1. The pressure gradient against U ---------------------------------------------------
    // For each bed and each drag law, one run per velocity. Printed beside each: Ergun's equation
    // at the voidage the run maps, and the law itself evaluated directly at that voidage.
    bool ok = true;
    double worst_ergun = 0.0, worst_law = 0.0, worst_steady = 0.0, worst_eps = 0.0;
    std::string csv = "# t16: frozen packed bed; -dp/dz in Pa/m, U in m/s\nbed,drag,U_m_per_s,eps,dpdz_sim_Pa_per_m,dpdz_ergun_Pa_per_m,dpdz_law_Pa_per_m\n";
    std::vector<Figure> panels;
    for (const Bed& bed : beds) {
      Figure f;
      f.title = bed.label;
      f.xlabel = "superficial velocity U [m/s]";
      f.ylabel = "-dp/dz [kPa/m]";
      f.key_position = "top left";
      double eps_map = NAN;
      std::printf("\n%s, nominal eps = %.5f\n  drag            U [m/s]  eps mapped  -dp/dz sim [Pa/m]  Ergun's eq.   the law   "
                  "sim/Ergun-1   sim/law-1\n",
                  bed.label.c_str(), bed.eps_nominal);
      for (const std::string& drag : drags) {
        const auto law = registry.create(drag);
        Series sim_points{drag + " (hotbed, frozen bed)", {}, {}, "points"};
        for (double U : velocities) {
          const Measured r = run_bed(cli.scene_file, with(with(cli.sets, bed.sets), {"closures.drag=\"" + drag + "\"",
                                                                                     "boundary.z_min.velocity=" + num(U)}));
          const double erg = ergun_gradient(m, r.eps, U), own = law_gradient(*law, m, r.eps, U);
          std::printf("  %-15s %5.2f    %.6f    %12.3f      %12.3f  %12.3f  %+.2e     %+.2e\n", drag.c_str(), U, r.eps,
                      r.gradient, erg, own, r.gradient / erg - 1.0, r.gradient / own - 1.0);
          char line[200];
          std::snprintf(line, sizeof line, "%s,%s,%.4f,%.8f,%.6f,%.6f,%.6f\n", bed.label.substr(0, bed.label.find(' ')).c_str(),
                        drag.c_str(), U, r.eps, r.gradient, erg, own);
          csv += line;
          sim_points.x.push_back(U);
          sim_points.y.push_back(r.gradient / 1e3);
          worst_law = std::max(worst_law, std::fabs(r.gradient / own - 1.0));
          if (drag == "ergun_1952") worst_ergun = std::max(worst_ergun, std::fabs(r.gradient / erg - 1.0));
          worst_steady = std::max(worst_steady, r.change);
          if (std::isfinite(bed.eps_nominal)) worst_eps = std::max(worst_eps, std::fabs(r.eps - bed.eps_nominal));
          eps_map = r.eps;
        }
        f.series.push_back(sim_points);
      }
      // Ergun's equation as a curve, the weight line, and Ergun's u_mf where they meet.
      Series erg{"Ergun's equation (written out)", {}, {}, "lines", 0, 7};
      const double umax = *std::max_element(velocities.begin(), velocities.end());
      for (int k = 0; k <= 60; ++k) {
        erg.x.push_back(umax * k / 60.0);
        erg.y.push_back(ergun_gradient(m, eps_map, erg.x.back()) / 1e3);
      }
      f.series.push_back(erg);
      const double w = buoyant_weight(m, eps_map) / 1e3, umf = ergun_umf(m, eps_map);
      f.series.push_back({"buoyant weight (1-eps)(rho_p-rho_g) g", {0.0, umax}, {w, w}, "lines", 2, 8});
      char lbl[80];
      std::snprintf(lbl, sizeof lbl, "Ergun u_mf = %.3f m/s (eps = %.3f)", umf, eps_map);
      f.series.push_back({lbl, {umf, umf}, {0.0, w}, "lines", 3, 1});
      f.xrange = {0.0, umax};
      panels.push_back(f);
    }
    write_file_atomic(output + "/pressure_gradient.csv", csv);
    render_png_multiplot(panels, 1, 2, output + "/pressure_gradient.png", 1300, 560);

    // ---- 2. u_mf: Ergun's root against the simulated crossing, at every voidage ------------------
    // The scene's lattice first, then bcc lattices at --voidages. For each: Ergun's u_mf (the root),
    // each law's own u_mf (bisection on the law), and the simulated crossing of each law.
    std::printf("\nu_mf: where -dp/dz reaches (1 - eps)(rho_p - rho_g) g\n"
                "  bed                    eps       Ergun's root  drag            law's u_mf  simulated    sim/law-1   runs\n");
    std::vector<Bed> umf_beds{beds.front()};
    for (double e : voidages)
      umf_beds.push_back({"bcc", e, bcc_bed(m, e, output + "/bcc_" + std::to_string(static_cast<int>(std::lround(e * 1000))) + ".csv")});
    double worst_umf_ergun = 0.0, worst_umf_law = 0.0, umf_lattice = NAN, umf_poured = NAN;
    std::vector<Series> umf_series;
    std::string umf_csv = "# t16: u_mf in m/s\nbed,eps,ergun_root,drag,law_umf,simulated_umf\n";
    for (const std::string& drag : drags) umf_series.push_back({drag + " (hotbed, frozen bed: crossing)", {}, {}, "points"});
    for (const Bed& bed : umf_beds) {
      for (std::size_t l = 0; l < drags.size(); ++l) {
        const auto law = registry.create(drags[l]);
        const Crossing c = crossing(cli.scene_file, with(with(cli.sets, bed.sets), {"closures.drag=\"" + drags[l] + "\""}), m, 0.2, 0.3);
        const double root = ergun_umf(m, c.eps), own = law_umf(*law, m, c.eps);
        std::printf("  %-20s   %.5f   %.6f      %-15s %.6f    %.6f    %+.2e   %d\n", bed.label.substr(0, 20).c_str(), c.eps,
                    root, drags[l].c_str(), own, c.umf, c.umf / own - 1.0, c.runs);
        char line[160];
        std::snprintf(line, sizeof line, "%s,%.8f,%.8f,%s,%.8f,%.8f\n", bed.label.substr(0, bed.label.find(' ')).c_str(), c.eps,
                      root, drags[l].c_str(), own, c.umf);
        umf_csv += line;
        umf_series[l].x.push_back(c.eps);
        umf_series[l].y.push_back(c.umf);
        worst_umf_law = std::max(worst_umf_law, std::fabs(c.umf / own - 1.0));
        if (drags[l] == "ergun_1952") worst_umf_ergun = std::max(worst_umf_ergun, std::fabs(c.umf / root - 1.0));
        if (&bed == &umf_beds.front() && drags[l] == "ergun_1952") umf_lattice = c.umf;
      }
    }
    write_file_atomic(output + "/umf.csv", umf_csv);
    // The curves u_mf(eps) of Ergun's root and of each law, the paper's two voidages marked.
    Figure u;
    u.title = "minimum fluidization velocity against the bed voidage";
    u.xlabel = "bed voidage eps [-]";
    u.ylabel = "u_mf [m/s]";
    u.key_position = "top left";
    Series root_curve{"Ergun's equation: the root of the quadratic", {}, {}, "lines", 0, 7};
    std::vector<Series> law_curves;
    for (const std::string& drag : drags)
      if (drag != "ergun_1952") law_curves.push_back({drag + ": the law's own u_mf", {}, {}, "lines", 2, 0});
    for (int k = 0; k <= 60; ++k) {
      const double e = 0.34 + 0.24 * k / 60.0;
      root_curve.x.push_back(e);
      root_curve.y.push_back(ergun_umf(m, e));
      std::size_t n = 0;
      for (const std::string& drag : drags)
        if (drag != "ergun_1952") {
          law_curves[n].x.push_back(e);
          law_curves[n++].y.push_back(law_umf(*registry.create(drag), m, e));
        }
    }
    u.series.push_back(root_curve);
    for (auto& s : law_curves) u.series.push_back(s);
    for (auto& s : umf_series) u.series.push_back(s);
    umf_poured = ergun_umf(m, 0.40);
    const double eps_lat = beds.front().eps_nominal;
    u.series.push_back({"paper: u_mf = 0.262 m/s (Ergun, eps = 0.40, a poured bed)", {0.40}, {0.262}, "points", 0, 8});
    if (std::isfinite(eps_lat))
      u.series.push_back({"the paper's lattice start, eps = 0.484", {eps_lat, eps_lat}, {0.0, ergun_umf(m, eps_lat)}, "lines", 3, 1});
    u.xrange = {0.34, 0.58};
    render_png(u, output + "/umf_vs_voidage.png");

    // ---- 3. The same bed, free: the plateau ------------------------------------------------------
    // Below u_mf the free bed lies still and its pressure drop follows the frozen bed's: the law's
    // gradient over the bed height H, plus the buoyancy of the particles, (1 - eps) rho_g g H
    // (the gas column removed from the pressure drop holds only the gas's share eps of the column).
    // The free bed is not quite the frozen lattice: it first settles under its weight (the
    // lattice's 5 um gaps close, the soft contacts press in: H falls from 30.0 to about 29.7 mm,
    // and the bed rings for a while), so the prediction takes the voidage of the bed as it is,
    // eps = 1 - N V_p / (A H), at every step, and the comparison is made on means over bins of
    // 0.05 m/s (the ringing averaged out). Above u_mf the gas cannot push harder than the bed
    // weighs: the bed lifts and the pressure drop stays at N m_p g / A. The lift is the first U at
    // which the pressure drop reaches that weight.
    double e_branch = NAN, e_plateau = NAN, e_lift = NAN, lift = NAN, umf_free_law = NAN;
    if (ramp_time > 0.0) {
      std::printf("\nthe scene's bed, free: inlet velocity 0 -> %.2f m/s over %.2f s\n", ramp_velocity, ramp_time);
      const Ramp r = free_ramp(cli.scene_file, cli.sets, ramp_velocity, ramp_time);
      const auto law = registry.create(scene_drag);
      auto eps_of = [&](double H) { return 1.0 - r.solid / H; };
      auto predicted = [&](double U, double H) {
        const double e = eps_of(H);
        return law_gradient(*law, m, e, U) * H + (1 - e) * m.rho_g * m.g * H;
      };
      const double H_still = r.H[r.H.size() / 4];  // the settled bed, a quarter into the ramp
      umf_free_law = law_umf(*law, m, eps_of(H_still));
      double plateau = 0.0;
      long np = 0;
      std::printf("  bed settled: H = %.5f m, eps = %.4f; the law's u_mf there %.4f m/s (Ergun's %.4f)\n"
                  "  U bin [m/s]    mean dp hotbed [Pa]   mean of the law [Pa]   rel. diff\n",
                  H_still, eps_of(H_still), umf_free_law, ergun_umf(m, eps_of(H_still)));
      e_branch = 0.0;
      for (double lo = 0.1; lo + 0.05 <= 0.8 * umf_free_law + 1e-12; lo += 0.05) {
        double a = 0.0, b = 0.0;
        long nb = 0;
        for (std::size_t k = 0; k < r.U.size(); ++k)
          if (r.U[k] >= lo && r.U[k] < lo + 0.05) a += r.dp[k], b += predicted(r.U[k], r.H[k]), ++nb;
        a /= static_cast<double>(nb), b /= static_cast<double>(nb);
        std::printf("  %.2f-%.2f      %9.3f             %9.3f              %+.2e\n", lo, lo + 0.05, a, b, a / b - 1.0);
        e_branch = std::max(e_branch, std::fabs(a / b - 1.0));
      }
      for (std::size_t k = 0; k < r.U.size(); ++k) {
        if (r.U[k] >= 1.25 * umf_free_law) plateau += r.dp[k], ++np;
        if (std::isnan(lift) && r.dp[k] >= r.weight) lift = r.U[k];
      }
      e_plateau = np ? plateau / np / r.weight - 1.0 : NAN;
      e_lift = lift / umf_free_law - 1.0;
      std::printf("  weight N m g / A = %.3f Pa; dp first reaches it at U = %.4f m/s (%+.2f %% of the law's u_mf)\n"
                  "  plateau (U >= 1.25 u_mf): %.2f Pa, %+.2f %% of the weight (%ld gas steps)\n",
                  r.weight, lift, 100 * e_lift, np ? plateau / np : NAN, 100 * e_plateau, np);
      std::string rc = "# t16: the free lattice bed, inlet ramped; pressure drop less the gas column, Pa\n"
                       "U_m_per_s,dp_Pa,bed_height_m,dp_frozen_law_Pa\n";
      Figure f;
      f.title = "the scene's lattice bed, free, inlet velocity ramped";
      f.xlabel = "superficial velocity U [m/s]";
      f.ylabel = "pressure drop - gas column [Pa]";
      f.key_position = "top left";
      Series sim_curve{"hotbed: free bed (" + scene_drag + ")", {}, {}, "lines"},
          pred{"still bed: the law at eps(H) x H + buoyancy", {}, {}, "lines", 2, 7};
      for (std::size_t k = 0; k < r.U.size(); ++k) {
        char line[120];
        std::snprintf(line, sizeof line, "%.5f,%.4f,%.6f,%.4f\n", r.U[k], r.dp[k], r.H[k], predicted(r.U[k], r.H[k]));
        rc += line;
        if (k % 5) continue;
        sim_curve.x.push_back(r.U[k]), sim_curve.y.push_back(r.dp[k]);
        if (r.U[k] <= 1.1 * umf_free_law) pred.x.push_back(r.U[k]), pred.y.push_back(predicted(r.U[k], H_still));
      }
      write_file_atomic(output + "/free_bed_ramp.csv", rc);
      f.series = {sim_curve, pred, {"bed weight N m g / A", {0.0, ramp_velocity}, {r.weight, r.weight}, "lines", 3, 8}};
      char lbl[120];
      std::snprintf(lbl, sizeof lbl, "%s u_mf at eps = %.3f: %.3f m/s", scene_drag.c_str(), eps_of(H_still), umf_free_law);
      f.series.push_back({lbl, {umf_free_law, umf_free_law}, {0.0, 1.3 * r.weight}, "lines", 4, 1});
      f.series.push_back({"paper: u_mf = 0.262 m/s (a poured bed)", {0.262, 0.262}, {0.0, 1.3 * r.weight}, "lines", 5, 4});
      f.xrange = {0.0, ramp_velocity};
      f.yrange = {0.0, 1.3 * r.weight};
      render_png(f, output + "/free_bed_ramp.png");
    }

    // ---- Check ----------------------------------------------------------------------------------
    // 1. The Ergun runs against Ergun's equation written out, every U and bed: 1e-6 relative (what
    //    is left is the pressure solver's convergence and round-off; measured 1.5e-10).
    // 2. Every run against its law evaluated directly: 1e-6 (the coupling applies the law exactly).
    // 3. The Ergun runs' crossing against the root of Ergun's quadratic: 1e-6.
    // 4. Ergun's u_mf at eps = 0.40 against the paper's 0.262 m/s: 1 % (the paper gives 3 digits).
    // 5. The lattices map their nominal voidage: 1e-9; the runs are steady: the gradient moved by
    //    less than 1e-8 over their last 10 steps (the pressure solver's floor: measured 3e-10).
    // 6. The free bed (unless --ramp-time 0): its fixed branch within 3 % of the still bed's law
    //    (measured 1.4-2.1 %: the kernel smears the bed's bottom and top layers over their cells,
    //    which the law x H leaves out; the frozen bed's whole pressure drop is 1.2 % above it too),
    //    the lift within 3 % of the law's u_mf at the settled voidage, the plateau within 5 % of the
    //    bed weight (a bed 5 particles wide rises as a plug and breaks: its pressure drop swings).
    const double e_paper = umf_poured / 0.262 - 1.0;
    const bool c1 = worst_ergun <= 1e-6, c2 = worst_law <= 1e-6, c3 = worst_umf_ergun <= 1e-6, c4 = std::fabs(e_paper) <= 0.01,
               c5 = worst_eps <= 1e-9 && worst_steady <= 1e-8,
               c6 = ramp_time <= 0.0 || (e_branch <= 0.03 && std::fabs(e_lift) <= 0.03 && std::fabs(e_plateau) <= 0.05);
    ok = c1 && c2 && c3 && c4 && c5 && c6;
    std::printf("\nthe lattice start: eps = %.4f, Ergun's u_mf %.4f m/s (simulated with Ergun drag %.4f); a poured bed, eps = "
                "0.40: %.4f m/s\n%.1f s wall; files in %s/ (pressure_gradient.png, umf_vs_voidage.png, free_bed_ramp.png and "
                "their CSV)\n",
                eps_lat, ergun_umf(m, eps_lat), umf_lattice, umf_poured, wall.seconds(), output.c_str());
    std::printf("check: Ergun runs vs Ergun's equation %.1e (<= 1e-6) %s; runs vs their law %.1e (<= 1e-6) %s; simulated "
                "u_mf vs Ergun's root %.1e (<= 1e-6) %s;\n       Ergun's u_mf at eps 0.40 vs 0.262 m/s %+.2f %% (<= 1 %%) %s; "
                "voidage %.1e (<= 1e-9), steadiness %.1e (<= 1e-8) %s;\n",
                worst_ergun, c1 ? "ok" : "FAIL", worst_law, c2 ? "ok" : "FAIL", worst_umf_ergun, c3 ? "ok" : "FAIL",
                100.0 * e_paper, c4 ? "ok" : "FAIL", worst_eps, worst_steady, c5 ? "ok" : "FAIL");
    if (ramp_time > 0.0)
      std::printf("       free bed: fixed branch %.2f %% (<= 3 %%), lift %+.2f %% (<= 3 %%), plateau %+.2f %% (<= 5 %%) %s\n",
                  100 * e_branch, 100 * e_lift, 100 * e_plateau, c6 ? "ok" : "FAIL");
    else
      std::printf("       free bed: skipped (--ramp-time 0)\n");
    return cli.check && !ok ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t16_porous_bed: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t16_porous_bed: internal error: " << e.what() << "\n";
    return 3;
  }
}
