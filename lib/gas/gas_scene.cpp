#include "lib/gas/gas_scene.h"

#include <algorithm>

#include "lib/core/error.h"

namespace hotbed::gas {

Grid grid_from_scene(const Scene& scene) {
  const auto size = scene.reals("domain.size");
  const auto cells = scene.integers("grid.cells");
  return Grid({static_cast<int>(cells[0]), static_cast<int>(cells[1]), static_cast<int>(cells[2])},
              {size[0], size[1], size[2]});
}

GasSetup gas_setup_from_scene(const Scene& scene, bool with_gravity) {
  GasSetup s;
  s.grid = grid_from_scene(scene);
  s.properties.density = scene.real("gas.density");
  s.properties.viscosity = scene.real("gas.viscosity");
  const auto g = scene.reals("physics.gravity");
  s.properties.gravity = with_gravity ? std::array<double, 3>{g[0], g[1], g[2]} : std::array<double, 3>{0.0, 0.0, 0.0};
  const auto u0 = scene.reals("gas.initial_velocity");
  s.initial_velocity = {u0[0], u0[1], u0[2]};
  for (grid::Side side : grid::kSides) {
    const std::string p = std::string("boundary.") + grid::side_name(side);
    BoundaryCondition& b = s.boundaries[static_cast<int>(side)];
    const std::string t = scene.string(p + ".type");
    if (!parse_bc_type(t, &b.type))
      throw scene.error(p + ".type", "unknown boundary type",
                        "velocity_inlet, pressure_outlet, no_slip, free_slip, periodic");
    b.superficial_velocity = scene.real(p + ".velocity");
    b.ramp_time = scene.real(p + ".ramp_time");
    b.pressure = scene.real(p + ".pressure");
  }
  for (int a = 0; a < 3; ++a) {
    const auto lo = s.boundaries[2 * a].type, hi = s.boundaries[2 * a + 1].type;
    const std::string plo = std::string("boundary.") + grid::side_name(static_cast<grid::Side>(2 * a)) + ".type";
    const std::string phi = std::string("boundary.") + grid::side_name(static_cast<grid::Side>(2 * a + 1)) + ".type";
    if ((lo == BcType::periodic) != (hi == BcType::periodic))
      throw scene.error(lo == BcType::periodic ? phi : plo,
                        "the opposite side is periodic, this one is not",
                        "periodic on both sides of an axis or on neither");
  }
  const std::string conv = scene.string("gas_solver.convection");
  s.options.convection = conv == "central" ? Convection::central : Convection::upwind;
  s.options.pressure_tolerance = scene.real("gas_solver.pressure_tolerance");
  s.options.pressure_max_iterations = static_cast<int>(scene.integer("gas_solver.pressure_max_iterations"));
  s.options.preconditioner = scene.string("gas_solver.preconditioner") == "jacobi"
                                 ? PressurePreconditioner::jacobi
                                 : PressurePreconditioner::incomplete_cholesky;
  s.options.check_every_step = scene.boolean("gas_solver.check_every_step");
  s.options.allow_unstable_dt = scene.boolean("time.allow_unstable_dt");
  s.dt = scene.real("time.dt_gas");
  return s;
}

GasSolver build_gas_solver(const Scene& scene, bool with_gravity) {
  GasSetup s = gas_setup_from_scene(scene, with_gravity);
  GasSolver gas(s.grid, s.properties, s.boundaries, s.options);
  for (int c = 0; c < 3; ++c) gas.velocity()[static_cast<Axis>(c)].fill(s.initial_velocity[c]);
  gas.apply_boundary_conditions(0.0);
  return gas;
}

bool check_gas_time_step(const Scene& scene, const GasSolver& solver) {
  const double dt = scene.real("time.dt_gas");
  const bool allow = scene.boolean("time.allow_unstable_dt");
  try {
    return solver.check_time_step(dt, allow, "time.dt_gas");
  } catch (const StabilityError& e) {
    throw StabilityError(scene.error("time.dt_gas", std::string("refused: ") + e.what()).what());
  }
}

}  // namespace hotbed::gas
