// dem_energy_conservation: a box of elastically colliding spheres (e = 1, mu = 0) conserves
// energy over 1e5 steps.
//
// 500 spheres (paper size and material) start on a 10 x 10 x 5 lattice of spacing 1.2 mm in a
// 12 mm cube with six walls, with random velocities (each component uniform in +-0.3 m/s), under
// gravity; Hertz (and, reported alongside, the linear law), dt = 1e-5 s (the paper's step; about
// 20 steps per contact). Independent value: the initial energy E0 = kinetic + rotational +
// m g z (z from the floor) + elastic. Reported: the drift (E_end - E0) / E0 and the largest
// excursion max |E - E0| / E0. Pass: Hertz drift and excursion <= 1e-3. The full case runs
// 1e5 steps (test_dem_energy_long, about 4 s); --quick runs 1e4.
#include <cmath>
#include <random>
#include <sstream>

#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "lib/dem/system.h"
#include "verification/common/case.h"

namespace hotbed::verification::dem_cases {
namespace {

using namespace hotbed::dem;

struct EnergyRun {
  double drift = 0.0, excursion = 0.0, E0 = 0.0, wall_s = 0.0;
  long steps = 0, particles = 0, builds = 0;
  double max_overlap_over_d = 0.0;
};

EnergyRun run_box(ContactModel model, long steps) {
  const double d = 0.995e-3, L = 0.012, a = 1.2e-3;
  ParticleSet ps;
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        const std::size_t n = ps.add({(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a}, d, 667.0);
        ps.velocity[n] = {U(rng), U(rng), U(rng)};
      }
  DemParameters p;
  p.model = model;
  p.dt = 1.0e-5;
  p.characteristic_velocity = 0.5;
  p.class_materials = {Material{5.0e5, 0.45, 1.0, 0.0}};
  p.wall_material = Material{5.0e5, 0.45, 1.0, 0.0};
  p.walls = box_walls({0, 0, 0}, {L, L, L});
  DemSystem sys(std::move(ps), p);
  EnergyRun r;
  r.particles = static_cast<long>(sys.particles().size());
  WallTimer t;
  r.E0 = sys.diagnostics().total_energy();
  const long every = 100;
  for (long s = 0; s < steps; s += every) {
    sys.advance(std::min(every, steps - s));
    const Diagnostics dg = sys.diagnostics();
    r.excursion = std::max(r.excursion, std::fabs(dg.total_energy() - r.E0) / r.E0);
    r.max_overlap_over_d = std::max(r.max_overlap_over_d, dg.max_overlap / d);
  }
  const Diagnostics dg = sys.diagnostics();
  r.drift = (dg.total_energy() - r.E0) / r.E0;
  r.steps = steps;
  r.builds = dg.neighbour_builds;
  r.wall_s = t.seconds();
  return r;
}

class EnergyCase : public VerificationCase {
 public:
  std::string name() const override { return "dem_energy_conservation"; }
  std::string category() const override { return "dem"; }
  bool round_off_sensitive() const override { return true; }  // many particles: chaotic
  std::string description() const override {
    return "500 elastic frictionless spheres in a walled box under gravity, 1e5 steps (quick: 1e4): energy drift <= 1e-3 (Hertz)";
  }
  Json run(const VerifyOptions& opt) const override {
    WallTimer total;
    const double tol = 1.0e-3;
    const long steps = opt.quick ? 10000 : 100000;
    Json runs = Json::array();
    bool pass = true;
    std::ostringstream log;
    log << "dem_energy_conservation: " << steps << " steps of 1e-5 s, e = 1, mu = 0\n";
    for (ContactModel m : {ContactModel::hertz_mindlin, ContactModel::linear_spring_dashpot}) {
      const EnergyRun r = run_box(m, steps);
      Json j = Json::object();
      j["model"] = contact_model_name(m);
      j["particles"] = r.particles;
      j["steps"] = r.steps;
      j["initial_energy_J"] = r.E0;
      j["relative_drift"] = r.drift;
      j["max_relative_excursion"] = r.excursion;
      j["max_overlap_over_d"] = r.max_overlap_over_d;
      j["neighbour_builds"] = r.builds;
      j["wall_s"] = r.wall_s;
      const bool asserted = m == ContactModel::hertz_mindlin;
      j["asserted"] = asserted;
      if (asserted) pass = pass && std::fabs(r.drift) <= tol && r.excursion <= tol;
      runs.push_back(j);
      log << "  " << contact_model_name(m) << ": E0 = " << r.E0 << " J, drift = " << r.drift
          << ", max excursion = " << r.excursion << ", max overlap/d = " << r.max_overlap_over_d << ", wall "
          << r.wall_s << " s" << (asserted ? "" : " (reported, not asserted)") << "\n";
    }
    Json out = Json::object();
    out["name"] = name();
    out["tolerance"] = tol;
    out["relative_drift"] = runs.items()[0].find("relative_drift") ? *runs.items()[0].find("relative_drift") : Json();
    out["runs"] = runs;
    out["pass"] = pass;
    out["wall_s"] = total.seconds();
    if (opt.log) *opt.log << log.str();
    return out;
  }
};

}  // namespace
}  // namespace hotbed::verification::dem_cases

HOTBED_REGISTER(hotbed::verification::VerificationCase, hotbed::verification::dem_cases::EnergyCase, "dem_energy_conservation")
