// The validity policies at the call boundary (closures/evaluate.h): strict throws InputError naming
// closure, input, value and range; warn evaluates as given, warns once per closure and counts; clamp
// evaluates at the nearest valid input, warns once, counts and reports. The physical domain is
// enforced under every policy.
#define BOOST_TEST_MODULE closures_validity
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <sstream>

#include "closures/evaluate.h"
#include "lib/core/registry.h"

using namespace hotbed;
using namespace hotbed::closures;

namespace {
std::unique_ptr<DragClosure> drag(const std::string& n) { return Registry<DragClosure>::instance().create(n); }
size_t count(const std::string& s, const std::string& what) {
  size_t k = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++k;
  return k;
}
}  // namespace

BOOST_AUTO_TEST_CASE(in_range_calls_are_plain_evaluations) {
  std::ostringstream log;
  ValidityMonitor m(ValidityPolicy::strict, &log);
  auto c = drag("beetstra_2007");
  const auto e = m.evaluate(*c, 0.4, 10.0);
  BOOST_CHECK(e.in_range());
  BOOST_CHECK(!e.clamped);
  BOOST_CHECK_EQUAL(e.value, c->F(0.4, 10.0));
  BOOST_CHECK_CLOSE(e.value, 41.19451127628237, 1e-10);  // percent
  BOOST_CHECK_EQUAL(m.calls("beetstra_2007"), 1);
  BOOST_CHECK_EQUAL(m.out_of_range("beetstra_2007"), 0);
  BOOST_CHECK(log.str().empty());
  BOOST_CHECK(m.report().empty());
}

BOOST_AUTO_TEST_CASE(strict_throws_naming_closure_input_value_and_range) {
  ValidityMonitor m(ValidityPolicy::strict);
  auto c = drag("tenneti_2011");
  try {
    m.evaluate(*c, 0.5, 500.0);
    BOOST_FAIL("strict accepted an out-of-range Re");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    BOOST_TEST_MESSAGE(msg);
    BOOST_CHECK(msg.find("tenneti_2011") != std::string::npos);
    BOOST_CHECK(msg.find("Re = 500") != std::string::npos);
    BOOST_CHECK(msg.find("[0.01, 300]") != std::string::npos);
    BOOST_CHECK(msg.find("strict") != std::string::npos);
  }
  auto n = Registry<NusseltClosure>::instance().create("sun_2015");
  BOOST_CHECK_THROW(m.evaluate(*n, 0.7, 10.0, 0.8), InputError);  // Pr = 0.8 outside [0.7, 0.7]
  BOOST_CHECK_NO_THROW(m.evaluate(*n, 0.7, 10.0, 0.7));
}

BOOST_AUTO_TEST_CASE(warn_evaluates_as_given_warns_once_and_counts) {
  std::ostringstream log;
  ValidityMonitor m(ValidityPolicy::warn, &log);
  auto t = drag("tenneti_2011"), b = drag("beetstra_2007");
  for (double Re : {400.0, 500.0, 800.0}) {
    const auto e = m.evaluate(*t, 0.5, Re);
    BOOST_CHECK(!e.in_range());
    BOOST_CHECK(!e.clamped);
    BOOST_CHECK_EQUAL(e.value, t->F(0.5, Re));  // not clipped
    BOOST_CHECK_EQUAL(e.used.Re, Re);
  }
  m.evaluate(*t, 0.5, 100.0);  // in range
  m.evaluate(*b, 0.95, 10.0);  // eps outside [0.4, 0.9]
  m.evaluate(*b, 0.97, 10.0);
  BOOST_CHECK_EQUAL(m.calls("tenneti_2011"), 4);
  BOOST_CHECK_EQUAL(m.out_of_range("tenneti_2011"), 3);
  BOOST_CHECK_EQUAL(m.out_of_range("beetstra_2007"), 2);
  BOOST_CHECK_EQUAL(count(log.str(), "warning"), 2u);  // once per closure
  BOOST_CHECK_EQUAL(count(log.str(), "tenneti_2011"), 1u);
  BOOST_CHECK_EQUAL(count(log.str(), "beetstra_2007"), 1u);
  const std::string rep = m.report();
  BOOST_TEST_MESSAGE(rep);
  BOOST_CHECK(rep.find("tenneti_2011': 3 of 4 calls") != std::string::npos);
  BOOST_CHECK(rep.find("Re seen in [400, 800]") != std::string::npos);
  BOOST_CHECK(rep.find("eps seen in [0.95, 0.97]") != std::string::npos);
  const Json j = m.to_json();
  BOOST_CHECK(j.dump(-1).find("\"out_of_range\":3") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(clamp_evaluates_at_nearest_valid_input_and_reports) {
  std::ostringstream log;
  ValidityMonitor m(ValidityPolicy::clamp, &log);
  auto t = drag("tenneti_2011");
  const auto e = m.evaluate(*t, 0.95, 500.0);
  BOOST_CHECK(e.clamped);
  BOOST_CHECK_EQUAL(e.violations.size(), 2u);
  BOOST_CHECK_EQUAL(e.used.eps, 0.9);
  BOOST_CHECK_EQUAL(e.used.Re, 300.0);
  BOOST_CHECK_EQUAL(e.value, t->F(0.9, 300.0));
  m.evaluate(*t, 0.6, 0.001);  // Re below 0.01 -> 0.01
  BOOST_CHECK_EQUAL(m.clamped("tenneti_2011"), 2);
  BOOST_CHECK_EQUAL(count(log.str(), "warning"), 1u);
  BOOST_CHECK(log.str().find("nearest valid input") != std::string::npos);
  BOOST_CHECK(m.report().find("(2 clamped)") != std::string::npos);
  auto z = Registry<ConductivityClosure>::instance().create("zehner_schluender_1970");
  const auto ez = m.evaluate(*z, 0.5, 0.5);  // k_s/k_g below 1 -> 1
  BOOST_CHECK_EQUAL(ez.used.ks_over_kg, 1.0);
  BOOST_CHECK_EQUAL(ez.value, z->k_eff_over_k_g(0.5, 1.0));
}

BOOST_AUTO_TEST_CASE(physical_domain_enforced_under_every_policy) {
  for (auto p : {ValidityPolicy::strict, ValidityPolicy::warn, ValidityPolicy::clamp}) {
    ValidityMonitor m(p);
    auto b = drag("beetstra_2007");
    BOOST_CHECK_THROW(m.evaluate(*b, 0.0, 1.0), InputError);
    BOOST_CHECK_THROW(m.evaluate(*b, 1.2, 1.0), InputError);
    BOOST_CHECK_THROW(m.evaluate(*b, 0.5, -1.0), InputError);
    BOOST_CHECK_THROW(m.evaluate(*b, 0.5, std::nan("")), InputError);
    auto g = Registry<NusseltClosure>::instance().create("gunn_1978");
    BOOST_CHECK_THROW(m.evaluate(*g, 0.5, 1.0, 0.0), InputError);
    auto s = Registry<ConductivityClosure>::instance().create("syamlal_gidaspow_1985");
    BOOST_CHECK_THROW(m.evaluate(*s, 0.5, -2.0), InputError);
    BOOST_CHECK_NO_THROW(m.evaluate(*drag("gidaspow_1994"), 1.0, 0.0));  // eps = 1, Re = 0 are physical
  }
}
