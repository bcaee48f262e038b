// coupling_fixed_bed: the paper's Section 3 verification through the full coupled code.
//
// A fixed bed of 3.95 mm particles on a 4 mm simple cubic lattice (eps = 0.49579; paper Tables 1-2,
// water-like "gas"), initially at 273 K, heated by gas entering at 373 K with a superficial
// velocity U (the paper gives none: docs/paper_notes.md item 7; 0.01 m/s, and 0.005 and 0.02 m/s in the full run),
// without and with a uniform heat production (1e7 W/m^3 of particle, paper Figs. 1-2). 4 mm
// cells, gas dt 2e-3 s (paper). Effects: gas_flow, porosity, gas_energy, particle_energy,
// interphase_heat (+ heat_production) — no particle_motion, so no contact search and no DEM step.
// The bed is uniform across, so one 4 mm x 4 mm column with periodic sides is the paper's
// 25 x 25 x 125 bed exactly (every column is the same); `hotbed run scenes/paper/fixed_bed_section3.toml`
// runs the full bed.
// Reference: the semi-analytic solution (verification/fixed_bed: Anzelius/Schumann with gas
// holdup and heat production, paper Eqs. 12-13) with the same h = Gunn(eps, Re = rho d U / mu, Pr).
// Measure: the largest |theta_sim - theta_ref| over all cell centres of the bed, gas and particles,
// at t = 5, 10 and 15 s (the front inside the bed), theta = (T - T0)/(T_in - T0). Tolerance 0.02.
#include <cmath>
#include <sstream>

#include "closures/nusselt.h"
#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "verification/common/case.h"
#include "verification/coupling/coupled_run.h"
#include "verification/fixed_bed/fixed_bed_problem.h"

namespace hotbed::verification::coupling_cases {
namespace {

std::string fixed_bed_scene(double U, double q) {
  std::ostringstream s;
  s << "[scene]\nname = \"coupling_fixed_bed\"\n"
    << "[domain]\nsize = [0.004, 0.004, 0.5]\n[grid]\ncells = [1, 1, 125]\n"
    << "[physics]\neffects = [\"gas_flow\", \"porosity\", \"gas_energy\", \"particle_energy\", \"interphase_heat\""
    << (q > 0 ? ", \"heat_production\"" : "") << "]\n"
    << "[gas]\ndensity = 1000.0\nviscosity = 1.0e-3\nheat_capacity = 4187.0\nconductivity = 0.5\n"
    << "initial_temperature = 273.0\n"
    << "[particles]\ndiameter = 3.95e-3\ndensity = 8400.0\nheat_capacity = 385.0\ninitial_temperature = 273.0\n"
    << "heat_production = " << q << "\n"
    << "[arrangement]\ntype = \"lattice\"\ncount = 0\nspacing = 4.0e-3\njitter = 0.0\n"
    << "[boundary.x_min]\ntype = \"periodic\"\n[boundary.x_max]\ntype = \"periodic\"\n"
    << "[boundary.y_min]\ntype = \"periodic\"\n[boundary.y_max]\ntype = \"periodic\"\n"
    << "[boundary.z_min]\ntype = \"velocity_inlet\"\nvelocity = " << U << "\ntemperature = 373.0\n"
    << "[boundary.z_max]\ntype = \"pressure_outlet\"\n"
    << "[closures]\nnusselt = \"gunn_1978\"\n[coupling]\nkernel = \"centroid\"\n"
    << "[time]\ndt_gas = 2.0e-3\n";
  return s.str();
}

class FixedBedCase : public VerificationCase {
 public:
  std::string name() const override { return "coupling_fixed_bed"; }
  std::string category() const override { return "coupling"; }
  std::string description() const override {
    return "paper Section 3 fixed bed through the coupled code (frozen particles): axial gas and particle "
           "temperatures vs the semi-analytic solution, with and without heat production, max deviation <= 0.02";
  }
  Json run(const VerifyOptions& opt) const override {
    WallTimer total;
    const double tol = 0.02, T0 = 273.0, Tin = 373.0;
    const std::vector<double> speeds = opt.quick ? std::vector<double>{0.01} : std::vector<double>{0.005, 0.01, 0.02};
    const std::vector<double> times = {5.0, 10.0, 15.0};
    Json rows = Json::array();
    bool pass = true;
    double worst = 0.0;
    std::ostringstream log;
    log << "coupling_fixed_bed: 125 layers of 4 mm, eps = 0.49579, dt_gas = 2e-3 s; max |theta_sim - theta_ref|\n"
        << "  U [m/s]  q [W/m^3]  h [W/m^2K]   t [s]   gas        particles   wall [s]\n";
    const auto gunn = Registry<closures::NusseltClosure>::instance().create("gunn_1978");
    for (double U : speeds)
      for (double q : {0.0, 1.0e7}) {
        WallTimer wt;
        CoupledRun run(fixed_bed_scene(U, q), "coupling_fixed_bed");
        const auto& st = run.sim->state();
        const double eps = st.gas->eps[0], d = 3.95e-3;
        fixed_bed::FixedBedProblem ref;
        ref.porosity = eps;
        ref.superficial_velocity = U;
        ref.heat_production = q;
        ref.h = gunn->Nu(eps, 1000.0 * d * U / 1.0e-3, 1.0e-3 * 4187.0 / 0.5) * 0.5 / d;
        for (double t : times) {
          run.advance_to(t);
          const auto& ps = st.particles->dem->particles();
          double eg = 0.0, ep = 0.0;
          for (int k = 0; k < st.gas->grid.nz(); ++k) {
            const double z = st.gas->grid.zc(k);
            const auto r = ref.temperatures(z, run.sim->time());
            eg = std::max(eg, std::fabs((st.gas->T[static_cast<std::size_t>(k)] - r.gas) / (Tin - T0)));
          }
          for (std::size_t i = 0; i < ps.size(); ++i) {
            const auto r = ref.temperatures(ps.position[i].z, run.sim->time());
            ep = std::max(ep, std::fabs((ps.temperature[i] - r.particle) / (Tin - T0)));
          }
          const bool ok = eg <= tol && ep <= tol;
          pass = pass && ok;
          worst = std::max({worst, eg, ep});
          char buf[200];
          std::snprintf(buf, sizeof buf, "  %.3f    %.1e    %8.1f     %4.1f    %.2e   %.2e    %.2f%s\n", U, q, ref.h, t, eg,
                        ep, wt.seconds(), ok ? "" : "  FAIL");
          log << buf;
          Json row = Json::object();
          row["superficial_velocity_m_per_s"] = U;
          row["heat_production_W_per_m3"] = q;
          row["h_W_per_m2K"] = ref.h;
          row["time_s"] = t;
          row["max_dev_gas"] = eg;
          row["max_dev_particles"] = ep;
          row["wall_s"] = wt.seconds();
          rows.push_back(row);
        }
        const auto b = run.sim->energy_balance();
        log << "    energy balance: relative residual " << b.relative << ", exchange mismatch " << b.exchange_mismatch
            << " J\n";
      }
    if (opt.log) *opt.log << log.str();
    Json j = Json::object();
    j["name"] = name();
    j["pass"] = pass;
    j["max_deviation"] = worst;
    j["tolerance"] = tol;
    j["runs"] = rows;
    j["wall_s"] = total.seconds();
    return j;
  }
};

}  // namespace
}  // namespace hotbed::verification::coupling_cases

HOTBED_REGISTER(hotbed::verification::VerificationCase, hotbed::verification::coupling_cases::FixedBedCase,
                "coupling_fixed_bed")
