// Unit tests of the foundation: scene schema and validation, JSON output, atomic files, gnuplot
// quoting, particle classes, observed order.
#define BOOST_TEST_MODULE core
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "lib/core/json.h"
#include "lib/core/particle_classes.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "lib/io/vtk.h"
#include "verification/common/convergence.h"

using namespace hotbed;

namespace {
std::string message_of(const std::string& toml, const std::vector<std::string>& sets = {}) {
  try {
    Scene::from_string(toml, "test.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

BOOST_AUTO_TEST_CASE(scene_defaults_and_values) {
  const Scene s = Scene::from_string("[gas]\ndensity = 1.2\n[grid]\ncells = [8, 1, 16]\n", "t.toml");
  BOOST_TEST(s.real("gas.density") == 1.2);
  BOOST_TEST(s.real("gas.viscosity") == 1.0e-5);  // declared default
  BOOST_TEST(s.has("gas.density"));
  BOOST_TEST(!s.has("gas.viscosity"));
  BOOST_TEST(s.integers("grid.cells")[2] == 16);
  BOOST_TEST(s.string("boundary.z_min.type") == "velocity_inlet");
}

BOOST_AUTO_TEST_CASE(scene_integer_accepted_for_real) {
  const Scene s = Scene::from_string("[gas]\ndensity = 2\n", "t.toml");
  BOOST_TEST(s.real("gas.density") == 2.0);
}

BOOST_AUTO_TEST_CASE(scene_errors_name_file_line_key_value_allowed) {
  const std::string m = message_of("\n\n[particles]\ndiameter = -0.001\n");
  BOOST_TEST(m.find("test.toml:4") != std::string::npos, m);
  BOOST_TEST(m.find("particles.diameter") != std::string::npos, m);
  BOOST_TEST(m.find("-0.001") != std::string::npos, m);
  BOOST_TEST(m.find("(0, inf)") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(scene_unknown_key_suggests) {
  const std::string m = message_of("[gas]\nviscosty = 1e-5\n");
  BOOST_TEST(m.find("did you mean gas.viscosity") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(scene_set_overrides_and_validates) {
  const Scene s = Scene::from_string("[gas]\ndensity = 1.2\n", "t.toml", {"gas.density=3.5", "scene.name=abc"});
  BOOST_TEST(s.real("gas.density") == 3.5);
  BOOST_TEST(s.string("scene.name") == "abc");
  const std::string m = message_of("", {"particles.restitution=0"});
  BOOST_TEST(m.find("command line") != std::string::npos, m);
  BOOST_TEST(m.find("particles.restitution") != std::string::npos, m);
  BOOST_TEST(message_of("", {"nonsense.key=1"}).find("unknown scene key") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(scene_wildcard_tables) {
  const Scene s = Scene::from_string(
      "[classes.inactive]\nfraction = 0.98\n[classes.active]\nfraction = 0.02\nheat_production = 3.3e7\n", "t.toml");
  const auto names = s.children("classes");
  BOOST_TEST(names.size() == 2u);
  BOOST_TEST(s.real("classes.active.heat_production") == 3.3e7);
  BOOST_TEST(s.real("classes.inactive.heat_production") == 0.0);
  const auto cls = particle_classes(s);
  BOOST_TEST(cls.size() == 2u);
  const auto n = class_counts(cls, 37225);
  BOOST_TEST(n[0] + n[1] == 37225);
}

BOOST_AUTO_TEST_CASE(class_fractions_must_sum_to_one) {
  const Scene s = Scene::from_string("[classes.a]\nfraction = 0.3\n[classes.b]\nfraction = 0.3\n", "t.toml");
  BOOST_CHECK_THROW(particle_classes(s), InputError);
  const Scene single = Scene::from_string("[particles]\nheat_production = 6.67e5\n", "t.toml");
  const auto c = particle_classes(single);
  BOOST_TEST(c.size() == 1u);
  BOOST_TEST(c[0].heat_production == 6.67e5);
}

BOOST_AUTO_TEST_CASE(class_counts_largest_remainder) {
  const std::vector<ParticleClass> c = {{"a", 1.0 / 3.0, 0}, {"b", 1.0 / 3.0, 0}, {"c", 1.0 / 3.0, 0}};
  const auto n = class_counts(c, 10);
  BOOST_TEST(n[0] + n[1] + n[2] == 10);
  for (long k : n) BOOST_TEST((k == 3 || k == 4));
}

BOOST_AUTO_TEST_CASE(schema_markdown_lists_every_key) {
  const std::string md = SceneSchema::instance().markdown();
  for (const auto& s : SceneSchema::instance().specs()) BOOST_TEST(md.find("`" + s.path + "`") != std::string::npos, s.path);
}

BOOST_AUTO_TEST_CASE(json_output) {
  Json j = Json::object();
  j["a"] = 1;
  j["b"] = 0.5;
  j["s"] = "x\"y\n";
  j["v"] = std::vector<double>{1.0, 2.0};
  j["nan"] = std::nan("");
  BOOST_TEST(j.dump(-1) == R"({"a":1,"b":0.5,"s":"x\"y\n","v":[1,2],"nan":null})");
}

BOOST_AUTO_TEST_CASE(json_read_back) {
  // What dump() writes, parse() reads back to the same text; hand-written JSON with every kind.
  Json j = Json::object();
  j["a"] = 1;
  j["b"] = -2.5e-7;
  j["s"] = "x\"y\n\\ \u00e9";
  j["v"] = std::vector<double>{1.0, 2.0};
  j["o"]["t"] = true;
  j["o"]["n"] = Json();
  const Json r = Json::parse(j.dump(2), "test");
  BOOST_TEST(r.dump(-1) == j.dump(-1));
  BOOST_TEST(r.at_path("o.t")->boolean());
  BOOST_TEST(r.at_path("b")->number() == -2.5e-7);
  BOOST_TEST(r.at_path("o.missing") == nullptr);
  BOOST_TEST(Json::parse(R"( {"k": [1, {"z": "\u0041"}], "e": []} )").at_path("k")->items()[1].find("z")->str() == "A");
  for (const char* bad : {"{", "[1,]", "{\"a\" 1}", "tru", "\"open", "1 2", "{\"a\":1,}"})
    BOOST_CHECK_EXCEPTION(Json::parse(bad, "bad.json"), InputError, [](const InputError& e) {
      return std::string(e.what()).find("bad.json: invalid JSON at byte") != std::string::npos;
    });
}

BOOST_AUTO_TEST_CASE(atomic_file_written_whole_or_not_at_all) {
  const std::string path = "atomic_test.txt";
  std::remove(path.c_str());
  {
    AtomicFile f(path);
    f.stream() << "partial";
    // destroyed without commit: nothing may appear
  }
  BOOST_TEST(!std::filesystem::exists(path));
  write_file_atomic(path, "whole\n");
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  BOOST_TEST(line == "whole");
  for (const auto& e : std::filesystem::directory_iterator("."))
    BOOST_TEST(e.path().filename().string().find(".tmp-") == std::string::npos);
  std::remove(path.c_str());
  BOOST_CHECK_THROW(write_file_atomic("/nonexistent-dir/x.txt", "x"), InputError);
}

BOOST_AUTO_TEST_CASE(gnuplot_quote_neutralises_commands) {
  BOOST_TEST(gnuplot_quote("it's") == "'it''s'");
  const std::string q = gnuplot_quote("`rm -rf /` @macro\nsystem('x')");
  BOOST_TEST(q.find('`') == std::string::npos);
  BOOST_TEST(q.find('@') == std::string::npos);
  BOOST_TEST(q.find('\n') == std::string::npos);
  // Inside a single-quoted gnuplot string, a lone ' would end it: all are doubled.
  BOOST_TEST(q == "'?rm -rf /? ?macro?system(''x'')'");
}

BOOST_AUTO_TEST_CASE(gnuplot_figure_with_hostile_title) {
  if (!gnuplot_available()) return;
  Figure f;
  f.title = "evil `touch hotbed_pwned` ' ; system('touch hotbed_pwned2') @x";
  f.series.push_back({"s'1", {1, 2, 3}, {1, 4, 9}});
  std::remove("hotbed_pwned");
  std::remove("hotbed_pwned2");
  BOOST_TEST(render_png(f, "hostile.png"));
  BOOST_TEST(std::filesystem::file_size("hostile.png") > 1000u);
  BOOST_TEST(!std::filesystem::exists("hotbed_pwned"));
  BOOST_TEST(!std::filesystem::exists("hotbed_pwned2"));
}

BOOST_AUTO_TEST_CASE(observed_order_of_known_sequence) {
  verification::ConvergenceStudy study("synthetic", "h", "L2", 2.0, 0.1);
  for (double h : {0.1, 0.05, 0.025}) {
    verification::LevelResult L;
    L.h = h;
    L.unknowns = static_cast<long>(1 / h);
    L.errors = {{"L2", 3.0 * h * h}, {"Linf", 5.0 * h}};
    study.add(L);
  }
  BOOST_TEST(study.observed() == 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(study.orders("Linf")[1] == 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(study.pass());
  const auto files = study.write("conv_out");
  BOOST_TEST(std::filesystem::exists("conv_out/synthetic_convergence.csv"));
  BOOST_TEST(study.to_json().find("observed_order") != nullptr);
}

BOOST_AUTO_TEST_CASE(vtk_files_are_complete) {
  const std::vector<double> x = {0, 1, 2}, y = {0, 0, 0}, z = {1, 2, 3}, T = {300, 310, 320};
  write_vtk_particles("p.vtp", x, y, z, {{"T_p", &T}}, {{"v", &x, &y, &z}});
  std::ifstream in("p.vtp");
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BOOST_TEST(all.find("NumberOfPoints=\"3\"") != std::string::npos);
  BOOST_TEST(all.find("Name=\"T_p\"") != std::string::npos);
  BOOST_TEST(all.rfind("</VTKFile>") != std::string::npos);
  const std::vector<double> eps(2 * 1 * 3, 0.5);
  const double origin[3] = {0, 0, 0};
  write_vtk_grid("g.vtr", 2, 1, 3, 0.1, 0.1, 0.1, origin, {{"eps_g", &eps}}, {});
  std::ifstream g("g.vtr");
  std::string grid((std::istreambuf_iterator<char>(g)), std::istreambuf_iterator<char>());
  BOOST_TEST(grid.find("WholeExtent=\"0 2 0 1 0 3\"") != std::string::npos);
  const std::vector<double> wrong(5, 0.0);
  BOOST_CHECK_THROW(write_vtk_grid("bad.vtr", 2, 1, 3, 0.1, 0.1, 0.1, origin, {{"eps_g", &wrong}}, {}), Error);
  BOOST_TEST(!std::filesystem::exists("bad.vtr"));
  write_pvd("series.pvd", {{0.0, "p.vtp"}, {0.1, "p&q.vtp"}});
  std::ifstream pv("series.pvd");
  std::string pvd((std::istreambuf_iterator<char>(pv)), std::istreambuf_iterator<char>());
  BOOST_TEST(pvd.find("p&amp;q.vtp") != std::string::npos);
}
