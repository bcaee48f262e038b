// hotbed tutorial t00 — scene files: what a scene says, how it is checked, what runs.
//
// What it shows
//   A hotbed scene is a TOML file. Every key it may hold is declared once in the code (type, unit,
//   default, allowed range or names; `hotbed scene keys` lists them), so a scene is checked
//   completely *before* anything runs: a typo, a negative diameter or a closure that does not exist
//   is refused with one message naming the file, the line, the key, the value and what is allowed.
//   The scene also names its physics, the "effects", and only those run. The API, step by step:
//     Scene::from_file(file, sets)   read, apply "key=value" overrides, validate every key
//     scene.real / .integer / ...    typed access; scene.has(key): given, or its default?
//     particle_classes, class_counts the [classes.*] tables and how many particles each gets
//     sim::check_scene(scene)        everything checkable before a step; returns the Pipeline
//     pipeline.explain()             the stages of one step and the effects acting at each
//     sim::Simulation(scene, pipeline)  builds what the effects need and places the particles
//   Builds on: nothing (the first tutorial). Next: t01 (closures, chosen by name in a scene).
//
// Sample runs
//   t00_scene_files                                 the scene beside this file (my_scene.toml)
//   t00_scene_files --check                         what CTest runs: exit 1 if a step misbehaves
//   t00_scene_files --set arrangement.count=1000    fewer particles: the class counts still add up
//   t00_scene_files --set classes.active.fraction=0.1 --set classes.inactive.fraction=0.9
//   t00_scene_files my_copy.toml                    your own copy of the scene
//
// The check (--check)
//   Each step must behave as the text says, judged against values the program works out on its
//   own: a key the file does not give reads the default declared in the schema; the class counts
//   add up to the particle count exactly and each lies within one particle of X_i N, and the
//   Simulation places as many particles of each class (counted by their heat production); an override
//   wins over the file; a gas grid is built exactly when the gas_flow effect is named; each of the
//   bad inputs of step 4 is refused with a message that names its key. Exit 1 if any step fails.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/particle_classes.h"
#include "lib/core/scene.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "lib/sim/check.h"
#include "lib/sim/effects.h"
#include "lib/sim/simulation.h"
#include "lib/sim/state.h"
#include "tutorials/common/scene_cli.h"

using namespace hotbed;

namespace {

// A step of the tutorial either behaves as the text says or counts as a failure for --check.
int failures = 0;
void expect(bool ok, const std::string& what) {
  std::cout << (ok ? "   [ok] " : "   [NOT AS EXPECTED] ") << what << "\n";
  if (!ok) ++failures;
}

// ---- 1. What the scene says ----------------------------------------------------------------------
// Typed access never guesses: a key absent from the file yields the default its declaration states,
// and scene.has() tells the two apart. The default is read here a second way, from the schema's
// declaration itself (SceneSchema::find), to show they are the same value.
void show_values(const Scene& scene) {
  std::cout << "1. What " << scene.source_name() << " says\n   name: " << scene.string("scene.name") << "\n";
  for (const std::string key : {"particles.diameter", "particles.density", "particles.friction", "gas.density"}) {
    const KeySpec* spec = SceneSchema::instance().find(key);
    std::printf("   %-20s = %-10g %-8s %s\n", key.c_str(), scene.real(key), spec->unit.c_str(),
                scene.has(key) ? "(given)" : ("(default " + spec->default_toml + ")").c_str());
    if (!scene.has(key)) expect(scene.real(key) == std::stod(spec->default_toml), key + " reads its declared default");
  }
}

// Particle classes: [classes.NAME] tables with a number fraction and a heat production. The count
// of each is floor(X_i N) plus one for the classes with the largest remainders, so that the counts
// add up to N exactly (class_counts); checked here against X_i N itself.
void show_classes(const Scene& scene) {
  const auto classes = particle_classes(scene);
  const long N = scene.integer("arrangement.count");
  const auto counts = class_counts(classes, N);
  long sum = 0;
  double off = 0.0;
  std::printf("   %zu classes (read in sorted name order: TOML tables are maps), of N = %ld particles:\n", classes.size(), N);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    std::printf("     %-10s fraction %-6g q = %-9g W/m^3: %ld particles (X N = %.2f)\n", classes[i].name.c_str(),
                classes[i].fraction, classes[i].heat_production, counts[i], classes[i].fraction * N);
    sum += counts[i];
    off = std::max(off, std::fabs(counts[i] - classes[i].fraction * N));
  }
  expect(sum == N, "the class counts add up to N exactly");
  expect(off < 1.0, "each class count lies within one particle of X_i N");
}

// ---- 2. What runs --------------------------------------------------------------------------------
// sim::check_scene builds the Pipeline from physics.effects, refuses an effect whose prerequisites
// are not named, and checks everything else that can be known before a step (time steps against
// their stability limits, the particles fitting in the box, ...). Only the named effects run.
sim::Pipeline show_pipeline(const Scene& scene) {
  std::cout << "\n2. What runs (sim::check_scene, pipeline.explain())\n";
  sim::Pipeline pipeline = sim::check_scene(scene);
  std::cout << pipeline.explain();
  const auto named = scene.strings("physics.effects");
  const bool gas_named = std::find(named.begin(), named.end(), "gas_flow") != named.end();
  expect(pipeline.gas() == gas_named, gas_named ? "gas_flow is named: a gas grid is built"
                                                : "gas_flow is not named: no gas grid is built");
  return pipeline;
}

// ---- 3. Overrides --------------------------------------------------------------------------------
// `--set key=value` changes any key for one run, validated exactly like the file; a later --set
// wins over an earlier one, and every --set over the file.
void show_override(const std::string& file, std::vector<std::string> sets) {
  std::cout << "\n3. Overrides\n";
  sets.push_back("particles.density=2500");
  const Scene denser = Scene::from_file(file, sets);
  std::cout << "   --set particles.density=2500 gives " << denser.real("particles.density") << " kg/m^3\n";
  expect(denser.real("particles.density") == 2500.0, "the override takes effect");
}

// ---- 4. Refusals ---------------------------------------------------------------------------------
// Each bad input gets one message with its file (or the --set that brought it), line, key, value and
// what is allowed. `hotbed run` and `hotbed scene check` print the same messages and exit with 2.
std::string refusal(const std::string& file, const std::string& text, const std::vector<std::string>& sets) {
  try {
    const Scene s = text.empty() ? Scene::from_file(file, sets) : Scene::from_string(text, "bad_scene.toml", sets);
    sim::check_scene(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void show_refusals(const std::string& file, const std::vector<std::string>& sets) {
  std::cout << "\n4. Bad input is refused before anything runs\n";
  struct Bad {
    std::string text;                // a scene held in memory; empty: the scene file with one more --set
    std::string set, key;
  };
  const std::vector<Bad> bad = {
      {"", "particles.diameter=-1e-3", "particles.diameter"},
      {"", "gas.viscosty=1e-5", "gas.viscosty"},
      {"", "particles.restitution=1.5", "particles.restitution"},
      {"", "closures.drag=stokes", "closures.drag"},
      {"", "physics.effects=[\"contacts\"]", "physics.effects"},
      {"", "classes.active.fraction=0.5", "classes"},
      {"", "time.dt_dem=0", "time.dt_dem"},
      {"[gas]\nviscosty = 1e-5\n", "", "gas.viscosty"},
      {"[particles]\ndiameter = \"1 mm\"\n", "", "particles.diameter"},
  };
  for (const auto& b : bad) {
    std::vector<std::string> s = sets;
    if (!b.set.empty()) s.push_back(b.set);
    const std::string msg = refusal(file, b.text, s);
    std::cout << "   " << (b.set.empty() ? "a file with " + b.key : "--set " + b.set) << ":\n     "
              << (msg.empty() ? "(accepted!)" : msg) << "\n";
    expect(!msg.empty() && msg.find(b.key) != std::string::npos, "refused, naming " + b.key);
  }
}

// ---- 5. The bed the scene builds ------------------------------------------------------------------
// sim::Simulation builds what the named effects need and places the particles (arrangement.*: a
// lattice by default), each with its class's heat production; no step is taken here. The picture
// shows the particles of the front tenth of the depth (all of them would hide one another) in the
// x-z plane, coloured by heat production: the 2 % active ones are spread through the bed. The check
// counts the particles of each class the Simulation made, all of them, against class_counts.
void draw_bed(const Scene& scene, const sim::Pipeline& pipeline, const std::string& png) {
  std::cout << "\n5. The bed the scene builds (sim::Simulation, before its first step)\n";
  const sim::Simulation simulation(scene, pipeline, &std::cerr);
  const auto& ps = simulation.state().particles->dem->particles();
  const auto classes = particle_classes(scene);
  const auto counts = class_counts(classes, static_cast<long>(ps.size()));
  MapFigure f;
  f.kind = MapFigure::Kind::points;
  f.title = scene.string("scene.name") + ": particles with y < D/10 before the first step, colour: q [W/m^3]";
  f.point_size = 0.6;
  const auto size = scene.reals("domain.size");
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.position[i].y < 0.1 * size[1])
      f.x.push_back(ps.position[i].x), f.y.push_back(ps.position[i].z), f.v.push_back(ps.heat_production[i]);
  f.xrange = {0.0, size[0]};
  double top = 0.0;
  for (const auto& p : ps.position) top = std::max(top, p.z);
  f.yrange = {0.0, std::max(1.2 * top, 1e-3)};
  const bool drawn = render_maps_png({f}, 1, 1, png, 1000, 700);
  std::printf("   %zu particles placed, highest centre at z = %.4g m; %zu of them in the picture%s\n", ps.size(), top,
              f.x.size(), drawn ? (", " + png).c_str() : "");
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const long n = static_cast<long>(std::count(ps.heat_production.begin(), ps.heat_production.end(), classes[c].heat_production));
    std::printf("   particles with q = %g W/m^3: %ld (class %s: %ld)\n", classes[c].heat_production, n, classes[c].name.c_str(),
                counts[c]);
    expect(n == counts[c], "the simulation made " + std::to_string(counts[c]) + " particles of class " + classes[c].name);
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options ------------------------------------------------------------------------------
    // The command line t09-t13 share (tutorials/common/scene_cli.h): the scene file (default: the
    // one beside this source), --set key=value, --output, --check.
    CLI::App app{"t00: scene files: what a scene says, how it is checked, what runs"};
    tutorials::SceneCli cli;
    tutorials::add_scene_options(app, cli, T00_SCENE_FILE, "exit 1 unless every step behaves as described");
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t00", {});

    // ---- Set up: read and validate the scene ----------------------------------------------------
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    show_values(scene);
    show_classes(scene);

    // ---- The pipeline, an override, the refusals ------------------------------------------------
    const sim::Pipeline pipeline = show_pipeline(scene);
    show_override(cli.scene_file, cli.sets);
    show_refusals(cli.scene_file, cli.sets);
    const std::string out = cli.output.empty() ? scene.string("output.directory") : cli.output;
    make_directories(out);
    draw_bed(scene, pipeline, out + "/bed.png");

    // ---- Output: the scene as it was read, after the overrides ----------------------------------
    // scene.to_toml() is what `hotbed run` copies into its output directory beside the results, so
    // that a run's directory says what ran. Written whole or not at all (a temporary name, renamed).
    write_file_atomic(out + "/scene_as_read.toml", scene.to_toml());
    std::cout << "\nwrote " << out << "/scene_as_read.toml (the scene after the overrides)\n";

    std::cout << "\ncheck: " << (failures ? std::to_string(failures) + " step(s) did not behave as described: FAIL"
                                          : "every step behaved as described: PASS")
              << "\n";
    return cli.check && failures ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t00_scene_files: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t00_scene_files: internal error: " << e.what() << "\n";
    return 3;
  }
}
