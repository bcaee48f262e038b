// The paper study's statistics: windows of shortened runs, the temperature histogram, and the
// study's case discovery (lib/sim/statistics.h, lib/paper/paper_study.h).
#define BOOST_TEST_MODULE paper_stats
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "lib/core/error.h"
#include "lib/paper/paper_study.h"
#include "lib/sim/statistics.h"

using namespace hotbed;

BOOST_AUTO_TEST_CASE(windows_of_full_and_shortened_runs) {
  // full run: the scene's window
  auto w = sim::effective_window(2.0, 10.0, 10.0, 10.0);
  BOOST_TEST(w.from == 2.0);
  BOOST_TEST(w.to == 10.0);
  BOOST_TEST(w.scale == 1.0);
  // shortened to 2 s: [2, 10] does not fit, scaled by 0.2 to [0.4, 2]
  w = sim::effective_window(2.0, 10.0, 2.0, 10.0);
  BOOST_TEST(w.scale == 0.2, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w.from == 0.4, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w.to == 2.0, boost::test_tools::tolerance(1e-15));
  // shortened to 2 s: the PDF window [0.25, 2] fits and stays
  w = sim::effective_window(0.25, 2.0, 2.0, 10.0);
  BOOST_TEST(w.scale == 1.0);
  BOOST_TEST(w.from == 0.25);
  BOOST_TEST(w.to == 2.0);
  // the open default [0, 1e9] is clipped, never scaled
  w = sim::effective_window(0.0, 1e9, 0.5, 1.0);
  BOOST_TEST(w.scale == 1.0);
  BOOST_TEST(w.to == 0.5);
  BOOST_TEST(w.contains(0.5));
  BOOST_TEST(!w.contains(0.51));
}

BOOST_AUTO_TEST_CASE(histogram_counts_bins_and_outside) {
  sim::Histogram h(25);
  // bin k holds [k/25, (k+1)/25); theta = 1 goes to the last bin
  for (double t : {0.0, 0.039, 0.04, 0.5, 0.999, 1.0, -0.01, 1.01, 3.0}) h.add(t);
  BOOST_TEST(h.counts[0] == 2);
  BOOST_TEST(h.counts[1] == 1);
  BOOST_TEST(h.counts[12] == 1);
  BOOST_TEST(h.counts[24] == 2);
  BOOST_TEST(h.below == 1);
  BOOST_TEST(h.above == 2);
  BOOST_TEST(h.total() == 9);
  // the density integrates to the fraction inside [0, 1]: 6 of 9
  double integral = 0.0;
  for (double d : h.density()) integral += d / 25.0;
  BOOST_TEST(integral == 6.0 / 9.0, boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(shipped_study_has_eighteen_cases) {
  const auto cases = paper::discover_cases(std::string(HOTBED_SOURCE_DIR) + "/scenes/paper/cases");
  BOOST_TEST(cases.size() == 18u);
  int active = 0;
  for (const auto& c : cases) {
    active += c.active;
    // the case is what its scene says, and its name says the same
    char want[64];
    std::snprintf(want, sizeof want, "H0W%g_u%g%s", c.H0_over_W, c.u0, c.active ? "_active" : "");
    BOOST_TEST(c.name == std::string(want));
    const long n = c.H0_over_W == 0.5 ? 37225 : c.H0_over_W == 1.0 ? 74450 : 148900;
    BOOST_TEST(c.particles == n);
    BOOST_TEST(c.scene_end == (c.active ? 20.0 : 10.0));
  }
  BOOST_TEST(active == 9);
}

BOOST_AUTO_TEST_CASE(missing_scene_directory_is_bad_input) {
  BOOST_CHECK_EXCEPTION(paper::discover_cases("/nonexistent/cases"), InputError,
                        [](const InputError& e) { return std::string(e.what()).find("--scenes") != std::string::npos; });
}
