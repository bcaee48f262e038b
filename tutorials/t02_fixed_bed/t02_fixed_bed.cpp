// hotbed tutorial t02 — the heated fixed bed: the paper's Figures 1 and 2, exactly, and how a
// solver is verified against them.
//
// What it shows
//   The paper (Section 3) checks its CFD-DEM heat transfer on a fixed bed with an exact answer:
//   cold particles (T0 = 273 K) heated by a hot gas (T_in = 373 K) entering at z = 0,
//       eps rho_g C_pg (dT_g/dt + u dT_g/dz) = h a_s (T_p - T_g)                 (paper Eq. 12)
//       (1 - eps) rho_p C_pp dT_p/dt       = h a_s (T_g - T_p) + (1 - eps) q   (paper Eq. 13)
//   with a_s = 6 (1 - eps)/d and u = U/eps the interstitial velocity. In the dimensionless
//       xi  = h a_s z / (rho_g C_pg U)                  transfer units from the inlet
//       eta = h a_s (t - z/u) / ((1 - eps) rho_p C_pp)  time after the gas front passed
//   the gas is at theta_g = J(xi, eta) and the particles at theta_p = 1 - J(eta, xi), with the
//   Anzelius/Schumann function J(x, y) = P[N_x <= N_y] of two Poisson variables; heat production
//   adds the terms docs/fixed_bed.md derives, including the bed ahead of the gas front heating up
//   uniformly (the paper's "gas" is water-like and stores as much heat as the particles: its holdup
//   gamma matters). hotbed's API for it (verification/fixed_bed/):
//     fixed_bed::FixedBedProblem     the dimensional bed; .temperatures(z, t) is the exact solution
//     fixed_bed::mol_solve_at_time   an independent method-of-lines solver sharing no code with it
//     fixed_bed::fixed_bed_theta     the exact solution in (xi, eta), for the convergence study
//   The program draws the axial profiles of both phases at several times without (Fig. 1) and
//   with (Fig. 2) heat production, the exact solution as lines and the method of lines as symbols,
//   as the paper overlays its CFD-DEM on the semi-analytical model; then the inlet velocity the
//   paper does not give; then how the method of lines converges.
//   Builds on: t00 (scene files, --set), t01 (h comes from a Nusselt closure). Next: t03 (the
//   fluidized bed's equilibrium) or t08 (the coupled fixed bed, CFD-DEM against this solution).
//
// Sample runs
//   t02_fixed_bed                                               figures and tables in t02-out/
//   t02_fixed_bed --check                                       what CTest runs: exit 1 on a failed check
//   t02_fixed_bed --set boundary.z_min.velocity=0.02            another inlet velocity
//   t02_fixed_bed --set particles.heat_production=3e7           more heat in the Fig. 2 case
//   t02_fixed_bed --set closures.nusselt=wakao_kaguei_1982      another correlation for h
//
// The check (--check)
//   At every time of fixed_bed.times and every node of the method-of-lines grid (fixed_bed.mol_cells,
//   800 in the scene), both phases of the two solutions must agree within 1e-4 in
//   theta = (T - T0)/(T_in - T0); and on refinement the method of lines' largest error must fall
//   with an observed order of at least 1.8 (its trapezoidal rule is second order). Exit 1 otherwise.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "closures/nusselt.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "tutorials/common/scene_cli.h"
#include "verification/fixed_bed/fixed_bed_problem.h"
#include "verification/fixed_bed/mol_solver.h"
#include "verification/fixed_bed/schumann.h"

using namespace hotbed;
using namespace hotbed::fixed_bed;

namespace {

// ---- Set up --------------------------------------------------------------------------------------
// The scene's keys become a FixedBedProblem, a struct of plain numbers: problem_from_scene makes the
// mapping `hotbed fixed-bed` also uses (the bed length is the domain's height, the voidage
// fixed_bed.porosity, the inlet boundary.z_min, q particles.heat_production). The velocity and q are
// then set per figure. h is not in the paper either: unless fixed_bed.h gives it, it comes from
// the Nusselt closure the scene names (closures.nusselt, Gunn's paper Eq. 9 in the scene) at the
// bed's voidage, Re = rho_g d U / mu (U superficial) and Pr = mu C_pg / k_g.
struct HeatTransfer {
  double Re = 0.0, Pr = 0.0, Nu = 0.0;
  std::string source;  // "fixed_bed.h" or the closure's name
};

FixedBedProblem bed_from_scene(const Scene& scene, double U, double q, HeatTransfer* ht = nullptr) {
  FixedBedProblem p = problem_from_scene(scene);  // every field but h
  p.superficial_velocity = U;
  p.heat_production = q;
  HeatTransfer h;
  if (scene.has("fixed_bed.h")) {
    p.h = scene.real("fixed_bed.h");
    h.source = "fixed_bed.h";
  } else {
    const double mu = scene.real("gas.viscosity"), k_g = scene.real("gas.conductivity");
    const auto closure = Registry<closures::NusseltClosure>::instance().create(scene.string("closures.nusselt"));
    h.Re = p.gas_density * p.diameter * U / mu;
    h.Pr = mu * p.gas_heat_capacity / k_g;
    h.Nu = closure->Nu(p.porosity, h.Re, h.Pr);
    h.source = closure->name();
    p.h = closures::heat_transfer_coefficient(h.Nu, k_g, p.diameter);
  }
  p.validate();
  if (ht) *ht = h;
  return p;
}

double theta(double T, const FixedBedProblem& p) {
  return (T - p.initial_temperature) / (p.inlet_temperature - p.initial_temperature);
}

// ---- Solve ---------------------------------------------------------------------------------------
// One figure: profiles of both phases at several times. The exact solution is evaluated at 201
// heights with p.temperatures(z, t). The method of lines solves in (xi, eta) on fixed_bed.mol_cells
// cells, every node at the same physical time t (node i at eta_i = t_eta - gamma xi_i:
// mol_solve_at_time). The largest difference over nodes, times and phases is what --check asserts.
struct ProfileRun {
  double max_difference = 0.0;  // max |theta_MOL - theta_exact| [-]
  double wall_exact = 0.0, wall_mol = 0.0;  // s
};

ProfileRun solve_profiles(const FixedBedProblem& p, const std::vector<double>& times, int cells,
                          const std::string& title, const std::string& stem) {
  ProfileRun run;
  Figure fig;
  fig.title = title;
  fig.xlabel = "height z [m]";
  fig.ylabel = "dimensionless temperature (T - T0) / (T_in - T0) [-]";
  fig.xrange = {0.0, p.length};
  fig.width_px = 1000;
  fig.height_px = 700;
  AtomicFile csv(stem + ".csv");
  csv.stream() << "# " << title << "\nsource,t_s,z_m,theta_g,theta_p\n";
  const int colors[] = {1, 2, 3, 4, 6, 7, 8};  // one colour per time (5, the yellow, is hard to see)
  double ymax = 1.0;
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    char label[64];
    std::snprintf(label, sizeof label, "t = %g s", t);
    Series g{label, {}, {}, "lines", 1, colors[k % 7]};
    Series s{"", {}, {}, "lines", 2, colors[k % 7]};
    WallTimer ta;
    for (int i = 0; i <= 200; ++i) {
      const double z = p.length * i / 200.0;
      const auto T = p.temperatures(z, t);
      g.x.push_back(z), g.y.push_back(theta(T.gas, p));
      s.x.push_back(z), s.y.push_back(theta(T.particle, p));
      csv.stream() << "exact," << t << "," << z << "," << g.y.back() << "," << s.y.back() << "\n";
      ymax = std::max({ymax, g.y.back(), s.y.back()});
    }
    run.wall_exact += ta.seconds();

    MolSettings ms;
    ms.xi_max = p.xi(p.length);
    ms.cells = cells;
    ms.sigma = p.particle_excess() / (p.inlet_temperature - p.initial_temperature);
    ms.gamma = p.gamma();
    WallTimer tm;
    const MolSolution m = mol_solve_at_time(ms, p.t_eta(t));
    run.wall_mol += tm.seconds();
    Series mg{k == 0 ? "method of lines, gas" : "", {}, {}, "points", 0, colors[k % 7]};
    Series mp{k == 0 ? "method of lines, particles" : "", {}, {}, "points", 0, colors[k % 7]};
    for (size_t i = 0; i < m.xi.size(); ++i) {
      const double z = m.xi[i] / ms.xi_max * p.length;
      const auto T = p.temperatures(z, t);
      run.max_difference = std::max({run.max_difference, std::fabs(m.gas[i] - theta(T.gas, p)),
                                     std::fabs(m.particle[i] - theta(T.particle, p))});
      csv.stream() << "mol," << t << "," << z << "," << m.gas[i] << "," << m.particle[i] << "\n";
      if (i % std::max<size_t>(1, m.xi.size() / 25) == 0) {
        mg.x.push_back(z), mg.y.push_back(m.gas[i]);
        mp.x.push_back(z), mp.y.push_back(m.particle[i]);
      }
    }
    fig.series.insert(fig.series.end(), {g, s, mg, mp});
  }
  csv.commit();
  fig.yrange = {0.0, 1.3 * ymax};  // room for the key above the profiles
  render_png(fig, stem + ".png");
  return run;
}

// The inlet velocity the paper left out (docs/theory.md, erratum 7): the profiles at one time for
// U/2, U and 2U. The front speed 1/(1/u + (1 - eps) rho_p C_pp / (rho_g C_pg U)) is proportional
// to U; h grows with U more slowly (the exponent printed is measured from the closure, not assumed),
// so xi(L) falls and the front widens as the gas speeds up.
void compare_velocities(const Scene& scene, double U, double t, const std::string& stem) {
  Figure fig;
  char title[160];
  std::snprintf(title, sizeof title, "the inlet velocity (not given in the paper): profiles at t = %g s, no heat production", t);
  fig.title = title;
  fig.xlabel = "height z [m]";
  fig.ylabel = "dimensionless temperature (T - T0) / (T_in - T0) [-]";
  fig.width_px = 1000;
  fig.height_px = 700;
  std::printf("\n3. The inlet velocity, at t = %g s without heat production\n"
              "   U [m/s]   h [W/m2K]   xi(L)    gamma   front [m/s]   z(theta_p = 1/2) [m]\n", t);
  double ymax = 1.0, h_lo = 0.0, h_hi = 0.0;
  int color = 1;
  for (double f : {0.5, 1.0, 2.0}) {
    const FixedBedProblem p = bed_from_scene(scene, f * U, 0.0);
    fig.xrange = {0.0, p.length};
    char label[64];
    std::snprintf(label, sizeof label, "U = %g m/s: gas", f * U);
    Series g{label, {}, {}, "lines", 1, color};
    std::snprintf(label, sizeof label, "U = %g m/s: particles", f * U);
    Series s{label, {}, {}, "lines", 2, color};
    double z_half = NAN, prev = 1.0;
    for (int i = 0; i <= 200; ++i) {
      const double z = p.length * i / 200.0;
      const auto T = p.temperatures(z, t);
      g.x.push_back(z), g.y.push_back(theta(T.gas, p));
      s.x.push_back(z), s.y.push_back(theta(T.particle, p));
      ymax = std::max({ymax, g.y.back(), s.y.back()});
      if (std::isnan(z_half) && prev >= 0.5 && s.y.back() < 0.5) z_half = z;
      prev = s.y.back();
    }
    std::printf("   %7.4g   %9.1f   %6.2f   %6.4f   %11.5f   %8.3f\n", f * U, p.h, p.xi(p.length), p.gamma(),
                p.thermal_front_speed(), z_half);
    if (f == 0.5) h_lo = p.h;
    if (f == 2.0) h_hi = p.h;
    fig.series.insert(fig.series.end(), {g, s});
    ++color;
  }
  std::printf("   h grows like U^%.2f between U/2 and 2U; the front speed like U^1\n", std::log(h_hi / h_lo) / std::log(4.0));
  fig.yrange = {0.0, 1.3 * ymax};
  render_png(fig, stem + ".png");
}

// ---- Convergence ---------------------------------------------------------------------------------
// How the method of lines' error falls on refinement, in dimensionless form (xi_L = 10 transfer
// units, eta = 5, sigma = 0.1 and the bed's gamma): cells 20, 40, ..., 320, the error the largest
// |theta_MOL - theta_exact| over the nodes (the maximum norm, dimensionless like theta). The exact
// value is fixed_bed_theta(xi, eta, sigma, gamma); the observed order between two levels is
// log(e_coarse / e_fine) / log 2.
struct Convergence {
  std::vector<double> dxi, gas, particle;
  double observed() const { return std::log(gas[gas.size() - 2] / gas.back()) / std::log(2.0); }
};

Convergence convergence_study(double gamma, const std::string& dir) {
  Convergence c;
  const double xi_max = 10.0, eta = 5.0, sigma = 0.1;
  std::printf("\n4. Convergence of the method of lines (xi_L = %g, eta = %g, sigma = %g, gamma = %.4f)\n"
              "   cells   dxi        max gas error  order   max particle error  order   wall [s]\n", xi_max, eta, sigma, gamma);
  std::string csv = "# t02: method-of-lines error (maximum norm over the nodes, dimensionless theta)\ncells,dxi,linf_gas,linf_particle,wall_s\n";
  for (int k = 0; k < 5; ++k) {
    MolSettings m;
    m.xi_max = xi_max;
    m.cells = 20 << k;
    m.sigma = sigma;
    m.gamma = gamma;
    WallTimer w;
    const MolSolution sol = mol_solve_at_eta(m, eta);
    const double wall = w.seconds();
    double eg = 0.0, ep = 0.0;
    for (size_t i = 0; i < sol.xi.size(); ++i) {
      const Theta a = fixed_bed_theta(sol.xi[i], sol.eta[i], sigma, gamma);
      eg = std::max(eg, std::fabs(sol.gas[i] - a.gas));
      ep = std::max(ep, std::fabs(sol.particle[i] - a.particle));
    }
    c.dxi.push_back(xi_max / m.cells), c.gas.push_back(eg), c.particle.push_back(ep);
    char line[160];
    if (k == 0)
      std::snprintf(line, sizeof line, "   %5d   %-9.5g  %.3e      -       %.3e           -       %.4f\n", m.cells, c.dxi.back(), eg, ep, wall);
    else
      std::snprintf(line, sizeof line, "   %5d   %-9.5g  %.3e      %.3f   %.3e           %.3f   %.4f\n", m.cells, c.dxi.back(), eg,
                    std::log(c.gas[k - 1] / eg) / std::log(2.0), ep, std::log(c.particle[k - 1] / ep) / std::log(2.0), wall);
    std::cout << line;
    std::snprintf(line, sizeof line, "%d,%.6g,%.6e,%.6e,%.6f\n", m.cells, c.dxi.back(), eg, ep, wall);
    csv += line;
  }
  write_file_atomic(dir + "/mol_convergence.csv", csv);
  Figure f;
  f.title = "method of lines against the exact solution: error on refinement";
  f.xlabel = "cell width in transfer units dxi [-]";
  f.ylabel = "max over the nodes of |theta_MOL - theta_exact| (maximum norm) [-]";
  f.logx = f.logy = true;
  f.key_position = "bottom right";
  f.series.push_back({"gas", c.dxi, c.gas, "linespoints", 1, 1});
  f.series.push_back({"particles", c.dxi, c.particle, "linespoints", 2, 2});
  const double a = 3.0 * c.gas.back() / (c.dxi.back() * c.dxi.back());  // drawn 3 x above the gas curve
  f.series.push_back({"slope 2 (error ~ dxi^2), for reference", {c.dxi.front(), c.dxi.back()},
                      {a * c.dxi.front() * c.dxi.front(), a * c.dxi.back() * c.dxi.back()}, "lines", 3, 8});
  render_png(f, dir + "/mol_convergence.png");
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options ------------------------------------------------------------------------------
    // The command line t09-t13 share (tutorials/common/scene_cli.h): the scene file, --set, --output,
    // --check. One option of this tutorial's own: the time of the velocity comparison.
    CLI::App app{"t02: the paper's heated fixed bed (Figs. 1-2), exact solution against the method of lines"};
    tutorials::SceneCli cli;
    double t_compare = 15.0;
    tutorials::add_scene_options(app, cli, T02_SCENE_FILE,
                                 "exit 1 unless the two solutions agree within 1e-4 in theta at every node and time "
                                 "and the method of lines converges with order >= 1.8");
    app.add_option("--compare-time", t_compare, "time of the inlet-velocity comparison [s]")->check(CLI::Range(0.001, 1.0e4));
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t02", {});
    WallTimer wall;

    // ---- Set up ---------------------------------------------------------------------------------
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    const std::string out = cli.output.empty() ? scene.string("output.directory") : cli.output;
    const double U = scene.real("boundary.z_min.velocity"), q = scene.real("particles.heat_production");
    const std::vector<double> times = scene.reals("fixed_bed.times");
    const int cells = static_cast<int>(scene.integer("fixed_bed.mol_cells"));
    if (!(U > 0.0)) throw scene.error("boundary.z_min.velocity", "the fixed bed needs gas flowing in", "> 0 m/s");
    if (cells < 10) throw scene.error("fixed_bed.mol_cells", "too few cells to compare with", ">= 10");
    if (times.empty()) throw scene.error("fixed_bed.times", "no profile time given", "one or more times >= 0 s");
    if (scene.real("boundary.z_min.temperature") == scene.real("particles.initial_temperature"))
      throw scene.error("boundary.z_min.temperature", "equals particles.initial_temperature: theta is undefined",
                        "an inlet temperature other than T0");
    make_directories(out);
    HeatTransfer ht;
    const FixedBedProblem bed = bed_from_scene(scene, U, q, &ht);
    std::printf("1. The bed: L = %g m, eps = %.5g, d = %g m, a_s = %.4g 1/m, U = %g m/s (u = %.4g m/s)\n", bed.length,
                bed.porosity, bed.diameter, bed.specific_area(), U, bed.interstitial_velocity());
    if (ht.source == "fixed_bed.h")
      std::printf("   h = %.1f W/(m^2 K) given (fixed_bed.h)\n", bed.h);
    else
      std::printf("   h = %.1f W/(m^2 K) from %s at Re = %.4g, Pr = %.4g: Nu = %.4g\n", bed.h, ht.source.c_str(), ht.Re,
                  ht.Pr, ht.Nu);
    std::printf("   xi(L) = %.3f transfer units, gamma = %.4f, eta/t = %.4f 1/s, thermal front %.5f m/s\n", bed.xi(bed.length),
                bed.gamma(), bed.t_eta(1.0), bed.thermal_front_speed());

    // ---- Solve: Figure 1 (no heat production) and Figure 2 (the scene's q) -----------------------
    double worst = 0.0;
    std::vector<double> qs = {0.0};
    if (q > 0.0) qs.push_back(q);
    for (double qq : qs) {
      const FixedBedProblem p = bed_from_scene(scene, U, qq);
      const std::string which = qq == 0.0 ? "fig1_no_heat_production" : "fig2_heat_production";
      char title[256];
      std::snprintf(title, sizeof title, "%s: U = %g m/s, h = %.0f W/(m2 K), q = %g W/m3; solid gas, dashed particles",
                    qq == 0.0 ? "Fig. 1 style" : "Fig. 2 style", U, p.h, qq);
      const ProfileRun r = solve_profiles(p, times, cells, title, out + "/" + which);
      std::printf("\n2. %s (q = %g W/m^3, sigma = %.5f)\n", which.c_str(), qq,
                  p.particle_excess() / (p.inlet_temperature - p.initial_temperature));
      std::printf("   steady state behind the front: T_g(L) - T_in = %.3f K (Eq. 15), T_p - T_g = %.4f K (Eq. 16)\n",
                  p.adiabatic_rise(p.length), p.particle_excess());
      for (double t : times) {
        const auto Tm = p.temperatures(0.5 * p.length, t), To = p.temperatures(p.length, t);
        std::printf("   t = %5.1f s: z = L/2 T_g %.3f K, T_p %.3f K;  z = L T_g %.3f K, T_p %.3f K\n", t, Tm.gas,
                    Tm.particle, To.gas, To.particle);
      }
      std::printf("   max |theta_MOL - theta_exact| = %.3e over %d nodes and %zu times (wall: exact %.3f s, MOL %.3f s)\n",
                  r.max_difference, cells + 1, times.size(), r.wall_exact, r.wall_mol);
      worst = std::max(worst, r.max_difference);
    }

    compare_velocities(scene, U, t_compare, out + "/velocity_comparison");

    // ---- Convergence ----------------------------------------------------------------------------
    const Convergence conv = convergence_study(bed.gamma(), out);

    // ---- Check ----------------------------------------------------------------------------------
    const double tol = 1e-4;
    const bool ok = worst <= tol && conv.observed() >= 1.8;
    std::printf("\nwall time %.2f s; files in %s/\n", wall.seconds(), out.c_str());
    std::printf("check: max difference %.3e (tolerance %.0e), observed order %.3f (>= 1.8): %s\n", worst, tol,
                conv.observed(), ok ? "PASS" : "FAIL");
    return cli.check && !ok ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t02_fixed_bed: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t02_fixed_bed: internal error: " << e.what() << "\n";
    return 3;
  }
}
