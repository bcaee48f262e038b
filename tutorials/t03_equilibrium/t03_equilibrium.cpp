// hotbed tutorial t03 — the equilibrium of a heated fluidized bed: the paper's Table 5 from the
// equilibrium calculator, one call at a time.
//
// What it shows
//   A fluidized bed whose particles produce heat (a stand-in for an exothermic reaction) settles,
//   when gas and particles are ideally mixed, into a steady state fixed by two energy balances and
//   nothing else:
//     the gas carries away everything the particles produce
//         rho_g C_pg U W D (T_g - T_in) = sum_i N_i V_p q_i                      (paper Eq. 15)
//     each particle hands its own production to the gas through its surface
//         h pi d^2 (T_pi - T_g) = V_p q_i   =>   T_pi - T_g = q_i d / (6 h)      (paper Eq. 16)
//   hotbed's equilibrium calculator (verification/equilibrium/equilibrium.h, namespace
//   hotbed::equilibrium; `hotbed equilibrium SCENE` on the command line) solves them for any number
//   of particle classes. Its API is three calls, and this program makes each in turn:
//     equilibrium::from_scene(scene)  the scene's keys -> an equilibrium::Input (plain numbers)
//     equilibrium::solve(input)       -> an equilibrium::Result: T_g, each class's T_p, h, Re, Nu
//     Input's fields                  changed in code, to sweep H0 and u0 over the paper's Table 5
//   Two things follow that a CFD-DEM run cannot show as cleanly: T_g does not depend on h at all
//   (it is set by the heat production, the bed mass and the gas flow), and the gap between an
//   active and an inactive particle does not depend on the bed height (it is set by h alone).
//   Builds on: t00 (scene files, --set, particle classes), t01 (the Nusselt closures: h comes from
//   one of them). Next: t11 (the same 2 % active particles in a CFD-DEM run, against this calculator).
//
// Sample runs
//   t03_equilibrium                                        the scene beside this file, Table 5, a figure
//   t03_equilibrium --check                                what CTest runs: exit 1 if a Table 5 row misses
//   t03_equilibrium --set equilibrium.voidage=0.40         h at the settled bed's voidage: T_p2 drops
//   t03_equilibrium --set classes.active.fraction=0.05 --set classes.inactive.fraction=0.95
//   t03_equilibrium --set classes.active.heat_production=6.67e6 --set classes.inactive.heat_production=5.4449e5
//                                                          a production ratio of 10 instead of 50, the same mean
//
// The check (--check)
//   Against two independent values: (1) the paper's Table 5 (as printed, typed in by hand in
//   verification/equilibrium/table5.cpp): every one of the nine rows within 1 K in T_g, T_p1 and
//   the uniform bed's T_g and T_p, 2 K in T_p2 and 5 % in the ratio column (the paper prints
//   integers; docs/equilibrium.md states these tolerances); (2) the paper's closed forms, evaluated
//   here by hand on another route (phi H0 instead of N V_p): T_g - T_in = phi H0 sum_i X_i q_i /
//   (rho_g C_pg u0) and T_pi - T_g = q_i d / (6 h), to 1e-9 relative. Exit 1 if either misses.
//   With the scene as shipped both hold; a knob turned away from the paper's bed makes (1) fail,
//   which is the point of comparing.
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
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "tutorials/common/scene_cli.h"
#include "verification/equilibrium/equilibrium.h"
#include "verification/equilibrium/table5.h"  // only for the paper's Table 5 as printed

using namespace hotbed;

namespace {

// ---- Set up --------------------------------------------------------------------------------------
// The scene file says what the bed is; equilibrium::from_scene turns it into an equilibrium::Input,
// a struct of plain numbers in SI units: width and depth from domain.size, the gas from gas.*, the
// particle diameter, u0 and T_in from boundary.z_min, the classes from [classes.*], the bed height
// (or the particle count) and the solids fraction from equilibrium.*, and how to get h: either
// equilibrium.h given, or the Nusselt closure closures.nusselt at equilibrium.voidage. Everything
// that involves several keys (the class fractions summing to 1, exactly one of H0 and N) is checked
// there, with the file and line of the key at fault.
void print_input(const equilibrium::Input& in) {
  std::printf("1. The input (equilibrium::from_scene)\n"
              "   W x D = %.3g x %.3g m, H0 = %.4g m, solids fraction phi = %.3g, d = %.4g m\n"
              "   u0 = %.3g m/s, T_in = %.1f K, gas rho = %.3g kg/m^3, C_p = %.4g J/(kg K), mu = %.3g Pa s, k = %.3g W/(m K)\n",
              in.width, in.depth, in.bed_height, in.solids_fraction, in.particle_diameter, in.superficial_velocity,
              in.inlet_temperature, in.gas.density, in.gas.heat_capacity, in.gas.viscosity, in.gas.conductivity);
  for (const auto& c : in.classes)
    std::printf("   class %-9s X = %.4g, q = %.4g W/m^3\n", c.name.c_str(), c.fraction, c.heat_production);
  if (in.heat_transfer.h > 0.0)
    std::printf("   h given: %.4g W/(m^2 K)\n", in.heat_transfer.h);
  else
    std::printf("   h from %s at eps = %.3g, slip %s\n", in.heat_transfer.closure.c_str(), in.heat_transfer.voidage,
                in.heat_transfer.slip > 0.0 ? std::to_string(in.heat_transfer.slip).c_str() : "u0/eps");
}

// The paper compares its non-uniform bed with a uniform one that produces the same total heat:
// one class, every particle at the mean production sum_i X_i q_i. That is an Input too.
equilibrium::Input uniform_bed(equilibrium::Input in) {
  double q_mean = 0.0;
  for (const auto& c : in.classes) q_mean += c.fraction * c.heat_production;
  in.classes = {{"uniform", 1.0, q_mean}};
  return in;
}

// ---- Compute -------------------------------------------------------------------------------------
// equilibrium::solve is the whole calculation. Its Result holds the bed (N, H0, V_p, the total heat),
// the gas temperature and its rise over the inlet, h with the Re, Pr and Nu it came from, and per
// class T_p and its offset over the gas; least_active and most_active index the paper's p1 and p2,
// ratio is the paper's column (T_p1 - T_p2) / (T_p1 - T_in).
void print_result(const equilibrium::Result& r) {
  const auto& ht = r.heat_transfer;
  std::printf("   N = %.0f particles of V_p = %.4g m^3, total heat %.4g W\n", r.particle_count, r.particle_volume,
              r.total_heat);
  if (!ht.closure.empty())
    std::printf("   %s: Re = %.4g, Pr = %.4g, Nu = %.4g -> h = %.2f W/(m^2 K)%s\n", ht.closure.c_str(), ht.Re, ht.Pr,
                ht.Nu, ht.h, ht.out_of_range.empty() ? "" : ("  (outside its validity: " + ht.out_of_range + ")").c_str());
  std::printf("   T_g = %.3f K (T_in + %.3f K)\n", r.T_g, r.adiabatic_rise);
  for (const auto& c : r.classes)
    std::printf("   T_p(%s) = %.3f K = T_g + %.4f K\n", c.name.c_str(), c.T_p, c.offset);
  if (std::isfinite(r.ratio)) std::printf("   ratio (T_p1 - T_p2) / (T_p1 - T_in) = %.4f\n", r.ratio);
}

// The independent route: the paper's Eqs. 15-16 in closed form, written out here. Eq. 15 uses the
// bed height directly (N V_p = phi W D H0), where solve() counts particles; both must agree.
// Returns the largest relative difference over T_g - T_in and every class's offset.
double closed_form_difference(const equilibrium::Input& in, const equilibrium::Result& r) {
  double q_mean = 0.0;
  for (const auto& c : in.classes) q_mean += c.fraction * c.heat_production;
  const double H0 = in.bed_height > 0.0 ? in.bed_height : r.bed_height;
  const double rise = in.solids_fraction * H0 * q_mean / (in.gas.density * in.gas.heat_capacity * in.superficial_velocity);
  double worst = rise > 0.0 ? std::fabs(r.adiabatic_rise - rise) / rise : std::fabs(r.adiabatic_rise);
  for (std::size_t i = 0; i < in.classes.size(); ++i) {
    const double offset = in.classes[i].heat_production * in.particle_diameter / (6.0 * r.heat_transfer.h);
    worst = std::max(worst, offset > 0.0 ? std::fabs(r.classes[i].offset - offset) / offset : std::fabs(r.classes[i].offset));
  }
  return worst;
}

// ---- Table 5 -------------------------------------------------------------------------------------
// The paper's nine cases keep the bed of the scene and change H0 (H0/W = 0.5, 1, 2) and u0 (0.4,
// 0.5, 0.6 m/s): two fields of the Input. Each case is solved twice, as the scene's classes and as
// the uniform bed of the same total heat.
struct Case {
  double H0_over_W = 0.0, u0 = 0.0;
  equilibrium::Result mixed, uniform;
};

Case solve_case(equilibrium::Input in, double H0_over_W, double u0) {
  in.bed_height = H0_over_W * in.width;
  in.particle_count = 0.0;  // H0 given: N follows from phi W D H0 / V_p
  in.superficial_velocity = u0;
  return {H0_over_W, u0, equilibrium::solve(in), equilibrium::solve(uniform_bed(in))};
}

double T_p1(const equilibrium::Result& r) { return r.classes[r.least_active].T_p; }
double T_p2(const equilibrium::Result& r) { return r.classes[r.most_active].T_p; }

// Row by row against the paper; returns the number of rows outside the tolerance. The implied h
// column inverts Eq. 16 with the paper's ratio column, which is printed to more digits than its
// integer temperatures: T_p2 - T_g = -ratio (T_g - T_in), h = q2 d / (6 (T_p2 - T_g)).
int compare_with_paper(const std::vector<Case>& cases, const equilibrium::Input& in, double* worst) {
  const auto& paper = equilibrium::table5_paper();
  const equilibrium::Table5Tolerance tol;
  int misses = 0;
  std::printf("\n3. Table 5: this calculation [the paper]\n"
              "   H0/W  u0   h [W/m2K]  T_g [K]        T_p1 [K]       T_p2 [K]       ratio            uniform T_p [K]  implied h\n");
  for (const auto& c : cases) {
    const auto p = std::find_if(paper.begin(), paper.end(), [&](const auto& row) {
      return std::fabs(row.H0_over_W - c.H0_over_W) < 1e-9 && std::fabs(row.u0 - c.u0) < 1e-9;
    });
    const double q2 = c.mixed.classes[c.mixed.most_active].heat_production;
    const double h_implied = q2 * in.particle_diameter / (6.0 * -p->ratio * (c.mixed.T_g - in.inlet_temperature));
    const double e[] = {std::fabs(c.mixed.T_g - p->T_g), std::fabs(T_p1(c.mixed) - p->T_p1),
                        std::fabs(T_p2(c.mixed) - p->T_p2), std::fabs(c.mixed.ratio / p->ratio - 1.0),
                        std::fabs(c.uniform.T_g - p->T_g_uniform), std::fabs(c.uniform.classes[0].T_p - p->T_p_uniform)};
    const bool ok = e[0] <= tol.T_g && e[1] <= tol.T_g && e[2] <= tol.T_p2 && e[3] <= tol.ratio_rel &&
                    e[4] <= tol.T_g && e[5] <= tol.T_g;
    for (int k = 0; k < 6; ++k) worst[k] = std::max(worst[k], e[k]);
    misses += ok ? 0 : 1;
    std::printf("   %.1f   %.1f  %7.1f    %6.2f [%3.0f]   %6.2f [%3.0f]   %6.2f [%3.0f]   %6.3f [%5.2f]   %6.2f [%3.0f]    %6.1f %s\n",
                c.H0_over_W, c.u0, c.mixed.heat_transfer.h, c.mixed.T_g, p->T_g, T_p1(c.mixed), p->T_p1, T_p2(c.mixed),
                p->T_p2, c.mixed.ratio, p->ratio, c.uniform.classes[0].T_p, p->T_p_uniform, h_implied, ok ? "" : " MISS");
  }
  std::printf("   largest |difference|: T_g %.3f K, T_p1 %.3f K, T_p2 %.3f K, ratio %.2f %%, uniform T_g %.3f K, T_p %.3f K\n"
              "   tolerance: %.0f K, %.0f K, %.0f K, %.0f %%, %.0f K, %.0f K\n",
              worst[0], worst[1], worst[2], 100.0 * worst[3], worst[4], worst[5], tol.T_g, tol.T_g, tol.T_p2,
              100.0 * tol.ratio_rel, tol.T_g, tol.T_g);
  return misses;
}

// ---- Output --------------------------------------------------------------------------------------
// The equilibrium against u0 for the three aspect ratios, with the paper's points: T_g (= T_p1, the
// inactive particles produce nothing) falls as 1/u0 and rises in proportion to H0; the active
// particles sit q2 d / (6 h) above it, which shrinks slowly as h grows with u0 and does not depend
// on H0. One colour per H0/W; solid the gas, dashed the active particles, symbols the paper.
void write_outputs(const equilibrium::Input& in, const std::string& dir) {
  std::string csv = "# t03_equilibrium: ideal-mixing equilibrium of the scene's bed against u0 (paper Eqs. 15-16)\n"
                    "H0_over_W,u0_m_per_s,h_W_per_m2K,T_g_K,T_p1_K,T_p2_K,ratio,T_p_uniform_K\n";
  Figure fig;
  fig.title = "Ideal-mixing equilibrium (paper Eqs. 15-16) against the paper's Table 5";
  fig.xlabel = "superficial gas velocity u0 [m/s]";
  fig.ylabel = "equilibrium temperature [K]";
  fig.key_position = "outside";
  fig.width_px = 1200;
  fig.xrange = {0.3, 0.8};
  const auto& paper = equilibrium::table5_paper();
  int color = 1;
  for (double a : {0.5, 1.0, 2.0}) {
    char lab[32];
    std::snprintf(lab, sizeof lab, "H0/W = %.1f", a);
    Series gas{std::string(lab) + ": gas and inactive particles", {}, {}, "lines", 1, color};
    Series act{std::string(lab) + ": active particles", {}, {}, "lines", 2, color};
    Series pg{std::string(lab) + ": paper, gas", {}, {}, "points", 0, color};
    Series pa{std::string(lab) + ": paper, active", {}, {}, "points", 0, color};
    for (int k = 0; k <= 50; ++k) {
      const Case c = solve_case(in, a, 0.3 + 0.01 * k);
      gas.x.push_back(c.u0), gas.y.push_back(c.mixed.T_g);
      act.x.push_back(c.u0), act.y.push_back(T_p2(c.mixed));
      char line[200];
      std::snprintf(line, sizeof line, "%.1f,%.2f,%.6g,%.6f,%.6f,%.6f,%.6f,%.6f\n", a, c.u0, c.mixed.heat_transfer.h,
                    c.mixed.T_g, T_p1(c.mixed), T_p2(c.mixed), c.mixed.ratio, c.uniform.classes[0].T_p);
      csv += line;
    }
    for (const auto& p : paper)
      if (p.H0_over_W == a) pg.x.push_back(p.u0), pg.y.push_back(p.T_g), pa.x.push_back(p.u0), pa.y.push_back(p.T_p2);
    fig.series.insert(fig.series.end(), {gas, act, pg, pa});
    ++color;
  }
  write_file_atomic(dir + "/t03_equilibrium.csv", csv);
  const bool drawn = render_png(fig, dir + "/t03_equilibrium.png");
  std::printf("\n4. Wrote %s/t03_equilibrium.csv%s\n", dir.c_str(), drawn ? (" and " + dir + "/t03_equilibrium.png").c_str() : "");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options ------------------------------------------------------------------------------
    // The command line t09-t13 share (tutorials/common/scene_cli.h): the scene file (default: the
    // one beside this source), --set key=value (any key of `hotbed scene keys`), --output, --check.
    CLI::App app{"t03: the ideal-mixing equilibrium of a heated bed (paper Eqs. 15-16) and the paper's Table 5"};
    tutorials::SceneCli cli;
    tutorials::add_scene_options(app, cli, T03_SCENE_FILE,
                                 "exit 1 unless every row of the paper's Table 5 is met within its tolerance and the "
                                 "closed forms of Eqs. 15-16 agree to 1e-9");
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t03", {});
    WallTimer wall;

    // ---- Set up ---------------------------------------------------------------------------------
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    const std::string output = cli.output.empty() ? scene.string("output.directory") : cli.output;
    const equilibrium::Input in = equilibrium::from_scene(scene);
    print_input(in);

    // ---- Compute: the scene's bed ---------------------------------------------------------------
    std::printf("\n2. The equilibrium (equilibrium::solve)\n");
    const equilibrium::Result mixed = equilibrium::solve(in);
    print_result(mixed);
    std::printf("   the uniform bed of the same total heat:\n");
    const equilibrium::Result uniform = equilibrium::solve(uniform_bed(in));
    print_result(uniform);
    const double closed = std::max(closed_form_difference(in, mixed), closed_form_difference(uniform_bed(in), uniform));
    std::printf("   closed forms of Eqs. 15-16 by hand: largest relative difference %.2e (tolerance 1e-9)\n", closed);

    // ---- Compute: Table 5 -----------------------------------------------------------------------
    std::vector<Case> cases;
    for (double a : {0.5, 1.0, 2.0})
      for (double u0 : {0.4, 0.5, 0.6}) cases.push_back(solve_case(in, a, u0));
    double worst[6] = {0, 0, 0, 0, 0, 0};
    const int misses = compare_with_paper(cases, in, worst);

    // ---- Output ---------------------------------------------------------------------------------
    make_directories(output);
    write_outputs(in, output);
    std::printf("   wall time %.2f s\n", wall.seconds());

    // ---- Check ----------------------------------------------------------------------------------
    const bool ok = misses == 0 && closed <= 1e-9;
    std::printf("check: %d of 9 Table 5 rows outside the tolerance, closed forms %.2e (<= 1e-9): %s\n", misses, closed,
                ok ? "PASS" : "FAIL");
    return cli.check && !ok ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t03_equilibrium: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t03_equilibrium: internal error: " << e.what() << "\n";
    return 3;
  }
}
