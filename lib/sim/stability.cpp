#include "lib/sim/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "closures/drag.h"
#include "closures/nusselt.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/dem/contact.h"
#include "lib/gas/gas_scene.h"

namespace hotbed::sim {
namespace {

/// Steps per Hertz contact below which the contact is advised against (LIGGGHTS'
/// check/timestep/gran warns above 0.1 of the Hertz time).
constexpr double kHertzFraction = 0.1;

std::string g4(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

/// The largest superficial inlet velocity [m/s] and the cell size along its axis [m] (0, 0: no
/// velocity inlet).
struct Inlet {
  double U = 0.0, h = 0.0, across = 0.0;  ///< velocity, cell size along, largest domain extent across [m]
};

Inlet inlet_of(const Scene& scene) {
  Inlet in;
  const auto L = scene.reals("domain.size");
  const auto n = scene.integers("grid.cells");
  const char* sides[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  for (int s = 0; s < 6; ++s) {
    const std::string key = std::string("boundary.") + sides[s];
    if (scene.string(key + ".type") != "velocity_inlet") continue;
    const double U = std::fabs(scene.real(key + ".velocity"));
    if (U <= in.U) continue;
    const int a = s / 2;
    in.U = U;
    in.h = L.at(a) / static_cast<double>(n.at(a));
    in.across = std::max(L.at((a + 1) % 3), L.at((a + 2) % 3));
  }
  return in;
}

StabilityLimit make(const std::string& name, const std::string& key, double step, double limit, double scale,
                    bool enforced, const std::string& why) {
  return {name, key, step, limit, scale, limit / step, enforced, why};
}

}  // namespace

double estimated_bed_voidage(const Scene& scene) {
  const double d = scene.real("particles.diameter");
  const double Vp = std::numbers::pi / 6.0 * d * d * d;
  const std::string type = scene.string("arrangement.type");
  if (type == "lattice") {
    const double a = scene.real("arrangement.spacing");
    return 1.0 - Vp / (a * a * a);
  }
  if (type == "random") {
    const double phi = scene.real("arrangement.solids_fraction");
    if (phi > 0.0) return 1.0 - phi;
    const auto lo = scene.reals("arrangement.region_min");
    const auto hi = scene.has("arrangement.region_max") ? scene.reals("arrangement.region_max") : scene.reals("domain.size");
    const double V = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    return V > 0.0 ? std::clamp(1.0 - static_cast<double>(scene.integer("arrangement.count")) * Vp / V, 0.26, 1.0) : 0.4;
  }
  return 0.4;  // csv: a packed bed assumed
}

std::vector<StabilityLimit> stability_limits(const Scene& scene, const Pipeline& p) {
  std::vector<StabilityLimit> out;
  const bool particles = p.particles();
  const double d = scene.real("particles.diameter"), R = 0.5 * d, rho_p = scene.real("particles.density");
  const double m = rho_p * std::numbers::pi / 6.0 * d * d * d;
  const double eps_bed = particles ? estimated_bed_voidage(scene) : 1.0;
  const double eps_gas = p.has("porosity") ? eps_bed : 1.0;  // what the gas sees
  const Inlet in = p.gas() ? inlet_of(scene) : Inlet{};

  // ---- DEM: the step against the Rayleigh time and the Hertz contact duration ----
  if (p.moving() && p.has("contacts")) {
    const double dt = scene.real("time.dt_dem");
    const double Y = scene.real("particles.young_modulus"), nu = scene.real("particles.poisson_ratio");
    const double tR = dem::rayleigh_time(R, rho_p, Y, nu);
    out.push_back(make("dem_rayleigh", "time.dt_dem", dt, dem::kMaxDtOverRayleigh * tR, tR, true,
                       "0.2 t_R; Rayleigh time t_R = pi R sqrt(rho_p / G) / (0.1631 nu + 0.8766), G = Y / (2 (1 + nu)) = " +
                           g4(tR) + " s: the surface (Rayleigh) wave that carries a contact's force across a particle must "
                           "be resolved (DemSystem refuses above 0.2 t_R)"));
    const dem::Material mat{Y, nu, scene.real("particles.restitution"), scene.real("particles.friction")};
    const double Ys = dem::pair_material(mat, mat, mat.restitution, mat.friction).Y_eff;
    const double v = std::max(scene.real("contact.characteristic_velocity"), 2.0 * in.U);
    const double tc = dem::hertz_time(0.5 * m, 0.5 * R, Ys, v);
    out.push_back(make("dem_hertz_contact", "time.dt_dem", dt, kHertzFraction * tc, tc, false,
                       "0.1 t_c, at least 10 steps per contact; Hertz contact duration of two particles t_c = 2.87 "
                       "(m*^2 / (R* Y*^2 v))^(1/5) = " + g4(tc) + " s at the largest plausible impact speed v = " + g4(v) +
                           " m/s (the larger of contact.characteristic_velocity and twice the inlet velocity: two "
                           "particles carried at it in opposite directions); fewer steps per contact make the "
                           "restitution and the peak overlap inaccurate (docs/dem.md), not unstable"));
  }

  // ---- gas: convective limits of the flow and of the gas energy ----
  if (p.gas()) {
    const double dt = scene.real("time.dt_gas");
    const gas::GasSolver solver = gas::build_gas_solver(scene, p.has("gravity"));
    const gas::StabilityLimits L = solver.stability_limits();
    const double lim = L.limit(solver.options().convection);
    out.push_back(make("gas_flow_start", "time.dt_gas", dt, lim, L.convective, true,
                       "the gas solver's own limit on the initial field before the particles are mapped (porosity 1): " +
                           L.describe(solver.options().convection) +
                           "; enforced on the mapped porosity (inlet velocity U / eps) before the first step, also by "
                           "`hotbed scene check`"));
    const bool every = scene.boolean("gas_solver.check_every_step");
    if (in.U > 0.0) {
      const double u = in.U / eps_gas;
      out.push_back(make("gas_cfl_bed", "time.dt_gas", dt, in.h / u, in.h / u, every,
                         "convective CFL h / u with the inlet's interstitial velocity in the bed u = U / eps = " + g4(in.U) +
                             " / " + g4(eps_gas) + " m/s (eps: the bed voidage the gas sees, estimated from the "
                             "arrangement), h = " + g4(in.h) + " m along the inlet; the solver checks the actual field " +
                             (every ? "at every step" : "only at the start (gas_solver.check_every_step = false)")));
      if (particles && p.has("gravity")) {
        const auto gv = scene.reals("physics.gravity");
        const double g = std::sqrt(gv[0] * gv[0] + gv[1] * gv[1] + gv[2] * gv[2]);
        const double ub = in.U + 0.711 * std::sqrt(g * in.across);
        out.push_back(make("gas_cfl_bubbles", "time.dt_gas", dt, in.h / ub, in.h / ub, every,
                           "convective CFL h / u_b with the rise velocity of the largest bubble that fits, an upper "
                           "estimate of the gas velocity in and around bubbles: u_b = U + 0.711 sqrt(g D_b) "
                           "(Davidson & Harrison, with U for U - u_mf), D_b = " + g4(in.across) +
                               " m (the domain across the inlet) = " + g4(ub) + " m/s"));
      }
      if (p.has("gas_energy")) {
        const bool tvd = scene.string("gas_energy.convection_scheme") != "upwind";
        const double w = tvd ? 2.0 : 1.0;
        const double t = eps_gas * in.h / (w * in.U);
        out.push_back(make("gas_energy_cfl_bed", "time.dt_gas", dt, t, eps_gas * in.h / in.U, true,
                           "bounded explicit convection of the gas energy: dt <= eps V / sum_f w_f |eps u|_f A_f = eps h / "
                           "(w U) in the bed, w = " + g4(w) + (tvd ? " (TVD scheme next to the fixed-temperature inlet)"
                                                                     : " (upwind)") +
                               "; the gas energy checks the actual fluxes and porosity at every step"));
      }
    }
  }

  // ---- exchange time scales against the gas step (stable at any step: exact relaxation) ----
  if (p.gas() && particles) {
    const double dt = scene.real("time.dt_gas");
    const double rho_g = scene.real("gas.density"), mu = scene.real("gas.viscosity");
    const double Re = rho_g * d * in.U / mu;  // superficial slip: gas at the inlet velocity, particles at rest
    const std::string at = " at the bed voidage eps = " + g4(eps_bed) + " and Re = rho_g d U / mu = " + g4(Re);
    if (p.has("drag") && p.moving()) {
      const std::string name = scene.string("closures.drag");
      const auto c = Registry<closures::DragClosure>::instance().create(name);
      const double F = c->F(eps_bed, Re);
      const double tau = m / closures::drag_particle_coefficient(F, eps_bed, mu, d);
      out.push_back(make("particle_momentum_response", "time.dt_gas", dt, tau, tau, false,
                         "tau_p = m / (3 pi mu d eps F), F = " + g4(F) + " from " + name + at +
                             "; the drag is integrated exactly over a gas step (stable for any step); a step above "
                             "tau_p no longer resolves how the slip relaxes"));
    }
    if (p.has("interphase_heat")) {
      const double k = scene.real("gas.conductivity"), Cg = scene.real("gas.heat_capacity");
      const double Cp = scene.real("particles.heat_capacity");
      const std::string name = scene.string("closures.nusselt");
      const auto c = Registry<closures::NusseltClosure>::instance().create(name);
      const double Pr = mu * Cg / k;
      const double Nu = c->Nu(eps_bed, Re, Pr);
      const double h = closures::heat_transfer_coefficient(Nu, k, d);
      const double tau_p = m * Cp / (h * std::numbers::pi * d * d);
      const double a_s = 6.0 * (1.0 - eps_bed) / d;
      const double tau_g = eps_gas * rho_g * Cg / (h * a_s);
      const std::string hs = "h = Nu k_g / d, Nu = " + g4(Nu) + " from " + name + at + ", Pr = " + g4(Pr) +
                             ": h = " + g4(h) + " W/(m^2 K)";
      out.push_back(make("particle_thermal_relaxation", "time.dt_gas", dt, tau_p, tau_p, false,
                         "tau_p,T = m C_p / (h A_p) = rho_p C_p d / (6 h), " + hs +
                             "; exact relaxation for the particle (stable for any step)"));
      out.push_back(make("gas_thermal_relaxation", "time.dt_gas", dt, tau_g, tau_g, false,
                         "tau_g,T = eps rho_g C_g / (h a_s), a_s = 6 (1 - eps) / d, " + hs +
                             "; the exchange is implicit in the gas (stable for any step): above tau_g,T the gas "
                             "takes the particles' temperature within a step"));
    }
  }
  return out;
}

std::string explain_stability(const std::vector<StabilityLimit>& limits, bool allow_unstable) {
  std::ostringstream os;
  os << "stability limits (margin = limit / step; enforced: refused unless time.allow_unstable_dt = true"
     << (allow_unstable ? ", which this scene sets: they are not refused" : "")
     << "; advisory: stable at any step, accuracy only):\n";
  if (limits.empty()) os << "  (none: no effect with a time-step limit is named)\n";
  for (const StabilityLimit& l : limits) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-28s %-11s %-10s limit %-10s margin %-8s %s%s\n", l.name.c_str(),
                  l.step_key.c_str(), (g4(l.step) + " s").c_str(), (g4(l.limit) + " s").c_str(), g4(l.margin).c_str(),
                  l.enforced ? "enforced" : "advisory", l.margin < 1.0 ? "  ** step above the limit **" : "");
    os << line << "      " << l.explanation << "\n";
  }
  return os.str();
}

Json stability_json(const std::vector<StabilityLimit>& limits) {
  Json a = Json::array();
  for (const StabilityLimit& l : limits) {
    Json j = Json::object();
    j["name"] = l.name;
    j["step_key"] = l.step_key;
    j["step_s"] = l.step;
    j["limit_s"] = l.limit;
    j["time_scale_s"] = l.time_scale;
    j["margin"] = l.margin;
    j["enforced"] = l.enforced;
    j["explanation"] = l.explanation;
    a.push_back(j);
  }
  return a;
}

}  // namespace hotbed::sim
