// The stability limits `hotbed run --explain` prints (lib/sim/stability.h): the paper's bubbling
// bed (scenes/paper/bubbling_h05_u05.toml) against values computed by hand from the paper's
// parameters (Mu et al., Tables 3-4; formulas written out here, docs/stability.md), and the
// enforced limits against what the run itself refuses.
#define BOOST_TEST_MODULE stability
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "closures/drag.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/sim/check.h"
#include "lib/sim/simulation.h"
#include "lib/sim/stability.h"

using hotbed::sim::StabilityLimit;

namespace {

const std::string kPaper = std::string(HOTBED_SOURCE_DIR) + "/scenes/paper/bubbling_h05_u05.toml";

std::map<std::string, StabilityLimit> limits_of(const hotbed::Scene& scene) {
  const hotbed::sim::Pipeline p = hotbed::sim::check_scene(scene);
  std::map<std::string, StabilityLimit> m;
  for (const StabilityLimit& l : hotbed::sim::stability_limits(scene, p)) m[l.name] = l;
  return m;
}

// The paper's values (Table 4 and the scene).
constexpr double d = 9.95e-4, R = d / 2, rho_p = 667.0, Y = 5.0e5, nu = 0.45, Cp = 1670.0;
constexpr double rho_g = 1.49, mu = 1.0e-5, Cg = 1670.0, k = 0.0209, U = 0.5, h = 2.5e-3;

}  // namespace

BOOST_AUTO_TEST_CASE(paper_scene_limits_against_hand_computation) {
  const hotbed::Scene scene = hotbed::Scene::from_file(kPaper);
  const auto L = limits_of(scene);
  for (const char* n : {"dem_rayleigh", "dem_hertz_contact", "gas_flow_start", "gas_cfl_bed", "gas_cfl_bubbles",
                        "gas_energy_cfl_bed", "particle_momentum_response", "particle_thermal_relaxation",
                        "gas_thermal_relaxation"})
    BOOST_TEST(L.count(n) == 1u, n);
  const double m = rho_p * std::numbers::pi / 6.0 * d * d * d;  // 3.440e-7 kg

  // Rayleigh time: pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = Y / (2 (1 + nu)) = 172,414 Pa:
  // pi 4.975e-4 sqrt(667 / 172414) / 0.949995 = 1.0233e-4 s; enforced at 0.2 t_R = 2.0466e-5 s.
  const auto& r = L.at("dem_rayleigh");
  BOOST_TEST(std::fabs(r.time_scale / 1.0233e-4 - 1.0) < 1e-4);
  BOOST_TEST(std::fabs(r.limit / 2.0466e-5 - 1.0) < 1e-4);
  BOOST_TEST(std::fabs(r.margin - 2.0466) < 1e-3);
  BOOST_TEST(r.enforced);
  BOOST_TEST(r.step == 1.0e-5);

  // Hertz contact of two particles at 1 m/s (max(characteristic velocity 1, 2 U = 1)):
  // m* = m/2, R* = R/2, Y* = Y / (2 (1 - nu^2)) = 3.1348e5 Pa;
  // t_c = 2.87 (m*^2 / (R* Y*^2 v))^(1/5) = 1.8812e-4 s; advised 0.1 t_c.
  const double Ys = Y / (2.0 * (1.0 - nu * nu));
  const double tc = 2.87 * std::pow((0.5 * m) * (0.5 * m) / (0.5 * R * Ys * Ys * 1.0), 0.2);
  const auto& c = L.at("dem_hertz_contact");
  BOOST_TEST(std::fabs(tc / 1.8812e-4 - 1.0) < 1e-3);
  BOOST_TEST(std::fabs(c.time_scale / tc - 1.0) < 1e-12);
  BOOST_TEST(std::fabs(c.margin - 0.1 * tc / 1.0e-5) < 1e-9);
  BOOST_TEST(!c.enforced);

  // Gas: bed voidage of the 1 mm lattice of 0.995 mm spheres, 1 - pi d^3 / (6 a^3) = 0.48422;
  // interstitial inlet velocity 0.5 / 0.48422 = 1.0326 m/s over 2.5 mm cells: 2.4211e-3 s.
  const double eps = 1.0 - std::numbers::pi * d * d * d / (6.0 * 1e-9);
  BOOST_TEST(std::fabs(eps - 0.48422) < 1e-5);
  const auto& b = L.at("gas_cfl_bed");
  BOOST_TEST(std::fabs(b.limit / 2.4211e-3 - 1.0) < 1e-4);
  BOOST_TEST(std::fabs(b.margin - 12.105) < 1e-2);
  BOOST_TEST(b.enforced);
  // bubbles: u_b = 0.5 + 0.711 sqrt(9.81 x 0.08) = 1.1299 m/s: 2.2126e-3 s
  BOOST_TEST(std::fabs(L.at("gas_cfl_bubbles").limit / 2.2126e-3 - 1.0) < 1e-4);
  // gas energy (TVD next to the inlet: w = 2): eps h / (2 U) = 1.2106e-3 s
  BOOST_TEST(std::fabs(L.at("gas_energy_cfl_bed").limit / 1.2106e-3 - 1.0) < 1e-4);
  // the flow at the start: porosity 1, the inlet face at 0.5 m/s: at most h / U = 5e-3 s
  BOOST_TEST(L.at("gas_flow_start").limit <= 5.0e-3 * (1.0 + 1e-12));
  BOOST_TEST(L.at("gas_flow_start").limit > 4.0e-3);

  // Particle momentum response: tau_p = m / (3 pi mu d eps F) = rho_p d^2 / (18 mu eps F), Beetstra's
  // F at eps = 0.48422, Re = rho_g d U / mu = 74.13.
  const double Re = rho_g * d * U / mu;
  BOOST_TEST(std::fabs(Re - 74.1275) < 1e-3);
  const double F = hotbed::Registry<hotbed::closures::DragClosure>::instance().create("beetstra_2007")->F(eps, Re);
  const double tau = rho_p * d * d / (18.0 * mu * eps * F);
  const auto& t = L.at("particle_momentum_response");
  BOOST_TEST(std::fabs(t.limit / tau - 1.0) < 1e-12);
  BOOST_TEST(!t.enforced);
  BOOST_TEST_MESSAGE("paper: Beetstra F = " << F << ", tau_p = " << tau << " s, margin " << t.margin);

  // Thermal: Gunn's Nu (written out), h = Nu k / d; tau_p,T = rho_p C_p d / (6 h);
  // tau_g,T = eps rho_g C_g d / (6 (1 - eps) h).
  const double Pr = mu * Cg / k;
  const double Nu = (7.0 - 10.0 * eps + 5.0 * eps * eps) * (1.0 + 0.7 * std::pow(Re, 0.2) * std::cbrt(Pr)) +
                    (1.33 - 2.4 * eps + 1.2 * eps * eps) * std::pow(Re, 0.7) * std::cbrt(Pr);
  const double hh = Nu * k / d;
  const double tp = rho_p * Cp * d / (6.0 * hh), tg = eps * rho_g * Cg * d / (6.0 * (1.0 - eps) * hh);
  BOOST_TEST(std::fabs(L.at("particle_thermal_relaxation").limit / tp - 1.0) < 1e-9);
  BOOST_TEST(std::fabs(L.at("gas_thermal_relaxation").limit / tg - 1.0) < 1e-9);
  BOOST_TEST_MESSAGE("paper: Nu = " << Nu << ", h = " << hh << " W/(m^2 K), tau_p,T = " << tp << " s, tau_g,T = " << tg
                                    << " s");
  for (const auto& [n, l] : L) BOOST_TEST(std::fabs(l.margin - l.limit / l.step) < 1e-12 * l.margin, n);
  (void)h;
}

BOOST_AUTO_TEST_CASE(only_the_named_effects_have_limits) {
  // DEM only (the default settling scene's effects): no gas limit
  const hotbed::Scene dem = hotbed::Scene::from_file(
      kPaper, {"physics.effects=[\"gravity\", \"particle_motion\", \"contacts\", \"rotation\"]"});
  const auto L = limits_of(dem);
  BOOST_TEST(L.size() == 2u);
  BOOST_TEST(L.count("dem_rayleigh") == 1u);
  // the fixed bed (no particle motion): no DEM limit, no momentum response
  const hotbed::Scene fixed = hotbed::Scene::from_file(
      kPaper, {"physics.effects=[\"gas_flow\", \"porosity\", \"drag\", \"gas_energy\", \"particle_energy\", \"interphase_heat\"]"});
  const auto F = limits_of(fixed);
  BOOST_TEST(F.count("dem_rayleigh") == 0u);
  BOOST_TEST(F.count("particle_momentum_response") == 0u);
  BOOST_TEST(F.count("gas_thermal_relaxation") == 1u);
  BOOST_TEST(F.count("gas_cfl_bubbles") == 0u);  // no gravity: no bubbles
}

// An enforced limit with a margin below 1 is what the run refuses, naming that limit; the same
// scene with time.allow_unstable_dt = true starts. (A reduced paper bed: the limits do not depend
// on the particle count.)
BOOST_AUTO_TEST_CASE(enforced_limits_are_the_refused_ones) {
  const std::vector<std::string> small = {"domain.size=[0.01, 0.01, 0.1]", "grid.cells=[4, 4, 40]", "arrangement.count=500"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> all = small;
    all.insert(all.end(), extra.begin(), extra.end());
    return hotbed::Scene::from_file(kPaper, all);
  };
  auto refusal = [](const hotbed::Scene& scene) {
    try {
      const hotbed::sim::Pipeline p = hotbed::sim::check_scene(scene);
      hotbed::sim::Simulation sim(scene, p, nullptr);
      sim.step();
    } catch (const hotbed::StabilityError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  {  // the DEM step at 1.22 x 0.2 t_R
    const hotbed::Scene s = with({"time.dt_dem=2.5e-5"});
    const auto L = limits_of(s);
    BOOST_TEST(L.at("dem_rayleigh").margin < 1.0);
    const std::string m = refusal(s);
    BOOST_TEST(m.find("Rayleigh time") != std::string::npos, m);
    BOOST_TEST(m.find("time.dt_dem") != std::string::npos, m);
  }
  {  // the gas step above the flow's start limit (dt_gas 6e-3 s > h / U = 5e-3 s)
    const hotbed::Scene s = with({"time.dt_gas=6.0e-3", "time.end=0.6"});
    const auto L = limits_of(s);
    BOOST_TEST(L.at("gas_flow_start").margin < 1.0);
    const std::string m = refusal(s);
    BOOST_TEST(m.find("time.dt_gas") != std::string::npos, m);
    BOOST_TEST(m.find("convective CFL limit") != std::string::npos, m);
  }
  {  // within the flow's start limit, above the gas energy's bound in the bed (1.2e-3 s): the gas
     // energy refuses at the first step, when the inlet flow reaches the bed (the gas starts at rest)
    const hotbed::Scene s = with({"time.dt_gas=2.0e-3", "time.end=0.2"});
    const auto L = limits_of(s);
    BOOST_TEST(L.at("gas_flow_start").margin > 1.0);
    BOOST_TEST(L.at("gas_energy_cfl_bed").margin < 1.0);
    const std::string m = refusal(s);
    BOOST_TEST(m.find("gas energy") != std::string::npos, m);
    BOOST_TEST(m.find("CFL") != std::string::npos, m);
  }
  BOOST_TEST(refusal(with({"time.dt_dem=2.5e-5", "time.allow_unstable_dt=true"})).empty());
  // the explain text says which, and flags the step above the limit
  const hotbed::Scene s = with({"time.dt_dem=2.5e-5"});
  const std::string text =
      hotbed::sim::explain_stability(hotbed::sim::stability_limits(s, hotbed::sim::check_scene(s)), false);
  BOOST_TEST(text.find("** step above the limit **") != std::string::npos, text);
}
