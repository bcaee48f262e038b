// hotbed — volume-averaged incompressible gas flow on a MAC grid (paper Eqs. 1-2), docs/gas.md.
//
// Equations (rho_g constant: the gas is treated as incompressible; eps = eps_g(x, t) is given):
//     d(eps)/dt + div(eps u) = 0                                                          (1)
//     d(eps rho u)/dt + div(eps rho u u) = -eps grad p + div(eps tau) - beta (u - v_p)
//                                          + eps rho g + S                                (2)
//     tau = mu (grad u + grad u^T - (2/3) (div u) I)
// u: interstitial gas velocity [m/s] (eps u is the superficial velocity), p: gas pressure [Pa],
// mu: viscosity [Pa s], rho: density [kg/m^3], beta: drag coefficient [kg/(m^3 s)], v_p: particle
// velocity [m/s], g: gravity [m/s^2], S: extra momentum source [N/m^3]. Paper Eq. 2 writes
// "- div(eps tau_g)" with the opposite sign convention for tau; the physics is the same.
//
// The hydrostatic part is absorbed exactly: since both eps grad p and eps rho g carry eps, the
// solver works with the modified pressure P = p - rho g.(x - x_ref) (x_ref: centre of the first
// pressure outlet face, or the origin if there is none) and reports p = P + rho g.(x - x_ref).
//
// Discretisation (docs/gas.md): finite volumes on the MAC grid of lib/grid; u on faces, P and eps in
// cells. Convection div(eps rho u u) explicit (first-order upwind or second-order central),
// viscous stress div(eps tau) explicit, second-order central; drag implicit; a pressure-correction
// (incremental projection) step enforces the discrete Eq. 1 exactly up to the linear-solver
// tolerance. The pressure-correction equation is solved with Eigen's conjugate gradients and an
// incomplete-Cholesky (or Jacobi) preconditioner.
//
// Stepping API (used by `hotbed run` and the coupling):
//     GasSolver gas(grid, properties, boundaries, options);
//     gas.velocity() = ...;                 // optional initial interstitial velocity
//     gas.check_time_step(dt, allow);       // before starting: StabilityError if dt too large
//     loop:
//       gas.set_porosity(eps_next);          // eps at the END of the coming step (cells)
//       gas.set_drag(beta_faces, vp_faces);  // optional, per face
//       gas.momentum_source() = ...;         // optional, per face [N/m^3]
//       StepInfo s = gas.step(dt);           // advances u, P by dt
//       gas.diagnostics();                   // mass balance, divergence residual, ...
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lib/grid/grid.h"

namespace hotbed {
class BinaryWriter;
class BinaryReader;
}  // namespace hotbed

namespace hotbed::gas {

using grid::Axis;
using grid::Field;
using grid::FaceVector;
using grid::Grid;
using grid::Location;
using grid::Side;

/// Gas properties (SI).
struct GasProperties {
  double density = 1.49;                          ///< rho_g [kg/m^3]
  double viscosity = 1.0e-5;                      ///< mu_g [Pa s]
  std::array<double, 3> gravity{0.0, 0.0, -9.81}; ///< g [m/s^2]
};

enum class BcType { velocity_inlet, pressure_outlet, no_slip, free_slip, periodic };
const char* bc_type_name(BcType t);
/// Parse a scene value ("velocity_inlet", ...); returns false if unknown.
bool parse_bc_type(const std::string& s, BcType* out);

/// Boundary condition on one side of the box.
///   velocity_inlet : normal interstitial velocity U / eps_face into the domain (U = superficial
///                    velocity [m/s], positive = into the domain), tangential velocity zero; or, if
///                    `velocity` is set, the prescribed interstitial velocity vector
///                    velocity(x, t) [m/s] on the side (normal and tangential; used by MMS and
///                    by profiled inlets).
///   pressure_outlet: P fixed to `pressure` (gauge, [Pa], total pressure p at the face centre of
///                    the side's reference point), zero normal gradient of the velocity.
///   no_slip        : u = 0 on the wall.
///   free_slip      : u.n = 0 and zero tangential shear.
///   periodic       : the opposite side must be periodic too.
struct BoundaryCondition {
  BcType type = BcType::no_slip;
  double superficial_velocity = 0.0;  ///< velocity_inlet [m/s], into the domain
  /// velocity_inlet: the superficial velocity rises linearly from 0 at t = 0 to its value at
  /// t = ramp_time [s] and stays there (0: constant from the start). A minimum-fluidization curve.
  double ramp_time = 0.0;
  /// The superficial inlet velocity at time t [m/s].
  double superficial_at(double t) const {
    return ramp_time > 0.0 && t < ramp_time ? superficial_velocity * (t / ramp_time) : superficial_velocity;
  }
  double pressure = 0.0;              ///< pressure_outlet [Pa]
  std::function<std::array<double, 3>(const std::array<double, 3>& x, double t)> velocity{};
};

/// Momentum convection scheme.
enum class Convection { upwind, central };
const char* convection_name(Convection c);

enum class PressurePreconditioner { incomplete_cholesky, jacobi };

struct GasSolverOptions {
  Convection convection = Convection::upwind;
  /// Pressure-correction equation: stop when ||r||_2 <= tolerance * ||F||_2, where F holds, per
  /// cell, the sum of |volume fluxes| through its faces [m^3/s] (a scale that does not vanish at
  /// steady state).
  double pressure_tolerance = 1.0e-10;
  int pressure_max_iterations = 5000;
  PressurePreconditioner preconditioner = PressurePreconditioner::incomplete_cholesky;
  /// Check the explicit stability limits at every step (StabilityError if exceeded, unless
  /// allow_unstable_dt).
  bool check_every_step = true;
  bool allow_unstable_dt = false;
};

/// Explicit stability limits for a given velocity field [s]. See docs/gas.md, "Stability".
struct StabilityLimits {
  double convective = 0.0;     ///< 1 / max_cells sum_d |u_d| / h_d   (convective CFL = 1)
  double viscous = 0.0;        ///< 2 / max_faces (Gershgorin bound of the viscous operator)
  double combined = 0.0;       ///< 1 / (1/convective + 1/viscous): the limit enforced
  double central = 0.0;        ///< central convection only: 2 nu_min / max_cells sum_d u_d^2
  double limit(Convection c) const;  ///< the enforced limit for this scheme
  /// Human-readable name and value of the binding limit.
  std::string describe(Convection c) const;
};

/// What one step did.
struct StepInfo {
  double dt = 0.0;                  ///< [s]
  int pressure_iterations = 0;
  double pressure_residual = 0.0;   ///< achieved ||r|| / ||F|| (0 if no solve was needed)
  double max_divergence = 0.0;      ///< max_cells |div(eps u) + d eps/dt| [1/s] after the step
  double max_velocity_change = 0.0; ///< max_faces |u^{n+1} - u^n| / dt [m/s^2] (steady-state test)
  double cfl = 0.0;                 ///< dt * max_cells sum_d |u_d| / h_d at the start of the step
};

/// Global diagnostics of the current state.
struct Diagnostics {
  double time = 0.0;                ///< [s]
  long steps = 0;
  double inflow = 0.0;              ///< volume flux of gas into the domain, sum eps u.n_in A [m^3/s]
  double outflow = 0.0;             ///< volume flux out [m^3/s]
  double storage_rate = 0.0;        ///< d/dt of the gas volume sum eps V [m^3/s] (last step)
  double mass_imbalance = 0.0;      ///< (inflow - outflow - storage_rate) / max(inflow, outflow, tiny)
  double max_divergence = 0.0;      ///< [1/s]
  double max_velocity = 0.0;        ///< max |u| over faces [m/s]
  double kinetic_energy = 0.0;      ///< sum 1/2 rho eps |u|^2 V (cell-centred average) [J]
};

class GasSolver {
 public:
  /// boundaries: one per side, in grid::kSides order (x_min, x_max, y_min, y_max, z_min, z_max).
  /// The initial porosity is 1 everywhere, velocity and pressure 0 (use the setters).
  /// Throws InputError for inconsistent boundaries (a periodic side opposite a non-periodic one).
  GasSolver(const Grid& grid, GasProperties props, std::array<BoundaryCondition, 6> boundaries,
            GasSolverOptions options = {});
  ~GasSolver();
  GasSolver(GasSolver&&) noexcept;
  GasSolver& operator=(GasSolver&&) noexcept;

  const Grid& grid() const { return grid_; }
  const GasProperties& properties() const { return props_; }
  const GasSolverOptions& options() const { return opt_; }
  GasSolverOptions& options() { return opt_; }
  const BoundaryCondition& boundary(Side s) const { return bc_[static_cast<int>(s)]; }

  // --- state -------------------------------------------------------------------------------
  /// Interstitial gas velocity on faces [m/s]. Writable for initial conditions; call
  /// apply_boundary_conditions() after writing it.
  FaceVector& velocity() { return u_; }
  const FaceVector& velocity() const { return u_; }
  /// Modified pressure P = p - rho g.(x - x_ref) in cells [Pa] (writable for initial conditions).
  Field& modified_pressure() { return p_; }
  const Field& modified_pressure() const { return p_; }
  /// Total gas pressure p = P + rho g.(x - x_ref) in cells [Pa].
  Field pressure() const;
  /// rho g.(x - x_ref) at a point [Pa] (the hydrostatic part added back).
  double hydrostatic(const std::array<double, 3>& x) const;
  /// Porosity eps_g in cells (the value at the current time) [-].
  const Field& porosity() const { return eps_; }
  /// Superficial velocity eps_face u on faces [m/s].
  FaceVector superficial_velocity() const;
  double time() const { return time_; }
  long steps() const { return steps_; }
  void set_time(double t) { time_ = t; }

  // --- inputs for the next step -----------------------------------------------------------
  /// Porosity at the end of the next step (each value in (0, 1]; HOTBED_VERIFY otherwise). The
  /// current porosity becomes the old one when step() runs. Calling it before the first step
  /// with reset = true sets both (initial porosity).
  void set_porosity(const Field& eps_next, bool reset = false);
  /// Drag: beta [kg/(m^3 s)] and particle velocity v_p [m/s] on faces, treated implicitly.
  void set_drag(const FaceVector& beta, const FaceVector& particle_velocity);
  /// Drag with a per-cell beta (averaged to faces) and per-face particle velocity.
  void set_drag_cells(const Field& beta_cells, const FaceVector& particle_velocity);
  void clear_drag();
  const FaceVector& drag_coefficient() const { return beta_; }
  const FaceVector& drag_particle_velocity() const { return vp_; }
  /// Extra explicit momentum source S on faces [N/m^3] (force per unit total volume). Persists
  /// between steps until changed.
  FaceVector& momentum_source() { return src_; }
  const FaceVector& momentum_source() const { return src_; }

  // --- stepping ---------------------------------------------------------------------------
  /// Explicit stability limits for the current velocity (and the inlet velocities).
  StabilityLimits stability_limits() const;
  /// The largest stable dt for the current state [s] (the enforced limit).
  double stable_dt() const { return stability_limits().limit(opt_.convection); }
  /// Refuse dt above the enforced limit: throws StabilityError naming the limit and the value,
  /// unless allow_unstable (then it returns false and the caller may log the warning).
  /// `what` names the setting in messages (e.g. "time.dt_gas").
  bool check_time_step(double dt, bool allow_unstable, const std::string& what = "dt") const;
  /// Advance by dt [s]. Throws StabilityError (if check_every_step and not allowed) and
  /// hotbed::Error if the pressure solver fails to converge.
  StepInfo step(double dt);
  /// Fill boundary-face normal velocities from the boundary conditions at time t.
  void apply_boundary_conditions(double t);

  // --- diagnostics ------------------------------------------------------------------------
  Diagnostics diagnostics() const;
  /// Per cell div(eps u) + (eps - eps_old)/dt of the last step [1/s] (0 before any step).
  Field divergence_residual() const;
  /// Plane averages along an axis: total pressure p [Pa] at cell centres.
  std::vector<double> pressure_profile(Axis a = Axis::z) const;
  /// Plane averages of the modified pressure P [Pa].
  std::vector<double> modified_pressure_profile(Axis a = Axis::z) const;
  /// Interstitial velocity component c at cell centres (average of the two faces) [m/s].
  Field cell_velocity(Axis c) const;
  /// Pressure-solver statistics of the last step.
  const StepInfo& last_step() const { return last_; }

  // --- checkpoints (lib/sim/checkpoint.h) -------------------------------------------------
  /// Everything that decides later steps, bit for bit: u, P, eps (current, old and the next one
  /// if set), drag, momentum source, time, step count, the last step's report, the divergence
  /// residual and the last pressure correction (the initial guess of the next conjugate-gradient
  /// solve). The pressure matrix and its preconditioner are not saved: they are rebuilt from the
  /// same eps, beta and dt, which gives the same matrix.
  void save(BinaryWriter& w) const;
  /// Restores what save() wrote into a solver built for the same grid (InputError naming the
  /// checkpoint file if a field has the wrong size).
  void restore(BinaryReader& r);

 private:
  struct Impl;
  Grid grid_;
  GasProperties props_;
  std::array<BoundaryCondition, 6> bc_;
  GasSolverOptions opt_;
  FaceVector u_, beta_, vp_, src_;
  Field p_, eps_, eps_old_;
  double time_ = 0.0, last_dt_ = 0.0;
  long steps_ = 0;
  long eps_version_ = 0;                  // counts the changes of eps_: the viscous limit's cache key
  mutable long visc_limit_version_ = -1;  // eps_version_ of visc_limit_
  mutable double visc_limit_ = 0.0;       // viscous stability limit [s] (porosity only)
  std::array<double, 3> x_ref_{0.0, 0.0, 0.0};
  StepInfo last_{};
  std::unique_ptr<Impl> impl_;
};

}  // namespace hotbed::gas
