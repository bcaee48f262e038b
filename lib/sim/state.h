// hotbed — the state a Simulation owns and its effects share.
//
// Every field says its time level. Within one outer step (effects.h lists the stages):
//   gas.eps_old, gas.eps   porosity at the previous and the current particle positions (cells)
//   gas.flow               u_g, p: level n until stage gas_flow, level n+1 after it
//   gas.T                  T_g: level n until stage gas_energy, level n+1 after it
//   gas.beta, gas.vp, gas.source, gas.H, gas.Tp, gas.Q
//                          exchange terms for the coming gas step, built in gas_sources from the
//                          particles at level n
//   particles              positions, velocities and temperatures at level n until the stages
//                          that advance them (particle_energy: T; dem_substeps: x, v, omega)
//   x (Exchange)           per-particle scratch by particle INDEX, valid from map_particles to the
//                          start of dem_substeps only (the DEM may re-sort particles in a step;
//                          data that must outlive a step lives in the ParticleSet, which moves it)
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

#include "lib/coupling/exchange.h"
#include "lib/coupling/kernel.h"
#include "lib/dem/system.h"
#include "lib/gas/gas_solver.h"
#include "lib/grid/grid.h"
#include "lib/thermal/gas_energy.h"

namespace hotbed::sim {

struct Clock {
  double time = 0.0;    ///< [s] at the start of the current outer step
  double dt = 0.0;      ///< outer step [s]: dt_gas with a gas, else dt_dem
  double dt_dem = 0.0;  ///< [s]
  long substeps = 1;    ///< DEM steps per outer step
  long step = 0;        ///< outer steps done
};

struct GasPhase {
  grid::Grid grid;
  double density = 0.0, viscosity = 0.0, heat_capacity = 0.0, conductivity = 0.0;  ///< SI
  std::array<double, 3> gravity{0.0, 0.0, 0.0};  ///< [m/s^2] as the gas sees it
  std::unique_ptr<gas::GasSolver> flow;
  std::unique_ptr<thermal::GasEnergySolver> energy;
  grid::Field T;              ///< T_g [K]
  grid::Field eps, eps_old;   ///< porosity [-]
  grid::FaceVector beta, vp, source;  ///< implicit drag [kg/(m^3 s)], particle velocity [m/s], explicit source [N/m^3]
  grid::Field H, Tp, Q;       ///< exchange [W/(m^3 K)], particle temperature [K], source [W/m^3]
  bool exchange_heat = false; ///< H, Tp, Q are set for the coming step
  explicit GasPhase(const grid::Grid& g) : grid(g) {}
};

struct ParticlePhase {
  std::unique_ptr<dem::DemSystem> dem;
  double heat_capacity = 0.0;  ///< C_pp [J/(kg K)]
  bool moving = false;         ///< integrated (particle_motion)
};

/// Per-particle scratch of one outer step, by particle index (see the header comment).
struct Exchange {
  std::vector<double> volume, eps;     ///< V_p [m^3], eps_g at the particle [-]
  std::vector<dem::Vec3> u;            ///< gas velocity at the particle, level n then n+1 [m/s]
  std::vector<dem::Vec3> f_press;      ///< -V_p grad p at level n [N]
  std::vector<double> G_drag;          ///< m (1 - e^{-a}) [kg]
  std::vector<dem::Vec3> K_drag;       ///< dt (phi1 - 1) F_o [N s]
  std::vector<double> power;           ///< heat production q V_p [W]
  std::vector<double> G_heat, K_heat;  ///< [J/K], [J]
  std::vector<double> heat_in;         ///< E_p: heat received from the gas this step [J]
  bool heat_exchanged = false;
};

/// What crossed between the phases and the boundaries (one step, and since the start).
struct Ledger {
  std::array<double, 3> drag_to_particles{0, 0, 0};  ///< impulse [N s]
  std::array<double, 3> drag_to_gas{0, 0, 0};        ///< impulse the gas received [N s]
  double heat_to_particles = 0.0;  ///< sum E_p [J]
  double heat_to_gas = 0.0;        ///< exchange + Q into the gas, evaluated at T_g^{n+1} [J]
  double production = 0.0;         ///< sum q V_p dt [J]
  double boundary_in = 0.0;        ///< heat into the gas through its boundaries [J]
  void add(const Ledger& o);
};

struct State {
  Clock clock;
  std::optional<GasPhase> gas;
  std::optional<ParticlePhase> particles;
  std::unique_ptr<coupling::ParticleGridMap> map;
  Exchange x;
  Ledger step, total;
  std::ostream* log = nullptr;
  /// Multiplies every drag coefficient (1: the physics). Not a scene key: a seam for the test that
  /// a coupled run with zero coupling is bit-identical to the DEM alone.
  double drag_scale = 1.0;
};

}  // namespace hotbed::sim
