// coupling_adiabatic_box and coupling_periodic_momentum: what the phases exchange is conserved.
//
// coupling_adiabatic_box: a closed box (no-slip, adiabatic walls, gas at rest) of air at 300 K
// with a frozen lattice of 1 mm glass spheres at 400 K. Effects gas_flow, porosity, gas_energy,
// particle_energy, interphase_heat. Total heat content (gas + particles) conserved to 1e-10
// relative over the run, and both phases reach the mixed temperature
//     T_mix = (sum_p m_p C_pp T_p0 + sum_c rho_g C_pg eps_c V T_g0) / (sum_p m_p C_pp + sum_c rho_g C_pg eps_c V)
// (computed here from the initial state) within 1e-6 K after 30 particle time constants (gas step
// 0.02 s, the viscous limit of the 2 mm cells).
//
// coupling_periodic_momentum: a fully periodic box of air at rest with 200 moving particles, no
// gravity, no contacts (so no walls act), drag only (eps_g = 1: with porosity the term -eps grad p of the gas does
// not telescope over a periodic box, so the gas alone would not conserve momentum; see
// docs/coupling.md). The sum of gas momentum (solved faces) and particle momentum is conserved
// to 1e-12 of sum m |v0| over 200 gas steps, for particles with response times far above and far
// below the DEM step (d = 1 mm: 3e4 DEM steps; d = 2 um: 0.12 DEM steps).
#include <cmath>
#include <random>
#include <sstream>

#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "verification/common/case.h"
#include "verification/coupling/coupled_run.h"

namespace hotbed::verification::coupling_cases {
namespace {

class AdiabaticBoxCase : public VerificationCase {
 public:
  std::string name() const override { return "coupling_adiabatic_box"; }
  std::string category() const override { return "coupling"; }
  std::string description() const override {
    return "closed adiabatic box, hot frozen particles in cold gas: heat content conserved to 1e-10, mixed "
           "temperature reached within 1e-6 K";
  }
  Json run(const VerifyOptions& opt) const override {
    WallTimer total;
    const std::string toml =
        "[scene]\nname = \"coupling_adiabatic_box\"\n"
        "[domain]\nsize = [0.008, 0.008, 0.008]\n[grid]\ncells = [4, 4, 4]\n"
        "[physics]\neffects = [\"gas_flow\", \"porosity\", \"gas_energy\", \"particle_energy\", \"interphase_heat\"]\n"
        "[gas]\ndensity = 1.2\nviscosity = 1.8e-5\nheat_capacity = 1000.0\nconductivity = 0.026\n"
        "initial_temperature = 300.0\n"
        "[particles]\ndiameter = 1.0e-3\ndensity = 2500.0\nheat_capacity = 800.0\ninitial_temperature = 400.0\n"
        "[arrangement]\ntype = \"lattice\"\ncount = 0\nspacing = 2.0e-3\njitter = 0.0\n"
        "[boundary.x_min]\ntype = \"no_slip\"\n[boundary.x_max]\ntype = \"no_slip\"\n"
        "[boundary.y_min]\ntype = \"no_slip\"\n[boundary.y_max]\ntype = \"no_slip\"\n"
        "[boundary.z_min]\ntype = \"no_slip\"\n[boundary.z_max]\ntype = \"no_slip\"\n"
        "[time]\ndt_gas = 0.02\n";
    CoupledRun run(toml, "coupling_adiabatic_box");
    const auto& st = run.sim->state();
    const auto& ps = st.particles->dem->particles();
    double cp = 0.0, cpT = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      cp += ps.mass[i] * 800.0;
      cpT += ps.mass[i] * 800.0 * ps.temperature[i];
    }
    double cg = 0.0, cgT = 0.0;
    const double V = st.gas->grid.cell_volume();
    for (std::size_t c = 0; c < st.gas->T.size(); ++c) {
      cg += 1.2 * 1000.0 * st.gas->eps[c] * V;
      cgT += 1.2 * 1000.0 * st.gas->eps[c] * V * st.gas->T[c];
    }
    const double Tmix = (cpT + cgT) / (cp + cg);
    const double H0 = run.sim->heat_content();
    // particle time constant m C / (h A) with Nu ~ 2: about 6.4 s; run 30 of them
    const double t_end = opt.quick ? 200.0 : 400.0;
    double worst_drift = 0.0;
    while (run.sim->time() < t_end - 1e-9) {
      run.sim->step();
      worst_drift = std::max(worst_drift, std::fabs(run.sim->heat_content() / H0 - 1.0));
    }
    double dev = 0.0;
    for (double T : ps.temperature) dev = std::max(dev, std::fabs(T - Tmix));
    for (double T : st.gas->T.data()) dev = std::max(dev, std::fabs(T - Tmix));
    const double tol_e = 1e-10, tol_T = 1e-6;
    const bool pass = worst_drift <= tol_e && dev <= tol_T;
    const auto b = run.sim->energy_balance();
    if (opt.log)
      *opt.log << "coupling_adiabatic_box: " << ps.size() << " particles, T_mix = " << Tmix << " K\n"
               << "  largest |H(t)/H(0) - 1| = " << worst_drift << " (tolerance " << tol_e << ")\n"
               << "  largest |T - T_mix| at t = " << run.sim->time() << " s: " << dev << " K (tolerance " << tol_T
               << ")\n  exchange mismatch gas vs particles: " << b.exchange_mismatch << " J\n";
    Json j = Json::object();
    j["name"] = name();
    j["pass"] = pass;
    j["heat_content_drift"] = worst_drift;
    j["heat_content_tolerance"] = tol_e;
    j["T_mix_K"] = Tmix;
    j["max_deviation_from_T_mix_K"] = dev;
    j["temperature_tolerance_K"] = tol_T;
    j["exchange_mismatch_J"] = b.exchange_mismatch;
    j["wall_s"] = total.seconds();
    return j;
  }
};

class PeriodicMomentumCase : public VerificationCase {
 public:
  std::string name() const override { return "coupling_periodic_momentum"; }
  std::string category() const override { return "coupling"; }
  std::string description() const override {
    return "periodic box, moving particles in gas at rest, drag only: gas + particle momentum conserved to 1e-12, "
           "for response times far above and far below the DEM step";
  }
  Json run(const VerifyOptions& opt) const override {
    WallTimer total;
    Json rows = Json::array();
    bool pass = true;
    double worst = 0.0;
    std::ostringstream log;
    log << "coupling_periodic_momentum: 200 particles, 200 gas steps of 1e-3 s\n"
        << "  d [m]     tau_p/dt_dem   |dP|/sum m|v0|   gas received / particles gave   wall [s]\n";
    for (double d : {1.0e-3, 2.0e-6}) {
      WallTimer wt;
      std::ostringstream s;
      s << "[scene]\nname = \"coupling_periodic_momentum\"\n"
        << "[domain]\nsize = [0.01, 0.01, 0.01]\n[grid]\ncells = [6, 6, 6]\n"
        << "[physics]\neffects = [\"gas_flow\", \"drag\", \"particle_motion\"]\n"
        << "[gas]\ndensity = 1.2\nviscosity = 1.8e-5\n"
        << "[particles]\ndiameter = " << d << "\ndensity = 1000.0\n"
        << "[arrangement]\ntype = \"lattice\"\ncount = 200\nspacing = 1.5e-3\njitter = 0.0\n"
        ;
      for (const char* side : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
        s << "[boundary." << side << "]\ntype = \"periodic\"\n";
      s << "[time]\ndt_gas = 1.0e-3\ndt_dem = 1.0e-4\n";
      CoupledRun run(s.str(), "coupling_periodic_momentum");
      auto& ps = run.sim->state().particles->dem->mutable_particles();
      std::mt19937_64 rng(42);
      std::uniform_real_distribution<double> U(-1.0, 1.0);
      double scale = 0.0;
      for (std::size_t i = 0; i < ps.size(); ++i) {
        ps.velocity[i] = {U(rng), U(rng), U(rng)};
        scale += ps.mass[i] * norm(ps.velocity[i]);
      }
      auto total_p = [&] {
        const auto g = run.sim->gas_momentum(), p = run.sim->particle_momentum();
        return std::array<double, 3>{g[0] + p[0], g[1] + p[1], g[2] + p[2]};
      };
      const auto P0 = total_p();
      double dev = 0.0;
      for (int k = 0; k < 200; ++k) {
        run.sim->step();
        const auto P = total_p();
        for (int c = 0; c < 3; ++c) dev = std::max(dev, std::fabs(P[c] - P0[c]) / scale);
      }
      const auto& L = run.sim->state().total;
      double ratio = 0.0;
      for (int c = 0; c < 3; ++c) ratio = std::max(ratio, std::fabs(L.drag_to_gas[c] + L.drag_to_particles[c]) / scale);
      const double tau = 1000.0 * d * d / (18.0 * 1.8e-5);
      const bool ok = dev <= 1e-12;
      pass = pass && ok;
      worst = std::max(worst, dev);
      char buf[200];
      std::snprintf(buf, sizeof buf, "  %.1e   %10.3g     %.2e         %.2e                         %.2f%s\n", d, tau / 1e-4,
                    dev, ratio, wt.seconds(), ok ? "" : "  FAIL");
      log << buf;
      Json row = Json::object();
      row["diameter_m"] = d;
      row["response_time_over_dt_dem"] = tau / 1e-4;
      row["momentum_drift_relative"] = dev;
      row["ledger_mismatch_relative"] = ratio;
      row["wall_s"] = wt.seconds();
      rows.push_back(row);
    }
    if (opt.log) *opt.log << log.str();
    Json j = Json::object();
    j["name"] = name();
    j["pass"] = pass;
    j["max_momentum_drift"] = worst;
    j["tolerance"] = 1e-12;
    j["runs"] = rows;
    j["wall_s"] = total.seconds();
    return j;
  }
};

}  // namespace
}  // namespace hotbed::verification::coupling_cases

HOTBED_REGISTER(hotbed::verification::VerificationCase, hotbed::verification::coupling_cases::AdiabaticBoxCase,
                "coupling_adiabatic_box")
HOTBED_REGISTER(hotbed::verification::VerificationCase, hotbed::verification::coupling_cases::PeriodicMomentumCase,
                "coupling_periodic_momentum")
