// hotbed — building the gas grid and the gas-flow solver from a scene.
//
// Scene keys read:
//   domain.size [m] (box [0, Lx] x [0, Ly] x [0, Lz]), grid.cells [-] (ny = 1: 2-D)
//   gas.density [kg/m^3], gas.viscosity [Pa s], gas.initial_velocity [m/s] (interstitial)
//   boundary.<side>.type, boundary.<side>.velocity [m/s] (superficial, into the domain),
//   boundary.<side>.pressure [Pa] (gauge, total pressure at the outlet)
//   physics.gravity [m/s^2] (declared in lib/core); the caller says whether gravity acts (the
//     effect `gravity` is the simulation's business, not this file's)
//   gas_solver.* (lib/gas/scene_keys.cpp), time.dt_gas [s], time.allow_unstable_dt
#pragma once

#include "lib/core/scene.h"
#include "lib/gas/gas_solver.h"

namespace hotbed::gas {

/// The grid of the scene: domain.size and grid.cells.
Grid grid_from_scene(const Scene& scene);

/// Everything the solver needs, read from the scene (validated).
struct GasSetup {
  Grid grid;
  GasProperties properties;
  std::array<BoundaryCondition, 6> boundaries;
  GasSolverOptions options;
  std::array<double, 3> initial_velocity{0.0, 0.0, 0.0};  ///< interstitial [m/s]
  double dt = 0.0;                                         ///< time.dt_gas [s]
};
/// Throws InputError (via Scene::error) for inconsistent boundaries (periodic on one side only, a
/// velocity inlet on an axis of one cell, ...).
GasSetup gas_setup_from_scene(const Scene& scene, bool with_gravity = true);

/// A solver with porosity 1, the scene's initial velocity and the boundary conditions applied.
GasSolver build_gas_solver(const Scene& scene, bool with_gravity = true);

/// Refuse time.dt_gas above the gas stability limit for the solver's current state: throws
/// StabilityError (exit code 2) naming the scene file, the key, the limit and the value, unless
/// time.allow_unstable_dt = true (then returns false: the caller should warn).
bool check_gas_time_step(const Scene& scene, const GasSolver& solver);

}  // namespace hotbed::gas
