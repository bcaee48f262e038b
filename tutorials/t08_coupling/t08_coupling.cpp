// hotbed tutorial t08 — the coupled CFD-DEM with heat: what the gas and the particles exchange,
// and how to check it.
//
// What it shows
//   The three steps from the parts (gas, gas energy, DEM: t04-t07) to the paper's fluidized bed,
//   each a scene that names only the physics it needs (docs/coupling.md):
//    1. one particle settling in still fluid: effects gas_flow, gravity, porosity, drag,
//       pressure_gradient_force, particle_motion — its terminal velocity against the drag law's
//       own prediction, and how the error grows when the cells shrink toward the particle size;
//    2. the paper's heated fixed bed (Section 3): frozen particles, so no particle_motion and no
//       contact search — gas and particle temperature profiles against the semi-analytic
//       solution of t02;
//    3. a bubbling bed (the paper's H0/W = 0.5, u0 = 0.5 m/s bed, 0.02 m wide to be quick) with
//       every effect: pressure drop about the bed weight, the bed expanding, and the energy balance
//       closing.
//   Builds on: t02 (fixed bed), t04 (gas flow), t05 (gas energy), t06-t07 (DEM).
//
// Sample runs
//   t08_coupling                          all three parts; CSV and figures in t08-out/
//   t08_coupling --check                  what CTest runs: exit 1 if a part misses its tolerance
//   t08_coupling --bubbling-time 0.3      run the bubbling bed longer [s]
//
// Equations
//   drag (paper Eqs. 3-4, model A):  F_d = 3 pi mu d eps F(eps, Re) (u - v),  Re = rho d eps |u - v| / mu
//   heat (paper Eqs. 8-11):          m C dT/dt = h A (T_g - T) + q V,   h = Nu(eps, Re, Pr) k / d
//   both exchanged over a gas step by exact relaxation for the particle and implicitly in the gas:
//   what the gas gives is what the particles get, to round-off (lib/coupling/exchange.h).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <sstream>
#include <vector>

#include "closures/nusselt.h"
#include "hotbed_paper_scene.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "lib/sim/diagnostics.h"
#include "verification/coupling/coupled_run.h"
#include "verification/fixed_bed/fixed_bed_problem.h"

using namespace hotbed;
using hotbed::verification::coupling_cases::CoupledRun;
using hotbed::verification::coupling_cases::terminal_slip;

int main(int argc, char** argv) {
  try {
    // --- set up: options ---------------------------------------------------------------------------
    CLI::App app{"t08: the coupled CFD-DEM with heat: settling particle, heated fixed bed, bubbling bed"};
    bool check = false;
    double bubbling_time = 0.1;
    std::string output = "t08-out";
    app.add_flag("--check", check,
                 "exit 1 if the settling error at h = 16 d exceeds 1 %, the fixed-bed deviation 0.02 or the bubbling "
                 "bed's energy residual 1e-8");
    app.add_option("--bubbling-time", bubbling_time, "simulated time of the bubbling bed [s]")->check(CLI::Range(0.02, 10.0));
    app.add_option("--output", output, "directory for the CSV and the gnuplot figures");
    CLI11_PARSE(app, argc, argv);
    std::cout << "t08: bubbling time = " << bubbling_time << " s, output = " << output << "\n";
    std::filesystem::create_directories(output);
    bool ok = true;

    // --- 1. couple: one particle settling ----------------------------------------------------------
    // A 0.2 mm sphere of 2500 kg/m^3 in a water-like fluid (1000 kg/m^3, 1e-3 Pa s). The scene
    // names drag (the particle feels the closure's force, the fluid the opposite), the pressure
    // gradient force (buoyancy, and the pressure of the fluid the particle pushes) and porosity
    // (the fluid sees the particle's volume). No contacts: a lone particle needs no neighbour
    // search, and the DEM time step then has no Rayleigh limit.
    std::cout << "\n1. one particle settling (Beetstra drag, trilinear kernel)\n"
              << "   h/d   v_t [m/s]   prediction   error     wall [s]\n";
    const double d = 2.0e-4, rho_p = 2500.0, rho_f = 1000.0, mu = 1.0e-3, g = 9.81;
    const double V = std::numbers::pi * d * d * d / 6.0, weight = (rho_p - rho_f) * V * g;
    std::vector<double> hs, errs;
    double err16 = 0.0;
    for (double r : {2.0, 4.0, 8.0, 16.0}) {
      const double h = r * d;
      std::ostringstream s;
      s.precision(17);
      s << "[scene]\nname = \"t08_settling\"\n[domain]\nsize = [" << 8 * h << ", " << 8 * h << ", " << 16 * h << "]\n"
        << "[grid]\ncells = [8, 8, 16]\n"
        << "[physics]\neffects = [\"gas_flow\", \"gravity\", \"porosity\", \"drag\", \"pressure_gradient_force\", "
           "\"particle_motion\"]\n"
        << "[gas]\ndensity = 1000.0\nviscosity = 1.0e-3\n[particles]\ndiameter = " << d << "\ndensity = 2500.0\n"
        << "[arrangement]\ntype = \"lattice\"\ncount = 1\nspacing = " << d << "\njitter = 0.0\nregion_min = ["
        << 4.3 * h - 0.5 * d << ", " << 3.8 * h - 0.5 * d << ", " << 12.4 * h - 0.5 * d << "]\n";
      for (const char* side : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
        s << "[boundary." << side << "]\ntype = \"no_slip\"\n";
      s << "[time]\ndt_gas = 1.0e-3\ndt_dem = 1.0e-4\n";
      WallTimer wt;
      CoupledRun run(s.str(), "t08 settling");
      run.advance_to(0.05);  // 9 response times m/c: at terminal velocity
      // --- advance and post-process: average over several cell crossings (the particle's own wake
      // depends on where in its cell it is)
      double sv = 0.0, se = 0.0;
      int n = 0;
      const auto& st = run.sim->state();
      while (run.sim->time() < 0.15 - 1e-12) {
        run.sim->step();
        sv += -st.particles->dem->particles().velocity[0].z;
        se += st.x.eps[0];
        ++n;
      }
      const double vt = sv / n, w = terminal_slip("beetstra_2007", weight, d, mu, rho_f, se / n);
      const double e = vt / w - 1.0;
      std::printf("   %3.0f   %.6f    %.6f     %+.4f   %.2f\n", r, vt, w, e, wt.seconds());
      hs.push_back(r);
      errs.push_back(std::fabs(e));
      if (r == 16.0) err16 = std::fabs(e);
    }
    // The particle drags the fluid of its own cell along: in cells of 2 d it falls about 12 %
    // too fast, in cells of 16 d it is within 0.2 %. That is the price of the point-particle
    // model, not of the numerics. The paper's cells are 2.5 d.
    const bool ok1 = err16 <= 0.01;
    ok = ok && ok1;

    // --- 2. the heated fixed bed of the paper's Section 3 ------------------------------------------
    // Frozen particles (no particle_motion: no DEM step, no contact search): gas_flow through the
    // porosity of the bed, gas_energy, particle_energy and interphase_heat. One 4 mm column with
    // periodic sides is the paper's 25 x 25 x 125 bed (every column is the same).
    std::cout << "\n2. the paper's fixed bed, U = 0.01 m/s, t = 10 s\n";
    std::ostringstream fb;
    fb << "[scene]\nname = \"t08_fixed_bed\"\n[domain]\nsize = [0.004, 0.004, 0.5]\n[grid]\ncells = [1, 1, 125]\n"
       << "[physics]\neffects = [\"gas_flow\", \"porosity\", \"gas_energy\", \"particle_energy\", \"interphase_heat\"]\n"
       << "[gas]\ndensity = 1000.0\nviscosity = 1.0e-3\nheat_capacity = 4187.0\nconductivity = 0.5\ninitial_temperature = 273.0\n"
       << "[particles]\ndiameter = 3.95e-3\ndensity = 8400.0\nheat_capacity = 385.0\ninitial_temperature = 273.0\n"
       << "[arrangement]\ntype = \"lattice\"\ncount = 0\nspacing = 4.0e-3\njitter = 0.0\n";
    for (const char* side : {"x_min", "x_max", "y_min", "y_max"}) fb << "[boundary." << side << "]\ntype = \"periodic\"\n";
    fb << "[boundary.z_min]\ntype = \"velocity_inlet\"\nvelocity = 0.01\ntemperature = 373.0\n"
       << "[boundary.z_max]\ntype = \"pressure_outlet\"\n[time]\ndt_gas = 2.0e-3\n";
    WallTimer wfb;
    CoupledRun bed(fb.str(), "t08 fixed bed");
    std::cout << bed.pipeline->explain();
    bed.advance_to(10.0);
    const auto& S = bed.sim->state();
    fixed_bed::FixedBedProblem ref;
    ref.porosity = S.gas->eps[0];
    const auto gunn = Registry<closures::NusseltClosure>::instance().create("gunn_1978");
    ref.h = gunn->Nu(ref.porosity, 1000.0 * 3.95e-3 * 0.01 / 1.0e-3, 1.0e-3 * 4187.0 / 0.5) * 0.5 / 3.95e-3;
    std::vector<double> z, tg, tp, rg, rp;
    double dev = 0.0;
    std::ostringstream csv;
    csv << "# t08: fixed bed at t = 10 s, theta = (T - 273)/(373 - 273)\nz_m,theta_gas,theta_particles,theta_gas_ref,theta_particles_ref\n";
    for (int k = 0; k < S.gas->grid.nz(); ++k) {
      const double zz = S.gas->grid.zc(k);
      const auto r = ref.temperatures(zz, bed.sim->time());
      z.push_back(zz);
      tg.push_back((S.gas->T[static_cast<std::size_t>(k)] - 273.0) / 100.0);
      rg.push_back((r.gas - 273.0) / 100.0);
      rp.push_back((r.particle - 273.0) / 100.0);
    }
    const auto& pb = S.particles->dem->particles();
    tp.assign(z.size(), 0.0);
    for (std::size_t i = 0; i < pb.size(); ++i) {
      const int k = static_cast<int>(pb.position[i].z / 0.004);
      tp[static_cast<std::size_t>(k)] = (pb.temperature[i] - 273.0) / 100.0;
    }
    for (std::size_t k = 0; k < z.size(); ++k) {
      dev = std::max({dev, std::fabs(tg[k] - rg[k]), std::fabs(tp[k] - rp[k])});
      csv << z[k] << "," << tg[k] << "," << tp[k] << "," << rg[k] << "," << rp[k] << "\n";
    }
    write_file_atomic(output + "/fixed_bed_profiles.csv", csv.str());
    std::printf("   max |theta - theta_semi-analytic| = %.2e (tolerance 0.02), energy balance %.1e, %.1f s wall\n", dev,
                bed.sim->energy_balance().relative, wfb.seconds());
    const bool ok2 = dev <= 0.02;
    ok = ok && ok2;

    // --- 3. a bubbling bed -------------------------------------------------------------------------
    // The paper's bed with every effect on, 0.02 m wide (9,306 particles) to keep this quick.
    std::cout << "\n3. bubbling bed (paper H0/W = 0.5, u0 = 0.5 m/s, 0.02 m wide), " << bubbling_time << " s\n";
    WallTimer wb;
    CoupledRun bub(kPaperBubblingScene, "scenes/paper/bubbling_h05_u05.toml",
                   {"domain.size=[0.02, 0.01, 0.2]", "grid.cells=[8, 4, 80]", "arrangement.count=9306"});
    std::cout << "   " << bub.pipeline->effects().size() << " effects named; DEM sub-steps per gas step: "
              << bub.sim->state().clock.substeps << "\n";
    std::vector<double> t, dp, tpm;
    const auto& B = bub.sim->state();
    while (bub.sim->time() < bubbling_time - 1e-9) {
      bub.sim->step();
      if (bub.sim->steps() % 25) continue;
      t.push_back(bub.sim->time());
      dp.push_back(sim::pressure_drop(B));  // inlet face to the top cell (lib/sim/diagnostics.h)
      double m = 0.0;
      for (double T : B.particles->dem->particles().temperature) m += T;
      tpm.push_back(m / static_cast<double>(B.particles->dem->particles().size()));
    }
    double mass = 0.0;
    for (double m : B.particles->dem->particles().mass) mass += m;
    const double w_bed = mass * g / (0.02 * 0.01);
    const auto bal = bub.sim->energy_balance();
    std::printf("   pressure drop at the end %.1f Pa (bed weight %.1f Pa), mean T_p %.3f K, energy residual %.1e, %.1f s wall\n",
                dp.back(), w_bed, tpm.back(), bal.relative, wb.seconds());
    const bool ok3 = bal.relative <= 1e-8;
    ok = ok && ok3;

    // --- output: figures ---------------------------------------------------------------------------
    Figure f1;
    f1.title = "settling particle: terminal velocity error vs cell size";
    f1.xlabel = "cell size h / d";
    f1.ylabel = "|v_t / prediction - 1|";
    f1.logx = f1.logy = true;
    f1.series.push_back({"Beetstra, trilinear kernel", hs, errs, "linespoints"});
    render_png(f1, output + "/settling_error.png");
    Figure f2;
    f2.title = "paper Section 3 fixed bed, t = 10 s";
    f2.xlabel = "z [m]";
    f2.ylabel = "theta = (T - T0)/(T_in - T0)";
    f2.series.push_back({"gas, hotbed", z, tg, "points"});
    f2.series.push_back({"particles, hotbed", z, tp, "points"});
    f2.series.push_back({"gas, semi-analytic", z, rg, "lines"});
    f2.series.push_back({"particles, semi-analytic", z, rp, "lines"});
    render_png(f2, output + "/fixed_bed_profiles.png");
    Figure f3;
    f3.title = "bubbling bed: pressure drop";
    f3.xlabel = "time [s]";
    f3.ylabel = "inlet face to top cell [Pa]";
    f3.series.push_back({"hotbed", t, dp, "lines"});
    f3.series.push_back({"bed weight N m g / A", {t.front(), t.back()}, {w_bed, w_bed}, "lines"});
    render_png(f3, output + "/bubbling_pressure_drop.png");

    // --- run: the verdict --------------------------------------------------------------------------
    std::cout << "\nsettling error at 16 d " << err16 << (ok1 ? " ok" : " FAIL") << "; fixed bed " << dev
              << (ok2 ? " ok" : " FAIL") << "; bubbling energy residual " << bal.relative << (ok3 ? " ok" : " FAIL") << "\n";
    return check && !ok ? 1 : 0;
  } catch (const hotbed::InputError& e) {
    std::cerr << "t08_coupling: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t08_coupling: internal error: " << e.what() << "\n";
    return 3;
  }
}
