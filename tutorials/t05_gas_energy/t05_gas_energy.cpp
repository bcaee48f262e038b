// hotbed tutorial t05 — a temperature front in a packed column: upwind against TVD.
//
// What it shows
//   The gas energy equation (paper Eq. 6) with the effective conductivity of paper Eq. 7, solved
//   by hotbed's gas energy solver (lib/thermal/gas_energy.h, docs/gas_energy.md) for the simplest
//   problem with an exact solution: cold gas (330 K, the paper's inlet temperature) enters a column
//   of uniform porosity filled with warm gas (345 K, the paper's initial particle temperature). The
//   front travels with the interstitial velocity u = U/eps and spreads by conduction. The program
//   builds the solver from a scene (GasEnergySolver::from_scene), gives it the porosity and the gas
//   flux (EnergyInput), steps it at 0.9 of the limit it computes (stable_dt), and compares
//   first-order upwind with the three TVD limiters against the exact solution, on four grids, with
//   what each refinement costs in wall time.
//   Builds on: t04 (the grid and the gas solver's scene keys). Next: t06 (the particles); the gas
//   energy meets the particle energy in t08 and t10.
//
// Sample runs
//   t05_gas_energy                                    100 cells (and 50, 200, 400), every scheme, figures in t05-out/
//   t05_gas_energy --check                            what CTest runs (the same): exit 1 if a check fails
//   t05_gas_energy --set grid.cells=[1,1,200]         the study on 100 .. 800 cells; the tolerance scales with the grid
//   t05_gas_energy --set gas_energy.time_scheme=euler Euler in time: TVD fronts steepen (anti-diffusion u^2 dt/2)
//   t05_gas_energy --set t05.porosity=0.8             a looser bed: a slower front (u = U/eps), a wider one
//
// Equations (docs/gas_energy.md)
//   rho_g Cp_g [d(eps T)/dt + d(U T)/dz] = d/dz(eps k_eff dT/dz),  eps k_eff = k_g (1 - sqrt(1 - eps))
//   With eps and U constant this is dT/dt + u dT/dz = D d2T/dz2, u = U/eps, D = k_eff/(rho_g Cp_g),
//   T(0, t) = T_in, T(z, 0) = T_0, whose exact solution on z > 0 is (Ogata & Banks 1961)
//     (T - T_0)/(T_in - T_0) = 1/2 [erfc((z - u t)/(2 sqrt(D t))) + exp(u z/D) erfc((z + u t)/(2 sqrt(D t)))].
//   The column is long enough that its outlet (zero gradient) does not feel the front.
#include <gsl/gsl_sf_erf.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/gas/gas_scene.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "lib/thermal/gas_energy.h"
#include "tutorials/common/scene_cli.h"

using namespace hotbed;
using grid::Field;
using grid::FaceVector;
using grid::Location;
using thermal::ConvectionScheme;

// ---- The tutorial's own scene keys ------------------------------------------------------------------
// Declared here as a hotbed component declares its own (HOTBED_SCENE_KEYS): checked before anything runs.
HOTBED_SCENE_KEYS({
    {.path = "t05.porosity", .type = KeyType::real, .unit = "-", .help = "uniform gas volume fraction eps of the packed column", .default_toml = "0.45", .range = Range::closed(0.05, 1.0), .section = "t05"},
    {.path = "t05.resolved_conductivity", .type = KeyType::real, .unit = "W/(m K)", .help = "k_g of the second, conducting gas", .default_toml = "2.0", .range = Range::positive(), .section = "t05"},
    {.path = "t05.cfl", .type = KeyType::real, .unit = "-", .help = "time step as a fraction of the solver's stability limit", .default_toml = "0.9", .range = Range::closed(0.01, 1.0), .section = "t05"},
    {.path = "t05.schemes", .type = KeyType::string_array, .help = "convection schemes to compare (the check needs upwind and tvd_van_leer)", .default_toml = "[\"upwind\", \"tvd_minmod\", \"tvd_van_leer\", \"tvd_superbee\"]", .allowed = {"upwind", "tvd_minmod", "tvd_van_leer", "tvd_superbee"}, .section = "t05"},
})

namespace {

// ---- Set up ---------------------------------------------------------------------------------------------
// One run is the scene with three more --set: the grid (grid.cells = [1, 1, n]), the scheme
// (gas_energy.convection_scheme) and the gas's conductivity. GasEnergySolver::from_scene reads the
// gas properties, the scheme, the time scheme, the conductivity closure (closures.conductivity,
// from the registry) and the thermal boundary conditions that follow from the flow's: the velocity
// inlet at z_min holds boundary.z_min.temperature, the pressure outlet is zero-gradient, the walls
// are adiabatic.
struct Case {
  int cells = 0;
  ConvectionScheme scheme = ConvectionScheme::upwind;
  double conductivity = 0.0;  // k_g [W/(m K)]
};

Scene case_scene(const std::string& file, std::vector<std::string> sets, const Case& c) {
  char k[64];
  std::snprintf(k, sizeof k, "gas.conductivity=%.10g", c.conductivity);
  sets.insert(sets.end(), {"grid.cells=[1, 1, " + std::to_string(c.cells) + "]",
                           "gas_energy.convection_scheme=" + thermal::to_string(c.scheme), k});
  return Scene::from_file(file, sets);
}

// The exact solution, evaluated without overflow: exp(a) erfc(b) = exp(a + log erfc(b)). Its
// diffusivity uses the same closure as the solver (GasThermalProperties::k_eff_over_k_g).
struct Front {
  double u = 0.0, D = 0.0, T_in = 0.0, T_0 = 0.0;
  double operator()(double z, double t) const {
    const double s = 2.0 * std::sqrt(D * t);
    const double theta = 0.5 * (gsl_sf_erfc((z - u * t) / s) + std::exp(u * z / D + gsl_sf_log_erfc((z + u * t) / s)));
    return T_0 + (T_in - T_0) * theta;
  }
};

Front exact_front(const Scene& scene, const thermal::GasThermalProperties& props) {
  const double eps = scene.real("t05.porosity");
  return {scene.real("boundary.z_min.velocity") / eps,
          props.conductivity * props.k_eff_over_k_g(eps) / (props.density * props.heat_capacity),
          scene.real("boundary.z_min.temperature"), scene.real("gas.initial_temperature")};
}

// ---- Solve ------------------------------------------------------------------------------------------------
// The solver needs, per step, the gas flux G = eps u on the faces and the porosity before and
// after the step (EnergyInput). Here both are uniform and constant: G = U on every z-face (continuity
// with constant eps), zero on the walls. The time step is t05.cfl of the limit the solver computes
// for this flux (it would refuse a larger one), adjusted so that whole steps end exactly at time.end.
struct Run {
  std::vector<double> z, T;  // cell centres [m], temperatures [K]
  double l1 = 0.0;           // mean |T - T_exact| over the cells [K]
  double linf = 0.0;         // max |T - T_exact| [K]
  double t_min = 0.0, t_max = 0.0;
  long steps = 0;
  double dt = 0.0, wall_s = 0.0;
};

Run solve(const Scene& scene) {
  WallTimer timer;
  const grid::Grid g = gas::grid_from_scene(scene);
  const thermal::GasEnergySolver solver = thermal::GasEnergySolver::from_scene(scene, g);
  Field eps(g, Location::cell, scene.real("t05.porosity")), T(g, Location::cell, scene.real("gas.initial_temperature"));
  FaceVector G(g, 0.0);
  G.w.fill(scene.real("boundary.z_min.velocity"));
  thermal::EnergyInput in;
  in.flux = &G;
  in.eps_old = &eps;
  in.eps_new = &eps;

  Run r;
  const double end = scene.real("time.end"), limit = solver.stable_dt(G, eps);
  r.steps = static_cast<long>(std::ceil(end / (scene.real("t05.cfl") * limit)));
  r.dt = end / static_cast<double>(r.steps);
  for (long s = 0; s < r.steps; ++s) solver.step(T, r.dt, in);

  // ---- Post-process: the error against the exact solution at the cell centres
  const Front exact = exact_front(scene, solver.properties());
  const int n = g.nz();
  for (int k = 0; k < n; ++k) {
    const double z = g.zc(k), e = std::fabs(T(0, 0, k) - exact(z, end));
    r.z.push_back(z);
    r.T.push_back(T(0, 0, k));
    r.l1 += e / n;
    r.linf = std::max(r.linf, e);
  }
  r.t_min = T.min();
  r.t_max = T.max();
  r.wall_s = timer.seconds();
  return r;
}

// ---- Output -------------------------------------------------------------------------------------------------
// The profiles on the scene's own grid against the exact front (one colour per scheme), and the L1
// error against wall time for both gases (the same colour per scheme, dashed for the conducting gas).
using Study = std::map<ConvectionScheme, std::vector<Run>>;

int scheme_colour(ConvectionScheme s) { return 1 + static_cast<int>(s); }
const char* scheme_title(ConvectionScheme s) {
  switch (s) {
    case ConvectionScheme::upwind: return "first-order upwind";
    case ConvectionScheme::tvd_minmod: return "TVD, minmod limiter";
    case ConvectionScheme::tvd_van_leer: return "TVD, van Leer limiter";
    case ConvectionScheme::tvd_superbee: return "TVD, Superbee limiter";
  }
  return "?";
}

bool draw_profiles(const std::string& file, const std::vector<std::string>& sets, const Study& runs,
                   const std::vector<ConvectionScheme>& schemes, int cells, double k_g, const std::string& png) {
  const Scene sc = case_scene(file, sets, {cells, ConvectionScheme::upwind, k_g});
  const grid::Grid g = gas::grid_from_scene(sc);
  const Front exact = exact_front(sc, thermal::GasEnergySolver::from_scene(sc, g).properties());
  const double end = sc.real("time.end");
  Figure prof;
  char title[160];
  std::snprintf(title, sizeof title, "front at t = %g s, k_g = %g W/(m K), %d cells", end, k_g, cells);
  prof.title = title;
  prof.xlabel = "height z [m]";
  prof.ylabel = "gas temperature [K]";
  prof.key_position = "bottom right";
  prof.xrange = {std::max(0.0, exact.u * end - 0.05), exact.u * end + 0.05};
  Series ex{"exact (Ogata-Banks)", {}, {}, "lines", 0, 8};
  const double L = g.length(grid::Axis::z);
  for (int q = 0; q <= 2000; ++q) {
    ex.x.push_back(L * q / 2000.0);
    ex.y.push_back(exact(L * q / 2000.0, end));
  }
  prof.series.push_back(ex);
  for (auto s : schemes) prof.series.push_back(Series{scheme_title(s), runs.at(s)[1].z, runs.at(s)[1].T, "points", 0, scheme_colour(s)});
  return render_png(prof, png);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options ---------------------------------------------------------------------------------------------
    CLI::App app{"hotbed tutorial t05: a temperature front in a packed column, upwind vs TVD (paper Eqs. 6-7)"};
    tutorials::SceneCli cli;
    tutorials::add_scene_options(app, cli, T05_SCENE_FILE,
                                 "exit 1 unless: every profile within [T_in, T_0]; conducting gas: van Leer L1 <= 0.05 K "
                                 "(100/cells)^2 and order >= 1.7; paper gas: van Leer L1 <= upwind L1 / 2");
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t05", {});
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    if (scene.has("gas_energy.convection_scheme"))
      throw scene.error("gas_energy.convection_scheme", "t05 sets this itself, run by run", "leave it out; choose the schemes with t05.schemes");
    const std::string output = cli.output.empty() ? scene.string("output.directory") : cli.output;
    const int cells = static_cast<int>(scene.integers("grid.cells")[2]);
    const double L = scene.reals("domain.size")[2], eps = scene.real("t05.porosity"), end = scene.real("time.end");
    const double T_in = scene.real("boundary.z_min.temperature"), T_0 = scene.real("gas.initial_temperature");
    const double k_paper = scene.real("gas.conductivity"), k_resolved = scene.real("t05.resolved_conductivity");
    if (scene.string("boundary.z_min.type") != "velocity_inlet" || scene.string("boundary.z_max.type") != "pressure_outlet")
      throw scene.error("boundary.z_min.type", "the front enters through a velocity inlet at z_min and leaves at z_max",
                        "boundary.z_min.type = \"velocity_inlet\", boundary.z_max.type = \"pressure_outlet\"");
    if (cells < 8) throw scene.error("grid.cells", "the coarsest grid (grid.cells[2] / 2) needs 4 cells at least", "grid.cells[2] >= 8");
    const double travel = scene.real("boundary.z_min.velocity") / eps * end;
    if (travel > 0.8 * L)
      throw scene.error("time.end", "the front (u t = " + std::to_string(travel) + " m) would come closer than 20 % of the length to the outlet",
                        "a shorter time.end or a longer domain.size[2]");
    std::vector<ConvectionScheme> schemes;
    for (const std::string& name : scene.strings("t05.schemes")) schemes.push_back(thermal::parse_convection_scheme(name));
    auto has = [&](ConvectionScheme s) { return std::find(schemes.begin(), schemes.end(), s) != schemes.end(); };
    if (!has(ConvectionScheme::upwind) || !has(ConvectionScheme::tvd_van_leer))
      throw scene.error("t05.schemes", "the check compares upwind with tvd_van_leer", "a list holding both");
    make_directories(output);

    // ---- Every scheme on four grids, for both gases --------------------------------------------------------
    // The paper's gas (k_g = 0.0209 W/(m K)) has a physical front 4 sqrt(D t) wide, printed below in
    // cells of each grid: under-resolved on the coarse grids, so it behaves like a discontinuity
    // there. The conducting gas's front is ten times wider and resolved: the schemes show their
    // formal orders.
    const std::vector<int> grids = {cells / 2, cells, 2 * cells, 4 * cells};
    AtomicFile csv(output + "/t05_errors.csv");
    csv.stream() << "# t05: L1 and Linf error [K] of the front against Ogata-Banks, and wall time [s]\n"
                    "gas,k_g_W_per_mK,scheme,cells,dz_m,steps,dt_s,L1_K,Linf_K,T_min_K,T_max_K,wall_s\n";
    auto study = [&](double k_g, const std::string& tag) {
      Study runs;
      const Scene sc = case_scene(cli.scene_file, cli.sets, {cells, ConvectionScheme::upwind, k_g});
      const Front f = exact_front(sc, thermal::GasEnergySolver::from_scene(sc, gas::grid_from_scene(sc)).properties());
      const double width = 4.0 * std::sqrt(f.D * end);
      std::printf("\n%s gas: column %.3g m, eps %.2f, U %.2f m/s (u = %.3f m/s), k_g %.4g W/(m K), D = %.3e m^2/s, %g K into %g K, "
                  "t = %g s, %s in time\n  front width 4 sqrt(D t) = %.2f mm = %.1f to %.1f cells (%d to %d cells)\n",
                  tag.c_str(), L, eps, f.u * eps, f.u, k_g, f.D, T_in, T_0, end, sc.string("gas_energy.time_scheme").c_str(),
                  1e3 * width, width / (L / grids.front()), width / (L / grids.back()), grids.front(), grids.back());
      std::printf("%-14s %6s %7s %10s %10s %9s %9s %9s\n", "scheme", "cells", "steps", "L1 [K]", "Linf [K]", "order L1", "Tmin [K]", "wall [s]");
      for (auto s : schemes)
        for (std::size_t l = 0; l < grids.size(); ++l) {
          const Run r = solve(case_scene(cli.scene_file, cli.sets, {grids[l], s, k_g}));
          runs[s].push_back(r);
          char order[16] = "-";
          if (l) std::snprintf(order, sizeof order, "%.3f", std::log(runs[s][l - 1].l1 / r.l1) / std::log(2.0));
          std::printf("%-14s %6d %7ld %10.4e %10.4e %9s %9.4f %9.4f\n", thermal::to_string(s).c_str(), grids[l], r.steps, r.l1, r.linf,
                      order, r.t_min, r.wall_s);
          csv.stream() << tag << "," << k_g << "," << thermal::to_string(s) << "," << grids[l] << "," << L / grids[l] << "," << r.steps
                       << "," << r.dt << "," << r.l1 << "," << r.linf << "," << r.t_min << "," << r.t_max << "," << r.wall_s << "\n";
        }
      return runs;
    };
    WallTimer wall;
    Study sharp = study(k_paper, "paper");
    Study smooth = study(k_resolved, "conducting");
    const double wall_s = wall.seconds();
    csv.commit();

    // ---- Output: profiles and what accuracy costs ------------------------------------------------------------
    Figure cost;
    cost.title = "what accuracy costs: L1 error against wall time (4 grids per line)";
    cost.xlabel = "wall time of the run [s]";
    cost.ylabel = "L1 error, mean |T - T_exact| over the cells [K]";
    cost.logx = cost.logy = true;
    for (auto* runs : {&sharp, &smooth})
      for (auto s : schemes) {
        Series c{std::string(scheme_title(s)) + (runs == &sharp ? ", paper gas" : ", conducting gas"), {}, {}, "linespoints",
                 runs == &sharp ? 0 : 2, scheme_colour(s)};
        for (const auto& r : (*runs)[s]) {
          c.x.push_back(std::max(r.wall_s, 1e-6));
          c.y.push_back(r.l1);
        }
        cost.series.push_back(c);
      }
    const bool figs = draw_profiles(cli.scene_file, cli.sets, sharp, schemes, cells, k_paper, output + "/t05_profiles_paper.png") &&
                      draw_profiles(cli.scene_file, cli.sets, smooth, schemes, cells, k_resolved, output + "/t05_profiles_conducting.png") &&
                      render_png(cost, output + "/t05_cost.png");
    std::printf("\nwrote %s/t05_errors.csv%s; the 32 runs took %.2f s wall\n", output.c_str(),
                figs ? ", t05_profiles_paper.png, t05_profiles_conducting.png, t05_cost.png" : " (no figures)", wall_s);

    // ---- Check ------------------------------------------------------------------------------------------------
    // No scheme may leave [T_in, T_0] (no new extrema). For the conducting gas the van Leer error
    // on the scene's grid must be below a stated tolerance and its observed order between the two
    // finest grids at least 1.7; for the paper's gas, van Leer must beat upwind by 2x.
    bool bounded = true;
    const double lo = std::min(T_in, T_0), hi = std::max(T_in, T_0);
    for (auto* runs : {&sharp, &smooth})
      for (auto s : schemes)
        for (const auto& r : (*runs)[s]) bounded = bounded && r.t_min >= lo - 1e-9 && r.t_max <= hi + 1e-9;
    const auto& vl = smooth[ConvectionScheme::tvd_van_leer];
    const double tol = 0.05 * std::pow(100.0 / cells, 2.0);
    const double order = std::log(vl[2].l1 / vl[3].l1) / std::log(2.0);
    const double ratio = sharp[ConvectionScheme::tvd_van_leer][1].l1 / sharp[ConvectionScheme::upwind][1].l1;
    const bool ok = bounded && vl[1].l1 <= tol && order >= 1.7 && ratio <= 0.5;
    std::printf("check: conducting gas, van Leer L1 %.4e K (tolerance %.4e K), order %.3f (>= 1.7); paper gas, van Leer / "
                "upwind L1 = %.3f (<= 0.5); all profiles within [%g, %g] K: %s -> %s\n",
                vl[1].l1, tol, order, ratio, lo, hi, bounded ? "yes" : "NO", ok ? "PASS" : "FAIL");
    return cli.check && !ok ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t05_gas_energy: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t05_gas_energy: internal error: " << e.what() << "\n";
    return 3;
  }
}
