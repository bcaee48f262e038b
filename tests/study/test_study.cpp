// Unit tests of `hotbed study` (lib/study): the Pareto front, the observed orders (successive and
// Richardson) and the refinement ratio on hand-computed values, the --vary parser and the grid of
// runs, the table built from a verification result, and the derived metric u_mf (read off a
// synthetic ramp; a drag law's own u_mf against Ergun's equation solved in closed form). The end-to-end runs are the CLI tests in
// tests/study/CMakeLists.txt.
#define BOOST_TEST_MODULE study
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/json.h"
#include "lib/study/derived.h"
#include "lib/study/study.h"
#include "lib/study/study_table.h"
#include "lib/study/vary.h"

using namespace hotbed;
using namespace hotbed::study;

BOOST_AUTO_TEST_CASE(pareto_front_of_a_known_set) {
  // (cost, error): A (1, 10) front; B (2, 5) front; C (3, 6) dominated by B; D (4, 1) front;
  // E (4, 1) equal to D: neither dominates, both on the front; F (0.5, 20) front (cheapest);
  // G (5, 1) dominated by D (same error, dearer); H (NaN, 0) never; I (6, 0.5) front.
  const std::vector<double> cost{1, 2, 3, 4, 4, 0.5, 5, NAN, 6};
  const std::vector<double> err{10, 5, 6, 1, 1, 20, 1, 0, 0.5};
  const std::vector<bool> expected{true, true, false, true, true, true, false, false, true};
  const auto front = pareto_front(cost, err);
  BOOST_REQUIRE_EQUAL(front.size(), expected.size());
  for (size_t i = 0; i < front.size(); ++i) BOOST_TEST(front[i] == expected[i], "point " << i);
}

BOOST_AUTO_TEST_CASE(pareto_front_zero_error_dominates_dearer_runs) {
  const auto front = pareto_front({1, 2, 3}, {0, 0, 1e-3});
  BOOST_TEST(front[0]);
  BOOST_TEST(!front[1]);
  BOOST_TEST(!front[2]);
}

BOOST_AUTO_TEST_CASE(orders_from_hand_computed_errors) {
  // e = C h^2, h halved: p = log(4) / log(2) = 2.
  BOOST_TEST(order_from_errors(4e-4, 1e-4, 2.0) == 2.0, boost::test_tools::tolerance(1e-12));
  // ratio 3, errors 27 : 1 -> p = 3.
  BOOST_TEST(order_from_errors(27.0, 1.0, 3.0) == 3.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(std::isnan(order_from_errors(0.0, 1.0, 2.0)));
  BOOST_TEST(std::isnan(order_from_errors(1.0, 0.0, 2.0)));
  BOOST_TEST(std::isnan(order_from_errors(1.0, 0.5, 1.0)));
  // Q(h) = 1 + 0.3 h^2 at h = 0.4, 0.2, 0.1: Richardson p = log((Q1-Q2)/(Q2-Q3)) / log 2 = 2.
  auto Q = [](double h) { return 1.0 + 0.3 * h * h; };
  BOOST_TEST(richardson_order(Q(0.4), Q(0.2), Q(0.1), 2.0) == 2.0, boost::test_tools::tolerance(1e-9));
  // First order with ratio 3: Q = 2 - h.
  BOOST_TEST(richardson_order(2 - 0.9, 2 - 0.3, 2 - 0.1, 3.0) == 1.0, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(refinement_ratio_of_scene_values) {
  BOOST_TEST(refinement_ratio("2e-3", "1e-3") == 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(refinement_ratio("10", "40") == 4.0, boost::test_tools::tolerance(1e-12));
  // Arrays: the elements that change, here x and z by 2; y stays 1.
  BOOST_TEST(refinement_ratio("[4,1,10]", "[8, 1, 20]") == 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(std::isnan(refinement_ratio("[4,1,10]", "[8,1,40]")));  // 2 and 4 disagree
  BOOST_TEST(std::isnan(refinement_ratio("centroid", "trilinear")));
  BOOST_TEST(std::isnan(refinement_ratio("1e-3", "1e-3")));
  BOOST_TEST(std::isnan(refinement_ratio("[4,1]", "[4,1,10]")));
}

BOOST_AUTO_TEST_CASE(vary_parser_keeps_arrays_and_quotes_together) {
  const Vary v = parse_vary("grid.cells=[4,1,10], [8,1,20]");
  BOOST_TEST(v.key == "grid.cells");
  BOOST_REQUIRE_EQUAL(v.values.size(), 2u);
  BOOST_TEST(v.values[0] == "[4,1,10]");
  BOOST_TEST(v.values[1] == "[8,1,20]");
  const Vary s = parse_vary("coupling.kernel=\"centroid\",trilinear,'a,b'");
  BOOST_REQUIRE_EQUAL(s.values.size(), 3u);
  BOOST_TEST(s.values[2] == "'a,b'");
  for (const char* bad : {"grid.cells", "=1,2", "time.dt_gas=1e-3,,2e-3", "time.dt_gas=", "grid.cells=[4,1,10",
                          "time.dt_gas=1e-3,1e-3", "coupling.kernel=\"centroid"}) {
    bool refused = false;
    try {
      parse_vary(bad);
    } catch (const InputError& e) {
      refused = true;
      BOOST_TEST(std::string(e.what()).find("--vary") != std::string::npos, bad << ": " << e.what());
    }
    BOOST_TEST(refused, bad);
  }
}

BOOST_AUTO_TEST_CASE(grid_of_runs_first_key_outermost) {
  const auto c = combinations({{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}});
  BOOST_REQUIRE_EQUAL(c.size(), 6u);
  BOOST_TEST(c[0][0].second == "1");
  BOOST_TEST(c[0][1].second == "x");
  BOOST_TEST(c[1][1].second == "y");
  BOOST_TEST(c[5][0].second == "2");
  BOOST_TEST(c[5][1].second == "z");
  BOOST_CHECK_THROW(combinations({{"a", {"1"}}, {"a", {"2"}}}), InputError);
}

namespace {

/// A synthetic study: Q(h) = 1 + 0.5 h^2 for one key, against the exact value 1.
StudyTable synthetic(bool exact) {
  StudyTable t;
  t.name = "synthetic";
  t.keys = {"time.dt_gas"};
  t.metric = "Q";
  const std::vector<std::string> h{"0.4", "0.2", "0.1", "0.05"};
  for (size_t i = 0; i < h.size(); ++i) {
    StudyRow r;
    r.run = "run_00" + std::to_string(i);
    r.values = {h[i]};
    const double x = std::stod(h[i]);
    r.metric = 1.0 + 0.5 * x * x;
    r.wall_s = 1.0 * static_cast<double>(1 << i);
    t.rows.push_back(r);
  }
  t.reference = exact ? 1.0 : t.rows.back().metric;
  evaluate(t);
  return t;
}

}  // namespace

BOOST_AUTO_TEST_CASE(observed_order_of_a_second_order_sequence) {
  const StudyTable t = synthetic(true);
  BOOST_REQUIRE(t.order.why_not.empty());
  BOOST_TEST(t.order.key == "time.dt_gas");
  BOOST_REQUIRE_EQUAL(t.order.groups.size(), 1u);
  const OrderGroup& g = t.order.groups[0];
  BOOST_REQUIRE_EQUAL(g.successive.size(), 3u);
  for (double p : g.successive) BOOST_TEST(p == 2.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(g.observed == 2.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(g.richardson == 2.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(t.rows[0].abs_error == 0.08, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(t.rows[0].rel_error == 0.08, boost::test_tools::tolerance(1e-12));
  for (const auto& r : t.rows) BOOST_TEST(r.pareto);  // each finer run costs more and is more accurate
}

BOOST_AUTO_TEST_CASE(finest_run_reference_gives_zero_error_and_richardson_still_two) {
  const StudyTable t = synthetic(false);
  BOOST_TEST(t.rows.back().abs_error == 0.0);
  const OrderGroup& g = t.order.groups[0];
  BOOST_TEST(std::isnan(g.successive.back()));  // against itself: no order
  // Against the finest run, e_k = 0.5 (h_k^2 - h_N^2): the successive order of the coarsest pair is
  // log((0.16 - 0.0025) / (0.04 - 0.0025)) / log 2 = 2.070.
  BOOST_TEST(g.successive[0] == std::log(0.1575 / 0.0375) / std::log(2.0), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(g.richardson == 2.0, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(no_order_when_two_keys_are_refined) {
  StudyTable t;
  t.keys = {"a", "b"};
  for (const char* a : {"1", "2"})
    for (const char* b : {"10", "20"}) {
      StudyRow r;
      r.run = std::string("r") + a + b;
      r.values = {a, b};
      r.metric = std::stod(a) + std::stod(b);
      r.wall_s = 1.0;
      t.rows.push_back(r);
    }
  t.reference = 0.0;
  evaluate(t);
  BOOST_TEST(t.order.groups.empty());
  BOOST_TEST(t.order.why_not.find("a, b") != std::string::npos, t.order.why_not);
}

BOOST_AUTO_TEST_CASE(failed_runs_are_kept_but_never_on_the_front) {
  StudyTable t = synthetic(true);
  t.rows[3].exit_code = 1;
  t.rows[3].message = "run stopped";
  evaluate(t);
  BOOST_TEST(!t.rows[3].pareto);
  BOOST_TEST(std::isnan(t.rows[3].abs_error));
  const Json j = to_json(t);
  BOOST_TEST(j.dump(-1).find("\"message\":\"run stopped\"") != std::string::npos);
  BOOST_TEST(text(t).find("run stopped") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(table_from_a_verification_result) {
  // Two levels of a ConvergenceStudy JSON, nested the way dem_restitution nests them.
  Json study = Json::object();
  study["name"] = "demo";
  study["h_label"] = "dx [m]";
  study["primary_norm"] = "l2";
  Json levels = Json::array();
  for (double h : {0.1, 0.05, 0.025}) {
    Json L = Json::object();
    L["h"] = h;
    Json e = Json::object();
    e["l2"] = 3.0 * h * h;
    e["linf"] = 5.0 * h;
    L["errors"] = e;
    L["wall_s"] = 1.0 / h;
    levels.push_back(L);
  }
  study["levels"] = levels;
  Json result = Json::object();
  result["name"] = "demo_case";
  Json arr = Json::array();
  arr.push_back(study);
  result["studies"] = arr;
  StudyTable t = table_from_verification({{"demo_case", result}}, "");
  BOOST_REQUIRE_EQUAL(t.rows.size(), 3u);
  BOOST_TEST(t.rows[1].run == "demo/level_1");
  BOOST_TEST(t.rows[1].values[1] == "0.05");
  BOOST_TEST(t.order.key == "h");
  BOOST_TEST(t.order.groups[0].observed == 2.0, boost::test_tools::tolerance(1e-9));
  StudyTable tl = table_from_verification({{"demo_case", result}}, "linf");
  BOOST_TEST(tl.order.groups[0].observed == 1.0, boost::test_tools::tolerance(1e-9));
  BOOST_CHECK_THROW(table_from_verification({{"demo_case", result}}, "nope"), InputError);
  BOOST_CHECK_THROW(table_from_verification({{"empty", Json::object()}}, ""), InputError);
}

BOOST_AUTO_TEST_CASE(a_group_whose_first_run_failed_is_named_once) {
  // The coarsest run failed (e.g. refused by a stability limit at run time): the group still has
  // one order entry, not one per row.
  StudyTable t;
  t.keys = {"time.dt_gas"};
  const std::vector<std::string> dts{"8e-4", "4e-4", "2e-4", "1e-4"};
  for (size_t i = 0; i < dts.size(); ++i) {
    StudyRow r;
    r.run = "run_00" + std::to_string(i);
    r.values = {dts[i]};
    r.wall_s = 1.0 + static_cast<double>(i);
    if (i == 0) {
      r.exit_code = 2;
      r.message = "time step exceeds the CFL limit";
    } else {
      r.metric = 1.0 + 1e-3 * std::stod(dts[i]) / 1e-4;
    }
    t.rows.push_back(r);
  }
  t.reference = 1.0;
  evaluate(t);
  BOOST_REQUIRE_EQUAL(t.order.groups.size(), 1u);
  BOOST_TEST(t.order.groups[0].runs.size() == 3u);
  BOOST_TEST(t.order.groups[0].observed == 1.0, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(u_mf_read_off_a_synthetic_ramp) {
  // dp = a U + b U^2 up to the bed weight W, then swinging about W by +-25 % (slugs): the read-off
  // recovers the intersection (-a + sqrt(a^2 + 4 b W)) / (2 b) exactly (the branch is exactly
  // quadratic, and the swings are not used).
  const double a = 100.0, b = 400.0, W = 40.0;
  const double umf = (-a + std::sqrt(a * a + 4.0 * b * W)) / (2.0 * b);
  std::vector<double> U, dp;
  for (int k = 0; k <= 350; ++k) {
    const double u = 1e-3 * k;
    U.push_back(u);
    dp.push_back(u < umf ? a * u + b * u * u : W * (1.0 + 0.25 * std::sin(0.5 * k)));
  }
  BOOST_TEST(read_off_u_mf(U, dp, W) == umf, boost::test_tools::tolerance(1e-9));
  // A ramp that ends before the bed fluidizes: refused with a message, not a number.
  BOOST_CHECK_THROW(read_off_u_mf(U, dp, 2.0 * W), Error);
}

BOOST_AUTO_TEST_CASE(drag_law_u_mf_is_ergun_for_the_ergun_closure) {
  // The paper's particles and gas at eps = 0.40 (docs/paper_notes.md item 12: Ergun gives 0.262 m/s):
  // 150 mu phi^2 U / (eps^3 d^2) + 1.75 phi rho_g U^2 / (eps^3 d) = phi (rho_p - rho_g) g, solved
  // as a quadratic, against the bisection on the registered ergun_1952 closure.
  const double eps = 0.40, phi = 0.60, d = 9.95e-4, rho_p = 667.0, rho_g = 1.49, mu = 1.0e-5, g = 9.81;
  const double A = 1.75 * phi * rho_g / (eps * eps * eps * d), B = 150.0 * mu * phi * phi / (eps * eps * eps * d * d),
               C = phi * (rho_p - rho_g) * g;
  const double u_ergun = (-B + std::sqrt(B * B + 4.0 * A * C)) / (2.0 * A);
  BOOST_TEST(drag_law_u_mf("ergun_1952", eps, d, rho_p, rho_g, mu, g) == u_ergun, boost::test_tools::tolerance(1e-10));
  BOOST_TEST(u_ergun == 0.262, boost::test_tools::tolerance(0.01));
}
