// The verification report (docs/verification/, made by `hotbed verify --all --quick --report DIR`)
// must be what the code gives now: the committed report.json against the one the fixture test
// docs_verification_report_generate has just made in the build tree (same cases, pass flags and
// numbers to 1e-3; times, throughput and paths are not compared). The comparison itself is checked
// first on small reports made here: a changed error, a new or lost case and a changed pass flag are
// each found; a changed wall time is not a difference.
#define BOOST_TEST_MODULE verification_report
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <sstream>

#include "lib/core/json.h"
#include "verification/common/report.h"

using hotbed::Json;
using namespace hotbed::verification;

namespace {
Json report(double error, double wall, bool pass, bool second_case) {
  Json cases = Json::array();
  auto one = [&](const std::string& name) {
    Json r = Json::object();
    r["name"] = name;
    r["pass"] = pass;
    r["max_relative_error"] = error;
    r["wall_s"] = wall;
    r["exchange_mismatch_J"] = 1e-17 * wall;  // round-off: below the floor
    Json c = Json::object();
    c["name"] = name;
    c["result"] = r;
    return c;
  };
  cases.push_back(one("case_a"));
  if (second_case) cases.push_back(one("case_b"));
  Json out = Json::object();
  out["cases"] = cases;
  return out;
}

Json read(const std::string& path) {
  std::ifstream in(path);
  BOOST_REQUIRE_MESSAGE(in, "cannot read " << path);
  std::stringstream ss;
  ss << in.rdbuf();
  return Json::parse(ss.str(), path);
}
}  // namespace

BOOST_AUTO_TEST_CASE(comparison_finds_what_changed) {
  const Json base = report(2.5e-3, 1.0, true, true);
  BOOST_CHECK(compare_reports(base, report(2.5e-3, 7.0, true, true)).empty());      // another machine's times
  BOOST_CHECK(compare_reports(base, report(2.5001e-3, 1.0, true, true)).empty());   // within 1e-3
  BOOST_CHECK_EQUAL(compare_reports(base, report(2.6e-3, 1.0, true, true)).size(), 2u);  // both cases
  BOOST_CHECK_EQUAL(compare_reports(base, report(2.5e-3, 1.0, false, true)).size(), 2u);
  const auto lost = compare_reports(base, report(2.5e-3, 1.0, true, false));
  BOOST_REQUIRE_EQUAL(lost.size(), 1u);
  BOOST_CHECK(lost[0].find("case_b") != std::string::npos);
  BOOST_CHECK_EQUAL(compare_reports(report(2.5e-3, 1.0, true, false), base).size(), 1u);
  // A solver residual moves with the solver's last iteration: a factor 2 is the same, 1e3 is not.
  Json res_a = report(2.5e-3, 1.0, true, false), res_b = res_a, res_c = res_a;
  auto set_residual = [](Json& rep, double v) {
    Json cs = Json::array();
    Json c = rep.find("cases")->items()[0];
    c["result"]["max_divergence_per_s"] = v;
    cs.push_back(c);
    rep["cases"] = cs;
  };
  set_residual(res_a, 8.5e-9);
  set_residual(res_b, 1.5e-8);
  set_residual(res_c, 1.5e-5);
  BOOST_CHECK(compare_reports(res_a, res_b).empty());
  BOOST_CHECK_EQUAL(compare_reports(res_a, res_c).size(), 1u);
  // A round-off-sensitive (chaotic) case: only its pass flag counts.
  Json chaotic = report(2.5e-3, 1.0, true, false);
  Json changed = report(9.9e-3, 1.0, true, false);
  Json failing = report(2.5e-3, 1.0, false, false);
  Json marked = Json::object();
  Json cases = Json::array();
  Json c = chaotic.find("cases")->items()[0];
  c["round_off_sensitive"] = true;
  cases.push_back(c);
  marked["cases"] = cases;
  BOOST_CHECK(compare_reports(marked, changed).empty());
  BOOST_CHECK_EQUAL(compare_reports(marked, failing).size(), 1u);
  // A case left out on purpose (--exclude) is not a difference.
  Json excluded = report(2.5e-3, 1.0, true, false);
  excluded["excluded"] = Json(std::vector<std::string>{"case_b"});
  BOOST_CHECK(compare_reports(base, excluded).empty());
}

BOOST_AUTO_TEST_CASE(headline_of_a_refinement_study) {
  Json r = Json::parse(R"({"name": "x", "pass": true, "primary_norm": "L2", "expected_order": 2,
    "observed_order": 1.97, "tolerance": 0.2, "wall_s": 3,
    "levels": [{"h": 0.1, "errors": {"L2": 4e-3}}, {"h": 0.05, "errors": {"L2": 1.02e-3}}]})");
  const auto h = report_headline(r);
  BOOST_REQUIRE_EQUAL(h.size(), 2u);
  BOOST_CHECK_EQUAL(h[0], "L2 error (finest) = 0.00102");
  BOOST_CHECK_EQUAL(h[1], "h (finest) = 0.05");
}

BOOST_AUTO_TEST_CASE(committed_report_is_current) {
  const std::string committed = std::string(HOTBED_SOURCE_DIR) + "/docs/verification/report.json";
  const std::string fresh = std::string(HOTBED_BINARY_DIR) + "/tests/docs/verification-report/report.json";
  const auto diff = compare_reports(read(committed), read(fresh));
  for (size_t i = 0; i < diff.size() && i < 30; ++i) std::cerr << "  " << diff[i] << "\n";
  BOOST_CHECK_MESSAGE(diff.empty(),
                      diff.size() << " difference(s) between docs/verification/report.json and what the code gives now "
                      "(the first listed above); regenerate the committed report with\n"
                      "    build/hotbed verify --all --quick --exclude coupling_min_fluidization --report docs/verification");
}
