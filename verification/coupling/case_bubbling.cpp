// coupling_bubbling_smoke: the paper's H0/W = 0.5, u0 = 0.5 m/s bed (scenes/paper/bubbling_h05_u05.toml,
// embedded at build time) run for 0.2 s from the paper's lattice start, with every effect on.
//
// Passes when: every particle position, velocity and temperature and every gas field value stays
// finite; the pressure drop from the inlet face to the top cell, averaged over 0.1-0.2 s, lies
// within 10 % of what the bed and the gas column weigh,
//     dp_expected = N m_p g / A + rho_g g sum_k eps_k dz        (static balance of both phases),
// and fluctuates (standard deviation over the window > 0.5 % of its mean); the bed voidage
// (cells below the 99 % bed height) changes over the window (standard deviation > 0.002); and the
// energy balance closes to 1e-8. Quick (CI) version: the same bed 0.02 m wide (8 cells, 9,306
// particles); full: the paper's 0.08 m (37,225 particles), test label long.
#include <cmath>
#include <numeric>
#include <sstream>

#include "hotbed_paper_scene.h"
#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "lib/sim/diagnostics.h"
#include "verification/common/case.h"
#include "verification/coupling/coupled_run.h"

namespace hotbed::verification::coupling_cases {
namespace {

double stddev(const std::vector<double>& v, double* mean) {
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  *mean = m;
  return std::sqrt(s / static_cast<double>(v.size()));
}

bool all_finite(const sim::State& st) {
  const auto& ps = st.particles->dem->particles();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!std::isfinite(ps.position[i].x + ps.position[i].y + ps.position[i].z + ps.velocity[i].x + ps.velocity[i].y +
                       ps.velocity[i].z + ps.temperature[i]))
      return false;
  for (double x : st.gas->T.data())
    if (!std::isfinite(x)) return false;
  for (double x : st.gas->flow->modified_pressure().data())
    if (!std::isfinite(x)) return false;
  return true;
}

class BubblingSmokeCase : public VerificationCase {
 public:
  std::string name() const override { return "coupling_bubbling_smoke"; }
  std::string category() const override { return "coupling"; }
  bool round_off_sensitive() const override { return true; }  // many particles: chaotic
  std::string description() const override {
    return "paper H0/W = 0.5, u0 = 0.5 m/s bed for 0.2 s, all effects: finite, pressure drop fluctuating about the "
           "bed weight (10%), voidage changing, energy balance closed";
  }
  Json run(const VerifyOptions& opt) const override {
    WallTimer total;
    std::vector<std::string> over = {"output.progress=false"};
    if (opt.quick) {
      over.push_back("domain.size=[0.02, 0.01, 0.2]");
      over.push_back("grid.cells=[8, 4, 80]");
      over.push_back("arrangement.count=9306");
    }
    CoupledRun run(kPaperBubblingScene, "scenes/paper/bubbling_h05_u05.toml", over);
    const auto& st = run.sim->state();
    const auto& G = *st.gas;
    const auto& ps = st.particles->dem->particles();
    const double A = G.grid.length(grid::Axis::x) * G.grid.length(grid::Axis::y);
    double mass = 0.0;
    for (double m : ps.mass) mass += m;
    const double g = 9.81;
    std::vector<double> dp, dp_exp, voidage;
    bool finite = true;
    const double t_end = 0.2, t0 = 0.1;
    while (run.sim->time() < t_end - 1e-9) {
      run.sim->step();
      if (run.sim->steps() % 25 != 0) continue;
      finite = finite && all_finite(st);
      if (!finite) break;
      if (run.sim->time() < t0 - 1e-9) continue;
      dp.push_back(sim::pressure_drop(st));
      dp_exp.push_back(mass * g / A + sim::gas_column_weight(st));
      voidage.push_back(sim::bed_voidage(st));
    }
    Json j = Json::object();
    j["name"] = name();
    j["particles"] = static_cast<long>(ps.size());
    if (!finite || dp.size() < 4) {
      j["pass"] = false;
      j["finite"] = finite;
      j["wall_s"] = total.seconds();
      return j;
    }
    double dp_mean = 0.0, exp_mean = 0.0, eps_mean = 0.0;
    const double dp_sd = stddev(dp, &dp_mean), eps_sd = stddev(voidage, &eps_mean);
    stddev(dp_exp, &exp_mean);
    const double dev = dp_mean / exp_mean - 1.0;
    const auto b = run.sim->energy_balance();
    const bool ok_dp = std::fabs(dev) <= 0.10, ok_fl = dp_sd > 0.005 * dp_mean, ok_eps = eps_sd > 0.002,
               ok_e = b.relative <= 1e-8;
    const bool pass = finite && ok_dp && ok_fl && ok_eps && ok_e;
    if (opt.log)
      *opt.log << "coupling_bubbling_smoke: " << ps.size() << " particles, 0.2 s, window 0.1-0.2 s\n"
               << "  pressure drop " << dp_mean << " Pa (sd " << dp_sd << "), bed + gas weight " << exp_mean
               << " Pa: deviation " << dev << (ok_dp ? "" : "  FAIL") << (ok_fl ? "" : "  (not fluctuating: FAIL)")
               << "\n  bed voidage " << eps_mean << " (sd " << eps_sd << ")" << (ok_eps ? "" : "  FAIL")
               << "\n  energy balance relative residual " << b.relative << (ok_e ? "" : "  FAIL") << "\n";
    j["pass"] = pass;
    j["finite"] = finite;
    j["pressure_drop_mean_Pa"] = dp_mean;
    j["pressure_drop_sd_Pa"] = dp_sd;
    j["weight_per_area_Pa"] = exp_mean;
    j["pressure_drop_deviation"] = dev;
    j["bed_voidage_mean"] = eps_mean;
    j["bed_voidage_sd"] = eps_sd;
    j["energy_relative_residual"] = b.relative;
    j["wall_s"] = total.seconds();
    return j;
  }
};

}  // namespace
}  // namespace hotbed::verification::coupling_cases

HOTBED_REGISTER(hotbed::verification::VerificationCase, hotbed::verification::coupling_cases::BubblingSmokeCase,
                "coupling_bubbling_smoke")
