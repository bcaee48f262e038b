// hotbed tutorial t04 — gas flow between two plates: the gas solver, step by step, against an
// exact flow; the observed order of accuracy and what each refinement costs.
//
// What it shows
//   How hotbed's gas solver (lib/gas/gas_solver.h: the volume-averaged equations of paper Eqs. 1-2
//   on the staggered MAC grid of lib/grid) is built from a scene (gas::build_gas_solver), driven
//   (a momentum source, GasSolver::step, its own stable time step) and read back (the face
//   velocities, the pressure). The flow is plane Poiseuille flow, whose exact solution is a
//   parabola: the program runs the same scene on a sequence of grids, measures the error, the
//   observed order and the wall time. A second case, a channel with a velocity inlet and a
//   pressure outlet, gives the pressure drop.
//   Builds on: t00 (scene files, --set). Next: t05 (the gas energy equation on the same grid).
//
// Sample runs
//   t04_gas_flow                                   4 grids (8 .. 64 cells across), table and figures in t04-out/
//   t04_gas_flow --check                           what CTest runs: 3 grids, exit 1 if order or error is off
//   t04_gas_flow --set gas.viscosity=0.5           half the viscosity: twice the velocity, the same relative error
//   t04_gas_flow --set gas_solver.convection=upwind  the convection term vanishes here: the same answer
//   t04_gas_flow --set t04.levels=5                one more grid (128 cells: about 8x the wall time of 64)
//
// Equations
//   Periodic in x, a uniform body force G [N/m^3] along x (the same as a pressure gradient
//   -dp/dx = G), eps = 1, no-slip plates at z = 0 and z = H:
//       0 = G + mu d^2u/dz^2   =>   u(z) = G z (H - z) / (2 mu),   Q = G H^3 / (12 mu)   (per width).
//   The channel: the parabola of mean velocity U enters at x = 0, p = 0 at x = L; exact
//       dp/dx = -12 mu U / H^2.
//   The solver marches the unsteady equations; its viscous stress is explicit, so dt ~ h^2 (it
//   computes its own limit and refuses a larger step). We stop when max |du/dt| < t04.steady_tolerance:
//   a steady state of the projection scheme does not depend on dt, so what we measure is the
//   spatial error.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/gas/gas_scene.h"
#include "lib/gas/gas_solver.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "tutorials/common/scene_cli.h"

using namespace hotbed;

// ---- The tutorial's own scene keys ----------------------------------------------------------------
// A component of hotbed declares the scene keys it reads where it reads them, with HOTBED_SCENE_KEYS;
// this program does the same for the few numbers that belong to the tutorial and not to the gas
// solver. They are checked like every other key: a wrong type, an out-of-range value or a misspelt
// name stops the program before anything runs (exit code 2).
HOTBED_SCENE_KEYS({
    {.path = "t04.body_force", .type = KeyType::real, .unit = "N/m^3", .help = "uniform body force G along x that drives the periodic channel", .default_toml = "8.0", .range = Range::positive(), .section = "t04"},
    {.path = "t04.levels", .type = KeyType::integer, .unit = "-", .help = "number of grids; each doubles grid.cells[2]", .default_toml = "4", .range = Range::closed(2, 7), .section = "t04"},
    {.path = "t04.steady_tolerance", .type = KeyType::real, .unit = "m/s^2", .help = "steady state: max |du/dt| below this", .default_toml = "1e-6", .range = Range::positive(), .section = "t04"},
    {.path = "t04.channel_length", .type = KeyType::real, .unit = "m", .help = "length L of the channel with an inlet and an outlet", .default_toml = "0.5", .range = Range::positive(), .section = "t04"},
    {.path = "t04.mean_velocity", .type = KeyType::real, .unit = "m/s", .help = "mean velocity U of the parabola entering the channel", .default_toml = "0.6666666666666666", .range = Range::positive(), .section = "t04"},
})

namespace {

// ---- Set up ---------------------------------------------------------------------------------------
// gas::build_gas_solver reads domain, grid, gas and boundary keys and returns a solver with
// porosity 1 and the boundary conditions applied (false: no gravity; this flow has none). The
// body force enters as a momentum source on the x-faces: GasSolver::momentum_source() is the
// per-face force density [N/m^3] the solver adds to its momentum equation, the same slot the
// coupling later fills with the drag of the particles.
gas::GasSolver set_up_periodic(const Scene& scene) {
  gas::GasSolver gas = gas::build_gas_solver(scene, false);
  gas.momentum_source().u.fill(scene.real("t04.body_force"));
  return gas;
}

// ---- Solve ----------------------------------------------------------------------------------------
// GasSolver::step(dt) is one step of the projection scheme: momentum, then the pressure
// correction that makes the velocity divergence-free. It returns what the step did, among it
// max |u^{n+1} - u^n| / dt. stable_dt() is the solver's own limit (convective and viscous); we take
// 0.9 of it. The loop stops at the steady state.
struct Solve {
  long steps = 0;
  double dt = 0.0, wall_s = 0.0;
};

Solve solve_to_steady(gas::GasSolver& gas, double tolerance) {
  WallTimer wall;
  Solve s;
  s.dt = 0.9 * gas.stable_dt();
  for (;;) {
    const gas::StepInfo info = gas.step(s.dt);
    ++s.steps;
    if (!std::isfinite(info.max_velocity_change) || s.steps > 10000000)
      throw std::runtime_error("t04: no steady state (max |du/dt| = " + std::to_string(info.max_velocity_change) + ")");
    if (info.max_velocity_change < tolerance) break;
  }
  s.wall_s = wall.seconds();
  return s;
}

// ---- Post-process ---------------------------------------------------------------------------------
// The x-velocity lives on the x-faces of the MAC grid, at the heights of the cell centres zc(k).
// Two norms of the error against the parabola, both in m/s: the root mean square over the n faces
// across the channel (the discrete L2 norm) and the largest difference (the max norm); and the
// relative error of the flow rate Q = sum_k u_k h.
struct Level {
  int n = 0;
  double h = 0.0, l2 = 0.0, linf = 0.0, flow_rate_rel = 0.0;
  Solve solve;
  std::vector<double> z, u, u_exact;
};

Level measure(const gas::GasSolver& gas, const Scene& scene, const Solve& solve) {
  const grid::Grid& g = gas.grid();
  const double G = scene.real("t04.body_force"), mu = scene.real("gas.viscosity"), H = g.length(grid::Axis::z);
  Level L;
  L.n = g.nz();
  L.h = g.dz();
  L.solve = solve;
  double sum2 = 0.0, q = 0.0;
  for (int k = 0; k < g.nz(); ++k) {
    const double z = g.zc(k), exact = G * z * (H - z) / (2.0 * mu), u = gas.velocity().u(0, 0, k);
    L.z.push_back(z);
    L.u.push_back(u);
    L.u_exact.push_back(exact);
    sum2 += (u - exact) * (u - exact);
    L.linf = std::max(L.linf, std::fabs(u - exact));
    q += u * g.dz();
  }
  L.l2 = std::sqrt(sum2 / g.nz());
  const double q_exact = G * H * H * H / (12.0 * mu);
  L.flow_rate_rel = std::fabs(q - q_exact) / q_exact;
  return L;
}

// ---- The channel with an inlet and an outlet -------------------------------------------------------
// The same scene with other boundaries. gas::gas_setup_from_scene returns everything the solver
// is built from — grid, properties, boundary conditions, options — so a program can change a piece
// before it builds the solver: here the inlet gets the exact parabola as a velocity profile
// (BoundaryCondition::velocity, a function of position and time) instead of the uniform velocity a
// scene can give. The pressure gradient is read from the plane-averaged pressure along x.
struct Channel {
  int nx = 0, nz = 0;
  double dpdx = 0.0, dpdx_exact = 0.0, rel = 0.0;
  Solve solve;
};

Channel run_channel(const std::string& file, std::vector<std::string> sets, int nz) {
  // Square cells of the same h as the periodic grid of nz cells; L must hold whole cells.
  Scene probe = Scene::from_file(file, sets);
  const double H = probe.reals("domain.size")[2], h = H / nz, L = probe.real("t04.channel_length");
  const int nx = std::max(2, static_cast<int>(std::lround(L / h)));
  sets.insert(sets.end(), {"boundary.x_min.type=velocity_inlet", "boundary.x_max.type=pressure_outlet",
                           "domain.size=[" + std::to_string(nx * h) + ", " + std::to_string(h) + ", " + std::to_string(H) + "]",
                           "grid.cells=[" + std::to_string(nx) + ", 1, " + std::to_string(nz) + "]"});
  const Scene scene = Scene::from_file(file, sets);
  const double U = scene.real("t04.mean_velocity"), mu = scene.real("gas.viscosity");
  auto parabola = [U, H](double z) { return 6.0 * U * z * (H - z) / (H * H); };

  gas::GasSetup setup = gas::gas_setup_from_scene(scene, false);
  gas::BoundaryCondition& inlet = setup.boundaries[static_cast<int>(grid::Side::x_min)];
  inlet.superficial_velocity = U;
  inlet.velocity = [parabola](const std::array<double, 3>& x, double) { return std::array<double, 3>{parabola(x[2]), 0.0, 0.0}; };
  gas::GasSolver gas(setup.grid, setup.properties, setup.boundaries, setup.options);
  for (int k = 0; k < nz; ++k)  // start from the developed flow: only the pressure has to settle
    for (int i = 0; i <= nx; ++i) gas.velocity().u(i, 0, k) = parabola(setup.grid.zc(k));
  gas.apply_boundary_conditions(0.0);

  Channel c;
  c.nx = nx;
  c.nz = nz;
  c.solve = solve_to_steady(gas, scene.real("t04.steady_tolerance"));
  const std::vector<double> p = gas.modified_pressure_profile(grid::Axis::x);
  c.dpdx = (p.back() - p.front()) / (setup.grid.xc(nx - 1) - setup.grid.xc(0));
  c.dpdx_exact = -12.0 * mu * U / (H * H);
  c.rel = std::fabs(c.dpdx / c.dpdx_exact - 1.0);
  return c;
}

// ---- Output ---------------------------------------------------------------------------------------
// A CSV of the study and two figures: the error against the cell size h, with a line of slope 2,
// and the error against the wall time it cost; and the finest profile against the parabola.
void write_outputs(const std::vector<Level>& levels, const std::string& dir) {
  std::string csv = "# t04: plane Poiseuille flow; errors in m/s against u = G z (H - z) / (2 mu)\n"
                    "cells_across,h_m,u_l2_m_per_s,u_linf_m_per_s,flow_rate_rel,steps,dt_s,wall_s\n";
  char line[200];
  for (const Level& L : levels) {
    std::snprintf(line, sizeof line, "%d,%.6g,%.6e,%.6e,%.6e,%ld,%.6e,%.4f\n", L.n, L.h, L.l2, L.linf, L.flow_rate_rel,
                  L.solve.steps, L.solve.dt, L.solve.wall_s);
    csv += line;
  }
  write_file_atomic(dir + "/convergence.csv", csv);

  Figure byh, bywall;
  byh.title = "error against cell size";
  byh.xlabel = "cell size h [m]";
  byh.ylabel = "error of u [m/s]";
  bywall.title = "error against what it cost";
  bywall.xlabel = "wall time to the steady state [s]";
  bywall.ylabel = byh.ylabel;
  byh.logx = byh.logy = bywall.logx = bywall.logy = true;
  byh.key_position = bywall.key_position = "bottom right";
  Series l2{"L2 norm (rms over the faces)", {}, {}, "linespoints", 0, 1}, li{"max norm (on the L2 line: the error is a uniform shift)", {}, {}, "linespoints", 3, 2};
  Series l2w = l2, liw = li;
  for (const Level& L : levels) {
    l2.x.push_back(L.h), l2.y.push_back(L.l2), li.x.push_back(L.h), li.y.push_back(L.linf);
    l2w.x.push_back(std::max(L.solve.wall_s, 1e-4)), l2w.y.push_back(L.l2);
    liw.x.push_back(std::max(L.solve.wall_s, 1e-4)), liw.y.push_back(L.linf);
  }
  const Level& c = levels.front();
  Series slope{"slope 2", {c.h, levels.back().h}, {0.5 * c.l2, 0.5 * c.l2 * std::pow(levels.back().h / c.h, 2.0)}, "lines", 2, 8};
  byh.series = {l2, li, slope};
  bywall.series = {l2w, liw};
  render_png_multiplot({byh, bywall}, 1, 2, dir + "/convergence.png", 1200, 500);

  const Level& f = levels.back();
  Figure prof;
  prof.title = "velocity across the channel, " + std::to_string(f.n) + " cells";
  prof.xlabel = "u [m/s]";
  prof.ylabel = "z [m]";
  prof.key_position = "bottom right";
  prof.series = {{"exact: G z (H - z) / (2 mu)", f.u_exact, f.z, "lines", 0, 8}, {"hotbed (x-faces)", f.u, f.z, "points", 0, 1}};
  render_png(prof, dir + "/profile.png");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options --------------------------------------------------------------------------------
    // The command line of t09-t13 (tutorials/common/scene_cli.h): a scene file, --set key=value,
    // --output, --check. --check runs three grids (t04.levels=3), ahead of your own --set.
    CLI::App app{"t04: plane Poiseuille flow with the hotbed gas solver; observed order and cost"};
    tutorials::SceneCli cli;
    tutorials::add_scene_options(app, cli, T04_SCENE_FILE,
                                 "run 3 grids and exit 1 unless the observed order of the L2 error >= 1.8, its finest value "
                                 "< 2e-3 u_max and the channel's dp/dx within 2 % of -12 mu U / H^2");
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t04", {"t04.levels=3"});

    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    const std::string output = cli.output.empty() ? scene.string("output.directory") : cli.output;
    const long levels = scene.integer("t04.levels");
    const long n0 = scene.integers("grid.cells")[2];
    const double G = scene.real("t04.body_force"), mu = scene.real("gas.viscosity"), H = scene.reals("domain.size")[2];
    const double u_max = G * H * H / (8.0 * mu);
    if (scene.string("boundary.x_min.type") != "periodic")
      throw scene.error("boundary.x_min.type", "the study is the periodic channel", "\"periodic\" (the channel with an inlet is the second case)");
    make_directories(output);

    // ---- The study: the same scene on each grid ---------------------------------------------------
    // Each grid is the scene with one more --set, grid.cells = [1, 1, n]: nothing else changes.
    std::vector<Level> study;
    for (long l = 0; l < levels; ++l) {
      const long n = n0 << l;
      std::vector<std::string> sets = cli.sets;
      sets.push_back("grid.cells=[1, 1, " + std::to_string(n) + "]");
      const Scene level_scene = Scene::from_file(cli.scene_file, sets);
      gas::GasSolver gas = set_up_periodic(level_scene);
      const Solve solve = solve_to_steady(gas, level_scene.real("t04.steady_tolerance"));
      study.push_back(measure(gas, level_scene, solve));
      std::printf("  %3ld cells across: %7ld steps of dt = %.4e s (0.9 of the solver's limit), %.3f s wall\n", n, solve.steps,
                  solve.dt, solve.wall_s);
    }

    // The table: the observed order p = log(e_k / e_{k+1}) / log 2 between successive grids.
    std::printf("\nu_max = G H^2 / (8 mu) = %.4g m/s\n%6s %10s %12s %6s %12s %6s %12s %8s %9s\n", u_max, "cells", "h [m]",
                "L2 [m/s]", "order", "max [m/s]", "order", "Q rel. err.", "steps", "wall [s]");
    for (std::size_t k = 0; k < study.size(); ++k) {
      const Level& L = study[k];
      char p2[16] = "-", pi[16] = "-";
      if (k) {
        std::snprintf(p2, sizeof p2, "%.2f", std::log(study[k - 1].l2 / L.l2) / std::log(2.0));
        std::snprintf(pi, sizeof pi, "%.2f", std::log(study[k - 1].linf / L.linf) / std::log(2.0));
      }
      std::printf("%6d %10.5g %12.4e %6s %12.4e %6s %12.4e %8ld %9.3f\n", L.n, L.h, L.l2, p2, L.linf, pi, L.flow_rate_rel,
                  L.solve.steps, L.solve.wall_s);
    }
    const Level& fine = study.back();
    const double order = std::log(study[study.size() - 2].l2 / fine.l2) / std::log(2.0);
    std::printf("\nfinest grid profile (z [m], u [m/s], exact [m/s]), every %zu-th face:\n", fine.z.size() / 4);
    for (std::size_t k = 0; k < fine.z.size(); k += fine.z.size() / 4)
      std::printf("  %.6f  %.6f  %.6f\n", fine.z[k], fine.u[k], fine.u_exact[k]);

    // ---- The channel -----------------------------------------------------------------------------
    const Channel ch = run_channel(cli.scene_file, cli.sets, 16);
    std::printf("\nchannel %d x %d cells (L = %.3g m, inlet parabola): dp/dx = %.4f Pa/m, exact %.4f Pa/m, relative error %.3e "
                "(%ld steps, %.2f s)\n",
                ch.nx, ch.nz, scene.real("t04.channel_length"), ch.dpdx, ch.dpdx_exact, ch.rel, ch.solve.steps, ch.solve.wall_s);

    write_outputs(study, output);
    std::printf("wrote %s/convergence.csv, convergence.png, profile.png\n", output.c_str());

    // ---- Check -----------------------------------------------------------------------------------
    // Against the exact solutions: second order (>= 1.8), the finest L2 error below 0.2 % of u_max,
    // the channel's pressure gradient within 2 % of -12 mu U / H^2.
    const bool ok_order = order >= 1.8, ok_error = fine.l2 < 2e-3 * u_max, ok_channel = ch.rel < 0.02;
    std::printf("check: order %.3f (>= 1.8) %s; finest L2 %.3e m/s (< %.3e) %s; channel dp/dx error %.4f (< 0.02) %s\n", order,
                ok_order ? "ok" : "FAIL", fine.l2, 2e-3 * u_max, ok_error ? "ok" : "FAIL", ch.rel, ok_channel ? "ok" : "FAIL");
    return cli.check && !(ok_order && ok_error && ok_channel) ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t04_gas_flow: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t04_gas_flow: internal error: " << e.what() << "\n";
    return 3;
  }
}
