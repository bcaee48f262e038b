#include "lib/thermal/gas_energy.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "closures/conductivity.h"
#include "closures/evaluate.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"

namespace hotbed::thermal {

using grid::Axis;
using grid::Field;
using grid::FaceVector;
using grid::Side;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using SpMat = Eigen::SparseMatrix<double>;
using Trip = Eigen::Triplet<double>;

int side_of(int axis, int dir) { return 2 * axis + (dir > 0 ? 1 : 0); }

/// The two tangential axes of a side, in increasing order.
std::array<int, 2> tangential(int axis) {
  return axis == 0 ? std::array<int, 2>{1, 2} : axis == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1};
}
}  // namespace

std::vector<std::string> convection_scheme_names() {
  return {"upwind", "tvd_van_leer", "tvd_superbee", "tvd_minmod"};
}

std::string to_string(ConvectionScheme s) {
  switch (s) {
    case ConvectionScheme::upwind: return "upwind";
    case ConvectionScheme::tvd_van_leer: return "tvd_van_leer";
    case ConvectionScheme::tvd_superbee: return "tvd_superbee";
    case ConvectionScheme::tvd_minmod: return "tvd_minmod";
  }
  return "?";
}

std::string to_string(TimeScheme s) { return s == TimeScheme::euler ? "euler" : "ssp_rk2"; }

TimeScheme parse_time_scheme(const std::string& name) {
  if (name == "euler") return TimeScheme::euler;
  if (name == "ssp_rk2") return TimeScheme::ssp_rk2;
  throw InputError("unknown gas energy time scheme '" + name + "' (allowed: ssp_rk2, euler)");
}

ConvectionScheme parse_convection_scheme(const std::string& name) {
  if (name == "upwind") return ConvectionScheme::upwind;
  if (name == "tvd_van_leer") return ConvectionScheme::tvd_van_leer;
  if (name == "tvd_superbee") return ConvectionScheme::tvd_superbee;
  if (name == "tvd_minmod") return ConvectionScheme::tvd_minmod;
  throw InputError("unknown gas energy convection scheme '" + name +
                   "' (allowed: upwind, tvd_van_leer, tvd_superbee, tvd_minmod)");
}

double limiter(ConvectionScheme s, double r) {
  switch (s) {
    case ConvectionScheme::upwind: return 0.0;
    case ConvectionScheme::tvd_van_leer: return r > 0.0 ? 2.0 * r / (1.0 + r) : 0.0;
    case ConvectionScheme::tvd_superbee:
      return std::max({0.0, std::min(2.0 * r, 1.0), std::min(r, 2.0)});
    case ConvectionScheme::tvd_minmod: return std::max(0.0, std::min(r, 1.0));
  }
  return 0.0;
}

std::string to_string(ThermalBc b) {
  switch (b) {
    case ThermalBc::fixed_temperature: return "fixed_temperature";
    case ThermalBc::zero_gradient: return "zero_gradient";
    case ThermalBc::adiabatic: return "adiabatic";
    case ThermalBc::periodic: return "periodic";
  }
  return "?";
}

std::size_t side_face_count(const grid::Grid& g, Side s) {
  const auto t = tangential(static_cast<int>(grid::side_axis(s)));
  return static_cast<std::size_t>(g.cells()[t[0]]) * g.cells()[t[1]];
}

std::size_t side_face_index(const grid::Grid& g, Side s, int i, int j, int k) {
  const auto t = tangential(static_cast<int>(grid::side_axis(s)));
  const int c[3] = {i, j, k};
  return static_cast<std::size_t>(c[t[0]]) + static_cast<std::size_t>(g.cells()[t[0]]) * c[t[1]];
}

SideBc fixed_temperature_side(const grid::Grid& g, Side s, double T_b) {
  return SideBc{ThermalBc::fixed_temperature, std::vector<double>(side_face_count(g, s), T_b)};
}

double syamlal_gidaspow_k_eff_over_k_g(double eps) {
  // Paper Eq. 7 lives in one place: the registered closure (closures/conductivity/).
  static const std::unique_ptr<closures::ConductivityClosure> closure =
      Registry<closures::ConductivityClosure>::instance().create("syamlal_gidaspow_1985");
  return closure->k_eff_over_k_g(eps, 1.0);
}

std::function<double(double)> conductivity_from_registry(const std::string& name, double ks_over_kg,
                                                         closures::ValidityMonitor* monitor) {
  std::shared_ptr<closures::ConductivityClosure> c =
      Registry<closures::ConductivityClosure>::instance().create(name);
  if (monitor)
    return [c, ks_over_kg, monitor](double eps) { return monitor->k_eff_over_k_g(*c, eps, ks_over_kg); };
  return [c, ks_over_kg](double eps) { return c->k_eff_over_k_g(eps, ks_over_kg); };
}

GasEnergySolver::GasEnergySolver(const grid::Grid& g, GasThermalProperties props, GasEnergyOptions opt,
                                 std::array<SideBc, 6> bcs)
    : grid_(g), props_(std::move(props)), opt_(opt), bcs_(std::move(bcs)) {
  if (!props_.k_eff_over_k_g) props_.k_eff_over_k_g = syamlal_gidaspow_k_eff_over_k_g;
  HOTBED_VERIFY(props_.density > 0 && props_.heat_capacity > 0 && props_.conductivity >= 0,
                "gas energy: rho_g, Cp_g must be > 0 and k_g >= 0");
  for (int a = 0; a < 3; ++a) {
    const bool lo = bcs_[2 * a].kind == ThermalBc::periodic, hi = bcs_[2 * a + 1].kind == ThermalBc::periodic;
    HOTBED_VERIFY(lo == hi, "gas energy: periodic boundary on one side of axis " << a << " only");
  }
  for (Side s : grid::kSides) {
    const SideBc& b = bcs_[static_cast<int>(s)];
    if (b.kind == ThermalBc::fixed_temperature)
      HOTBED_VERIFY(b.temperature.size() == side_face_count(g, s),
                    "gas energy: side " << grid::side_name(s) << " has " << b.temperature.size()
                                        << " boundary temperatures, needs " << side_face_count(g, s));
  }
}

GasEnergySolver GasEnergySolver::from_scene(const Scene& scene, const grid::Grid& g,
                                            std::function<double(double)> k_eff_over_k_g) {
  GasThermalProperties p;
  p.density = scene.real("gas.density");
  p.heat_capacity = scene.real("gas.heat_capacity");
  p.conductivity = scene.real("gas.conductivity");
  p.k_eff_over_k_g = std::move(k_eff_over_k_g);
  GasEnergyOptions o;
  o.scheme = parse_convection_scheme(scene.string("gas_energy.convection_scheme"));
  o.time_scheme = parse_time_scheme(scene.string("gas_energy.time_scheme"));
  o.allow_unstable_dt = scene.boolean("time.allow_unstable_dt");
  o.linear_tolerance = scene.real("gas_energy.linear_tolerance");
  std::vector<std::string> iso;
  if (scene.has("gas_energy.isothermal_walls")) iso = scene.strings("gas_energy.isothermal_walls");
  std::array<SideBc, 6> bcs;
  for (Side s : grid::kSides) {
    const std::string name = grid::side_name(s), key = "boundary." + name;
    const std::string type = scene.string(key + ".type");
    const bool isothermal = std::find(iso.begin(), iso.end(), name) != iso.end();
    SideBc& b = bcs[static_cast<int>(s)];
    if (type == "velocity_inlet") {
      b = fixed_temperature_side(g, s, scene.real(key + ".temperature"));
    } else if (type == "pressure_outlet") {
      b.kind = ThermalBc::zero_gradient;
    } else if (type == "periodic") {
      b.kind = ThermalBc::periodic;
      const Side opp = static_cast<Side>(static_cast<int>(s) ^ 1);
      if (scene.string("boundary." + std::string(grid::side_name(opp)) + ".type") != "periodic")
        throw scene.error(key + ".type", "periodic on one side only: the opposite side must be periodic too",
                          "periodic on both sides of an axis");
    } else {  // no_slip, free_slip: walls
      if (isothermal) b = fixed_temperature_side(g, s, scene.real(key + ".temperature"));
      else b.kind = ThermalBc::adiabatic;
    }
    if (isothermal && type != "no_slip" && type != "free_slip")
      throw scene.error("gas_energy.isothermal_walls",
                        "side " + name + " is of type " + type + ", not a wall",
                        "sides whose boundary.<side>.type is no_slip or free_slip");
  }
  return GasEnergySolver(g, std::move(p), o, std::move(bcs));
}

GasEnergySolver GasEnergySolver::from_scene(const Scene& scene, const grid::Grid& g,
                                            closures::ValidityMonitor* monitor) {
  const double ks_over_kg = scene.real("particles.conductivity") / scene.real("gas.conductivity");
  return from_scene(scene, g, conductivity_from_registry(scene.string("closures.conductivity"), ks_over_kg, monitor));
}

GasEnergySolver::Neighbour GasEnergySolver::neighbour(int i, int j, int k, int axis, int dir) const {
  int c[3] = {i, j, k};
  c[axis] += dir;
  const int n = grid_.cells()[axis];
  if (c[axis] < 0 || c[axis] >= n) {
    if (bcs_[side_of(axis, dir)].kind != ThermalBc::periodic) return {-1, side_of(axis, dir)};
    c[axis] = (c[axis] + n) % n;
  }
  return {static_cast<long>(grid_.cell_index(c[0], c[1], c[2])), -1};
}

double GasEnergySolver::boundary_T(int side, int i, int j, int k) const {
  return bcs_[side].temperature[side_face_index(grid_, static_cast<Side>(side), i, j, k)];
}

std::vector<double> GasEnergySolver::cell_conductance(const Field& eps, const Field* f) const {
  std::vector<double> K(eps.size());
  for (std::size_t p = 0; p < K.size(); ++p) {
    const double e = eps[p];
    const double ratio = f ? (*f)[p] : props_.k_eff_over_k_g(e);
    K[p] = e * props_.conductivity * ratio;
  }
  return K;
}

void GasEnergySolver::validate(const Field& T, const EnergyInput& in, bool need_old) const {
  const std::size_t n = grid_.count(grid::Location::cell);
  HOTBED_VERIFY(T.size() == n, "gas energy: temperature field has " << T.size() << " values, grid has " << n << " cells");
  HOTBED_VERIFY(in.flux, "gas energy: no face fluxes given");
  HOTBED_VERIFY(in.eps_new && in.eps_new->size() == n, "gas energy: eps (new level) missing or of wrong size");
  if (need_old) HOTBED_VERIFY(in.eps_old && in.eps_old->size() == n, "gas energy: eps (old level) missing or of wrong size");
  for (int a = 0; a < 3; ++a)
    HOTBED_VERIFY((*in.flux)[static_cast<Axis>(a)].size() == grid_.count(grid::face_location(static_cast<Axis>(a))),
                  "gas energy: face flux on axis " << a << " of wrong size");
  if (in.exchange) HOTBED_VERIFY(in.exchange->size() == n && in.particle_temperature && in.particle_temperature->size() == n,
                                 "gas energy: exchange coefficient given without a particle temperature of the grid's size");
  if (in.source) HOTBED_VERIFY(in.source->size() == n, "gas energy: heat source of wrong size");
  if (in.k_eff_over_k_g) HOTBED_VERIFY(in.k_eff_over_k_g->size() == n, "gas energy: k_eff/k_g field of wrong size");
  for (std::size_t p = 0; p < n; ++p) {
    const double e = (*in.eps_new)[p];
    HOTBED_VERIFY(e > 0.0 && e <= 1.0, "gas energy: eps = " << e << " in cell " << p << " is outside (0, 1]");
  }
}

// The convective increment (1/V) sum_f G_f A_f (T_f - T_P) of every cell, G_f outward. Every face
// is visited once; its face value T_f is the upwind value, or the TVD value from the upwind (C),
// downwind (D) and upwind-upwind (U) values. Missing U or D values come from ghosts: 2 T_b - T_C
// beyond a fixed-temperature side, T_C beyond any other side.
std::vector<double> GasEnergySolver::convection(const Field& T, const FaceVector& G, bool upwind_only) const {
  const std::size_t N = T.size();
  std::vector<double> conv(N, 0.0);
  const ConvectionScheme scheme = upwind_only ? ConvectionScheme::upwind : opt_.scheme;
  auto face_value = [scheme](double TC, double TD, double TU) {
    if (scheme == ConvectionScheme::upwind) return TC;
    const double den = TD - TC;
    if (den == 0.0) return TC;
    return TC + 0.5 * limiter(scheme, (TC - TU) / den) * den;
  };
  // value beyond cell C (i,j,k) along axis a in direction dir (a cell or a ghost)
  auto beyond = [&](int i, int j, int k, int a, int dir, double TC) {
    const Neighbour nb = neighbour(i, j, k, a, dir);
    if (nb.cell >= 0) return T[nb.cell];
    if (bcs_[nb.side].kind == ThermalBc::fixed_temperature) return 2.0 * boundary_T(nb.side, i, j, k) - TC;
    return TC;
  };
  const double V = grid_.cell_volume();
  for (int a = 0; a < 3; ++a) {
    const Axis ax = static_cast<Axis>(a);
    const Field& F = G[ax];
    const double AV = grid_.face_area(ax) / V;
    const auto e = F.extent();
    const int n = grid_.cells()[a];
    const bool periodic = bcs_[2 * a].kind == ThermalBc::periodic;
    for (int k = 0; k < e[2]; ++k)
      for (int j = 0; j < e[1]; ++j)
        for (int i = 0; i < e[0]; ++i) {
          const double f = F(i, j, k);
          if (f == 0.0) continue;
          int c[3] = {i, j, k};
          const int m = c[a];
          if (m == n && periodic) continue;  // the same face as m = 0
          if ((m == 0 || m == n) && !periodic) {
            // boundary face of cell P
            const int side = side_of(a, m == n ? +1 : -1);
            const ThermalBc kind = bcs_[side].kind;
            if (kind == ThermalBc::adiabatic) continue;  // T_f = T_P: no increment
            if (m == n) c[a] = n - 1;
            const long P = static_cast<long>(grid_.cell_index(c[0], c[1], c[2]));
            const double out = m == n ? f : -f;  // outward flux
            if (kind == ThermalBc::zero_gradient) {
              // outflow: upwind T_P, or (TVD) the linear extrapolation T_P + (T_P - T_U)/2;
              // back-flow: T_P
              if (out > 0.0 && scheme != ConvectionScheme::upwind)
                conv[P] += AV * out * 0.5 * (T[P] - beyond(c[0], c[1], c[2], a, m == n ? -1 : +1, T[P]));
              continue;
            }
            const double Tb = boundary_T(side, c[0], c[1], c[2]);
            double Tf;
            if (out < 0.0) Tf = Tb;
            else Tf = face_value(T[P], 2.0 * Tb - T[P], beyond(c[0], c[1], c[2], a, m == n ? -1 : +1, T[P]));
            conv[P] += AV * out * (Tf - T[P]);
            continue;
          }
          // interior (or periodic wrap) face between L (lower) and R (upper)
          int cl[3] = {c[0], c[1], c[2]};
          cl[a] = (m - 1 + n) % n;
          const long L = static_cast<long>(grid_.cell_index(cl[0], cl[1], cl[2]));
          const long R = static_cast<long>(grid_.cell_index(c[0], c[1], c[2]));
          double Tf;
          if (f > 0.0) Tf = face_value(T[L], T[R], beyond(cl[0], cl[1], cl[2], a, -1, T[L]));
          else Tf = face_value(T[R], T[L], beyond(c[0], c[1], c[2], a, +1, T[R]));
          conv[L] += AV * f * (Tf - T[L]);
          conv[R] -= AV * f * (Tf - T[R]);
        }
  }
  return conv;
}

double GasEnergySolver::stable_dt(const FaceVector& G, const Field& eps_new, std::array<int, 3>* where) const {
  const std::size_t N = grid_.count(grid::Location::cell);
  std::vector<double> rate(N, 0.0);  // sum_f w_f |G_f| A_f / V  [1/s]
  const bool tvd = opt_.scheme != ConvectionScheme::upwind;
  const double V = grid_.cell_volume();
  // weight of an outflow face of cell C whose upwind-upwind lies along axis a, direction dir
  auto out_weight = [&](int i, int j, int k, int a, int dir) {
    if (!tvd) return 0.0;
    const Neighbour nb = neighbour(i, j, k, a, dir);
    return nb.cell < 0 && bcs_[nb.side].kind == ThermalBc::fixed_temperature ? 2.0 : 1.0;
  };
  for (int a = 0; a < 3; ++a) {
    const Axis ax = static_cast<Axis>(a);
    const Field& F = G[ax];
    const double AV = grid_.face_area(ax) / V;
    const auto e = F.extent();
    const int n = grid_.cells()[a];
    const bool periodic = bcs_[2 * a].kind == ThermalBc::periodic;
    for (int k = 0; k < e[2]; ++k)
      for (int j = 0; j < e[1]; ++j)
        for (int i = 0; i < e[0]; ++i) {
          const double f = F(i, j, k);
          if (f == 0.0) continue;
          int c[3] = {i, j, k};
          const int m = c[a];
          if (m == n && periodic) continue;
          if ((m == 0 || m == n) && !periodic) {
            const int side = side_of(a, m == n ? +1 : -1);
            if (bcs_[side].kind == ThermalBc::adiabatic) continue;
            if (m == n) c[a] = n - 1;
            const long P = static_cast<long>(grid_.cell_index(c[0], c[1], c[2]));
            const double out = m == n ? f : -f;
            if (bcs_[side].kind == ThermalBc::zero_gradient) {
              if (out > 0.0) rate[P] += AV * out * out_weight(c[0], c[1], c[2], a, m == n ? -1 : +1);
              continue;
            }
            rate[P] += AV * std::fabs(f) * (out < 0.0 ? 1.0 : out_weight(c[0], c[1], c[2], a, m == n ? -1 : +1));
            continue;
          }
          int cl[3] = {c[0], c[1], c[2]};
          cl[a] = (m - 1 + n) % n;
          const long L = static_cast<long>(grid_.cell_index(cl[0], cl[1], cl[2]));
          const long R = static_cast<long>(grid_.cell_index(c[0], c[1], c[2]));
          if (L == R) continue;
          if (f > 0.0) {
            rate[R] += AV * f;
            rate[L] += AV * f * out_weight(cl[0], cl[1], cl[2], a, -1);
          } else {
            rate[L] += AV * -f;
            rate[R] += AV * -f * out_weight(c[0], c[1], c[2], a, +1);
          }
        }
  }
  double dt = kInf;
  std::size_t arg = 0;
  for (std::size_t p = 0; p < N; ++p)
    if (rate[p] > 0.0 && eps_new[p] / rate[p] < dt) {
      dt = eps_new[p] / rate[p];
      arg = p;
    }
  if (where) {
    const long nx = grid_.nx(), ny = grid_.ny();
    const long q = static_cast<long>(arg);
    *where = {static_cast<int>(q % nx), static_cast<int>((q / nx) % ny), static_cast<int>(q / (nx * ny))};
  }
  return dt;
}

void GasEnergySolver::check_time_step(double dt, const FaceVector& G, const Field& eps_new, const Scene* scene) const {
  std::array<int, 3> at{};
  const double lim = stable_dt(G, eps_new, &at);
  refuse_unstable(dt, lim, at, scene);
}

void GasEnergySolver::refuse_unstable(double dt, double lim, const std::array<int, 3>& at, const Scene* scene) const {
  if (dt <= lim || opt_.allow_unstable_dt) return;
  std::ostringstream problem;
  problem.precision(6);
  problem << "gas energy: time step " << dt << " s exceeds the convective stability (CFL) limit "
          << lim << " s of scheme '" << to_string(opt_.scheme) << "' (dt <= eps V / sum_f w_f |eps u|_f A_f, set by cell ("
          << at[0] << ", " << at[1] << ", " << at[2] << ")); diffusion and interphase exchange are implicit and add no limit";
  const std::string allowed = "dt <= " + [&] { std::ostringstream o; o.precision(6); o << lim; return o.str(); }() +
                              " s, or set time.allow_unstable_dt = true";
  if (scene) throw StabilityError(scene->error("time.dt_gas", problem.str(), allowed).what());
  throw StabilityError(problem.str() + " (allowed: " + allowed + ")");
}

void GasEnergySolver::add_implicit_diffusion(const std::vector<double>& K, std::vector<Trip>& trip,
                                             std::vector<double>& diag, Eigen::VectorXd& b) const {
  for (int a = 0; a < 3; ++a) {
    const double h = grid_.h(static_cast<Axis>(a));
    for (int k = 0; k < grid_.nz(); ++k)
      for (int j = 0; j < grid_.ny(); ++j)
        for (int i = 0; i < grid_.nx(); ++i) {
          const std::size_t P = grid_.cell_index(i, j, k);
          for (int dir : {-1, +1}) {
            const Neighbour nb = neighbour(i, j, k, a, dir);
            if (nb.cell >= 0) {
              if (static_cast<std::size_t>(nb.cell) == P) continue;
              const double s = K[P] + K[nb.cell];
              const double c = s > 0.0 ? 2.0 * K[P] * K[nb.cell] / s / (h * h) : 0.0;
              diag[P] += c;
              trip.emplace_back(static_cast<int>(P), static_cast<int>(nb.cell), -c);
            } else if (bcs_[nb.side].kind == ThermalBc::fixed_temperature) {
              const double c = 2.0 * K[P] / (h * h);
              diag[P] += c;
              b[P] += c * boundary_T(nb.side, i, j, k);
            }
          }
        }
  }
}

StepReport GasEnergySolver::step(Field& T, double dt, const EnergyInput& in) const {
  validate(T, in, true);
  HOTBED_VERIFY(dt > 0.0 && std::isfinite(dt), "gas energy: time step " << dt << " s must be positive");
  StepReport rep;
  rep.dt = dt;
  std::array<int, 3> at{};
  rep.dt_limit = stable_dt(*in.flux, *in.eps_new, &at);
  refuse_unstable(dt, rep.dt_limit, at, nullptr);

  const auto& G = *in.flux;
  const Field& eps1 = *in.eps_new;
  const Field& eps0 = *in.eps_old;
  const std::size_t N = T.size();
  const double rc = props_.density * props_.heat_capacity;
  const double V = grid_.cell_volume();

  // discrete continuity residual (reported; the convective form is insensitive to it)
  std::vector<double> div(N, 0.0);  // (1/V) sum_f G_f A_f, outward [1/s]
  {
    for (int a = 0; a < 3; ++a) {
      const Axis ax = static_cast<Axis>(a);
      const double AV = grid_.face_area(ax) / V;
      const int n = grid_.cells()[a];
      for (int k = 0; k < grid_.nz(); ++k)
        for (int j = 0; j < grid_.ny(); ++j)
          for (int i = 0; i < grid_.nx(); ++i) {
            int hi[3] = {i, j, k};
            hi[a] += 1;
            const double fhi = hi[a] == n && bcs_[2 * a].kind == ThermalBc::periodic
                                   ? G[ax](hi[0] - (a == 0 ? n : 0), hi[1] - (a == 1 ? n : 0), hi[2] - (a == 2 ? n : 0))
                                   : G[ax](hi[0], hi[1], hi[2]);
            div[grid_.cell_index(i, j, k)] += AV * (fhi - G[ax](i, j, k));
          }
    }
    for (std::size_t p = 0; p < N; ++p)
      rep.continuity_residual = std::max(rep.continuity_residual, std::fabs((eps1[p] - eps0[p]) / dt + div[p]));
  }

  // explicit convection: Euler, or SSP-RK2 (Shu & Osher 1988: the mean of T^n and two Euler
  // stages, so bounded under the same limit); the convective increment is the stage average
  std::vector<double> conv = convection(T, G, false);
  auto conv_in0 = boundary_inflow(T, in, true, false);
  if (opt_.time_scheme == TimeScheme::ssp_rk2) {
    Field T1 = T;
    for (std::size_t p = 0; p < N; ++p) T1[p] = T[p] - dt * conv[p] / eps1[p];
    const std::vector<double> conv1 = convection(T1, G, false);
    const auto in1 = boundary_inflow(T1, in, true, false);
    // (1/V) sum_f G A (T_f - T_P) = div(G T) - T_P div G. Both stages take the continuity part at
    // T^n (the second adds (T1_P - T^n_P) div G back), so that the step conserves heat exactly when
    // the porosity changes (moving particles): sum_P [eps^{n+1} T^{n+1} - eps^n T^n] V = what
    // crosses the boundaries, with eps^{n+1} - eps^n = -dt div G. Where the porosity is steady
    // (div G = 0) the correction vanishes and the scheme is unchanged.
    for (std::size_t p = 0; p < N; ++p) conv[p] = 0.5 * (conv[p] + conv1[p] + (T1[p] - T[p]) * div[p]);
    for (int s = 0; s < 6; ++s) conv_in0[s] = 0.5 * (conv_in0[s] + in1[s]);
  }
  const std::vector<double> K = cell_conductance(eps1, in.k_eff_over_k_g);

  std::vector<Trip> trip;
  trip.reserve(7 * N);
  Eigen::VectorXd b(N), x(N);
  std::vector<double> diag(N, 0.0);
  for (std::size_t p = 0; p < N; ++p) {
    diag[p] = rc * eps1[p] / dt + (in.exchange ? (*in.exchange)[p] : 0.0);
    b[p] = rc * eps1[p] / dt * T[p] - rc * conv[p] + (in.exchange ? (*in.exchange)[p] * (*in.particle_temperature)[p] : 0.0) +
           (in.source ? (*in.source)[p] : 0.0);
    x[p] = T[p];
  }
  add_implicit_diffusion(K, trip, diag, b);
  for (std::size_t p = 0; p < N; ++p) trip.emplace_back(static_cast<int>(p), static_cast<int>(p), diag[p]);
  SpMat A(static_cast<int>(N), static_cast<int>(N));
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(opt_.linear_tolerance);
  cg.setMaxIterations(opt_.max_linear_iterations);
  cg.compute(A);
  x = cg.solveWithGuess(b, x);
  rep.linear_iterations = static_cast<int>(cg.iterations());
  rep.linear_residual = cg.error();
  if (cg.info() != Eigen::Success && !(rep.linear_residual <= 10.0 * opt_.linear_tolerance))
    throw Error("gas energy: conjugate gradients did not converge (" + std::to_string(rep.linear_iterations) +
                " iterations, relative residual " + std::to_string(rep.linear_residual) + ")");

  // heat that entered during the step [J]: explicit convection at T^n, implicit terms at T^{n+1}
  Field T1 = T;
  for (std::size_t p = 0; p < N; ++p) T1[p] = x[p];
  {
    const auto diff1 = boundary_inflow(T1, in, false, true);
    double e = 0.0;
    for (int s = 0; s < 6; ++s) e += conv_in0[s] + diff1[s];
    for (std::size_t p = 0; p < N; ++p) {
      if (in.exchange) e += V * (*in.exchange)[p] * ((*in.particle_temperature)[p] - x[p]);
      if (in.source) e += V * (*in.source)[p];
    }
    rep.energy_in = e * dt;
  }
  T = std::move(T1);
  return rep;
}

SteadyReport GasEnergySolver::solve_steady(Field& T, const EnergyInput& in) const {
  validate(T, in, false);
  const auto& G = *in.flux;
  const Field& eps = *in.eps_new;
  const std::size_t N = T.size();
  const double rc = props_.density * props_.heat_capacity;
  const double V = grid_.cell_volume();
  const std::vector<double> K = cell_conductance(eps, in.k_eff_over_k_g);

  std::vector<Trip> trip;
  trip.reserve(9 * N);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(N);
  std::vector<double> diag(N, 0.0);
  for (std::size_t p = 0; p < N; ++p) {
    diag[p] = in.exchange ? (*in.exchange)[p] : 0.0;
    b[p] = (in.exchange ? (*in.exchange)[p] * (*in.particle_temperature)[p] : 0.0) + (in.source ? (*in.source)[p] : 0.0);
  }
  // diffusion
  add_implicit_diffusion(K, trip, diag, b);
  // upwind convection, implicit: inflow faces couple P to its upwind neighbour
  for (int a = 0; a < 3; ++a) {
    const Axis ax = static_cast<Axis>(a);
    const Field& F = G[ax];
    const double AV = grid_.face_area(ax) / V;
    const auto e = F.extent();
    const int n = grid_.cells()[a];
    const bool periodic = bcs_[2 * a].kind == ThermalBc::periodic;
    for (int k = 0; k < e[2]; ++k)
      for (int j = 0; j < e[1]; ++j)
        for (int i = 0; i < e[0]; ++i) {
          const double f = F(i, j, k);
          if (f == 0.0) continue;
          int c[3] = {i, j, k};
          const int m = c[a];
          if (m == n && periodic) continue;
          if ((m == 0 || m == n) && !periodic) {
            const int side = side_of(a, m == n ? +1 : -1);
            if (bcs_[side].kind != ThermalBc::fixed_temperature) continue;
            if (m == n) c[a] = n - 1;
            const long P = static_cast<long>(grid_.cell_index(c[0], c[1], c[2]));
            const double out = m == n ? f : -f;
            if (out < 0.0) {
              diag[P] += rc * AV * -out;
              b[P] += rc * AV * -out * boundary_T(side, c[0], c[1], c[2]);
            }
            continue;
          }
          int cl[3] = {c[0], c[1], c[2]};
          cl[a] = (m - 1 + n) % n;
          const long L = static_cast<long>(grid_.cell_index(cl[0], cl[1], cl[2]));
          const long R = static_cast<long>(grid_.cell_index(c[0], c[1], c[2]));
          if (L == R) continue;
          const long down = f > 0.0 ? R : L, up = f > 0.0 ? L : R;
          diag[down] += rc * AV * std::fabs(f);
          trip.emplace_back(static_cast<int>(down), static_cast<int>(up), -rc * AV * std::fabs(f));
        }
  }
  for (std::size_t p = 0; p < N; ++p) trip.emplace_back(static_cast<int>(p), static_cast<int>(p), diag[p]);
  SpMat A(static_cast<int>(N), static_cast<int>(N));
  A.setFromTriplets(trip.begin(), trip.end());
  A.makeCompressed();
  Eigen::SparseLU<SpMat> lu;
  lu.analyzePattern(A);
  lu.factorize(A);
  if (lu.info() != Eigen::Success) throw Error("gas energy: steady system could not be factorised (singular?)");

  SteadyReport rep;
  Eigen::VectorXd x(N);
  for (std::size_t p = 0; p < N; ++p) x[p] = T[p];
  const bool upwind = opt_.scheme == ConvectionScheme::upwind;
  auto correction = [&](const Field& Tk) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(N);
    if (upwind) return d;
    const auto hi = convection(Tk, G, false), lo = convection(Tk, G, true);
    for (std::size_t p = 0; p < N; ++p) d[p] = rc * (hi[p] - lo[p]);
    return d;
  };
  Field Tk = T;
  for (int it = 1; it <= opt_.max_steady_iterations; ++it) {
    const Eigen::VectorXd xn = lu.solve(b - correction(Tk));
    rep.iterations = it;
    rep.change = (xn - x).cwiseAbs().maxCoeff();
    x = xn;
    for (std::size_t p = 0; p < N; ++p) Tk[p] = x[p];
    if (upwind || rep.change <= opt_.steady_tolerance) {
      rep.converged = true;
      break;
    }
  }
  rep.residual = (A * x - b + correction(Tk)).cwiseAbs().maxCoeff();
  T = std::move(Tk);
  return rep;
}

double GasEnergySolver::heat_content(const Field& T, const Field& eps) const {
  double s = 0.0;
  for (std::size_t p = 0; p < T.size(); ++p) s += eps[p] * T[p];
  return s * props_.density * props_.heat_capacity * grid_.cell_volume();
}

std::array<double, 6> GasEnergySolver::boundary_heat_inflow(const Field& T, const EnergyInput& in) const {
  return boundary_inflow(T, in, true, true);
}

std::array<double, 6> GasEnergySolver::boundary_inflow(const Field& T, const EnergyInput& in, bool convective,
                                                       bool diffusive) const {
  std::array<double, 6> q{};
  const double rc = props_.density * props_.heat_capacity;
  const std::vector<double> K = cell_conductance(*in.eps_new, in.k_eff_over_k_g);
  const ConvectionScheme scheme = opt_.scheme;
  for (Side s : grid::kSides) {
    const int side = static_cast<int>(s), a = side / 2;
    const SideBc& bc = bcs_[side];
    if (bc.kind == ThermalBc::periodic) continue;
    const Axis ax = static_cast<Axis>(a);
    const int n = grid_.cells()[a];
    const bool hi = grid::side_is_max(s);
    const double A = grid_.face_area(ax), h = grid_.h(ax);
    const auto ce = grid_.cells();
    int lo_[3] = {0, 0, 0}, up_[3] = {ce[0], ce[1], ce[2]};
    lo_[a] = hi ? n - 1 : 0;
    up_[a] = lo_[a] + 1;
    for (int k = lo_[2]; k < up_[2]; ++k)
      for (int j = lo_[1]; j < up_[1]; ++j)
        for (int i = lo_[0]; i < up_[0]; ++i) {
          const std::size_t P = grid_.cell_index(i, j, k);
          int f[3] = {i, j, k};
          if (hi) f[a] = n;
          const double out = (hi ? 1.0 : -1.0) * (*in.flux)[ax](f[0], f[1], f[2]);
          double Tf = T[P];
          if (bc.kind == ThermalBc::zero_gradient && out > 0.0 && scheme != ConvectionScheme::upwind) {
            const Neighbour nb = neighbour(i, j, k, a, hi ? -1 : +1);
            const double TU = nb.cell >= 0 ? T[nb.cell]
                              : bcs_[nb.side].kind == ThermalBc::fixed_temperature ? 2.0 * boundary_T(nb.side, i, j, k) - T[P]
                                                                                 : T[P];
            Tf = T[P] + 0.5 * (T[P] - TU);
          }
          if (bc.kind == ThermalBc::fixed_temperature) {
            const double Tb = boundary_T(side, i, j, k);
            if (out < 0.0) Tf = Tb;
            else if (scheme != ConvectionScheme::upwind) {
              const Neighbour nb = neighbour(i, j, k, a, hi ? -1 : +1);
              const double TU = nb.cell >= 0 ? T[nb.cell]
                                : bcs_[nb.side].kind == ThermalBc::fixed_temperature ? 2.0 * boundary_T(nb.side, i, j, k) - T[P]
                                                                                   : T[P];
              const double den = 2.0 * (Tb - T[P]);
              if (den != 0.0) Tf = T[P] + 0.5 * limiter(scheme, (T[P] - TU) / den) * den;
            }
            if (diffusive) q[side] += 2.0 * K[P] * (Tb - T[P]) / h * A;  // into the domain
          }
          if (convective) q[side] -= rc * out * A * Tf;  // into the domain
        }
  }
  return q;
}

FaceVector GasEnergySolver::diffusive_flux(const Field& T, const Field& eps, const Field* f) const {
  FaceVector q(grid_, 0.0);
  const std::vector<double> K = cell_conductance(eps, f);
  for (int a = 0; a < 3; ++a) {
    const Axis ax = static_cast<Axis>(a);
    Field& Q = q[ax];
    const auto e = Q.extent();
    const int n = grid_.cells()[a];
    const double h = grid_.h(ax);
    for (int k = 0; k < e[2]; ++k)
      for (int j = 0; j < e[1]; ++j)
        for (int i = 0; i < e[0]; ++i) {
          int c[3] = {i, j, k};
          const int m = c[a];
          if (m == 0 || m == n) {
            const int side = side_of(a, m == n ? +1 : -1);
            const SideBc& bc = bcs_[side];
            if (bc.kind == ThermalBc::periodic) {
              int cl[3] = {c[0], c[1], c[2]}, cr[3] = {c[0], c[1], c[2]};
              cl[a] = n - 1;
              cr[a] = 0;
              const std::size_t L = grid_.cell_index(cl[0], cl[1], cl[2]), R = grid_.cell_index(cr[0], cr[1], cr[2]);
              const double s = K[L] + K[R];
              Q(i, j, k) = s > 0.0 ? -2.0 * K[L] * K[R] / s * (T[R] - T[L]) / h : 0.0;
            } else if (bc.kind == ThermalBc::fixed_temperature) {
              if (m == n) c[a] = n - 1;
              const std::size_t P = grid_.cell_index(c[0], c[1], c[2]);
              const double Tb = boundary_T(side, c[0], c[1], c[2]);
              Q(i, j, k) = -K[P] * (m == n ? (Tb - T[P]) : (T[P] - Tb)) / (0.5 * h);
            }
            continue;
          }
          int cl[3] = {c[0], c[1], c[2]};
          cl[a] = m - 1;
          const std::size_t L = grid_.cell_index(cl[0], cl[1], cl[2]), R = grid_.cell_index(c[0], c[1], c[2]);
          const double s = K[L] + K[R];
          Q(i, j, k) = s > 0.0 ? -2.0 * K[L] * K[R] / s * (T[R] - T[L]) / h : 0.0;
        }
  }
  return q;
}

}  // namespace hotbed::thermal
