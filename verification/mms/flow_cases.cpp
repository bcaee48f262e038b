// Verification cases of the gas flow solver, run by `hotbed verify NAME`:
//   mms_flow_steady          manufactured solution, central convection, mu = 0.1 Pa s, observed order ~2
//   mms_flow_steady_upwind   same, first-order upwind convection at mu = 0.01 Pa s (a ten times
//                            higher cell Peclet number), ~1
//   mms_flow_steady_lowvisc  central convection on the problem of mms_flow_steady_upwind (mu = 0.01
//                            Pa s): the two schemes on one problem, ~2
//   mms_flow_transient       time-dependent eps, u, p (dt ~ h^2, so the first-order time error is
//                            O(h^2) too), observed order ~2
//   mms_flow_dt              the time step alone: the transient solution fifteen times faster on
//                            one 32 x 32 grid, dt halved from 2e-3 s, observed order in time ~1
//   poiseuille_plane         plane Poiseuille flow: profile and pressure drop, order 2
//   porous_uniform_flow      uniform flow through a uniform porous medium with prescribed drag:
//                            the pressure gradient is exact on every grid
#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <sstream>
#include <vector>

#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "verification/common/case.h"
#include "verification/common/convergence.h"
#include "verification/mms/analytic_flow.h"
#include "verification/mms/flow_mms.h"

namespace hotbed::verification {
namespace {

int level_count(const VerifyOptions& o, int quick, int normal) {
  if (o.levels > 0) return std::max(3, o.levels);
  return o.quick ? quick : normal;
}

Json finish(const ConvergenceStudy& study, const std::string& name, const VerifyOptions& o, bool pass,
            double wall, Json extra = Json::object()) {
  Json j = study.to_json();
  j["name"] = name;
  j["pass"] = pass;
  j["wall_s"] = wall;
  for (const auto& kv : extra.members()) j[kv.first] = kv.second;
  if (o.write_files) {
    Json files = Json::array();
    for (const auto& f : study.write(o.output_dir)) files.push_back(f);
    j["files"] = files;
  }
  if (o.log) *o.log << study.table() << "\n";
  return j;
}

class FlowMmsCase : public VerificationCase {
 public:
  FlowMmsCase(std::string name, bool transient, gas::Convection conv, double mu, double expected)
      : name_(std::move(name)), transient_(transient), conv_(conv), mu_(mu), expected_(expected) {}
  std::string name() const override { return name_; }
  std::string category() const override { return "gas"; }
  std::string description() const override {
    return std::string("gas momentum + mass manufactured solution (") + (transient_ ? "transient" : "steady") +
           ", eps 0.35..0.95, " + gas::convection_name(conv_) + " convection, mu = " + viscosity_text() +
           " Pa s) vs exact u, p; expected order " + std::to_string(static_cast<int>(expected_));
  }
  Json run(const VerifyOptions& o) const override {
    WallTimer total;
    ConvergenceStudy study(name_, "h [m]", "u_l2", expected_, expected_ >= 2.0 ? 0.3 : 0.2);
    const int levels = level_count(o, 3, 4);
    FlowMmsSpec spec;
    spec.transient = transient_;
    spec.convection = conv_;
    spec.params.mu = mu_;
    double dt0 = 0.0;
    for (int l = 0; l < levels; ++l) {
      spec.n = 8 << l;
      if (transient_) {  // dt proportional to h^2 from the stable step of the coarsest grid
        if (l == 0) dt0 = flow_mms_stable_dt(spec);
        spec.dt = dt0 / static_cast<double>(1 << (2 * l));
      }
      const FlowMmsResult r = run_flow_mms(spec);
      LevelResult L;
      L.h = 1.0 / spec.n;
      L.unknowns = static_cast<long>(spec.n) * spec.n;
      L.errors = {{"u_l2", r.u_l2}, {"u_linf", r.u_linf}, {"p_l2", r.p_l2}, {"p_linf", r.p_linf}};
      L.wall_s = r.wall_s;
      study.add(L);
      if (o.log)
        *o.log << name_ << ": n = " << spec.n << ", " << r.steps << " steps of dt = " << r.dt
               << " s, max div residual " << r.max_divergence << " 1/s, " << r.wall_s << " s\n";
    }
    const double p_order = study.orders("p_l2").back();
    const double u_order = study.observed();
    // "About 1" for upwind: also bounded above, so a scheme that is secretly second order fails.
    const bool order_ok = expected_ >= 2.0 ? p_order >= expected_ - 0.3 : u_order <= expected_ + 0.4;
    Json extra = Json::object();
    extra["p_l2_observed_order"] = p_order;
    extra["u_linf_observed_order"] = study.orders("u_linf").back();
    extra["p_linf_observed_order"] = study.orders("p_linf").back();
    extra["convection"] = gas::convection_name(conv_);
    extra["viscosity_Pa_s"] = mu_;
    return finish(study, name_, o, study.pass() && order_ok, total.seconds(), extra);
  }

 private:
  std::string viscosity_text() const {
    std::ostringstream t;
    t << mu_;
    return t.str();
  }
  std::string name_;
  bool transient_;
  gas::Convection conv_;
  double mu_, expected_;
};

class MmsSteady : public FlowMmsCase {
 public:
  MmsSteady() : FlowMmsCase("mms_flow_steady", false, gas::Convection::central, 0.1, 2.0) {}
};
class MmsSteadyUpwind : public FlowMmsCase {
 public:
  MmsSteadyUpwind() : FlowMmsCase("mms_flow_steady_upwind", false, gas::Convection::upwind, 0.01, 1.0) {}
};
class MmsSteadyLowVisc : public FlowMmsCase {
 public:
  MmsSteadyLowVisc() : FlowMmsCase("mms_flow_steady_lowvisc", false, gas::Convection::central, 0.01, 2.0) {}
};
class MmsTransient : public FlowMmsCase {
 public:
  MmsTransient() : FlowMmsCase("mms_flow_transient", true, gas::Convection::central, 0.1, 2.0) {}
};

// The gas-flow time step alone, at a fixed grid. The step is forward Euler for convection, stress
// and the source (taken at t^n), backward Euler for the drag, with a first-order incremental
// pressure correction (docs/gas.md, section 3): formal order 1 in time. At the transient's own rate
// and mu = 0.1 Pa s no grid can show it: the explicit viscous limit (dt ~ h^2) keeps the time error
// a few per cent of the space error at every stable step (h = 1/16: u_l2 1.656e-3 at dt = 1.3e-3 s,
// 1.735e-3 at dt / 16). So the case runs the same manufactured fields fifteen times faster
// (time_rate 15: T = cos 30t, W = 1 + 0.4 sin 75t, Q = 1 + 0.3 cos 60t) at mu = 0.02 Pa s, where the
// step limit (central convection: 2 nu / |u|^2, about 2e-3 s here) no longer shrinks as h^2, on
// 32 x 32 cells to t = 0.2 s, dt = 2e-3 s / 2^l. Asserted: the observed order of u_l2 over the two
// finest steps within 1 +- 0.15; u_l2 at dt = 2.5e-4 s (level 3) below 5e-3 m/s; and the space error left
// at dt -> 0, estimated from the two finest levels as the RMS of 2 e(dt_L) - e(dt_{L-1}) (e = u -
// u_exact per face; the first-order time error cancels), below a quarter of the finest error: the
// errors measured are time errors.
class MmsTimeStep : public VerificationCase {
 public:
  static constexpr int kCells = 32;
  static constexpr double kViscosity = 0.02;  // Pa s
  static constexpr double kTimeRate = 15.0;   // -
  static constexpr double kDt0 = 2e-3;        // s
  static constexpr int kStatedLevel = 3;      // dt = kDt0 / 8 = 2.5e-4 s
  static constexpr double kStatedBound = 5e-3;  // m/s, u_l2 at kStatedLevel
  static constexpr double kSpaceShare = 0.25;   // space error estimate / finest u_l2, at most

  std::string name() const override { return "mms_flow_dt"; }
  std::string category() const override { return "gas"; }
  std::string description() const override {
    return "gas transient manufactured solution at time rate 15, mu = 0.02 Pa s, central convection, one 32 x 32 "
           "grid, dt = 2e-3 s / 2^l vs exact u; expected order in time 1 (forward Euler, implicit drag)";
  }
  Json run(const VerifyOptions& o) const override {
    WallTimer total;
    const int levels = std::max(kStatedLevel + 1, level_count(o, 4, 5));
    ConvergenceStudy study(name(), "dt [s]", "u_l2", 1.0, 0.15);
    FlowMmsSpec spec;
    spec.transient = true;
    spec.n = kCells;
    spec.params.mu = kViscosity;
    spec.params.time_rate = kTimeRate;
    std::vector<double> e_prev, e_last;
    for (int l = 0; l < levels; ++l) {
      spec.dt = kDt0 / static_cast<double>(1 << l);
      FlowMmsResult r = run_flow_mms(spec);
      LevelResult L;
      L.h = r.dt;
      L.unknowns = r.steps;
      L.errors = {{"u_l2", r.u_l2}, {"u_linf", r.u_linf}, {"p_l2", r.p_l2}, {"p_linf", r.p_linf}};
      L.wall_s = r.wall_s;
      study.add(L);
      if (o.log)
        *o.log << name() << ": n = " << spec.n << ", " << r.steps << " steps of dt = " << r.dt << " s, u_l2 "
               << r.u_l2 << " m/s, " << r.wall_s << " s\n";
      e_prev = std::move(e_last);
      e_last = std::move(r.u_error);
    }
    // Richardson in time: 2 e(dt/2) - e(dt) removes the O(dt) error and leaves the space error.
    double s2 = 0.0;
    for (size_t i = 0; i < e_last.size(); ++i) s2 += std::pow(2.0 * e_last[i] - e_prev[i], 2);
    const double space = std::sqrt(s2 / static_cast<double>(e_last.size()));
    const double finest = study.levels().back().error("u_l2");
    const double stated = study.levels()[kStatedLevel].error("u_l2");
    const double order = study.observed();
    const bool pass = study.pass() && order <= 1.0 + 0.15 && stated < kStatedBound && space <= kSpaceShare * finest;
    if (o.log)
      *o.log << name() << ": space error estimate (dt -> 0) " << space << " m/s = " << space / finest
             << " of the finest error; u_l2 at dt = " << study.levels()[kStatedLevel].h << " s: " << stated
             << " m/s (bound " << kStatedBound << ")\n";
    Json extra = Json::object();
    extra["formal_time_order"] = 1.0;
    extra["cells_per_direction"] = kCells;
    extra["viscosity_Pa_s"] = kViscosity;
    extra["time_rate"] = kTimeRate;
    extra["t_end_s"] = spec.t_end;
    extra["stated_level_dt_s"] = study.levels()[kStatedLevel].h;
    extra["stated_level_u_l2"] = stated;
    extra["stated_level_bound"] = kStatedBound;
    extra["space_error_estimate_u_l2"] = space;
    extra["space_error_share"] = space / finest;
    extra["space_error_share_bound"] = kSpaceShare;
    extra["p_l2_observed_order"] = study.orders("p_l2").back();
    extra["u_linf_observed_order"] = study.orders("u_linf").back();
    return finish(study, name(), o, pass, total.seconds(), extra);
  }
};

class PoiseuilleCase : public VerificationCase {
 public:
  std::string name() const override { return "poiseuille_plane"; }
  std::string category() const override { return "gas"; }
  std::string description() const override {
    return "plane Poiseuille flow: periodic profile vs G z (H - z) / (2 mu), and the pressure drop of a "
           "channel with inlet and outlet vs 12 mu U / H^2; expected order 2";
  }
  Json run(const VerifyOptions& o) const override {
    WallTimer total;
    const int levels = level_count(o, 3, 4);
    ConvergenceStudy periodic("poiseuille_periodic", "h [m]", "u_l2", 2.0, 0.2);
    ConvergenceStudy channel("poiseuille_channel", "h [m]", "dpdx_rel", 2.0, 0.35);
    Json prof = Json::array();
    for (int l = 0; l < levels; ++l) {
      PoiseuilleSpec s;
      s.n = 8 << l;
      s.periodic = true;
      const PoiseuilleResult a = run_poiseuille(s);
      periodic.add({s.H / s.n, s.n, {{"u_l2", a.u_l2}, {"u_linf", a.u_linf}, {"flow_rate_rel", a.flow_rate_rel}}, a.wall_s});
      if (l + 1 < levels || levels <= 3) {  // the channel costs n^2 cells: one level less when > 3
        s.periodic = false;
        const PoiseuilleResult b = run_poiseuille(s);
        channel.add({s.H / s.n, static_cast<long>(s.n) * s.n / 2,
                     {{"dpdx_rel", b.dpdx_rel}, {"u_l2", b.u_l2}, {"p_linf", b.p_linf}}, b.wall_s});
        if (o.log)
          *o.log << "poiseuille channel n = " << s.n << ": dp/dx = " << b.dpdx << " Pa/m (exact " << b.dpdx_exact
                 << "), " << b.steps << " steps, " << b.wall_s << " s\n";
      }
      if (o.log)
        *o.log << "poiseuille periodic n = " << s.n << ": flow rate error " << a.flow_rate_rel << ", " << a.steps
               << " steps, " << a.wall_s << " s\n";
    }
    Json j = finish(periodic, "poiseuille_plane", o, false, 0.0);
    Json ch = channel.to_json();
    if (o.write_files) channel.write(o.output_dir);
    if (o.log) *o.log << channel.table() << "\n";
    const double fine_dp = channel.levels().back().error("dpdx_rel");
    const bool pass = periodic.pass() && channel.pass() && fine_dp < 0.01;
    j["channel"] = ch;
    j["channel_dpdx_rel_finest"] = fine_dp;
    j["pass"] = pass;
    j["wall_s"] = total.seconds();
    return j;
  }
};

class PorousCase : public VerificationCase {
 public:
  std::string name() const override { return "porous_uniform_flow"; }
  std::string category() const override { return "gas"; }
  std::string description() const override {
    return "uniform flow through a uniform porous medium (eps 0.36, beta 1e5 kg/m^3/s, dt 1e-3 s): "
           "dp/dz vs -beta U / eps^2 - rho g, exact to 1e-8 on every grid";
  }
  Json run(const VerifyOptions& o) const override {
    WallTimer total;
    const int levels = level_count(o, 3, 4);
    Json lv = Json::array();
    bool pass = true;
    double worst = 0.0;
    // Exact on every grid: the study only records error and cost (no order is asserted).
    ConvergenceStudy study("porous_uniform_flow", "h [m]", "dpdz_rel", 0.0, 1000.0);
    for (int l = 0; l < levels; ++l) {
      PorousSpec s;
      s.n = 8 << l;
      const PorousResult r = run_porous_uniform(s);
      Json e = Json::object();
      e["cells"] = 4L * s.n;
      e["dpdz_Pa_per_m"] = r.dpdz;
      e["dpdz_exact_Pa_per_m"] = r.dpdz_exact;
      e["dpdz_rel_error"] = r.dpdz_rel;
      e["p_linf_rel_error"] = r.p_linf_rel;
      e["u_linf_rel_error"] = r.u_linf_rel;
      e["max_divergence_per_s"] = r.max_divergence;
      e["wall_s"] = r.wall_s;
      lv.push_back(e);
      study.add({s.Lz / s.n, 4L * s.n,
                 {{"dpdz_rel", std::max(r.dpdz_rel, 1e-300)}, {"p_linf_rel", std::max(r.p_linf_rel, 1e-300)},
                  {"u_linf_rel", std::max(r.u_linf_rel, 1e-300)}},
                 r.wall_s});
      worst = std::max({worst, r.dpdz_rel, r.p_linf_rel, r.u_linf_rel});
      pass = pass && r.dpdz_rel < 1e-8 && r.p_linf_rel < 1e-8 && r.u_linf_rel < 1e-8;
      if (o.log)
        *o.log << "porous n = " << s.n << ": dp/dz = " << r.dpdz << " Pa/m (exact " << r.dpdz_exact
               << "), relative error " << r.dpdz_rel << ", " << r.wall_s << " s\n";
    }
    Json j = Json::object();
    j["name"] = name();
    j["levels"] = lv;
    j["max_rel_error"] = worst;
    j["tolerance"] = 1e-8;
    j["pass"] = pass;
    j["wall_s"] = total.seconds();
    if (o.write_files) {
      Json files = Json::array();
      for (const auto& f : study.write(o.output_dir)) files.push_back(f);
      j["files"] = files;
    }
    if (o.log) *o.log << study.table() << "\n";
    return j;
  }
};

}  // namespace

HOTBED_REGISTER(VerificationCase, MmsSteady, "mms_flow_steady")
HOTBED_REGISTER(VerificationCase, MmsSteadyUpwind, "mms_flow_steady_upwind")
HOTBED_REGISTER(VerificationCase, MmsSteadyLowVisc, "mms_flow_steady_lowvisc")
HOTBED_REGISTER(VerificationCase, MmsTransient, "mms_flow_transient")
HOTBED_REGISTER(VerificationCase, MmsTimeStep, "mms_flow_dt")
HOTBED_REGISTER(VerificationCase, PoiseuilleCase, "poiseuille_plane")
HOTBED_REGISTER(VerificationCase, PorousCase, "porous_uniform_flow")

}  // namespace hotbed::verification
