// hotbed — helpers of the coupled verification cases: a scene from TOML text, a Simulation, and
// the drag law's own terminal-velocity prediction.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lib/core/scene.h"
#include "lib/sim/check.h"
#include "lib/sim/simulation.h"

namespace hotbed::verification::coupling_cases {

/// A scene, its pipeline and a Simulation built from them (kept together: the Simulation refers
/// to both).
struct CoupledRun {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<sim::Pipeline> pipeline;
  std::unique_ptr<sim::Simulation> sim;
  CoupledRun(const std::string& toml, const std::string& name, const std::vector<std::string>& overrides = {});
  /// Step until time >= t [s].
  void advance_to(double t);
};

/// Slip speed w [m/s] at which the drag of the named closure balances the force `force` [N] on a
/// sphere of diameter d [m] in gas of viscosity mu [Pa s] and density rho [kg/m^3] at porosity
/// eps: 3 pi mu d eps F(eps, rho d eps w / mu) w = force (bisection to 1e-14 relative).
double terminal_slip(const std::string& drag, double force, double d, double mu, double rho, double eps);

}  // namespace hotbed::verification::coupling_cases
