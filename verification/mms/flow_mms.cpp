#include "verification/mms/flow_mms.h"

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/timer.h"

namespace hotbed::verification {

using gas::Axis;
using gas::BcType;
using gas::BoundaryCondition;
using gas::Field;
using gas::FaceVector;
using gas::Grid;
using gas::Location;

namespace {

mms_flow::FlowValues exact(const FlowMmsSpec& s, double x, double z, double t) {
  return s.transient ? mms_flow::transient(x, z, t, s.params) : mms_flow::steady(x, z, t, s.params);
}

/// The grid axes carrying the MMS x (A) and z (B) directions, and the normal one (N).
struct Axes {
  int A, B, N;
  explicit Axes(int normal) : N(normal) {
    A = normal == 0 ? 1 : 0;
    B = normal == 2 ? 1 : 2;
  }
  std::array<int, 3> idx(int a, int b) const {
    std::array<int, 3> q{0, 0, 0};
    q[A] = a;
    q[B] = b;
    return q;
  }
};

double at(const Field& f, const std::array<int, 3>& q) { return f(q[0], q[1], q[2]); }
double& at(Field& f, const std::array<int, 3>& q) { return f(q[0], q[1], q[2]); }

gas::GasSolver make_solver(const FlowMmsSpec& s) {
  const Axes ax(s.normal_axis);
  std::array<int, 3> cells{s.n, s.n, s.n};
  std::array<double, 3> size{1.0, 1.0, 1.0};
  cells[ax.N] = 1;
  size[ax.N] = 1.0 / s.n;
  const Grid g(cells, size);
  gas::GasProperties props;
  props.density = s.params.rho;
  props.viscosity = s.params.mu;
  props.gravity = {0.0, 0.0, 0.0};
  std::array<BoundaryCondition, 6> bc;
  const auto exact_velocity = [s, ax](const std::array<double, 3>& x, double t) {
    const auto v = exact(s, x[ax.A], x[ax.B], t);
    std::array<double, 3> u{0.0, 0.0, 0.0};
    u[ax.A] = v.ux;
    u[ax.B] = v.uz;
    return u;
  };
  for (int k = 0; k < 6; ++k) {
    if (k / 2 == ax.N) {
      bc[k].type = BcType::free_slip;
    } else {
      bc[k].type = BcType::velocity_inlet;
      bc[k].velocity = exact_velocity;
    }
  }
  gas::GasSolverOptions opt;
  opt.convection = s.convection;
  opt.pressure_tolerance = 1e-12;
  gas::GasSolver gas(g, props, bc, opt);
  // Initial state: the exact fields at t = 0.
  const double h = 1.0 / s.n;
  Field eps(g, Location::cell);
  for (int k = 0; k < s.n; ++k)
    for (int i = 0; i < s.n; ++i) {
      const auto v = exact(s, (i + 0.5) * h, (k + 0.5) * h, 0.0);
      at(eps, ax.idx(i, k)) = v.eps;
      at(gas.modified_pressure(), ax.idx(i, k)) = v.p;
    }
  gas.set_porosity(eps, true);
  FaceVector& u = gas.velocity();
  Field& ua = u[static_cast<Axis>(ax.A)];
  Field& ub = u[static_cast<Axis>(ax.B)];
  for (int k = 0; k < s.n; ++k)
    for (int i = 0; i <= s.n; ++i) at(ua, ax.idx(i, k)) = exact(s, i * h, (k + 0.5) * h, 0.0).ux;
  for (int k = 0; k <= s.n; ++k)
    for (int i = 0; i < s.n; ++i) at(ub, ax.idx(i, k)) = exact(s, (i + 0.5) * h, k * h, 0.0).uz;
  FaceVector beta(g, s.params.beta), vp(g);
  vp[static_cast<Axis>(ax.A)].fill(s.params.vpx);
  vp[static_cast<Axis>(ax.B)].fill(s.params.vpz);
  gas.set_drag(beta, vp);
  return gas;
}

void set_source(gas::GasSolver& gas, const FlowMmsSpec& s, double t) {
  const Axes ax(s.normal_axis);
  const double h = 1.0 / s.n;
  Field& Sa = gas.momentum_source()[static_cast<Axis>(ax.A)];
  Field& Sb = gas.momentum_source()[static_cast<Axis>(ax.B)];
  for (int k = 0; k < s.n; ++k)
    for (int i = 0; i <= s.n; ++i) at(Sa, ax.idx(i, k)) = exact(s, i * h, (k + 0.5) * h, t).sx;
  for (int k = 0; k <= s.n; ++k)
    for (int i = 0; i < s.n; ++i) at(Sb, ax.idx(i, k)) = exact(s, (i + 0.5) * h, k * h, t).sz;
}

}  // namespace

double flow_mms_stable_dt(const FlowMmsSpec& spec) { return 0.5 * make_solver(spec).stable_dt(); }

FlowMmsResult run_flow_mms(const FlowMmsSpec& s) {
  WallTimer timer;
  FlowMmsResult r;
  const Axes ax(s.normal_axis);
  gas::GasSolver gas = make_solver(s);
  const double h = 1.0 / s.n;
  double t = 0.0;
  if (s.transient) {
    const double dt0 = s.dt > 0.0 ? s.dt : 0.5 * gas.stable_dt();
    const long nsteps = static_cast<long>(std::ceil(s.t_end / dt0 - 1e-9));
    const double dt = s.t_end / nsteps;
    r.dt = dt;
    Field eps(gas.grid(), Location::cell);
    for (long n = 0; n < nsteps; ++n) {
      set_source(gas, s, t);
      const double t1 = (n + 1 == nsteps) ? s.t_end : t + dt;
      for (int k = 0; k < s.n; ++k)
        for (int i = 0; i < s.n; ++i) at(eps, ax.idx(i, k)) = exact(s, (i + 0.5) * h, (k + 0.5) * h, t1).eps;
      gas.set_porosity(eps);
      gas.step(t1 - t);
      t = t1;
      ++r.steps;
    }
  } else {
    set_source(gas, s, 0.0);
    const double dt = 0.9 * gas.stable_dt();
    r.dt = dt;
    for (;;) {
      const auto info = gas.step(dt);
      ++r.steps;
      r.final_velocity_change = info.max_velocity_change;
      if (info.max_velocity_change < s.steady_tolerance) break;
      HOTBED_VERIFY(r.steps < s.max_steps, "mms: no steady state after " << r.steps << " steps (max |du/dt| = "
                                                                           << info.max_velocity_change << ")");
      HOTBED_VERIFY(std::isfinite(info.max_velocity_change), "mms: the solution blew up");
    }
  }
  // Errors against the exact fields at the final time (positions in MMS coordinates (x, z)).
  const Field& ua = gas.velocity()[static_cast<Axis>(ax.A)];
  const Field& ub = gas.velocity()[static_cast<Axis>(ax.B)];
  double su = 0.0, area = 0.0;
  r.u_error.reserve(2 * static_cast<size_t>(s.n) * (s.n + 1));
  for (int k = 0; k < s.n; ++k)
    for (int i = 0; i <= s.n; ++i) {
      const double e = at(ua, ax.idx(i, k)) - exact(s, i * h, (k + 0.5) * h, t).ux;
      r.u_error.push_back(e);
      su += e * e * h * h;
      area += h * h;
      if (std::abs(e) > r.u_linf) r.where_u_linf = {i * h, 0.0, (k + 0.5) * h};
      r.u_linf = std::max(r.u_linf, std::abs(e));
    }
  for (int k = 0; k <= s.n; ++k)
    for (int i = 0; i < s.n; ++i) {
      const double e = at(ub, ax.idx(i, k)) - exact(s, (i + 0.5) * h, k * h, t).uz;
      r.u_error.push_back(e);
      su += e * e * h * h;
      area += h * h;
      if (std::abs(e) > r.u_linf) r.where_u_linf = {(i + 0.5) * h, 0.0, k * h};
      r.u_linf = std::max(r.u_linf, std::abs(e));
    }
  r.u_l2 = std::sqrt(su / area);
  const Field& P = gas.modified_pressure();
  double pm = 0.0, em = 0.0;
  const double N = static_cast<double>(s.n) * s.n;
  for (int k = 0; k < s.n; ++k)
    for (int i = 0; i < s.n; ++i) {
      pm += at(P, ax.idx(i, k)) / N;
      em += exact(s, (i + 0.5) * h, (k + 0.5) * h, t).p / N;
    }
  double sp = 0.0;
  for (int k = 0; k < s.n; ++k)
    for (int i = 0; i < s.n; ++i) {
      const double e = (at(P, ax.idx(i, k)) - pm) - (exact(s, (i + 0.5) * h, (k + 0.5) * h, t).p - em);
      sp += e * e / N;
      if (std::abs(e) > r.p_linf) r.where_p_linf = {(i + 0.5) * h, 0.0, (k + 0.5) * h};
      r.p_linf = std::max(r.p_linf, std::abs(e));
    }
  r.p_l2 = std::sqrt(sp);
  r.max_divergence = gas.diagnostics().max_divergence;
  r.wall_s = timer.seconds();
  return r;
}

}  // namespace hotbed::verification
