// Unit tests for issue 10 items 1 and 3: safe file names from scene text, the outer step count
// and the output-directory check (lib/sim/check.h, lib/io/atomic_file.h).
#define BOOST_TEST_MODULE bad_input
#include <boost/test/unit_test.hpp>

#include <string>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/io/atomic_file.h"
#include "lib/sim/check.h"

using namespace hotbed;

namespace {
std::string check_message(const std::vector<std::string>& sets, double end = -1.0) {
  try {
    const Scene s = Scene::from_string("[scene]\nname = \"t\"\n", "test.toml", sets);
    sim::check_scene(s, end);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

BOOST_AUTO_TEST_CASE(safe_file_stem_is_one_safe_component) {
  BOOST_TEST(safe_file_stem("fixed_bed-paper.v2") == "fixed_bed-paper.v2");
  BOOST_TEST(safe_file_stem("../../x") == "_._.._x");
  BOOST_TEST(safe_file_stem("a/b\\c d") == "a_b_c_d");
  BOOST_TEST(safe_file_stem("") == "_");
  BOOST_TEST(safe_file_stem(".") == "_");
  BOOST_TEST(safe_file_stem("..") == "_.");
  BOOST_TEST(safe_file_stem(".hidden") == "_hidden");
  BOOST_TEST(safe_file_stem(std::string("a\0b", 3)) == "a_b");
  BOOST_TEST(safe_file_stem("\xc3\xa9t\xc3\xa9") == "__t__");  // UTF-8 bytes each become '_'
  for (const std::string s : {"/", "..", ".", "../..", "a/../b", "~", "*?"}) {
    const std::string r = safe_file_stem(s);
    BOOST_TEST(!r.empty());
    BOOST_TEST(r != ".");
    BOOST_TEST(r != "..");
    BOOST_TEST(r.find('/') == std::string::npos);
    BOOST_TEST(r.front() != '.');
  }
}

BOOST_AUTO_TEST_CASE(empty_output_directory_is_refused) {
  BOOST_CHECK_THROW(require_output_directory("", "--output"), InputError);
  BOOST_CHECK_NO_THROW(require_output_directory(".", "--output"));
  const std::string m = check_message({"output.directory=\"\""});
  BOOST_TEST(m.find("output.directory") != std::string::npos, m);
  BOOST_TEST(m.find("empty") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(outer_step_count_checks) {
  // No gas_flow in the default effects: the outer step is time.dt_dem = 1e-5.
  BOOST_TEST(check_message({"time.end=0.005"}).empty());
  BOOST_TEST(check_message({"time.end=0.02"}).empty());
  BOOST_TEST(check_message({}, 0.004).empty());
  std::string m = check_message({"time.end=1e14"});
  BOOST_TEST(m.find("time.end") != std::string::npos, m);
  BOOST_TEST(m.find("9223372036854775807") != std::string::npos, m);
  m = check_message({"time.end=1e-6"});
  BOOST_TEST(m.find("shorter than one step") != std::string::npos, m);
  m = check_message({"time.end=0.0012345"});
  BOOST_TEST(m.find("0.00123 s or 0.00124 s") != std::string::npos, m);
  m = check_message({}, 1e14);
  BOOST_TEST(m.find("--end-time") != std::string::npos, m);
  // With gas_flow the outer step is time.dt_gas.
  m = check_message({"physics.effects=[\"gas_flow\"]", "time.end=0.0003"});
  BOOST_TEST(m.find("time.dt_gas") != std::string::npos, m);
  BOOST_TEST(check_message({"physics.effects=[\"gas_flow\"]", "time.end=0.0004"}).empty());
}
