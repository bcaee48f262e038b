// hotbed tutorial t07 — pour a bed, let it settle, measure how densely it packs, and hand the
// settled bed to `hotbed run`.
//
// What it shows
//   How a DEM bed is started from a scene (dem::particles_from_scene: random non-overlapping
//   insertion, lib/dem/arrangement.h), settled under gravity with the paper's contact law
//   (Hertz-Mindlin, E = 5e5 Pa, nu = 0.45, e = 0.6, friction 0.3 assumed; dem::build_dem_system,
//   DemSystem::advance, DemSystem::diagnostics), how "settled" is decided (kinetic energy per
//   particle against m g d), and how the solid fraction is measured where walls and the free
//   surface do not disturb it. The answer is a property of random packings of frictional spheres,
//   between random loose (~0.55) and random close packing (~0.64). The paper's particle counts
//   assume 0.60 (docs/theory.md, erratum 9); this tutorial checks that a poured bed packs so.
//   Then the settled bed is written as a particle file and a scene that reads it, and read back
//   through the same code `hotbed run` uses.
//   Builds on: t06 (one contact). Next: t14 and t15 (the bridges), then t08 (the coupling: the gas through such a bed).
//
// Sample runs
//   t07_packing --check                                    3,000 particles, 12 d x 12 d (~5 s of CPU)
//   t07_packing --set particles.friction=0.0 --set walls.friction=0.0   frictionless: denser, towards 0.64
//   t07_packing --set particles.friction=1.0 --set walls.friction=1.0   rough: looser
//   t07_packing --set arrangement.seed=7                   another random start: the scatter of phi
//   hotbed run t07-out/packed_bed.toml                     the settled bed as the start of a run
//
// Equations
//   solid fraction  phi = V_solid / V   in a box t07.margin d from the side walls and the floor and
//                   t07.margin d below the free surface; V_solid = volume of the union of the spheres in it
//   settled         E_kin / N < t07.settle_tolerance m g d,  E_kin = sum m v^2 / 2 (translation only, see below)
//   overlaps        pair: r_i + r_j - |x_i - x_j|;  wall: r_i - (distance of the centre from the wall)
//
// Output (in --output, default t07-out): profile.csv and profile.png (solid fraction in slabs of
// d/2 over height, interior and full width), particles.csv (the settled bed) and packed_bed.toml
// (a scene that reads it, with arrangement.max_overlap set to the bed's largest overlap).
// --check exits 1 unless the bed settled, its bulk solid fraction is in 0.55-0.66 and the
// written bed reads back.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/dem/arrangement.h"
#include "lib/dem/dem_scene.h"
#include "lib/dem/system.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "tutorials/common/scene_cli.h"
#include "verification/dem_packing/packing.h"

using namespace hotbed;

// ---- The tutorial's own scene keys ---------------------------------------------------------------
HOTBED_SCENE_KEYS({
    {.path = "t07.settle_tolerance", .type = KeyType::real, .unit = "-", .help = "settled: translational kinetic energy per particle below this times m g d", .default_toml = "1e-6", .range = Range::positive(), .section = "t07"},
    {.path = "t07.max_time", .type = KeyType::real, .unit = "s", .help = "simulated time after which an unsettled bed is given up", .default_toml = "1.5", .range = Range::positive(), .section = "t07"},
    {.path = "t07.margin", .type = KeyType::real, .unit = "-", .help = "distance of the bulk measurement box from side walls, floor and free surface, in particle diameters", .default_toml = "3.0", .range = Range::closed(0.0, 100.0), .section = "t07"},
    {.path = "t07.samples_per_diameter", .type = KeyType::integer, .unit = "-", .help = "sample points per particle diameter of the solid-fraction count", .default_toml = "24", .range = Range::closed(4, 200), .section = "t07"},
})

namespace {

// ---- Set up ----------------------------------------------------------------------------------------
// dem::particles_from_scene builds the arrangement the scene asks for (here: random sequential
// addition of arrangement.count spheres in the region) with the scene's density; the DemSystem
// gets the scene's contact law, materials, gravity, the six box walls of domain.size and the
// step, which build_dem_system checks against 0.2 of the Rayleigh time. Random sequential
// addition cannot go much above a solids fraction of 0.38 (it jams), which is why the bed is
// poured, not placed: only gravity and contacts make a dense packing.
dem::DemSystem set_up(const Scene& scene) {
  dem::ParticleSet particles = dem::particles_from_scene(scene);
  std::printf("%zu particles placed at random in the region, dt / t_Rayleigh = ", particles.size());
  dem::DemSystem sys = dem::build_dem_system(scene, std::move(particles));
  std::printf("%.3f\n", sys.time_step_limits().dt_over_rayleigh());
  return sys;
}

// ---- Solve: pour and settle -------------------------------------------------------------------------
// The particles start at rest and fall. A bed is "settled" when its kinetic energy per particle
// has dropped below t07.settle_tolerance of m g d, the energy to lift one particle by one
// diameter: then no particle moves by more than a tiny fraction of d in the time we would keep
// waiting. Only translation counts: the contact law has no rolling or torsional resistance
// (neither has the paper's, nor LIGGGHTS' `hertz tangential history`), so a sphere spinning about
// its contact normal feels no torque and spins for ever. One such "spinning top" on the floor holds
// more rotational energy than the rest of the resting bed; the rotational energy is printed anyway.
struct Settling {
  bool settled = false;
  double ke_ratio = 1.0;
  dem::Diagnostics diag;
};

Settling settle(dem::DemSystem& sys, const Scene& scene) {
  const double d = scene.real("particles.diameter"), vp = std::numbers::pi * d * d * d / 6.0;
  const double mgd = scene.real("particles.density") * vp * 9.81 * d, n = static_cast<double>(sys.particles().size());
  const double tolerance = scene.real("t07.settle_tolerance"), max_time = scene.real("t07.max_time");
  Settling s;
  while (sys.time() < max_time) {
    sys.advance(500);
    s.diag = sys.diagnostics();
    s.ke_ratio = s.diag.kinetic_translational / n / mgd;
    if (sys.step_count() % 5000 == 0)
      std::printf("  t = %.2f s  E_kin/(N m g d) = %.4g (rotation %.4g)  coordination %.3f  top %.5f m\n", sys.time(), s.ke_ratio,
                  s.diag.kinetic_rotational / n / mgd, s.diag.coordination, s.diag.bed_height);
    if (sys.time() > 0.05 && s.ke_ratio < tolerance) {
      s.settled = true;
      break;
    }
  }
  return s;
}

// ---- Post-process: the solid fraction ------------------------------------------------------------------
// Walls order the spheres into layers (the first layer sits exactly at z = d/2, a dense plane
// followed by a loose one), and the free surface is ragged. Both disturb the packing over a few
// diameters, so the bulk value is measured in a box t07.margin d away from the side walls and the
// floor and t07.margin d below the top of the highest particle. The solid volume inside it is
// counted on a grid of t07.samples_per_diameter points per diameter (a point is solid if it lies in
// some sphere): for hundreds of spheres at random offsets this is accurate to about 1e-4.
struct Packing {
  dem::Region box, bulk_box;
  double phi = 0.0, top = 0.0, mean_height = 0.0;
  verification::dem_packing::Profile profile;
};

Packing measure(const dem::DemSystem& sys, const Scene& scene, double top) {
  const dem::ParticleSet& ps = sys.particles();
  const double d = scene.real("particles.diameter"), m = scene.real("t07.margin") * d;
  const auto L = scene.reals("domain.size");
  const int samples = static_cast<int>(scene.integer("t07.samples_per_diameter"));
  Packing p;
  p.top = top;
  p.box = {{0.0, 0.0, 0.0}, {L[0], L[1], L[2]}};
  p.bulk_box = {{m, m, m}, {L[0] - m, L[1] - m, top - m}};
  if (!(p.bulk_box.hi[2] > p.bulk_box.lo[2]) || !(p.bulk_box.hi[0] > p.bulk_box.lo[0]) || !(p.bulk_box.hi[1] > p.bulk_box.lo[1]))
    throw scene.error("t07.margin", "the bed is too small for a measurement box this far from walls and surface",
                      "a smaller margin, more particles (arrangement.count) or a wider domain");
  p.phi = verification::dem_packing::solid_fraction(ps.position, ps.diameter, p.bulk_box, d, samples).phi;
  // The profile over height, in slabs of d/2, inside the same side margins and over the full
  // width: the second shows how much the walls loosen the packing next to them.
  p.profile = verification::dem_packing::solid_fraction_profile(ps, p.box, p.bulk_box, top, 0.5 * d, d, samples);
  p.mean_height = ps.total_volume() / (p.phi * L[0] * L[1]);  // if the whole bed packed at the bulk value
  return p;
}

// A settled bed is pressed together by its own weight: soft spheres (E = 5e5 Pa) overlap their
// neighbours and press into the floor and the walls. These overlaps are the contact forces that
// hold the bed up; a particle file that is to start another run must keep them, and the run that
// reads it must be told how much overlap to accept (arrangement.max_overlap: by default none).
// Here the largest of them, between two particles and between a particle and a wall, by brute
// force over all pairs (a few million distances for a few thousand particles).
struct Overlaps {
  double pair = 0.0, wall = 0.0;
};

Overlaps largest_overlaps(const dem::ParticleSet& ps, const dem::Region& box) {
  Overlaps o;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const dem::Vec3& x = ps.position[i];
    const double r = 0.5 * ps.diameter[i];
    const double c[3] = {x.x, x.y, x.z};
    for (int a = 0; a < 3; ++a) o.wall = std::max({o.wall, r - (c[a] - box.lo[a]), r - (box.hi[a] - c[a])});
    for (std::size_t j = i + 1; j < ps.size(); ++j)
      o.pair = std::max(o.pair, r + 0.5 * ps.diameter[j] - norm(ps.position[j] - x));
  }
  return o;
}

// ---- Output ----------------------------------------------------------------------------------------------
// The settled bed as a particle file (x, y, z, d in metres, full precision) and a scene that reads
// it: domain, materials, contact law and step of this scene, arrangement.type = "csv" and
// arrangement.max_overlap = the bed's largest overlap rounded up to the next 0.1 um. Nothing is
// moved or clipped: the file holds the bed as it settled.
std::string packed_bed_scene(const Scene& scene, double max_overlap) {
  const auto L = scene.reals("domain.size");
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return std::string(b);
  };
  std::ostringstream s;
  s << "# Written by tutorial t07 (t07_packing): the settled bed of " << scene.source_name() << ".\n"
    << "# particles.csv holds it as it settled; its particles press into each other and into the walls by up to\n"
    << "# arrangement.max_overlap (the bed's weight on soft spheres), which the reader must accept.\n"
    << "# Run it with: hotbed run packed_bed.toml\n"
    << "[scene]\nname = \"t07_packed_bed\"\ndescription = \"the settled bed of tutorial t07, at rest\"\n\n"
    << "[domain]\nsize = [" << num(L[0]) << ", " << num(L[1]) << ", " << num(L[2]) << "]\n\n";
  for (const char* table : {"particles", "walls"}) {
    s << "[" << table << "]\n";
    for (const char* key : {"young_modulus", "poisson_ratio", "restitution", "friction"})
      s << key << " = " << num(scene.real(std::string(table) + "." + key)) << "\n";
    if (std::string(table) == "particles")
      s << "diameter = " << num(scene.real("particles.diameter")) << "\ndensity = " << num(scene.real("particles.density")) << "\n";
    s << "\n";
  }
  s << "[contact]\nmodel = \"" << scene.string("contact.model") << "\"\n\n"
    << "[time]\ndt_dem = " << num(scene.real("time.dt_dem")) << "\nend = 0.05\n\n"
    << "[arrangement]\ntype = \"csv\"\nfile = \"particles.csv\"\nmax_overlap = " << num(max_overlap) << "   # m\n\n"
    << "[output]\ndirectory = \"packed-bed-out\"\n";
  return s.str();
}

void write_outputs(const dem::DemSystem& sys, const Scene& scene, const Packing& p, double max_overlap, const std::string& dir) {
  std::ostringstream csv;
  csv << "# t07_packing: solid fraction over height; z in m; " << sys.particles().size() << " particles, friction "
      << scene.real("particles.friction") << "\nz,phi_interior,phi_full_width\n";
  csv.precision(8);
  for (std::size_t k = 0; k < p.profile.z.size(); ++k)
    csv << p.profile.z[k] << "," << p.profile.phi_interior[k] << "," << p.profile.phi_full[k] << "\n";
  write_file_atomic(dir + "/profile.csv", csv.str());

  const dem::ParticleSet& ps = sys.particles();
  dem::Arrangement bed;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    bed.position.push_back({ps.position[i].x, ps.position[i].y, ps.position[i].z});
    bed.diameter.push_back(ps.diameter[i]);
  }
  dem::write_csv(bed, dir + "/particles.csv");
  write_file_atomic(dir + "/packed_bed.toml", packed_bed_scene(scene, max_overlap));

  Figure fig;
  char title[120];
  std::snprintf(title, sizeof title, "poured bed, friction %.2f: solid fraction over height", scene.real("particles.friction"));
  fig.title = title;
  fig.xlabel = "solid fraction [-]";
  fig.ylabel = "height z [m]";
  fig.key_position = "bottom left";
  fig.xrange = {0.0, 0.8};
  fig.series.push_back({"slabs of d/2, away from the side walls", p.profile.phi_interior, p.profile.z, "linespoints", 0, 1});
  fig.series.push_back({"slabs of d/2, full width", p.profile.phi_full, p.profile.z, "lines", 2, 2});
  fig.series.push_back({"bulk value, in its box", {p.phi, p.phi}, {p.bulk_box.lo[2], p.bulk_box.hi[2]}, "lines", 0, 8});
  render_png(fig, dir + "/profile.png");
}

// ---- Check: the written bed reads back --------------------------------------------------------------------
// The same calls `hotbed run` makes for its particles: Scene::from_file, dem::particles_from_scene
// (the CSV reader refuses a particle outside the domain, or overlapping another, by more than
// arrangement.max_overlap) and dem::build_dem_system. Then 0.01 s of the read-back bed: it must stay
// at rest (only the tangential springs, which a file does not hold, start again from zero).
// A refusal by the reader is the failure this check is for: it is reported, not thrown on.
struct ReadBack {
  long particles = 0;
  double ke_ratio = 0.0;
  std::string refused;
};

ReadBack read_back(const std::string& file, const Scene& scene) {
  ReadBack rb;
  try {
    const Scene back = Scene::from_file(file);
    dem::DemSystem sys = dem::build_dem_system(back, dem::particles_from_scene(back));
    sys.advance(1000);
    const double d = scene.real("particles.diameter");
    const double mgd = scene.real("particles.density") * std::numbers::pi * d * d * d / 6.0 * 9.81 * d;
    rb.particles = static_cast<long>(sys.particles().size());
    rb.ke_ratio = sys.diagnostics().kinetic_translational / static_cast<double>(rb.particles) / mgd;
  } catch (const InputError& e) {
    rb.refused = e.what();
  }
  return rb;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options -------------------------------------------------------------------------------------
    CLI::App app{"t07_packing: pour, settle and measure the solid fraction of a random bed; write it for hotbed run"};
    tutorials::SceneCli cli;
    tutorials::add_scene_options(app, cli, T07_SCENE_FILE,
                                 "exit 1 unless the bed settles, its bulk solid fraction is in [0.55, 0.66] and the written "
                                 "bed reads back (all particles, at rest)");
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t07", {});
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    const std::string output = cli.output.empty() ? scene.string("output.directory") : cli.output;
    make_directories(output);
    const double d = scene.real("particles.diameter");
    WallTimer wall;

    // ---- Set up and settle -----------------------------------------------------------------------------
    dem::DemSystem sys = set_up(scene);
    const Settling s = settle(sys, scene);
    const Overlaps o = largest_overlaps(sys.particles(), {{0.0, 0.0, 0.0}, {scene.reals("domain.size")[0], scene.reals("domain.size")[1], scene.reals("domain.size")[2]}});
    std::printf("%s at t = %.2f s, coordination %.3f; largest overlap between particles %.3e m (%.4f d), into a wall %.3e m (%.4f d)\n",
                s.settled ? "settled" : "NOT settled", sys.time(), s.diag.coordination, o.pair, o.pair / d, o.wall, o.wall / d);

    // ---- Post-process and output ---------------------------------------------------------------------------
    const Packing p = measure(sys, scene, s.diag.bed_height);
    const double max_overlap = std::ceil(std::max(o.pair, o.wall) / 1e-7) * 1e-7;
    write_outputs(sys, scene, p, max_overlap, output);
    std::printf("bulk solid fraction phi = %.6f in the box [%.6g, %.6g] x [%.6g, %.6g] x [%.6g, %.6g] m\n"
                "bed: top of the highest particle %.6g m, mean height at phi %.6g m\n"
                "wrote %s/profile.csv, profile.png, particles.csv, packed_bed.toml (arrangement.max_overlap = %.3g m)\n",
                p.phi, p.bulk_box.lo[0], p.bulk_box.hi[0], p.bulk_box.lo[1], p.bulk_box.hi[1], p.bulk_box.lo[2], p.bulk_box.hi[2],
                p.top, p.mean_height, output.c_str(), max_overlap);

    // ---- Check --------------------------------------------------------------------------------------------------
    // The band 0.55-0.66 spans random loose to random close packing and a little more (a frictionless
    // bed of these soft spheres reaches 0.65): it is wider than the verification case's 0.58-0.64
    // because the scene lets you change the friction.
    const ReadBack rb = read_back(output + "/packed_bed.toml", scene);
    if (rb.refused.empty())
      std::printf("read back %s/packed_bed.toml: %ld particles; after 0.01 s E_kin/(N m g d) = %.3g\n", output.c_str(), rb.particles,
                  rb.ke_ratio);
    else
      std::printf("read back %s/packed_bed.toml: REFUSED: %s\n", output.c_str(), rb.refused.c_str());
    std::printf("wall time %.1f s\n", wall.seconds());
    const bool ok_phi = p.phi >= 0.55 && p.phi <= 0.66;
    const bool ok_back = rb.refused.empty() && rb.particles == static_cast<long>(sys.particles().size()) && rb.ke_ratio < 1e-3;
    std::printf("check: settled %s; phi %.4f in [0.55, 0.66] %s; read back %ld of %zu particles, at rest (E_kin/(N m g d) %.2g < 1e-3) %s\n",
                s.settled ? "ok" : "FAIL", p.phi, ok_phi ? "ok" : "FAIL", rb.particles, sys.particles().size(), rb.ke_ratio,
                ok_back ? "ok" : "FAIL");
    return cli.check && !(s.settled && ok_phi && ok_back) ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t07_packing: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t07_packing: internal error: " << e.what() << "\n";
    return 3;
  }
}
