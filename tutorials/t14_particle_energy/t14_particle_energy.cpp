// hotbed tutorial t14 — the energy of a particle with heat production (paper Eq. 11), alone.
//
// What it shows
//   The one equation every particle of the paper's bed obeys,
//       m_p C_pp dT_p/dt = h A_p (T_g - T_p) + q V_p,     h = Nu(eps, Re, Pr) k_g / d  (Gunn 1978),
//   run with nothing else: particles held still in gas at rest (particle_energy.toml beside this
//   file names six effects and no DEM), and compared particle by particle with its closed-form
//   solution, evaluated here:
//    1. in a heat bath (gas of fixed temperature): each particle relaxes exponentially to its own
//       T_g + q d / (6 h) with the time constant tau_p = m C_pp / (h A_p) = rho_p C_pp d / (6 h);
//       hotbed's step is the exact solution of this equation over the step (exact relaxation),
//       so the simulated history lies on the closed form to round-off at any step, even a step
//       longer than tau_p, where an explicit Euler step (drawn for comparison) is off or unstable;
//    2. adiabatic (heat production only, no gas at all): the linear rise q t / (rho_p C_pp);
//    3. with the paper's gas, whose heat capacity per volume is ~500 times smaller than the
//       particles': now the gas temperature moves too, with a time constant tau_g of a few
//       milliseconds, and the step does matter: hotbed holds T_g at its new level over the step
//       (implicit in the gas), which is first order in dt / tau_g. The error against the closed
//       form of the two-temperature system is measured for steps from dt/tau = 0.02 to 7;
//    4. tau_p and tau_g at the paper's operating point, and what they mean for the gas step.
//   Builds on: t01 (closures), t05 (gas energy). A bridge to t08 (the coupling), with t15.
//
// Sample runs
//   t14_particle_energy                   all four parts; CSV and figures in t14-out/
//   t14_particle_energy --check           what CTest runs (the same, a second): exit 1 on a failed check
//   t14_particle_energy --set time.dt_gas=4.0        one step of 4 s, longer than tau_p = 2.6 s: still exact
//   t14_particle_energy --set closures.nusselt=ranz_marshall_1952     another closure, another h
//   hotbed run tutorials/t14_particle_energy/particle_energy.toml --explain      what runs, and what not
//
// Equations
//   heat bath (T_g fixed):   T_p(t) = T_eq + (T_p0 - T_eq) e^{-t/tau_p},  T_eq = T_g + q d / (6 h)
//   adiabatic (no exchange): T_p(t) = T_p0 + q t / (rho_p C_pp)
//   hotbed's step (lib/coupling/exchange.h): T^{n+1} = T^n + (1 - e^{-b}) (T_eq - T^n),  b = dt / tau_p
//   two temperatures (one cell, N equal particles, closed):
//     C_p dT_p/dt = H (T_g - T_p) + P,   C_g dT_g/dt = H (T_p - T_g)
//     C_p = N m C_pp, C_g = eps rho_g C_pg V, H = N h A_p, P = N q V_p
//     => C_p T_p + C_g T_g = E_0 + P t,   D = T_p - T_g = D_inf + (D_0 - D_inf) e^{-lambda t},
//        lambda = H (1/C_p + 1/C_g),  D_inf = P / (C_p lambda)
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "closures/nusselt.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "lib/sim/check.h"
#include "lib/sim/simulation.h"
#include "tutorials/common/scene_cli.h"

using namespace hotbed;

namespace {

// ---- Set up ---------------------------------------------------------------------------------------
// A scene, its checked pipeline and a Simulation, kept together (the Simulation refers to both).
// Every part reads the same file with the user's --set first and the part's own settings last
// (they define the part), and prints them.
struct Run {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<sim::Pipeline> pipeline;
  std::unique_ptr<sim::Simulation> sim;
  Run(const std::string& file, std::vector<std::string> sets, const std::vector<std::string>& part, bool explain = false) {
    sets.insert(sets.end(), part.begin(), part.end());
    scene = std::make_unique<Scene>(Scene::from_file(file, sets));
    pipeline = std::make_unique<sim::Pipeline>(sim::check_scene(*scene));
    if (explain) std::cout << pipeline->explain();
    sim = std::make_unique<sim::Simulation>(*scene, *pipeline, nullptr);
  }
  const dem::ParticleSet& particles() const { return sim->state().particles->dem->particles(); }
};

// The closed form needs h, and h needs eps at the particles. In one cell eps is exact and known
// before anything runs: one minus the particles' volume over the box. The Nusselt closure comes
// from its registry by the scene's name (Gunn by default), at Re = 0: gas and particles at rest.
struct Heat {
  double eps = 0, Nu = 0, h = 0, tau_p = 0;  // [-], [-], W/(m^2 K), s
  double d = 0, rho_p = 0, C_p = 0, V_p = 0, A_p = 0, m_p = 0;
};

Heat heat_of(const Scene& scene, std::size_t n_particles, double Re = 0.0) {
  Heat H;
  H.d = scene.real("particles.diameter");
  H.rho_p = scene.real("particles.density");
  H.C_p = scene.real("particles.heat_capacity");
  H.V_p = std::numbers::pi * H.d * H.d * H.d / 6.0;
  H.A_p = std::numbers::pi * H.d * H.d;
  H.m_p = H.rho_p * H.V_p;
  const auto L = scene.reals("domain.size");
  H.eps = 1.0 - static_cast<double>(n_particles) * H.V_p / (L[0] * L[1] * L[2]);
  const double Pr = scene.real("gas.viscosity") * scene.real("gas.heat_capacity") / scene.real("gas.conductivity");
  const auto nu = Registry<closures::NusseltClosure>::instance().create(scene.string("closures.nusselt"));
  H.Nu = nu->Nu(H.eps, Re, Pr);
  H.h = H.Nu * scene.real("gas.conductivity") / H.d;
  H.tau_p = H.m_p * H.C_p / (H.h * H.A_p);
  return H;
}

// ---- Run ------------------------------------------------------------------------------------------
// Step to the end; after every step compare every particle with its closed form (exact(i, t)) and
// keep the largest difference. `trace` keeps the history of a few particles for the figures.
struct History {
  std::vector<double> t, worst;               // time [s], max_i |T_i - exact_i| after each step [K]
  std::vector<std::vector<double>> T;         // T of the traced particles [K]
  double max_error = 0.0;                     // over all particles and steps [K]
};

template <class Exact>
History run(Run& r, const Exact& exact, const std::vector<std::size_t>& trace) {
  History out;
  out.T.resize(trace.size());
  const double end = r.scene->real("time.end");
  auto record = [&] {
    const auto& ps = r.particles();
    double w = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i) w = std::max(w, std::fabs(ps.temperature[i] - exact(i, r.sim->time())));
    out.t.push_back(r.sim->time());
    out.worst.push_back(w);
    for (std::size_t k = 0; k < trace.size(); ++k) out.T[k].push_back(ps.temperature[trace[k]]);
    out.max_error = std::max(out.max_error, w);
  };
  record();
  while (r.sim->time() < end - 1e-9 * r.sim->dt()) {
    r.sim->step();
    record();
  }
  return out;
}

// The first particle of each class, to draw one history per class.
std::vector<std::size_t> one_per_class(const dem::ParticleSet& ps, std::vector<int>& cls) {
  std::vector<std::size_t> out;
  cls.clear();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (std::find(cls.begin(), cls.end(), ps.class_index[i]) == cls.end()) {
      cls.push_back(ps.class_index[i]);
      out.push_back(i);
    }
  return out;
}

std::vector<double> grid_of(double end, int n) {
  std::vector<double> t(n + 1);
  for (int k = 0; k <= n; ++k) t[k] = end * k / n;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options --------------------------------------------------------------------------------
    CLI::App app{"t14: particle energy with heat production (paper Eq. 11) against its closed form"};
    tutorials::SceneCli cli;
    double u0 = 0.5, dt_paper = 2.0e-4;
    std::vector<double> paper_eps = {0.45, 0.58};
    tutorials::add_scene_options(app, cli, T14_SCENE_FILE,
                                 "exit 1 unless every particle follows its closed form (heat bath and adiabatic: "
                                 "1e-9 K at every step tried; the paper's gas: first order in dt, of the size backward "
                                 "Euler predicts to 5 %)");
    app.add_option("--u0", u0, "superficial gas velocity of the paper's bed for part 4's tau [m/s]")->check(CLI::Range(0.0, 10.0));
    app.add_option("--paper-voidage", paper_eps, "voidages at which part 4 evaluates h [-]")->check(CLI::Range(0.36, 0.99));
    app.add_option("--paper-dt", dt_paper, "the paper's gas step, compared with tau_g in part 4 [s]")->check(CLI::PositiveNumber);
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t14", {});
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    std::string output = cli.output.empty() ? scene.string("output.directory") : cli.output;
    make_directories(output);
    WallTimer wall;
    bool ok = true;
    char line[320];

    // ---- 1. the heat bath ---------------------------------------------------------------------
    // The scene as it is. `--explain` shows the pipeline: six effects, no DEM step, no contacts.
    std::cout << "\n1. heat bath: particles held still in gas at " << scene.real("gas.initial_temperature") << " K\n";
    Run bath(cli.scene_file, cli.sets, {}, true);
    const std::size_t n_particles = bath.particles().size();
    const Heat H = heat_of(*bath.scene, n_particles);
    const double Tg = bath.scene->real("gas.initial_temperature"), T0 = bath.scene->real("particles.initial_temperature");
    // eps at the particles, as the porosity effect mapped it (one step of a second run maps them),
    // against the box's own value
    double eps_dev = 0.0;
    {
      Run probe(cli.scene_file, cli.sets, {});
      probe.sim->step();
      for (double e : probe.sim->state().x.eps) eps_dev = std::max(eps_dev, std::fabs(e - H.eps));
    }
    std::printf("   %zu particles, eps = 1 - N V_p / V = %.6f (mapped: within %.1e), Nu = %.4f (%s at Re = 0), "
                "h = %.3f W/(m^2 K), tau_p = m C_pp / (h A_p) = %.4f s\n",
                n_particles, H.eps, eps_dev, H.Nu, bath.scene->string("closures.nusselt").c_str(), H.h, H.tau_p);
    // The closed form of each particle, with its own heat production q_i (its class's).
    auto bath_exact = [&](std::size_t i, double t) {
      const double Teq = Tg + bath.particles().heat_production[i] * H.d / (6.0 * H.h);
      return Teq + (T0 - Teq) * std::exp(-t / H.tau_p);
    };
    std::vector<int> cls;
    const std::vector<std::size_t> trace = one_per_class(bath.particles(), cls);
    const History h1 = run(bath, bath_exact, trace);
    double Tg_drift = 0.0;
    for (double T : bath.sim->state().gas->T.data()) Tg_drift = std::max(Tg_drift, std::fabs(T - Tg));
    const auto names = bath.scene->children("classes");
    for (std::size_t k = 0; k < trace.size(); ++k) {
      const std::size_t i = trace[k];
      std::printf("   class %-9s q = %.4g W/m^3: T_eq = %.4f K, T(%.1f s) = %.6f K, closed form %.6f K\n",
                  names[static_cast<std::size_t>(cls[k])].c_str(), bath.particles().heat_production[i],
                  Tg + bath.particles().heat_production[i] * H.d / (6.0 * H.h), h1.t.back(), h1.T[k].back(),
                  bath_exact(i, h1.t.back()));
    }
    std::printf("   largest |T_p - closed form| over %zu particles and %zu steps: %.2e K; the bath moved %.1e K\n",
                n_particles, h1.t.size() - 1, h1.max_error, Tg_drift);

    // The step does not matter: the same run at other steps, up to 2.3 tau_p. Beside it, what an
    // explicit Euler step of the same equation would give, T += dt (T_eq - T) / tau_p, computed
    // here for the uniform class (it oscillates for dt > tau_p and grows for dt > 2 tau_p).
    std::cout << "   dt [s]   dt/tau_p   hotbed max error [K]   explicit Euler max error [K]\n";
    std::vector<double> dts = {0.01, 0.1, 0.5, 2.0, 4.0, 6.0}, bath_err, euler_err, bath_ratio;
    double bath_worst = h1.max_error;
    const double end = bath.scene->real("time.end");
    const double q_u = bath.particles().heat_production[trace[std::min<std::size_t>(1, trace.size() - 1)]];
    for (double dt : dts) {
      char s[64];
      std::snprintf(s, sizeof s, "time.dt_gas=%.17g", dt);
      Run r(cli.scene_file, cli.sets, {s});
      const History hr = run(r, bath_exact, {});
      const double Teq = Tg + q_u * H.d / (6.0 * H.h);
      double T = T0, e = 0.0;
      for (double t = dt; t <= end + 1e-9; t += dt) {
        T += dt * (Teq - T) / H.tau_p;
        e = std::max(e, std::fabs(T - (Teq + (T0 - Teq) * std::exp(-t / H.tau_p))));
      }
      bath_err.push_back(hr.max_error);
      euler_err.push_back(e);
      bath_ratio.push_back(dt / H.tau_p);
      bath_worst = std::max(bath_worst, hr.max_error);
      std::printf("   %6.2f   %8.4f   %.2e               %.3e\n", dt, dt / H.tau_p, hr.max_error, e);
    }
    const double tol_exact = 1e-9;  // K: round-off of ~1e3 steps at 345 K, plus the bath's drift (~1e-11 K)
    const bool ok1 = bath_worst <= tol_exact && eps_dev <= 1e-12;
    ok = ok && ok1;

    // ---- 2. adiabatic: heat production only ----------------------------------------------------
    // The same particles, and only two effects: no gas at all (the outer step is then time.dt_dem).
    std::cout << "\n2. adiabatic: effects heat_production and particle_energy only\n";
    Run adi(cli.scene_file, cli.sets, {"physics.effects=[\"heat_production\", \"particle_energy\"]"}, true);
    auto adi_exact = [&](std::size_t i, double t) { return T0 + adi.particles().heat_production[i] * t / (H.rho_p * H.C_p); };
    const History h2 = run(adi, adi_exact, trace);
    for (std::size_t k = 0; k < trace.size(); ++k)
      std::printf("   class %-9s dT/dt = q / (rho_p C_pp) = %.4f K/s: T(%.1f s) = %.6f K, closed form %.6f K\n",
                  names[static_cast<std::size_t>(cls[k])].c_str(), adi.particles().heat_production[trace[k]] / (H.rho_p * H.C_p),
                  h2.t.back(), h2.T[k].back(), adi_exact(trace[k], h2.t.back()));
    std::printf("   largest |T_p - closed form|: %.2e K\n", h2.max_error);
    const bool ok2 = h2.max_error <= tol_exact;
    ok = ok && ok2;

    // ---- 3. the paper's gas: two temperatures, and now the step matters --------------------------
    // gas.density back to the paper's 1.49 kg/m^3, and every class at the paper's q, so that all
    // particles are alike and the system has the two-temperature closed form of the header.
    std::cout << "\n3. the paper's gas (gas.density = 1.49): gas and particles relax together\n";
    std::vector<std::string> paper = {"gas.density=1.49", "time.dt_gas=1e-4", "time.end=0.04"};
    for (const auto& c : names) paper.push_back("classes." + c + ".heat_production=6.67e5");
    Run probe(cli.scene_file, cli.sets, paper);
    const Heat Hp = heat_of(*probe.scene, probe.particles().size());
    const double N = static_cast<double>(probe.particles().size());
    const double V = [&] { const auto L = probe.scene->reals("domain.size"); return L[0] * L[1] * L[2]; }();
    const double Cp = N * Hp.m_p * Hp.C_p;
    const double Cg = Hp.eps * probe.scene->real("gas.density") * probe.scene->real("gas.heat_capacity") * V;
    const double Hx = N * Hp.h * Hp.A_p, P = N * 6.67e5 * Hp.V_p;
    const double lambda = Hx * (1.0 / Cp + 1.0 / Cg), D_inf = P / (Cp * lambda);
    const double Tp0 = probe.scene->real("particles.initial_temperature"), Tg0 = probe.scene->real("gas.initial_temperature");
    const double E0 = Cp * Tp0 + Cg * Tg0;
    auto two_temperature = [&](double t, double& Tp, double& Tgas) {
      const double D = D_inf + (Tp0 - Tg0 - D_inf) * std::exp(-lambda * t);
      Tp = (E0 + P * t + Cg * D) / (Cp + Cg);
      Tgas = Tp - D;
    };
    std::printf("   C_p = %.4e J/K (particles), C_g = %.4e J/K (gas, %.0f times less), H = %.4e W/K\n"
                "   tau_p = C_p / H = %.4f s, tau_g = C_g / H = %.3e s, 1 / lambda = %.3e s\n",
                Cp, Cg, Cp / Cg, Hx, Cp / Hx, Cg / Hx, 1.0 / lambda);
    std::cout << "   dt [s]    dt*lambda   max |T_g - exact| [K]   max |T_p - exact| [K]   energy residual\n";
    std::vector<double> pdts = {1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 4e-2}, gas_err, part_err, gas_ratio;
    double worst_residual = 0.0;
    for (double dt : pdts) {
      char s[64];
      std::snprintf(s, sizeof s, "time.dt_gas=%.17g", dt);
      std::vector<std::string> set = paper;
      set.push_back(s);
      Run r(cli.scene_file, cli.sets, set);
      double eg = 0.0, ep = 0.0;
      while (r.sim->time() < 0.04 - 1e-9 * dt) {
        r.sim->step();
        double Tp, Tgas;
        two_temperature(r.sim->time(), Tp, Tgas);
        eg = std::max(eg, std::fabs(r.sim->state().gas->T[0] - Tgas));
        for (double T : r.particles().temperature) ep = std::max(ep, std::fabs(T - Tp));
      }
      const double res = std::fabs(r.sim->energy_balance().relative);
      worst_residual = std::max(worst_residual, res);
      gas_err.push_back(eg);
      part_err.push_back(ep);
      gas_ratio.push_back(dt * lambda);
      std::printf("   %.0e     %7.4f     %.3e               %.3e               %.1e\n", dt, dt * lambda, eg, ep, res);
    }
    // The observed order of the gas error between the two smallest steps: the scheme holds T_g
    // at its new level over the step (backward Euler in the gas), first order.
    const double order = std::log(gas_err[1] / gas_err[0]) / std::log(pdts[1] / pdts[0]);
    // And its size: the gas starts X_0 = (T_p0 - T_g0) C_p / (C_p + C_g) away from where it is
    // going and relaxes as e^{-lambda t}; backward Euler gives (1 + lambda dt)^{-n} instead, whose
    // error, largest at lambda t = 1, is X_0 lambda dt / (2 e) to leading order in lambda dt.
    const double X0 = (Tp0 - Tg0) * Cp / (Cp + Cg), predicted = X0 * lambda * pdts[0] / (2.0 * std::numbers::e);
    std::printf("   observed order of the gas error (dt = 1e-4 and 2e-4 s): %.3f (expected 1); error at dt = 1e-4 s "
                "%.4e K, backward Euler's leading term X_0 lambda dt / (2 e) = %.4e K (ratio %.4f)\n",
                order, gas_err[0], predicted, gas_err[0] / predicted);
    const double tol_residual = 1e-9;  // relative, as the coupled tutorials (t08: 1e-8)
    const bool ok3 = order >= 0.9 && order <= 1.1 && std::fabs(gas_err[0] / predicted - 1.0) <= 0.05 && worst_residual <= tol_residual;
    ok = ok && ok3;

    // ---- 4. tau at the paper's values -----------------------------------------------------------
    // The paper's bed: gas flowing at u0, h from the same closure at Re = rho_g d u0 / mu (the slip
    // u0 / eps times eps: the closure's superficial Re), at two voidages (emulsion, bed mean).
    std::cout << "\n4. the paper's operating point (u0 = " << u0 << " m/s, dt_gas = " << dt_paper << " s)\n";
    const Scene& ref = *probe.scene;
    const double Re = ref.real("gas.density") * Hp.d * u0 / ref.real("gas.viscosity");
    const double Pr = ref.real("gas.viscosity") * ref.real("gas.heat_capacity") / ref.real("gas.conductivity");
    const auto nu = Registry<closures::NusseltClosure>::instance().create(ref.string("closures.nusselt"));
    std::vector<std::string> tau_lines;
    for (double e : paper_eps) {
      const double h = nu->Nu(e, Re, Pr) * ref.real("gas.conductivity") / Hp.d;
      const double tp = Hp.rho_p * Hp.C_p * Hp.d / (6.0 * h);
      const double tg = e * ref.real("gas.density") * ref.real("gas.heat_capacity") * Hp.d / (6.0 * (1.0 - e) * h);
      std::snprintf(line, sizeof line,
                    "   eps = %.2f: Re = %.1f, Pr = %.3f, Nu = %.3f, h = %.1f W/(m^2 K); tau_p = %.3f s (dt/tau_p = %.1e), "
                    "tau_g = %.3e s (dt/tau_g = %.3f; an explicit exchange needs dt < 2 tau_g = %.1e s)\n",
                    e, Re, Pr, nu->Nu(e, Re, Pr), h, tp, dt_paper / tp, tg, dt_paper / tg, 2.0 * tg);
      std::cout << line;
      tau_lines.push_back(line);
    }

    // ---- Output -----------------------------------------------------------------------------------
    std::string csv = "# t14 part 1 (heat bath) and 2 (adiabatic): traced particles, simulated and closed form [K]\ntime_s";
    for (std::size_t k = 0; k < trace.size(); ++k) {
      const std::string c = names[static_cast<std::size_t>(cls[k])];
      csv += ",bath_" + c + "_K,bath_" + c + "_exact_K";
    }
    csv += ",bath_max_error_K\n";
    for (std::size_t n = 0; n < h1.t.size(); ++n) {
      std::snprintf(line, sizeof line, "%.6g", h1.t[n]);
      csv += line;
      for (std::size_t k = 0; k < trace.size(); ++k) {
        std::snprintf(line, sizeof line, ",%.12g,%.12g", h1.T[k][n], bath_exact(trace[k], h1.t[n]));
        csv += line;
      }
      std::snprintf(line, sizeof line, ",%.3e\n", h1.worst[n]);
      csv += line;
    }
    write_file_atomic(output + "/temperature_history.csv", csv);
    std::string ecsv = "# t14: largest error against the closed form [K] by step\ncase,dt_s,dt_over_tau,error_K,error_Tp_K\n";
    for (std::size_t k = 0; k < dts.size(); ++k) {
      std::snprintf(line, sizeof line, "heat_bath,%.6g,%.6g,%.3e,\nexplicit_euler,%.6g,%.6g,%.6e,\n", dts[k], bath_ratio[k],
                    bath_err[k], dts[k], bath_ratio[k], euler_err[k]);
      ecsv += line;
    }
    for (std::size_t k = 0; k < pdts.size(); ++k) {
      std::snprintf(line, sizeof line, "paper_gas,%.6g,%.6g,%.6e,%.6e\n", pdts[k], gas_ratio[k], gas_err[k], part_err[k]);
      ecsv += line;
    }
    write_file_atomic(output + "/error_vs_dt.csv", ecsv);

    Figure a, b;
    a.title = "heat bath: T_p(t), hotbed (points) and closed form (lines)";
    b.title = "adiabatic: T_p(t), hotbed (points) and q t / (rho_p C_pp) (lines)";
    a.xlabel = b.xlabel = "time [s]";
    a.ylabel = b.ylabel = "T_p [K]";
    a.key_position = "top right";
    b.key_position = "top left";
    const auto tf = grid_of(h1.t.back(), 200);
    for (std::size_t k = 0; k < trace.size(); ++k) {
      const std::string c = names[static_cast<std::size_t>(cls[k])];
      std::vector<double> ts, Ts, ta, Ta, ex, ea;
      for (std::size_t n = 0; n < h1.t.size(); n += 6) ts.push_back(h1.t[n]), Ts.push_back(h1.T[k][n]);
      for (std::size_t n = 0; n < h2.t.size(); n += 6) ta.push_back(h2.t[n]), Ta.push_back(h2.T[k][n]);
      for (double t : tf) ex.push_back(bath_exact(trace[k], t)), ea.push_back(adi_exact(trace[k], t));
      const int col = static_cast<int>(k) + 1;
      a.series.push_back({c + ", hotbed", ts, Ts, "points", 0, col});
      a.series.push_back({c + ", closed form", tf, ex, "lines", 0, col});
      b.series.push_back({c + ", hotbed", ta, Ta, "points", 0, col});
      b.series.push_back({c + ", closed form", tf, ea, "lines", 0, col});
    }
    render_png_multiplot({a, b}, 1, 2, output + "/temperature_history.png", 1400, 540);

    Figure c, e;
    c.title = "heat bath: largest |T_p - closed form| over the particles";
    c.xlabel = "time [s]";
    c.ylabel = "error [K]";
    c.logy = true;
    c.series.push_back({"hotbed, dt = " + std::to_string(bath.scene->real("time.dt_gas")).substr(0, 4) + " s", h1.t, h1.worst, "lines"});
    e.title = "largest error against the closed form, by step";
    e.xlabel = "dt / tau  (tau: tau_p in the bath, 1 / lambda with the paper's gas)";
    e.ylabel = "max |T - closed form| [K]";
    e.logx = e.logy = true;
    e.key_position = "top right";
    e.yrange = {1e-16, 1e9};
    e.series.push_back({"heat bath, hotbed (exact relaxation)", bath_ratio, bath_err, "linespoints", 0, 1});
    e.series.push_back({"heat bath, explicit Euler (for comparison)", bath_ratio, euler_err, "linespoints", 2, 2});
    e.series.push_back({"paper's gas, hotbed: T_g", gas_ratio, gas_err, "linespoints", 0, 3});
    e.series.push_back({"paper's gas, hotbed: T_p", gas_ratio, part_err, "linespoints", 0, 4});
    render_png_multiplot({c, e}, 1, 2, output + "/error.png", 1400, 540);

    // ---- Check ------------------------------------------------------------------------------------
    std::printf("\nwall time %.1f s; files in %s/ (temperature_history.png, error.png, temperature_history.csv, error_vs_dt.csv)\n",
                wall.seconds(), output.c_str());
    std::printf("check: heat bath max error %.2e K at every dt (tolerance %.0e K), eps mapped within %.1e (1e-12) %s\n",
                bath_worst, tol_exact, eps_dev, ok1 ? "ok" : "FAIL");
    std::printf("check: adiabatic max error %.2e K (tolerance %.0e K) %s\n", h2.max_error, tol_exact, ok2 ? "ok" : "FAIL");
    std::printf("check: paper's gas, observed order %.3f in [0.9, 1.1], error / backward-Euler prediction %.4f "
                "(1 +- 0.05), energy residual %.1e (%.0e) %s\n",
                order, gas_err[0] / predicted, worst_residual, tol_residual, ok3 ? "ok" : "FAIL");
    return cli.check && !ok ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t14_particle_energy: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t14_particle_energy: internal error: " << e.what() << "\n";
    return 3;
  }
}
