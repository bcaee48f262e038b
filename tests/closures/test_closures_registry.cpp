// The registry round trip (every name creates an object whose name() is that name; an unknown name
// is an InputError listing every valid name), the closure metadata every closure must carry, the
// closures.* scene keys (a scene naming a closure that does not exist is refused with the valid
// names), and the generated catalogue: docs/closures_catalogue.md must equal the generated text.
#define BOOST_TEST_MODULE closures_registry
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <sstream>

#include "closures/closure.h"
#include "closures/conductivity.h"
#include "closures/drag.h"
#include "closures/nusselt.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"

using namespace hotbed;
using namespace hotbed::closures;

namespace {
template <class Base>
void round_trip(size_t expected_count) {
  auto& reg = Registry<Base>::instance();
  const auto names = reg.names();
  BOOST_CHECK_EQUAL(names.size(), expected_count);
  for (const auto& n : names) {
    auto c = reg.create(n);
    BOOST_REQUIRE(c);
    BOOST_CHECK_EQUAL(c->name(), n);
    BOOST_CHECK_MESSAGE(!c->citation().empty() && !c->definition().empty(), n << ": citation/definition missing");
    for (const auto& r : c->validity()) {
      BOOST_CHECK_MESSAGE(r.min <= r.max, n << ": empty validity range for " << r.input);
      BOOST_CHECK_MESSAGE(r.input == "eps" || r.input == "Re" || r.input == "Pr" || r.input == "ks_over_kg",
                          n << ": unknown input " << r.input);
    }
  }
  try {
    reg.create("no_such_closure");
    BOOST_FAIL("unknown name accepted");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    BOOST_CHECK(msg.find("no_such_closure") != std::string::npos);
    for (const auto& n : names) BOOST_CHECK_MESSAGE(msg.find(n) != std::string::npos, "message lacks " << n << ": " << msg);
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(registry_round_trip) {
  round_trip<DragClosure>(9);
  round_trip<NusseltClosure>(5);
  round_trip<ConductivityClosure>(3);
  for (const auto& f : families()) {
    BOOST_CHECK(f.create(f.default_name)->name() == f.default_name);
    BOOST_CHECK_THROW(f.create("nope"), InputError);
  }
  BOOST_CHECK_THROW(family("viscosity"), InputError);
  BOOST_CHECK_EQUAL(family("drag").default_name, "beetstra_2007");
  BOOST_CHECK_EQUAL(family("nusselt").default_name, "gunn_1978");
  BOOST_CHECK_EQUAL(family("conductivity").default_name, "syamlal_gidaspow_1985");
}

// The author is Syamlal; the paper writes "Syamal". Both spellings select the closure, the created
// object and the list give the correct one only.
BOOST_AUTO_TEST_CASE(paper_spelling_is_an_alias) {
  auto& reg = Registry<ConductivityClosure>::instance();
  BOOST_CHECK(reg.contains("syamlal_gidaspow_1985"));
  BOOST_CHECK(reg.contains("syamal_gidaspow_1985"));
  BOOST_CHECK_EQUAL(reg.create("syamal_gidaspow_1985")->name(), "syamlal_gidaspow_1985");
  for (const auto& n : reg.names()) BOOST_CHECK_NE(n, "syamal_gidaspow_1985");
  Scene s = Scene::from_string("[closures]\nconductivity = \"syamal_gidaspow_1985\"\n", "paper.toml");
  BOOST_CHECK_EQUAL(reg.create(s.string("closures.conductivity"))->name(), "syamlal_gidaspow_1985");
}

BOOST_AUTO_TEST_CASE(scene_keys_default_and_refuse_unknown_closure) {
  Scene s = Scene::from_string("", "empty.toml");
  BOOST_CHECK_EQUAL(s.string("closures.drag"), "beetstra_2007");
  BOOST_CHECK_EQUAL(s.string("closures.nusselt"), "gunn_1978");
  BOOST_CHECK_EQUAL(s.string("closures.conductivity"), "syamlal_gidaspow_1985");
  BOOST_CHECK_EQUAL(s.string("closures.validity_policy"), "warn");
  Scene t = Scene::from_string("[closures]\ndrag = \"tang_2015\"\nvalidity_policy = \"strict\"\n", "ok.toml");
  BOOST_CHECK_EQUAL(t.string("closures.drag"), "tang_2015");
  BOOST_CHECK(parse_validity_policy(t.string("closures.validity_policy")) == ValidityPolicy::strict);
  try {
    Scene::from_string("[closures]\n\ndrag = \"beetstra_2008\"\n", "bad.toml");
    BOOST_FAIL("unknown drag closure accepted");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    BOOST_TEST_MESSAGE(msg);
    BOOST_CHECK(msg.find("bad.toml") != std::string::npos);
    BOOST_CHECK(msg.find("closures.drag") != std::string::npos);
    BOOST_CHECK(msg.find("beetstra_2008") != std::string::npos);
    for (const auto& n : Registry<DragClosure>::instance().names()) BOOST_CHECK(msg.find(n) != std::string::npos);
  }
  BOOST_CHECK_THROW(Scene::from_string("", "o.toml", {"closures.nusselt=nusselt_9999"}), InputError);
  BOOST_CHECK_THROW(Scene::from_string("", "o.toml", {"closures.validity_policy=sometimes"}), InputError);
  BOOST_CHECK_THROW(parse_validity_policy("sometimes"), InputError);
}

BOOST_AUTO_TEST_CASE(committed_catalogue_equals_generated) {
  const std::string path = std::string(HOTBED_SOURCE_DIR) + "/docs/closures_catalogue.md";
  std::ifstream in(path);
  BOOST_REQUIRE_MESSAGE(in, "cannot open " << path);
  std::stringstream ss;
  ss << in.rdbuf();
  BOOST_CHECK_MESSAGE(ss.str() == catalogue_markdown(),
                      "docs/closures_catalogue.md is out of date: regenerate with "
                      "`hotbed closures list --format markdown > docs/closures_catalogue.md`");
}
