// Verification of the gas flow solver through its registered cases (quick versions): the flow
// manufactured solutions (sympy-derived sources, exact fields), plane Poiseuille flow and uniform
// porous flow (analytic). Each compares with an independent exact solution and asserts the
// observed order (or the exactness) stated in verification/mms/flow_cases.cpp.
#define BOOST_TEST_MODULE gas_verification
#include <boost/test/unit_test.hpp>

#include <iostream>

#include "lib/core/registry.h"
#include "verification/common/case.h"

using namespace hotbed;
using namespace hotbed::verification;

namespace {
Json run_case(const std::string& name) {
  VerifyOptions o;
  o.quick = true;
  o.write_files = false;
  o.log = &std::cout;
  return Registry<VerificationCase>::instance().create(name)->run(o);
}
double num(const Json& j, const std::string& k) { return j.find(k) ? j.find(k)->number() : -1.0; }
}  // namespace

BOOST_AUTO_TEST_CASE(porous_uniform_flow_exact) {
  const Json j = run_case("porous_uniform_flow");
  BOOST_TEST(j.find("pass")->boolean());
  BOOST_TEST(num(j, "max_rel_error") < 1e-8);
}

BOOST_AUTO_TEST_CASE(mms_flow_steady_second_order) {
  const Json j = run_case("mms_flow_steady");
  BOOST_TEST_MESSAGE(j.dump(-1));
  BOOST_TEST(num(j, "observed_order") > 1.7);
  BOOST_TEST(num(j, "p_l2_observed_order") > 1.7);
  BOOST_TEST(j.find("pass")->boolean());
}

BOOST_AUTO_TEST_CASE(mms_flow_steady_upwind_first_order) {
  const Json j = run_case("mms_flow_steady_upwind");
  BOOST_TEST(num(j, "observed_order") > 0.8);
  BOOST_TEST(num(j, "observed_order") < 1.4);
  BOOST_TEST(j.find("pass")->boolean());
}

// Central convection on the upwind case's problem (mu = 0.01 Pa s): the two schemes on one problem.
BOOST_AUTO_TEST_CASE(mms_flow_steady_lowvisc_second_order) {
  const Json j = run_case("mms_flow_steady_lowvisc");
  BOOST_TEST(num(j, "viscosity_Pa_s") == 0.01);
  BOOST_TEST(num(j, "observed_order") > 1.7);
  BOOST_TEST(num(j, "p_l2_observed_order") > 1.7);
  BOOST_TEST(j.find("pass")->boolean());
}

// The time step alone on one grid: first order in time (forward Euler, implicit drag), the error at
// dt = 2.5e-4 s below 5e-3 m/s, and the space error (dt -> 0) below a quarter of the finest error.
BOOST_AUTO_TEST_CASE(mms_flow_dt_first_order_in_time) {
  const Json j = run_case("mms_flow_dt");
  BOOST_TEST_MESSAGE(j.dump(-1));
  BOOST_TEST(num(j, "observed_order") > 0.85);
  BOOST_TEST(num(j, "observed_order") < 1.15);
  BOOST_TEST(num(j, "stated_level_dt_s") == 2.5e-4, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(num(j, "stated_level_u_l2") < 5e-3);
  BOOST_TEST(num(j, "space_error_share") < 0.25);
  BOOST_TEST(j.find("levels")->items().size() >= 4u);
  BOOST_TEST(j.find("pass")->boolean());
}

BOOST_AUTO_TEST_CASE(mms_flow_transient_second_order) {
  const Json j = run_case("mms_flow_transient");
  BOOST_TEST(num(j, "observed_order") > 1.7);
  BOOST_TEST(j.find("pass")->boolean());
}

BOOST_AUTO_TEST_CASE(poiseuille_plane_second_order) {
  const Json j = run_case("poiseuille_plane");
  BOOST_TEST(num(j, "observed_order") > 1.8);
  BOOST_TEST(num(j, "channel_dpdx_rel_finest") < 0.01);
  BOOST_TEST(j.find("pass")->boolean());
}
