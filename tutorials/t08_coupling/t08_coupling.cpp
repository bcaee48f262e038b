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
//   Builds on: t02 (fixed bed), t04 (gas flow), t05 (gas energy), t06-t07 (DEM), t14 (a particle's energy
//   alone), t15 (particles to grid).
//
// Scenes: one file per part, beside this file: settling.toml, fixed_bed.toml, bubbling.toml (the
// last builds on scenes/paper/bubbling_h05_u05.toml). The command line is that of the other
// tutorials (tutorials/common/scene_cli.h): the scene argument is part 3's, --settling-scene and
// --fixed-bed-scene name the others, and every --set applies to all three parts (the settling part
// then sets its own cell size, domain.size and arrangement.region_min, last).
//
// Sample runs
//   t08_coupling                          all three parts; CSV and figures in t08-out/
//   t08_coupling --check                  what CTest runs: exit 1 if a part misses its tolerance
//   t08_coupling --bubbling-time 0.3      run the bubbling bed longer [s] (its time.end)
//   t08_coupling --set coupling.kernel=satellite      another kernel, in all three parts
//   t08_coupling --set closures.drag=di_felice_1994   another drag law (part 1 predicts with it too)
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
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "closures/nusselt.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "lib/sim/diagnostics.h"
#include "tutorials/common/scene_cli.h"
#include "verification/coupling/coupled_run.h"
#include "verification/fixed_bed/fixed_bed_problem.h"

using namespace hotbed;
using hotbed::verification::coupling_cases::terminal_slip;

namespace {

// ---- set up: a scene from its file, the command line's --set, then the part's own settings --------
// The scene, its checked pipeline and the Simulation are kept together (the Simulation refers to
// both). The part's settings come last: they define the part (the settling sweep's cell size).
struct Part {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<sim::Pipeline> pipeline;
  std::unique_ptr<sim::Simulation> sim;
  Part(const std::string& file, std::vector<std::string> sets, const std::vector<std::string>& own = {}) {
    sets.insert(sets.end(), own.begin(), own.end());
    scene = std::make_unique<Scene>(Scene::from_file(file, sets));
    pipeline = std::make_unique<sim::Pipeline>(sim::check_scene(*scene));
    sim = std::make_unique<sim::Simulation>(*scene, *pipeline, nullptr);
  }
  void advance_to(double t) {
    while (sim->time() < t - 1e-9 * sim->dt()) sim->step();
  }
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // --- set up: options ---------------------------------------------------------------------------
    CLI::App app{"t08: the coupled CFD-DEM with heat: settling particle, heated fixed bed, bubbling bed"};
    tutorials::SceneCli cli;
    std::string settling_file = T08_DIR "/settling.toml", fixed_bed_file = T08_DIR "/fixed_bed.toml";
    double bubbling_time = 0.0;
    tutorials::add_scene_options(app, cli, T08_DIR "/bubbling.toml",
                                 "exit 1 if the settling error at h = 16 d exceeds 1 %, the fixed-bed deviation 0.02 or the "
                                 "bubbling bed's energy residual 1e-8");
    app.add_option("--settling-scene", settling_file, "part 1's scene (default: " + settling_file + ")");
    app.add_option("--fixed-bed-scene", fixed_bed_file, "part 2's scene (default: " + fixed_bed_file + ")");
    app.add_option("--bubbling-time", bubbling_time, "simulated time of the bubbling bed [s] (its time.end; default: the scene's)")
        ->check(CLI::Range(0.02, 10.0));
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t08 (part 3)", {});
    const std::string output = cli.output.empty() ? Scene::from_file(cli.scene_file, cli.sets).string("output.directory") : cli.output;
    std::cout << "t08: part 1 " << settling_file << ", part 2 " << fixed_bed_file << " (with the same --set), output = " << output << "\n";
    std::filesystem::create_directories(output);
    bool ok = true;

    // --- 1. couple: one particle settling ----------------------------------------------------------
    // settling.toml: a 0.2 mm sphere of 2500 kg/m^3 in a water-like fluid, six effects (no contacts:
    // a lone particle needs no neighbour search, and the DEM step then has no Rayleigh limit). The
    // cell size h is swept: 8 x 8 x 16 cells of h, the particle started at (4.3 h, 3.8 h, 12.4 h).
    std::cout << "\n1. one particle settling (" << settling_file << ")\n";
    std::vector<double> hs, errs;
    double err16 = 0.0;
    bool header = true;
    for (double r : {2.0, 4.0, 8.0, 16.0}) {
      const Scene base = Scene::from_file(settling_file, cli.sets);
      const double d = base.real("particles.diameter"), h = r * d;
      const std::vector<std::string> own = {
          "domain.size=[" + num(8 * h) + ", " + num(8 * h) + ", " + num(16 * h) + "]",
          "arrangement.region_min=[" + num(4.3 * h - 0.5 * d) + ", " + num(3.8 * h - 0.5 * d) + ", " + num(12.4 * h - 0.5 * d) + "]"};
      WallTimer wt;
      Part run(settling_file, cli.sets, own);
      const Scene& S1 = *run.scene;
      const double rho_p = S1.real("particles.density"), rho_f = S1.real("gas.density"), mu = S1.real("gas.viscosity");
      const double g = std::fabs(S1.reals("physics.gravity")[2]);
      const double V = std::numbers::pi * d * d * d / 6.0, weight = (rho_p - rho_f) * V * g;
      if (header) {
        std::cout << "   " << S1.string("closures.drag") << " drag, " << S1.string("coupling.kernel") << " kernel\n"
                  << "   h/d   v_t [m/s]   prediction   error     wall [s]\n";
        header = false;
      }
      run.advance_to(0.05);  // 9 response times m/c: at terminal velocity
      // --- advance and post-process: average over several cell crossings (the particle's own wake
      // depends on where in its cell it is)
      double sv = 0.0, se = 0.0;
      int n = 0;
      const auto& st = run.sim->state();
      const double end1 = S1.real("time.end");
      while (run.sim->time() < end1 - 1e-12) {
        run.sim->step();
        sv += -st.particles->dem->particles().velocity[0].z;
        se += st.x.eps[0];
        ++n;
      }
      const double vt = sv / n, w = terminal_slip(S1.string("closures.drag"), weight, d, mu, rho_f, se / n);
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
    // fixed_bed.toml: frozen particles (no particle_motion: no DEM step, no contact search), gas_flow
    // through the porosity of the bed, gas_energy, particle_energy and interphase_heat. One 4 mm
    // column with periodic sides is the paper's 25 x 25 x 125 bed (every column is the same). The
    // semi-analytic solution (t02) takes the same properties from the scene, the porosity the bed
    // mapped, and h from the scene's Nusselt closure at the inlet's Re and the gas's Pr.
    std::cout << "\n2. the paper's fixed bed (" << fixed_bed_file << ")\n";
    WallTimer wfb;
    Part bed(fixed_bed_file, cli.sets);
    const Scene& F = *bed.scene;
    std::printf("   U = %g m/s, t = %g s\n", F.real("boundary.z_min.velocity"), F.real("time.end"));
    std::cout << bed.pipeline->explain();
    bed.advance_to(F.real("time.end"));
    const auto& S = bed.sim->state();
    fixed_bed::FixedBedProblem ref = fixed_bed::problem_from_scene(F);  // every field but the porosity and h
    ref.porosity = S.gas->eps[0];
    if (!bed.pipeline->has("heat_production")) ref.heat_production = 0.0;
    const auto nusselt = Registry<closures::NusseltClosure>::instance().create(F.string("closures.nusselt"));
    const double mu_f = F.real("gas.viscosity"), k_f = F.real("gas.conductivity");
    ref.h = nusselt->Nu(ref.porosity, ref.gas_density * ref.diameter * ref.superficial_velocity / mu_f,
                        mu_f * ref.gas_heat_capacity / k_f) * k_f / ref.diameter;
    const double T0f = ref.initial_temperature, dTf = ref.inlet_temperature - ref.initial_temperature;
    const double cell_h = F.reals("domain.size")[2] / S.gas->grid.nz();
    std::vector<double> z, tg, tp, rg, rp;
    double dev = 0.0;
    std::ostringstream csv;
    csv << "# t08: fixed bed at t = " << bed.sim->time() << " s, theta = (T - T0)/(T_in - T0)\nz_m,theta_gas,theta_particles,theta_gas_ref,theta_particles_ref\n";
    for (int k = 0; k < S.gas->grid.nz(); ++k) {
      const double zz = S.gas->grid.zc(k);
      const auto r = ref.temperatures(zz, bed.sim->time());
      z.push_back(zz);
      tg.push_back((S.gas->T[static_cast<std::size_t>(k)] - T0f) / dTf);
      rg.push_back((r.gas - T0f) / dTf);
      rp.push_back((r.particle - T0f) / dTf);
    }
    const auto& pb = S.particles->dem->particles();
    tp.assign(z.size(), 0.0);
    for (std::size_t i = 0; i < pb.size(); ++i) {
      const int k = static_cast<int>(pb.position[i].z / cell_h);  // one particle per cell
      tp[static_cast<std::size_t>(k)] = (pb.temperature[i] - T0f) / dTf;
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
    // bubbling.toml: the paper's bed with every effect on, 0.02 m wide (9,306 particles) to keep this
    // quick. --bubbling-time sets its time.end.
    std::vector<std::string> own3;
    if (bubbling_time > 0.0) own3.push_back("time.end=" + num(bubbling_time));
    Part bub(cli.scene_file, cli.sets, own3);
    const Scene& Bs = *bub.scene;
    bubbling_time = Bs.real("time.end");
    const auto Lb = Bs.reals("domain.size");
    const double g = std::fabs(Bs.reals("physics.gravity")[2]);
    std::cout << "\n3. bubbling bed (" << cli.scene_file << ": " << Lb[0] << " m wide, u0 = " << Bs.real("boundary.z_min.velocity")
              << " m/s), " << bubbling_time << " s\n";
    WallTimer wb;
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
    const double w_bed = mass * g / (Lb[0] * Lb[1]);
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
    f2.title = "paper Section 3 fixed bed, t = " + num(bed.sim->time()).substr(0, 5) + " s";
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
    return cli.check && !ok ? 1 : 0;
  } catch (const hotbed::InputError& e) {
    std::cerr << "t08_coupling: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t08_coupling: internal error: " << e.what() << "\n";
    return 3;
  }
}
