// Unit tests of lib/gas: stability-limit refusal (solver and scene), boundary consistency,
// exact mass conservation with a moving porosity field, implicit drag in dense cells, scene builder.
#define BOOST_TEST_MODULE gas_solver
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/gas/gas_scene.h"
#include "lib/gas/gas_solver.h"
#include "verification/mms/flow_mms.h"

using namespace hotbed;
using namespace hotbed::gas;

namespace {

std::array<BoundaryCondition, 6> column_bcs(double U) {
  std::array<BoundaryCondition, 6> bc;
  bc[0].type = bc[1].type = BcType::no_slip;
  bc[2].type = bc[3].type = BcType::free_slip;
  bc[4].type = BcType::velocity_inlet;
  bc[4].superficial_velocity = U;
  bc[5].type = BcType::pressure_outlet;
  return bc;
}

const char* kScene = R"(
[domain]
size = [0.02, 0.01, 0.05]
[grid]
cells = [8, 4, 20]
[physics]
effects = ["gas_flow"]
[boundary.z_min]
type = "velocity_inlet"
velocity = 2.0
[time]
dt_gas = 0.01
)";

}  // namespace

BOOST_AUTO_TEST_CASE(refuses_time_step_above_convective_limit) {
  const Grid g({8, 1, 16}, {0.02, 0.0025, 0.04});
  GasSolver gas(g, GasProperties{}, column_bcs(1.0));
  const StabilityLimits L = gas.stability_limits();
  // Inlet interstitial velocity 1 m/s, h = 2.5 mm: convective limit 2.5e-3 s.
  BOOST_TEST(L.convective == 2.5e-3, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(L.combined < L.convective);
  BOOST_TEST(gas.check_time_step(0.9 * L.combined, false));
  bool thrown = false;
  try {
    gas.check_time_step(0.01, false, "time.dt_gas");
  } catch (const StabilityError& e) {
    thrown = true;
    const std::string m = e.what();
    BOOST_TEST_MESSAGE(m);
    BOOST_TEST(m.find("time.dt_gas = 0.01 s") != std::string::npos);
    BOOST_TEST(m.find("convective CFL limit") != std::string::npos);
    BOOST_TEST(m.find("allow_unstable_dt") != std::string::npos);
  }
  BOOST_TEST(thrown);
  BOOST_TEST(!gas.check_time_step(0.01, true));  // allowed: reported, not refused
  BOOST_CHECK_THROW(gas.step(0.01), StabilityError);  // step() checks too
  GasSolverOptions o;
  o.allow_unstable_dt = true;
  GasSolver loose(g, GasProperties{}, column_bcs(1.0), o);
  BOOST_CHECK_NO_THROW(loose.step(0.004));
}

BOOST_AUTO_TEST_CASE(refuses_time_step_above_viscous_limit) {
  const Grid g({16, 1, 16}, {0.01, 0.001, 0.01});
  GasProperties props;
  props.density = 1.0;
  props.viscosity = 1.0;  // nu = 1 m^2/s: viscous limit ~ h^2 / 8 = 4.9e-8 s
  std::array<BoundaryCondition, 6> bc;
  bc[2].type = bc[3].type = BcType::free_slip;
  GasSolver gas(g, props, bc);
  const StabilityLimits L = gas.stability_limits();
  BOOST_TEST(L.viscous < 1e-7);
  BOOST_TEST(L.viscous > 1e-8);
  BOOST_CHECK_THROW(gas.check_time_step(1e-6, false), StabilityError);
  try {
    gas.check_time_step(1e-6, false);
  } catch (const StabilityError& e) {
    BOOST_TEST(std::string(e.what()).find("viscous limit") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(scene_refusal_names_file_key_and_limit) {
  const Scene s = Scene::from_string(kScene, "unstable.toml");
  GasSolver gas = build_gas_solver(s);
  try {
    check_gas_time_step(s, gas);
    BOOST_FAIL("time step not refused");
  } catch (const StabilityError& e) {
    const std::string m = e.what();
    BOOST_TEST_MESSAGE(m);
    BOOST_TEST(m.find("unstable.toml") != std::string::npos);
    BOOST_TEST(m.find("time.dt_gas") != std::string::npos);
    BOOST_TEST(m.find("limit") != std::string::npos);
  }
  const Scene ok = Scene::from_string(kScene, "allowed.toml", {"time.allow_unstable_dt=true"});
  BOOST_TEST(!check_gas_time_step(ok, build_gas_solver(ok)));
  const Scene small = Scene::from_string(kScene, "small.toml", {"time.dt_gas=1e-4"});
  BOOST_TEST(check_gas_time_step(small, build_gas_solver(small)));
}

BOOST_AUTO_TEST_CASE(scene_builder_reads_grid_gas_and_boundaries) {
  const Scene s = Scene::from_string(kScene, "b.toml", {"gas.density=1.2", "boundary.x_max.type=\"free_slip\""});
  const GasSetup st = gas_setup_from_scene(s, false);
  BOOST_TEST(gas_setup_from_scene(s, true).properties.gravity[2] == -9.81);
  BOOST_TEST(st.grid.nx() == 8);
  BOOST_TEST(st.grid.nz() == 20);
  BOOST_TEST(st.grid.dz() == 0.0025, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(st.properties.density == 1.2);
  BOOST_TEST(st.properties.gravity[2] == 0.0);  // without the gravity effect
  BOOST_TEST(static_cast<int>(st.boundaries[1].type) == static_cast<int>(BcType::free_slip));
  BOOST_TEST(static_cast<int>(st.boundaries[4].type) == static_cast<int>(BcType::velocity_inlet));
  BOOST_TEST(st.boundaries[4].superficial_velocity == 2.0);
  BOOST_CHECK_THROW(gas_setup_from_scene(Scene::from_string(kScene, "p.toml", {"boundary.x_min.type=\"periodic\""})),
                    InputError);
}

BOOST_AUTO_TEST_CASE(mass_conserved_with_moving_porosity) {
  // A porosity wave travels up a column with inlet and outlet; after every step the discrete
  // d(eps)/dt + div(eps u) = 0 holds to the pressure tolerance, and inflow - outflow = storage.
  const Grid g({6, 3, 24}, {0.015, 0.0075, 0.06});
  GasSolver gas(g, GasProperties{}, column_bcs(0.3));
  auto eps_at = [&](double t) {
    Field e(g, Location::cell);
    for (int k = 0; k < g.nz(); ++k)
      for (int j = 0; j < g.ny(); ++j)
        for (int i = 0; i < g.nx(); ++i)
          e(i, j, k) = 0.65 + 0.25 * std::sin(200.0 * g.zc(k) - 40.0 * t) * std::cos(300.0 * g.xc(i) + 100.0 * g.yc(j));
    return e;
  };
  gas.set_porosity(eps_at(0.0), true);
  const double dt = 2e-4;
  gas.check_time_step(dt, false);
  for (int n = 1; n <= 50; ++n) {
    gas.set_porosity(eps_at(n * dt));
    const StepInfo s = gas.step(dt);
    BOOST_TEST(s.max_divergence < 1e-6);  // |d eps/dt| ~ 10 1/s here
  }
  const Diagnostics d = gas.diagnostics();
  BOOST_TEST_MESSAGE("imbalance " << d.mass_imbalance << " storage " << d.storage_rate);
  BOOST_TEST(std::abs(d.storage_rate) > 1e-7);  // the porosity really moved
  BOOST_TEST(std::abs(d.mass_imbalance) < 1e-8);
}

BOOST_AUTO_TEST_CASE(implicit_drag_stable_in_dense_cells) {
  // eps = 0.36 and beta = 1e7 kg/m^3/s: explicit drag would need dt < rho eps / beta ~ 5e-8 s.
  // With the implicit treatment a 1e-3 s step relaxes the gas onto the particle velocity.
  const Grid g({4, 1, 8}, {0.01, 0.0025, 0.02});
  std::array<BoundaryCondition, 6> bc;
  for (auto& b : bc) b.type = BcType::periodic;
  GasSolver gas(g, GasProperties{}, bc);
  gas.set_porosity(Field(g, Location::cell, 0.36), true);
  gas.velocity().w.fill(0.0);
  FaceVector beta(g, 1e7), vp(g, 0.0);
  vp.w.fill(0.05);
  gas.set_drag(beta, vp);
  for (int n = 0; n < 20; ++n) gas.step(1e-3);
  for (double w : gas.velocity().w.data()) BOOST_TEST(w == 0.05, boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(mms_does_not_depend_on_the_plane) {
  // The same manufactured problem solved in the x-z, y-z and x-y planes of the 3-D solver gives
  // the same errors: every axis (u, v, w, their edges and ghosts) is discretised alike.
  hotbed::verification::FlowMmsSpec s;
  s.n = 8;
  s.transient = true;
  s.t_end = 0.05;
  s.dt = 2.5e-3;
  double ref = 0.0, pref = 0.0;
  for (int normal : {1, 0, 2}) {
    s.normal_axis = normal;
    const auto r = hotbed::verification::run_flow_mms(s);
    BOOST_TEST_MESSAGE("normal axis " << normal << ": u_l2 " << r.u_l2 << " p_l2 " << r.p_l2);
    if (normal == 1) {
      ref = r.u_l2;
      pref = r.p_l2;
      BOOST_TEST(ref > 0.0);
    } else {
      BOOST_TEST(r.u_l2 == ref, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(r.p_l2 == pref, boost::test_tools::tolerance(1e-9));
    }
  }
}
