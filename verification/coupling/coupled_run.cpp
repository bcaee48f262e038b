#include "verification/coupling/coupled_run.h"

#include <cmath>
#include <numbers>

#include "closures/drag.h"
#include "lib/core/registry.h"

namespace hotbed::verification::coupling_cases {

CoupledRun::CoupledRun(const std::string& toml, const std::string& name, const std::vector<std::string>& overrides)
    : scene(std::make_unique<Scene>(Scene::from_string(toml, name, overrides))),
      pipeline(std::make_unique<sim::Pipeline>(sim::check_scene(*scene))),
      sim(std::make_unique<sim::Simulation>(*scene, *pipeline, nullptr)) {}

void CoupledRun::advance_to(double t) {
  while (sim->time() < t - 1e-9 * sim->dt()) sim->step();
}

double terminal_slip(const std::string& drag, double force, double d, double mu, double rho, double eps) {
  const auto c = Registry<closures::DragClosure>::instance().create(drag);
  auto f = [&](double w) {
    const double Re = rho * d * eps * w / mu;
    return closures::drag_particle_coefficient(c->F(eps, Re), eps, mu, d) * w - force;
  };
  double lo = 0.0, hi = 1e-6;
  while (f(hi) < 0.0) hi *= 2.0;
  for (int k = 0; k < 200 && (hi - lo) > 1e-14 * hi; ++k) {
    const double m = 0.5 * (lo + hi);
    (f(m) < 0.0 ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

}  // namespace hotbed::verification::coupling_cases
