// hotbed <-> LIGGGHTS (docs/scale-out.md): the exported deck, the liggghts_dump arrangement, and the
// proof that the exported case is the same case.
//
//   dump_reader   (unit)      read_liggghts_dump: snapshots, chosen timestep, sorting by id, types
//                             as classes, and every bad-data message (file, line, column, value, allowed)
//   export_deck   (unit)      export_liggghts: what the deck and the data file say, the data file read
//                             back to the bit, refusals (exit 2), sanitized scene text, whole-or-nothing
//   roundtrip     (interop)   export -> LIGGGHTS run 0 steps -> its dump read back by the
//                             liggghts_dump arrangement: the same particles bit for bit
//   settle_serial (interop)   the small settling bed (tests/interop/data/settle_small.toml) in hotbed
//                             and in LIGGGHTS serial: coordination, bed height, kinetic energy
//   settle_mpi2   (interop)   the same with LIGGGHTS on 2 MPI ranks (exit 77 = skipped, only if
//                             mpirun is missing or cannot start 2 ranks)
#define BOOST_TEST_MODULE interop
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/dem/arrangement.h"
#include "lib/interop/liggghts_export.h"
#include "lib/sim/check.h"
#include "lib/sim/simulation.h"
#include "tests/interop/interop_test_util.h"

using namespace hotbed;
using namespace hotbed::interop_test;
namespace fs = std::filesystem;

namespace {

dem::Arrangement read_dump(const fs::path& file, long timestep = -1, std::vector<std::string> classes = {},
                           double box = 0.01, double max_overlap = 0.0) {
  dem::LiggghtsDumpSpec s;
  s.file = file.string();
  s.box = {{0, 0, 0}, {box, box, box}};
  s.timestep = timestep;
  s.class_names = std::move(classes);
  s.max_overlap = max_overlap;
  return dem::read_liggghts_dump(s);
}

const char* kHead = "ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff ff\n0 0.01\n0 0.01\n0 0.01\n";

std::string head(int step, int n) {
  char buf[200];
  std::snprintf(buf, sizeof buf, kHead, step, n);
  return buf;
}

// ---- the comparison measures, computed here from positions and velocities (the same function
// for both codes, independent of either code's own diagnostics) ----

struct Measures {
  double coordination = 0.0;  ///< 2 (touching pairs) / N
  double bed_height = 0.0;    ///< max(z + r) [m]
  double mean_z = 0.0;        ///< mean centre height [m]
  double kinetic = 0.0;       ///< sum m v^2 / 2 [J], m = rho pi d^3 / 6
};

Measures measure(const std::vector<std::array<double, 3>>& x, const std::vector<double>& d,
                 const std::vector<std::array<double, 3>>& v, double rho) {
  Measures m;
  const std::size_t n = x.size();
  double dmax = 0.0;
  for (double di : d) dmax = std::max(dmax, di);
  std::map<std::array<long, 3>, std::vector<std::size_t>> cells;
  auto key = [&](const std::array<double, 3>& p) {
    return std::array<long, 3>{static_cast<long>(std::floor(p[0] / dmax)), static_cast<long>(std::floor(p[1] / dmax)),
                               static_cast<long>(std::floor(p[2] / dmax))};
  };
  for (std::size_t i = 0; i < n; ++i) cells[key(x[i])].push_back(i);
  long pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = key(x[i]);
    for (long a = -1; a <= 1; ++a)
      for (long b = -1; b <= 1; ++b)
        for (long c = -1; c <= 1; ++c) {
          const auto it = cells.find({k[0] + a, k[1] + b, k[2] + c});
          if (it == cells.end()) continue;
          for (std::size_t j : it->second) {
            if (j <= i) continue;
            const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
            const double rs = 0.5 * (d[i] + d[j]);
            if (dx * dx + dy * dy + dz * dz < rs * rs) ++pairs;
          }
        }
    m.bed_height = std::max(m.bed_height, x[i][2] + 0.5 * d[i]);
    m.mean_z += x[i][2] / static_cast<double>(n);
    const double mass = rho * std::numbers::pi * d[i] * d[i] * d[i] / 6.0;
    m.kinetic += 0.5 * mass * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
  }
  m.coordination = 2.0 * static_cast<double>(pairs) / static_cast<double>(n);
  return m;
}

Measures measure(const dem::Arrangement& a, double rho) { return measure(a.position, a.diameter, a.velocity, rho); }

Measures measure(const dem::ParticleSet& ps, double rho) {
  std::vector<std::array<double, 3>> x, v;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    x.push_back({ps.position[i].x, ps.position[i].y, ps.position[i].z});
    v.push_back({ps.velocity[i].x, ps.velocity[i].y, ps.velocity[i].z});
  }
  return measure(x, ps.diameter, v, rho);
}

/// Run LIGGGHTS on the exported deck in `dir` (ranks = 1: serial). Returns the exit status.
int run_liggghts(const fs::path& dir, int ranks, long steps) {
  std::string cmd = "cd '" + dir.string() + "' && ";
  // As root in CI, and on a machine with fewer free cores than ranks: idle ranks yield the CPU
  // instead of spinning (without it 2 ranks on a loaded 2-core machine ran 3x slower).
  if (ranks > 1)
    cmd += "mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -np " + std::to_string(ranks) + " ";
  cmd += "liggghts -in in.hotbed -var nsteps " + std::to_string(steps);
  // A shallow bed split along z (LIGGGHTS' choice for a tall box) leaves the upper rank empty once
  // the bed has settled; split along x so that both ranks hold particles and exchange ghosts.
  if (ranks > 1) cmd += " -var px " + std::to_string(ranks) + " -var py 1 -var pz 1";
  cmd += " -log log.liggghts > screen.liggghts 2>&1";
  return std::system(cmd.c_str());
}

/// What the comparison demands (docs/scale-out.md, "Agreement", says why).
struct Tolerances {
  long ke_until = 0;          ///< kinetic energy compared at steps <= this (the deterministic phase)
  double ke_rel = 0.0;        ///< |KE_h / KE_l - 1|
  long late_from = 0;         ///< coordination, heights compared at steps >= this
  double dz = 0.0;            ///< |Z_h - Z_l|
  double dh_over_d = 0.0;     ///< |h_h - h_l| / d, h = max(z + r)
  double mean_z_rel = 0.0;    ///< |zmean_h / zmean_l - 1|
  double settled = 0.0;       ///< > 0: both codes' KE at steps >= late_from below this fraction of their peak KE
};

/// A scene of tests/interop/data in hotbed (the `hotbed run` Simulation) and, exported, in LIGGGHTS
/// on `ranks` MPI ranks, compared every dump (1,000 steps). Prints the table; checks `tol`.
void compare_settling(const std::string& scene_file, int ranks, const Tolerances& tol,
                      const std::vector<std::string>& sets = {}) {
  BOOST_REQUIRE_MESSAGE(have("liggghts"), "liggghts is not installed (scripts/install-deps.sh installs it)");
  const Scene scene = Scene::from_file(kData + scene_file, sets);
  const double rho = scene.real("particles.density"), d = scene.real("particles.diameter");
  const auto ex = interop::export_liggghts(scene);
  const fs::path dir = fresh_dir("settle" + std::to_string(ranks));
  interop::write_export_directory(ex.files, (dir / "case").string(), false);
  const long steps = ex.steps, every = ex.dump_every;
  BOOST_REQUIRE_EQUAL(every, 1000);
  const int rc = run_liggghts(dir / "case", ranks, steps);
  BOOST_REQUIRE_MESSAGE(rc == 0, "LIGGGHTS failed (" << rc << "): " << read(dir / "case" / "screen.liggghts"));
  const std::string log = read(dir / "case" / "log.liggghts");
  if (ranks > 1)
    BOOST_REQUIRE_MESSAGE(log.find(std::to_string(ranks) + " by 1 by 1 MPI processor grid") != std::string::npos,
                          "LIGGGHTS did not split the box over " << ranks << " ranks");
  BOOST_REQUIRE_MESSAGE(log.find("on " + std::to_string(ranks) + " procs for " + std::to_string(steps) + " steps") != std::string::npos,
                        "LIGGGHTS did not run " << steps << " steps on " << ranks << " ranks: " << log.substr(log.size() > 2000 ? log.size() - 2000 : 0));

  const sim::Pipeline pipe = sim::check_scene(scene);
  sim::Simulation sim(scene, pipe, nullptr);
  std::ostringstream table;
  table << scene_file;
  for (const auto& x : sets) table << " --set " << x;
  table << ", " << ex.particles << " particles, LIGGGHTS on " << ranks << " rank(s)\n"
        << " step   Z_hotbed Z_liggghts   h_hotbed h_liggghts [mm]   zmean_h zmean_l [mm]   KE_hotbed  KE_liggghts [J]\n";
  double worst_ke = 0.0, worst_z = 0.0, worst_h = 0.0, worst_mz = 0.0, peak_h = 0.0, peak_l = 0.0, late_h = 0.0, late_l = 0.0;
  for (long s = every; s <= steps; s += every) {
    while (sim.steps() < s) sim.step();
    const Measures h = measure(sim.state().particles->dem->particles(), rho);
    const dem::Arrangement la = read_dump(dir / "case" / "dump.hotbed", s, {}, 1.0, 1e-3);
    BOOST_REQUIRE_EQUAL(la.size(), static_cast<std::size_t>(ex.particles));
    const Measures l = measure(la, rho);
    char row[256];
    std::snprintf(row, sizeof row, "%6ld  %7.4f  %7.4f    %8.4f  %8.4f       %7.4f %7.4f    %10.4e %10.4e\n", s, h.coordination,
                  l.coordination, 1e3 * h.bed_height, 1e3 * l.bed_height, 1e3 * h.mean_z, 1e3 * l.mean_z, h.kinetic, l.kinetic);
    table << row;
    peak_h = std::max(peak_h, h.kinetic);
    peak_l = std::max(peak_l, l.kinetic);
    if (s <= tol.ke_until) worst_ke = std::max(worst_ke, std::abs(h.kinetic / l.kinetic - 1.0));
    if (s >= tol.late_from) {
      worst_z = std::max(worst_z, std::abs(h.coordination - l.coordination));
      worst_h = std::max(worst_h, std::abs(h.bed_height - l.bed_height));
      worst_mz = std::max(worst_mz, std::abs(h.mean_z / l.mean_z - 1.0));
      late_h = std::max(late_h, h.kinetic);
      late_l = std::max(late_l, l.kinetic);
    }
  }
  table << "worst: KE rel " << worst_ke << " (steps <= " << tol.ke_until << ", tol " << tol.ke_rel << "); from step " << tol.late_from
        << ": |dZ| " << worst_z << " (tol " << tol.dz << "), |dh|/d " << worst_h / d << " (tol " << tol.dh_over_d
        << "), mean-z rel " << worst_mz << " (tol " << tol.mean_z_rel << "), late KE / peak KE " << late_h / peak_h << " hotbed, "
        << late_l / peak_l << " LIGGGHTS\n";
  std::cout << table.str();
  std::cout.flush();
  BOOST_CHECK_LE(worst_ke, tol.ke_rel);
  BOOST_CHECK_LE(worst_z, tol.dz);
  BOOST_CHECK_LE(worst_h, tol.dh_over_d * d);
  BOOST_CHECK_LE(worst_mz, tol.mean_z_rel);
  if (tol.settled > 0.0) {
    BOOST_CHECK_LE(late_h, tol.settled * peak_h);
    BOOST_CHECK_LE(late_l, tol.settled * peak_l);
  }
  fs::remove_all(dir);
}

/// The lattice bed: it compresses and its columns start to buckle; the two codes stay close
/// throughout (0.1 s).
const Tolerances kLattice{.ke_until = 4000, .ke_rel = 2e-2, .late_from = 0, .dz = 0.1, .dh_over_d = 0.01, .mean_z_rel = 1e-3};
/// The poured bed: free fall (deterministic), impact and packing (chaotic), rest.
const Tolerances kPour{.ke_until = 4000, .ke_rel = 1e-2, .late_from = 13000, .dz = 0.15, .dh_over_d = 0.5, .mean_z_rel = 1e-2,
                       .settled = 1e-4};

}  // namespace

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(dump_reader)

BOOST_AUTO_TEST_CASE(snapshots_sorting_types) {
  const fs::path dir = fresh_dir("dump");
  const fs::path f = dir / "dump.txt";
  write(f, head(0, 2) + "ITEM: ATOMS id type x y z vx vy vz radius mass\n" +
               "2 2 0.003 0.002 0.001 0.5 0 -1 0.0005 1e-6\n1 1 0.001 0.002 0.001 0 0 0 0.0005 1e-6\n" + head(100, 2) +
               "ITEM: ATOMS id type x y z vx vy vz radius mass\n" +
               "1 1 0.0011 0.002 0.001 0 0 0 0.0005 1e-6\n2 2 0.0031 0.002 0.001 0.25 0 -1 0.0005 1e-6\n");
  const auto last = read_dump(f, -1, {"a", "b"});
  BOOST_REQUIRE_EQUAL(last.size(), 2u);
  BOOST_CHECK_EQUAL(last.position[0][0], 0.0011);
  BOOST_CHECK_EQUAL(last.velocity[1][0], 0.25);
  BOOST_CHECK_EQUAL(last.diameter[0], 0.001);
  BOOST_CHECK_EQUAL(last.class_index[1], 1);
  const auto first = read_dump(f, 0, {"a", "b"});
  BOOST_CHECK_EQUAL(first.position[0][0], 0.001);  // sorted by id: id 1 first although written second
  BOOST_CHECK_EQUAL(first.position[1][0], 0.003);
  BOOST_CHECK_EQUAL(first.velocity[1][2], -1.0);
  // diameter instead of radius, no velocities, no type
  write(f, head(5, 1) + "ITEM: ATOMS x y z diameter id\n0.005 0.005 0.005 0.002 7\n");
  const auto one = read_dump(f);
  BOOST_CHECK_EQUAL(one.diameter[0], 0.002);
  BOOST_CHECK(one.velocity.empty());
  BOOST_CHECK(one.class_index.empty());
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(bad_data) {
  const fs::path dir = fresh_dir("dumpbad");
  const fs::path f = dir / "d.dump";
  const std::string atoms = "ITEM: ATOMS id type x y z radius\n";
  struct Case {
    std::string text, expect;
    long timestep = -1;
  };
  const std::vector<Case> cases = {
      {head(0, 1) + atoms + "1 1 0.005 abc 0.005 0.0005\n", "d.dump:10: column 'y' (column 4) = 'abc': not a number (allowed: a finite real number, in m)"},
      {head(0, 1) + atoms + "1 1 0.005 0.005 0.005 -0.0005\n", "d.dump:10: column 'radius' (column 6) = '-0.0005': non-positive radius (allowed: radius > 0, in m)"},
      {head(0, 1) + atoms + "1 1 0.005 0.0098 0.005 0.0005\n", "d.dump:10: column 'y' (column 4) = '0.0098': particle of diameter 0.001 m reaches outside the box (allowed: 0.0005 <= y <= 0.0095 m)"},
      {head(0, 1) + atoms + "1 1 0.005 0.005 0.005\n", "d.dump:10: row has 5 columns, ITEM: ATOMS (line 9) names 6 (allowed: exactly 6 space-separated values)"},
      {head(0, 2) + atoms + "1 1 0.005 0.005 0.005 0.0005\n2 1 0.0055 0.005 0.005 0.0005\n", "d.dump:11: columns x,y,z = [0.0055, 0.005, 0.005]: particle overlaps the particle of line 10 by 0.0005 m (allowed: overlap <= arrangement.max_overlap = 0 m)"},
      {head(0, 2) + atoms + "1 1 0.002 0.005 0.005 0.0005\n1 1 0.007 0.005 0.005 0.0005\n", "d.dump:11: column 'id' (column 1) = '1': id already used on line 10 (allowed: each atom id once per snapshot)"},
      {head(0, 1) + atoms + "0 1 0.005 0.005 0.005 0.0005\n", "d.dump:10: column 'id' (column 1) = '0': not a positive integer (allowed: a positive integer atom id)"},
      {head(0, 1) + atoms + "1 3 0.005 0.005 0.005 0.0005\n", "d.dump:10: column 'type' (column 2) = '3': not a particle type of this scene (allowed: atom type 1 (the scene declares no classes"},
      {head(0, 1) + "ITEM: ATOMS id type x y radius\n1 1 0.005 0.005 0.0005\n", "d.dump:9: ITEM: ATOMS lacks column 'z'"},
      {head(0, 1) + "ITEM: ATOMS id type x y z\n1 1 0.005 0.005 0.005\n", "d.dump:9: ITEM: ATOMS has neither 'radius' nor 'diameter'"},
      {head(0, 1) + "ITEM: ATOMS id x y z vx radius\n1 0.005 0.005 0.005 0 0.0005\n", "d.dump:9: ITEM: ATOMS has only some of vx, vy, vz (allowed: all three or none)"},
      {head(0, 1) + "ITEM: ATOMS id x y z x radius\n1 0.005 0.005 0.005 0 0.0005\n", "d.dump:9: column 5 of ITEM: ATOMS = 'x': column given twice (allowed: each name once)"},
      {head(0, 2) + atoms + "1 1 0.005 0.005 0.005 0.0005\n", "d.dump:10: the file ends after 1 of the 2 atom rows of timestep 0 (line 9)"},
      {head(0, 1) + atoms + "1 1 0.005 0.005 0.005 0.0005\n" + head(10, 1) + atoms + "1 1 0.005 0.005 0.005 0.0005\n",
       "d.dump: key 'arrangement.timestep' = 5: no snapshot of that timestep in the file (allowed: -1 for the last, or one of 0, 10)", 5},
      {"ITEM: TIMESTEP\nx1\n", "d.dump:2: value of ITEM: TIMESTEP = 'x1': not a non-negative integer (allowed: one integer)"},
      {"hello\n", "d.dump:1: line 'hello' where an ITEM: line was expected"},
      {"ITEM: BONDS\n", "d.dump:1: unknown item 'ITEM: BONDS'"},
      {"", "d.dump: no snapshot (no ITEM: ATOMS block) in the file"},
      {head(0, 0) + atoms, "d.dump:1: timestep 0 has no atoms (allowed: at least one particle)"},
  };
  for (const auto& c : cases) {
    write(f, c.text);
    const std::string msg = input_error([&] { read_dump(f, c.timestep); });
    BOOST_TEST_CONTEXT(c.expect) { BOOST_CHECK_MESSAGE(msg.find(c.expect) != std::string::npos, "got: " << msg); }
  }
  // not a regular file
  BOOST_CHECK_NE(input_error([&] { read_dump(dir); }).find("must be a regular file (this is a directory)"), std::string::npos);
  BOOST_CHECK_NE(input_error([&] { read_dump(dir / "missing"); }).find("cannot open the particle file"), std::string::npos);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(scene_arrangement) {
  // The scene key arrangement.type = "liggghts_dump": file relative to the scene, timestep, count.
  const fs::path dir = fresh_dir("dumpscene");
  write(dir / "bed.dump", head(0, 2) + "ITEM: ATOMS id type x y z radius\n1 1 0.002 0.005 0.005 0.0005\n2 1 0.007 0.005 0.005 0.0005\n");
  write(dir / "s.toml", "[domain]\nsize = [0.01, 0.01, 0.01]\n[arrangement]\ntype = \"liggghts_dump\"\nfile = \"bed.dump\"\n");
  const Scene s = Scene::from_file((dir / "s.toml").string());
  const auto a = dem::build_arrangement(s);
  BOOST_CHECK_EQUAL(a.size(), 2u);
  BOOST_CHECK_NE(a.description.find("liggghts_dump: 2 particles of timestep 0"), std::string::npos);
  const Scene s3 = Scene::from_file((dir / "s.toml").string(), {"arrangement.count=3"});
  BOOST_CHECK_NE(input_error([&] { dem::build_arrangement(s3); }).find("holds 2 particles"), std::string::npos);
  const Scene s5 = Scene::from_file((dir / "s.toml").string(), {"arrangement.timestep=5"});
  BOOST_CHECK_NE(input_error([&] { dem::build_arrangement(s5); }).find("no snapshot of that timestep"), std::string::npos);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(export_deck)

BOOST_AUTO_TEST_CASE(deck_and_data) {
  const Scene scene = Scene::from_file(kData + "settle_small.toml");
  const auto ex = interop::export_liggghts(scene);
  BOOST_CHECK_EQUAL(ex.particles, 1000);
  BOOST_CHECK_EQUAL(ex.steps, 10000);
  BOOST_CHECK_EQUAL(ex.dump_every, 1000);
  BOOST_REQUIRE_EQUAL(ex.files.size(), 3u);
  const std::string& in = ex.files[0].content;
  for (const char* line :
       {"processors      ${px} ${py} ${pz}", "variable px index *", "boundary        ff ff ff", "read_data       data.hotbed",
        "fix m1 all property/global youngsModulus peratomtype 500000 500000",
        "fix m3 all property/global coefficientRestitution peratomtypepair 2 0.59999999999999998 0.59999999999999998",
        "pair_style      gran model hertz tangential history", "timestep        1.0000000000000001e-05",
        "fix wall_z_min all wall/gran model hertz tangential history primitive type 2 zplane 0",
        "fix wall_x_max all wall/gran model hertz tangential history primitive type 2 xplane 0.02",
        "fix gravi all gravity 9.8100000000000005 vector 0 0 -1", "fix integr all nve/sphere",
        "dump            dmp all custom ${dumpevery} dump.hotbed id type x y z vx vy vz radius",
        "variable nsteps    index 10000"})
    BOOST_CHECK_MESSAGE(in.find(line) != std::string::npos, "deck lacks: " << line);
  // The data file read back: every position, to the bit.
  const auto arr = dem::build_arrangement(scene);
  std::istringstream data(ex.files[1].content);
  std::string line;
  while (std::getline(data, line) && line != "Atoms") {
  }
  std::getline(data, line);
  std::size_t n = 0, exact = 0;
  while (std::getline(data, line) && !line.empty()) {
    std::istringstream ls(line);
    long id, type;
    double dd, rho, x, y, z;
    ls >> id >> type >> dd >> rho >> x >> y >> z;
    const auto& p = arr.position[static_cast<std::size_t>(id - 1)];
    exact += (x == p[0] && y == p[1] && z == p[2] && dd == arr.diameter[static_cast<std::size_t>(id - 1)]);
    ++n;
  }
  BOOST_CHECK_EQUAL(n, 1000u);
  BOOST_CHECK_EQUAL(exact, 1000u);
  // What LIGGGHTS does not get is listed; a DEM-only scene still lists hotbed's outputs.
  BOOST_CHECK_NE(ex.files[2].content.find("## Not carried over"), std::string::npos);
  BOOST_CHECK_NE(ex.files[2].content.find("mpirun -np 4 liggghts -in in.hotbed"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(gas_scene_lists_what_is_missing) {
  const Scene scene = Scene::from_file(std::string(HOTBED_SOURCE_DIR) + "/scenes/paper/bubbling_h05_u05.toml",
                                       {"time.end=0.0002"});
  const auto ex = interop::export_liggghts(scene);
  std::string all;
  for (const auto& s : ex.not_carried) all += s + "\n";
  for (const char* e : {"gas_flow:", "drag:", "interphase_heat:", "particle_energy:", "heat_production:", "porosity:",
                        "pressure_gradient_force:", "gas_energy:"})
    BOOST_CHECK_MESSAGE(all.find(e) != std::string::npos, "not listed: " << e);
  BOOST_CHECK_NE(ex.files[2].content.find("gas_flow: the gas"), std::string::npos);
  BOOST_CHECK_EQUAL(ex.steps, 20);  // 1 gas step of 2e-4 s = 20 DEM steps of 1e-5 s
}

BOOST_AUTO_TEST_CASE(refusals) {
  const std::string f = kData + "settle_small.toml";
  auto msg = [&](std::vector<std::string> sets) {
    return input_error([&] { interop::export_liggghts(Scene::from_file(f, sets)); });
  };
  BOOST_CHECK_NE(msg({"dem.planes.tilted.point=[0,0,0.001]", "dem.planes.tilted.normal=[0,1,1]"})
                     .find("plane wall 'tilted' is not perpendicular to an axis"),
                 std::string::npos);
  BOOST_CHECK_NE(msg({"dem.planes.shelf.point=[0,0,0.003]", "dem.planes.shelf.normal=[0,0,1]"}).find("lies behind plane wall 'shelf'"),
                 std::string::npos);
  BOOST_CHECK_NE(msg({"physics.effects=[\"particle_energy\"]"}).find("does not name particle_motion"), std::string::npos);
  BOOST_CHECK_NE(msg({"physics.effects=[\"particle_motion\",\"gravity\"]"}).find("does not name contacts"), std::string::npos);
  BOOST_CHECK_NE(msg({"particles.poisson_ratio=-0.2"}).find("LIGGGHTS 3.8 refuses poissonsRatio <= 0"), std::string::npos);
  BOOST_CHECK_NE(msg({"time.dt_dem=1e-4"}).find("Rayleigh"), std::string::npos);  // what hotbed run refuses
  // an axis-aligned extra plane with every particle in front of it is exported
  const auto ok = interop::export_liggghts(Scene::from_file(f, {"dem.planes.roof.point=[0,0,0.03]", "dem.planes.roof.normal=[0,0,-1]"}));
  BOOST_CHECK_NE(ok.files[0].content.find("fix wall_roof all wall/gran model hertz tangential history primitive type 2 zplane 0.029999999999999999"),
                 std::string::npos);
  // no rotation -> fix nve; open faces -> boundary m; linear law -> hooke with characteristicVelocity
  const auto nr = interop::export_liggghts(Scene::from_file(
      f, {"physics.effects=[\"particle_motion\",\"gravity\",\"contacts\"]", "dem.box_walls=[\"z_min\",\"x_min\",\"x_max\",\"y_min\",\"y_max\"]",
          "contact.model=linear_spring_dashpot", "contact.characteristic_velocity=0.5"}));
  const std::string& in = nr.files[0].content;
  BOOST_CHECK_NE(in.find("fix integr all nve "), std::string::npos);
  BOOST_CHECK_NE(in.find("boundary        ff ff fm"), std::string::npos);
  BOOST_CHECK_NE(in.find("pair_style      gran model hooke tangential history"), std::string::npos);
  BOOST_CHECK_NE(in.find("characteristicVelocity scalar 0.5"), std::string::npos);
  BOOST_CHECK_EQUAL(in.find("wall_z_max"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(scene_text_cannot_inject_commands) {
  BOOST_CHECK_EQUAL(interop::liggghts_comment_text("a\nshell rm -rf /"), "a_shell rm -rf /");
  BOOST_CHECK_EQUAL(interop::liggghts_comment_text("x &"), "x _");
  BOOST_CHECK_EQUAL(interop::liggghts_comment_text("${v} \"q\" 'q' #c"), "__v_ _q_ _q_ _c");
  const fs::path dir = fresh_dir("inject");
  std::string text = read(kData + "settle_small.toml");
  text.replace(text.find("name = \"settle_small\""), 21, "name = \"x &\"\ndescription = \"line\\nrun 1000000\\nshell touch /tmp/pwned &\"");
  text.erase(text.find("description = \"1000"), text.find('\n', text.find("description = \"1000")) - text.find("description = \"1000") + 1);
  write(dir / "evil.toml", text);
  const auto ex = interop::export_liggghts(Scene::from_file((dir / "evil.toml").string()));
  for (const auto& f : ex.files) {
    std::istringstream is(f.content);
    std::string line;
    while (std::getline(is, line)) {
      BOOST_CHECK_MESSAGE(line.rfind("run 1000000", 0) != 0 && line.rfind("shell", 0) != 0, f.name << ": injected line: " << line);
      if (f.name == "in.hotbed" && line.find("x _") != std::string::npos)
        BOOST_CHECK_MESSAGE(line[0] == '#' && line.back() != '&', "scene text outside a closed comment: " << line);
    }
  }
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(whole_or_nothing) {
  const fs::path dir = fresh_dir("atomic");
  const std::vector<interop::ExportFile> files = {{"a.txt", "A"}, {"b.txt", "B"}};
  interop::write_export_directory(files, (dir / "case").string(), false);
  BOOST_CHECK_EQUAL(read(dir / "case" / "b.txt"), "B");
  // an existing directory is refused unless --overwrite, and then replaced whole
  BOOST_CHECK_NE(input_error([&] { interop::write_export_directory(files, (dir / "case").string(), false); }).find("exists"),
                 std::string::npos);
  interop::write_export_directory({{"c.txt", "C"}}, (dir / "case").string(), true);
  BOOST_CHECK(!fs::exists(dir / "case" / "a.txt"));
  BOOST_CHECK_EQUAL(read(dir / "case" / "c.txt"), "C");
  // a failure while writing (a file where a subdirectory must go) leaves nothing behind
  BOOST_CHECK(!input_error([&] { interop::write_export_directory({{"ok.txt", "1"}, {"ok.txt/dir.txt", "2"}}, (dir / "bad").string(), false); }).empty());
  BOOST_CHECK(!fs::exists(dir / "bad"));
  std::size_t left = 0;
  for (const auto& e : fs::directory_iterator(dir)) left += e.path().filename().string().find(".tmp-") != std::string::npos;
  BOOST_CHECK_EQUAL(left, 0u);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(roundtrip)

BOOST_AUTO_TEST_CASE(export_liggghts_step0_import) {
  BOOST_REQUIRE_MESSAGE(have("liggghts"), "liggghts is not installed (scripts/install-deps.sh installs it)");
  // Particles with velocities and classes from a CSV, so every exported quantity is checked.
  const fs::path dir = fresh_dir("roundtrip");
  const Scene base = Scene::from_file(kData + "settle_small.toml", {"arrangement.count=300"});
  dem::Arrangement a = dem::build_arrangement(base);
  a.velocity.clear();
  for (std::size_t i = 0; i < a.size(); ++i) a.velocity.push_back({0.1 * std::sin(1.0 * i), 0.3 / (1.0 + i), -0.7 * std::cos(0.1 * i)});
  a.class_names = {"active", "inactive"};
  a.class_index.clear();
  for (std::size_t i = 0; i < a.size(); ++i) a.class_index.push_back(static_cast<int>(i % 7 == 0 ? 0 : 1));
  dem::write_csv(a, (dir / "start.csv").string());
  std::string text = read(kData + "settle_small.toml");
  text.replace(text.find("type = \"lattice\""), 16, "type = \"csv\"\nfile = \"start.csv\"");
  text.erase(text.find("count = 1000"), 12);
  text += "\n[classes.active]\nfraction = 0.15\n[classes.inactive]\nfraction = 0.85\n";
  write(dir / "start.toml", text);
  const Scene scene = Scene::from_file((dir / "start.toml").string());
  const auto ex = interop::export_liggghts(scene);
  interop::write_export_directory(ex.files, (dir / "case").string(), false);
  const int rc = run_liggghts(dir / "case", 1, 0);
  BOOST_REQUIRE_MESSAGE(rc == 0, "LIGGGHTS failed: " << read(dir / "case" / "screen.liggghts"));
  // Import the step-0 dump through the scene arrangement, as a user would.
  write(dir / "back.toml", text.substr(0, text.find("[arrangement]")) +
                               "[arrangement]\ntype = \"liggghts_dump\"\nfile = \"case/dump.hotbed\"\ntimestep = 0\n" +
                               text.substr(text.find("[time]")));
  const dem::Arrangement back = dem::build_arrangement(Scene::from_file((dir / "back.toml").string()));
  const dem::Arrangement orig = dem::build_arrangement(scene);
  BOOST_REQUIRE_EQUAL(back.size(), orig.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < orig.size(); ++i)
    same += back.position[i] == orig.position[i] && back.diameter[i] == orig.diameter[i] && back.velocity[i] == orig.velocity[i] &&
            back.class_index[i] == orig.class_index[i];
  BOOST_CHECK_EQUAL(same, orig.size());
  BOOST_CHECK(back.class_names == orig.class_names);
  std::cout << "round trip: " << same << " of " << orig.size() << " particles identical (x, y, z, d, vx, vy, vz, class)\n";
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(settle)

BOOST_AUTO_TEST_CASE(lattice_serial) { compare_settling("settle_small.toml", 1, kLattice); }

/// The other law and no rotation (fix nve), an open top and an extra plane: the deck's other branches.
BOOST_AUTO_TEST_CASE(lattice_hooke_no_rotation_serial) {
  compare_settling("settle_small.toml", 1, kLattice,
                   {"contact.model=linear_spring_dashpot", "physics.effects=[\"particle_motion\",\"gravity\",\"contacts\"]",
                    "dem.box_walls=[\"z_min\",\"x_min\",\"x_max\",\"y_min\",\"y_max\"]", "dem.planes.lid.point=[0,0,0.03]",
                    "dem.planes.lid.normal=[0,0,-1]"});
}

BOOST_AUTO_TEST_CASE(pour_serial) { compare_settling("pour_small.toml", 1, kPour); }

BOOST_AUTO_TEST_CASE(pour_mpi2) {
  const bool mpi = have("mpirun") &&
                   std::system("mpirun --allow-run-as-root --oversubscribe -np 2 true > /dev/null 2>&1") == 0;
  if (!mpi) {
    std::cout << "SKIPPED: mpirun is not available or cannot start 2 ranks (apt-get install openmpi-bin); "
                 "the 2-rank comparison did not run\n";
    std::cout.flush();
    std::_Exit(77);  // ctest SKIP_RETURN_CODE
  }
  compare_settling("pour_small.toml", 2, kPour);
}

BOOST_AUTO_TEST_SUITE_END()
