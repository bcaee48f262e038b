// hotbed — the gas energy equation (paper Eq. 6) on the Cartesian gas grid.
//
// Equation as implemented (docs/gas_energy.md), per unit volume, SI units:
//
//   rho_g Cp_g [ d(eps T)/dt + div(G T) ] = div(eps k_eff grad T) + H (T_p - T) + Q
//
//   symbol  meaning                                                   unit
//   T       gas temperature (cell centres)                            K
//   eps     gas volume fraction (cell centres, old and new level)     -
//   G       superficial velocity eps u, normal to each MAC face       m/s
//   k_eff   effective gas conductivity k_g * f(eps, k_s/k_g)          W/(m K)
//           (f from a ConductivityClosure; paper Eq. 7 by default)
//   H       interphase coefficient h a_s (per cell)                   W/(m^3 K)
//   T_p     particle temperature seen by the gas (per cell)           K
//   Q       other volumetric heat source (per cell)                   W/m^3
//   rho_g, Cp_g constant (incompressible gas)                         kg/m^3, J/(kg K)
//
// Discretisation (finite volumes, cell-centred T):
//  * time: convection explicit (first-order upwind or a flux-limited TVD scheme) with SSP-RK2
//    (default) or Euler; then diffusion and the interphase term implicit (backward Euler). One
//    symmetric positive-definite system per step, solved by conjugate gradients (Eigen, Jacobi
//    preconditioner). Time accuracy: first order overall (backward Euler and the splitting);
//    SSP-RK2 makes the convective part second order.
//  * the convective term is written as (1/V) sum_f G_f A_f (T_f - T_P) (outward G), which equals
//    the conservative form div(G T) minus T times the discrete continuity residual
//    (eps^{n+1} - eps^n)/dt + div_h G. When the supplied fluxes satisfy discrete continuity (as a
//    projection gives) the scheme is exactly conservative; when they do not, a uniform
//    temperature still stays uniform. The time term is then eps^{n+1} (T^{n+1} - T^n)/dt.
//  * diffusion: central, face conductivity eps k_eff as the harmonic mean of the two cells (flux
//    continuity across porosity jumps); half-cell distance to a fixed-temperature face.
//  * stability: explicit convection is bounded (no new extrema) for
//        dt <= eps_P^{n+1} V / sum_f w_f |G_f| A_f      in every cell P,
//    w_f = 1 on inflow faces; on outflow faces w_f = 0 (upwind) or 1 (TVD; 2 where the
//    upwind-upwind value is a fixed-temperature ghost). Diffusion and exchange impose no limit.
//    A step above the limit is refused with StabilityError unless allow_unstable_dt.
#pragma once

#include <Eigen/SparseCore>

#include <array>
#include <functional>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "lib/grid/grid.h"

namespace hotbed {
class Scene;
namespace closures {
class ValidityMonitor;
}
}  // namespace hotbed

namespace hotbed::thermal {

/// Convection schemes: first-order upwind, or a TVD face value T_C + psi(r)/2 (T_D - T_C) with
/// r = (T_C - T_U)/(T_D - T_C) (U, C, D: upwind-upwind, upwind, downwind cells).
enum class ConvectionScheme { upwind, tvd_van_leer, tvd_superbee, tvd_minmod };
/// "upwind", "tvd_van_leer", "tvd_superbee", "tvd_minmod".
std::vector<std::string> convection_scheme_names();
std::string to_string(ConvectionScheme s);
/// Throws InputError listing the allowed names.
ConvectionScheme parse_convection_scheme(const std::string& name);
/// The limiter psi(r) (0 for upwind). Every limiter here satisfies 0 <= psi <= min(2r, 2).
double limiter(ConvectionScheme s, double r);

/// Time integration of the explicit convection (diffusion and exchange are always backward Euler):
///  ssp_rk2: two Euler stages averaged (Shu & Osher 1988), second order for the convection, bounded
///           under the same limit; removes the anti-diffusion u^2 dt / 2 of an Euler step, which
///           would steepen fronts with the TVD schemes
///  euler:   one explicit Euler stage (IMEX Euler): first order in time
enum class TimeScheme { ssp_rk2, euler };
std::string to_string(TimeScheme s);
TimeScheme parse_time_scheme(const std::string& name);  ///< throws InputError

/// Thermal boundary condition of one side of the box.
///  fixed_temperature: T = T_b on the face (velocity inlet, isothermal wall, manufactured cases);
///                     convective face value T_b on inflow, diffusive flux with half-cell distance
///  zero_gradient:     outflow (pressure outlet): no diffusive flux; outflow face value T_P
///                     (upwind) or the linear extrapolation T_P + (T_P - T_U)/2 (TVD), T_P on
///                     back-flow
///  adiabatic:         wall: no convective or diffusive heat flux
///  periodic:          both sides of the axis must be periodic
enum class ThermalBc { fixed_temperature, zero_gradient, adiabatic, periodic };
std::string to_string(ThermalBc b);
inline std::ostream& operator<<(std::ostream& os, ConvectionScheme s) { return os << to_string(s); }
inline std::ostream& operator<<(std::ostream& os, ThermalBc b) { return os << to_string(b); }

struct SideBc {
  ThermalBc kind = ThermalBc::adiabatic;
  /// fixed_temperature only: T_b [K] on each boundary face of the side, indexed
  /// a + n_a * b with (a, b) the two tangential axes in increasing order (x < y < z).
  std::vector<double> temperature;
};
/// Number of faces on a side, and the index of the face of cell (i, j, k) in SideBc::temperature.
std::size_t side_face_count(const grid::Grid& g, grid::Side s);
std::size_t side_face_index(const grid::Grid& g, grid::Side s, int i, int j, int k);
/// A side held at one temperature T_b [K].
SideBc fixed_temperature_side(const grid::Grid& g, grid::Side s, double T_b);

/// Gas properties. k_eff_over_k_g(eps) is the conductivity closure f (paper Eq. 7 by default).
struct GasThermalProperties {
  double density = 1.49;         ///< rho_g [kg/m^3]
  double heat_capacity = 1670.0; ///< Cp_g [J/(kg K)]
  double conductivity = 0.0209;  ///< k_g [W/(m K)]
  std::function<double(double eps)> k_eff_over_k_g;  ///< f(eps) [-]; empty: paper Eq. 7
};
/// Paper Eq. 7 (Syamlal & Gidaspow 1985): k_eff / k_g = (1 - sqrt(1 - eps)) / eps.
double syamlal_gidaspow_k_eff_over_k_g(double eps);
/// f(eps) = closure(eps, ks_over_kg) from Registry<closures::ConductivityClosure>; throws
/// InputError listing the registered names if `name` is unknown. With a monitor, every call is
/// checked against the closure's validity under the monitor's policy (the monitor must outlive f).
std::function<double(double)> conductivity_from_registry(const std::string& name, double ks_over_kg,
                                                         closures::ValidityMonitor* monitor = nullptr);

struct GasEnergyOptions {
  ConvectionScheme scheme = ConvectionScheme::tvd_van_leer;
  TimeScheme time_scheme = TimeScheme::ssp_rk2;
  bool allow_unstable_dt = false;    ///< run above the convective limit (still reported)
  double linear_tolerance = 1e-12;   ///< CG: relative residual |r| / |b|
  int max_linear_iterations = 2000;
  double steady_tolerance = 1e-10;   ///< steady solve: max |T^{k+1} - T^k| [K] to stop
  int max_steady_iterations = 2000;  ///< steady solve: deferred-correction iterations
};

/// Fields a step needs. Pointers are not owned; optional ones may be null.
struct EnergyInput {
  const grid::FaceVector* flux = nullptr;       ///< G = eps u on faces at the new level [m/s] (required)
  const grid::Field* eps_old = nullptr;         ///< eps^n at cell centres [-] (step: required)
  const grid::Field* eps_new = nullptr;         ///< eps^{n+1} [-] (required; steady: the porosity)
  const grid::Field* exchange = nullptr;        ///< H = h a_s [W/(m^3 K)], implicit in T_g
  const grid::Field* particle_temperature = nullptr;  ///< T_p [K] (required if exchange given)
  const grid::Field* source = nullptr;          ///< Q [W/m^3]
  const grid::Field* k_eff_over_k_g = nullptr;  ///< per-cell f [-], overrides the closure
};

struct StepReport {
  double dt = 0.0;            ///< step taken [s]
  double dt_limit = 0.0;      ///< convective limit [s] (inf without flow)
  int linear_iterations = 0;
  double linear_residual = 0.0;       ///< CG relative residual reached
  double continuity_residual = 0.0;   ///< max |(eps^{n+1}-eps^n)/dt + div_h G| [1/s]
  double energy_in = 0.0;     ///< heat that entered this step (boundaries + exchange + Q) [J]
};

struct SteadyReport {
  int iterations = 0;     ///< deferred-correction iterations (1 for upwind)
  double change = 0.0;    ///< last max |T^{k+1} - T^k| [K]
  double residual = 0.0;  ///< max |residual of the steady equations| [W/m^3]
  bool converged = false;
};

class GasEnergySolver {
 public:
  GasEnergySolver(const grid::Grid& g, GasThermalProperties props, GasEnergyOptions opt,
                  std::array<SideBc, 6> bcs);
  /// Properties from gas.*, scheme from gas_energy.convection_scheme, boundary conditions from
  /// boundary.<side>.type / .temperature and gas_energy.isothermal_walls, time.allow_unstable_dt.
  /// k_eff_over_k_g: the conductivity closure (the caller picks it from the closure registry).
  static GasEnergySolver from_scene(const Scene& scene, const grid::Grid& g,
                                    std::function<double(double)> k_eff_over_k_g);
  /// The same with the closure named by closures.conductivity (default syamlal_gidaspow_1985,
  /// paper Eq. 7) and k_s/k_g = particles.conductivity / gas.conductivity.
  static GasEnergySolver from_scene(const Scene& scene, const grid::Grid& g,
                                    closures::ValidityMonitor* monitor = nullptr);

  const grid::Grid& grid() const { return grid_; }
  const GasThermalProperties& properties() const { return props_; }
  const GasEnergyOptions& options() const { return opt_; }
  GasEnergyOptions& options() { return opt_; }
  SideBc& boundary(grid::Side s) { return bcs_[static_cast<int>(s)]; }
  const SideBc& boundary(grid::Side s) const { return bcs_[static_cast<int>(s)]; }

  /// Largest bounded time step of the explicit convection [s] for these fluxes (inf: no flow).
  /// If `where` is given it receives the cell that sets the limit.
  double stable_dt(const grid::FaceVector& flux, const grid::Field& eps_new,
                   std::array<int, 3>* where = nullptr) const;
  /// Throws StabilityError if dt > stable_dt (unless allow_unstable_dt), naming the limit, the
  /// value and the cell; with a scene, the message also names its file, line and time.dt_gas.
  void check_time_step(double dt, const grid::FaceVector& flux, const grid::Field& eps_new,
                       const Scene* scene = nullptr) const;

  /// Advance T [K] (cell field) by dt [s] in place. Refuses an unstable dt (check_time_step).
  StepReport step(grid::Field& T, double dt, const EnergyInput& in) const;
  /// Solve the steady equations (eps_new is the porosity; eps_old is ignored) starting from T.
  /// Upwind: one linear solve; TVD: deferred correction on the upwind operator.
  SteadyReport solve_steady(grid::Field& T, const EnergyInput& in) const;

  /// Heat content sum_P rho_g Cp_g eps_P T_P V [J].
  double heat_content(const grid::Field& T, const grid::Field& eps) const;
  /// Heat flowing INTO the domain through each side [W] (convective and diffusive), for T.
  std::array<double, 6> boundary_heat_inflow(const grid::Field& T, const EnergyInput& in) const;
  /// Diffusive heat flux [W/m^2] in +axis direction through every face (harmonic-mean
  /// conductivity), for checks of flux continuity.
  grid::FaceVector diffusive_flux(const grid::Field& T, const grid::Field& eps,
                                  const grid::Field* k_eff_over_k_g = nullptr) const;

 private:
  struct Neighbour {
    long cell = -1;       ///< flat index, or -1 at a boundary
    int side = -1;        ///< boundary side index if cell < 0
  };
  Neighbour neighbour(int i, int j, int k, int axis, int dir) const;
  /// Backward-Euler diffusion with harmonic-mean face conductance: adds the coefficients of every
  /// interior face to `trip` and `diag`, and of fixed-temperature boundary faces to `diag` and `b`.
  void add_implicit_diffusion(const std::vector<double>& K, std::vector<Eigen::Triplet<double>>& trip,
                              std::vector<double>& diag, Eigen::VectorXd& b) const;
  /// eps k_eff per cell [W/(m K)].
  std::vector<double> cell_conductance(const grid::Field& eps, const grid::Field* f) const;
  /// (1/V) sum_f G_f A_f (T_f - T_P) per cell [K/s], with the configured scheme (or upwind).
  std::vector<double> convection(const grid::Field& T, const grid::FaceVector& G, bool upwind_only) const;
  double boundary_T(int side, int i, int j, int k) const;
  void refuse_unstable(double dt, double limit, const std::array<int, 3>& at, const Scene* scene) const;
  std::array<double, 6> boundary_inflow(const grid::Field& T, const EnergyInput& in, bool convective,
                                        bool diffusive) const;
  void validate(const grid::Field& T, const EnergyInput& in, bool need_old) const;

  grid::Grid grid_;
  GasThermalProperties props_;
  GasEnergyOptions opt_;
  std::array<SideBc, 6> bcs_;
};

}  // namespace hotbed::thermal
