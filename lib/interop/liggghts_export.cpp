// The DEM part of a scene as a LIGGGHTS 3.8 case. See liggghts_export.h and docs/scale-out.md.
#include "lib/interop/liggghts_export.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/dem/arrangement.h"
#include "lib/dem/dem_scene.h"
#include "lib/interop/number_text.h"
#include "lib/io/atomic_file.h"
#include "lib/sim/check.h"
#include "lib/sim/effects.h"

namespace hotbed::interop {
namespace {

/// What each effect that LIGGGHTS does not get means for the exported case.
std::string omitted_effect_text(const std::string& e) {
  if (e == "gas_flow") return "gas_flow: the gas (volume-averaged mass and momentum, paper Eqs. 1-3) is not simulated; the particles move in vacuum (CFDEM coupling to OpenFOAM would be needed)";
  if (e == "gas_energy") return "gas_energy: no gas temperature";
  if (e == "porosity") return "porosity: no gas volume fraction is mapped from the particles";
  if (e == "drag") return "drag: no gas-particle drag force (closures.drag is not used)";
  if (e == "pressure_gradient_force") return "pressure_gradient_force: no -V_p grad p force on the particles";
  if (e == "heat_production") return "heat_production: no heat production in the particles (classes.*.heat_production is not used)";
  if (e == "interphase_heat") return "interphase_heat: no gas-particle heat exchange (closures.nusselt is not used)";
  if (e == "particle_energy") return "particle_energy: no particle temperatures (particles.initial_temperature, heat_capacity are not used; LIGGGHTS' fix heat/gran models particle-particle conduction, which hotbed does not, so it is not switched on)";
  return e + ": not expressed in LIGGGHTS";
}

struct AxisPlane {
  std::string fix_name, name;  ///< LIGGGHTS fix id, hotbed wall name
  int axis = 2;
  double position = 0.0;
  int side = +1;  ///< +1: particles on the + side
};

}  // namespace

std::string liggghts_comment_text(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (out.size() >= 200) {
      out += "...";
      break;
    }
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    std::string(" .,:;=+-_/()[]<>%*@!?^~|").find(static_cast<char>(c)) != std::string::npos;
    out += ok ? static_cast<char>(c) : '_';
  }
  return out;
}

LiggghtsExport export_liggghts(const Scene& scene) {
  const sim::Pipeline pipe = sim::check_scene(scene);
  if (!pipe.moving())
    throw scene.error("physics.effects",
                      "the scene does not name particle_motion: its particles never move, so there is no DEM for LIGGGHTS to run",
                      "physics.effects with particle_motion and contacts (e.g. particle_motion, gravity, contacts, rotation)");
  if (!pipe.has("contacts"))
    throw scene.error("physics.effects",
                      "the scene does not name contacts: LIGGGHTS' granular pair style and walls are contacts, and the exporter "
                      "writes no deck that would differ from hotbed's contact-free motion",
                      "physics.effects with contacts");

  const dem::Arrangement arr = dem::build_arrangement(scene);
  dem::DemParameters params = dem::dem_parameters_from_scene(scene);
  const bool gravity = pipe.has("gravity"), rotation = pipe.has("rotation");
  if (!gravity) params.gravity = {0.0, 0.0, 0.0};
  params.contacts = true;
  params.rotation = rotation;
  const double rho = scene.real("particles.density");
  {
    // The checks `hotbed run` makes on the DEM (the time step against the Rayleigh limit, ...).
    (void)dem::build_dem_system(scene, dem::to_particle_set(arr, rho), params);
  }

  LiggghtsExport ex;
  ex.particles = static_cast<long>(arr.size());
  ex.dt = params.dt;
  const long outer = sim::outer_step_count(scene, pipe, scene.real("time.end"), "time.end");
  const long substeps = pipe.gas() ? std::lround(scene.real("time.dt_gas") / params.dt) : 1;
  ex.steps = outer * substeps;
  ex.dump_every = std::max(1L, static_cast<long>(std::llround(scene.real("output.interval") / params.dt)));

  // ---- walls: axis-aligned planes only (LIGGGHTS primitive walls) ----
  const auto L = scene.reals("domain.size");
  std::vector<AxisPlane> planes;
  bool face_wall[3][2] = {{false, false}, {false, false}, {false, false}};
  for (const auto& w : params.walls) {
    const double n = std::sqrt(dem::dot(w.normal, w.normal));
    const double c[3] = {w.normal.x / n, w.normal.y / n, w.normal.z / n};
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (std::abs(std::abs(c[a]) - 1.0) < 1e-12 && std::abs(c[(a + 1) % 3]) < 1e-12 && std::abs(c[(a + 2) % 3]) < 1e-12) axis = a;
    const bool box_face = w.name.size() == 5 && (w.name.substr(1) == "_min" || w.name.substr(1) == "_max");
    const std::string key = box_face ? "dem.box_walls" : "dem.planes." + w.name + ".normal";
    if (axis < 0)
      throw scene.error(key,
                        "plane wall '" + w.name + "' is not perpendicular to an axis: LIGGGHTS' primitive walls are xplane, yplane "
                        "and zplane only (an inclined infinite plane has no faithful LIGGGHTS counterpart; a mesh wall would be finite)",
                        "a normal along x, y or z, e.g. [0, 0, 1]");
    const double point[3] = {w.point.x, w.point.y, w.point.z};
    AxisPlane P;
    P.axis = axis;
    P.position = point[axis];
    P.side = c[axis] > 0 ? +1 : -1;
    P.name = w.name;
    P.fix_name = "wall_" + liggghts_comment_text(w.name);
    for (auto& ch : P.fix_name)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    // LIGGGHTS' primitive planes are two-sided, hotbed's are one-sided: the same only while every
    // centre stays on the side the normal points to. Refuse a start that is not.
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const double h = (arr.position[i][static_cast<std::size_t>(axis)] - P.position) * P.side;
      if (!(h > 0.0))
        throw scene.error(key,
                          "particle " + std::to_string(i + 1) + " (centre " + g6(arr.position[i][0]) + ", " + g6(arr.position[i][1]) +
                              ", " + g6(arr.position[i][2]) + " m) lies behind plane wall '" + w.name +
                              "': hotbed's wall pushes it through to the front, LIGGGHTS' two-sided primitive wall would keep it behind",
                          "every particle centre on the side the wall's normal points to");
    }
    if (box_face) {
      const int a = w.name[0] - 'x';
      face_wall[a][w.name.substr(1) == "_max" ? 1 : 0] = true;
    }
    planes.push_back(P);
  }

  // ---- types and materials ----
  const std::vector<std::string> classes = dem::dem_class_names(scene);
  const int K = static_cast<int>(classes.size());
  const int W = K + 1;  // wall type
  const dem::Material pm = params.class_materials.front(), wm = params.wall_material;
  for (const auto& m : params.class_materials)
    HOTBED_VERIFY(m.young_modulus == pm.young_modulus && m.poisson_ratio == pm.poisson_ratio &&
                      m.restitution == pm.restitution && m.friction == pm.friction,
                  "classes with different materials are not exported");
  for (const auto& [what, key, v] : {std::tuple{"Poisson ratio", "particles.poisson_ratio", pm.poisson_ratio},
                                     std::tuple{"Poisson ratio", "walls.poisson_ratio", wm.poisson_ratio}})
    if (!(v > 0.0))
      throw scene.error(key, std::string(what) + " <= 0: LIGGGHTS 3.8 refuses poissonsRatio <= 0", "0 < poisson_ratio <= 0.5");

  const std::string model = params.model == dem::ContactModel::hertz_mindlin ? "hertz" : "hooke";
  const std::string name = liggghts_comment_text(scene.string("scene.name"));
  const std::string descr = liggghts_comment_text(scene.string("scene.description"));
  const std::string source = liggghts_comment_text(scene.source_name());

  // ---- what carries over, what does not ----
  ex.carried.push_back(std::to_string(arr.size()) + " particles (" + liggghts_comment_text(arr.description) + "), positions, diameters" +
                       (arr.velocity.empty() ? "" : ", velocities") + " at %.17g; density " + g6(rho) + " kg/m^3");
  ex.carried.push_back("contact law: contact.model = " + scene.string("contact.model") + " -> pair_style gran model " + model +
                       " tangential history (LIGGGHTS' law, which hotbed implements; no rolling friction, no cohesion in either)" +
                       (model == "hooke" ? "; characteristicVelocity = contact.characteristic_velocity = " + g6(params.characteristic_velocity) + " m/s" : ""));
  ex.carried.push_back("materials: particles Y = " + g6(pm.young_modulus) + " Pa, nu = " + g6(pm.poisson_ratio) + ", e = " +
                       g6(pm.restitution) + ", mu = " + g6(pm.friction) +
                       (K == 1 ? std::string(" (atom type 1)") : " (atom types 1.." + std::to_string(K) + ", one per class)") +
                       "; walls Y = " + g6(wm.young_modulus) + " Pa, nu = " + g6(wm.poisson_ratio) +
                       ", e = " + g6(wm.restitution) + ", mu = " + g6(wm.friction) + " (type " + std::to_string(W) +
                       "; particle-wall pairs use the wall's e and mu, as hotbed)");
  {
    std::string wl;
    for (const auto& P : planes) wl += (wl.empty() ? "" : ", ") + liggghts_comment_text(P.name);
    ex.carried.push_back("walls: " + (wl.empty() ? std::string("none") : wl) +
                         " as fix wall/gran primitive planes; box faces without a wall are open (boundary m: the box grows, as hotbed "
                         "lets particles leave)");
  }
  ex.carried.push_back(std::string("gravity: ") +
                       (gravity ? "[" + g6(params.gravity.x) + ", " + g6(params.gravity.y) + ", " + g6(params.gravity.z) + "] m/s^2 (fix gravity)"
                                : "off (effect gravity not named)"));
  ex.carried.push_back(std::string("integration: velocity Verlet, ") +
                       (rotation ? "fix nve/sphere (translation and rotation)" : "fix nve (no rotation: effect rotation not named; angular velocities stay 0)"));
  ex.carried.push_back("time step " + g6(params.dt) + " s, " + std::to_string(ex.steps) + " steps = time.end " + g6(scene.real("time.end")) +
                       " s; neighbour skin dem.skin = " + g6(params.skin) + " m");
  ex.carried.push_back("output: dump custom every " + std::to_string(ex.dump_every) + " steps (output.interval) to dump.hotbed: id type x y z vx vy vz radius at %.17g, sorted by id");

  for (const auto& e : pipe.effects())
    if (e != "particle_motion" && e != "gravity" && e != "contacts" && e != "rotation") ex.not_carried.push_back(omitted_effect_text(e));
  if (!scene.children("classes").empty())
    ex.not_carried.push_back("particle classes are kept as atom types 1.." + std::to_string(K) +
                             " (same material); their heat production is not used");
  ex.not_carried.push_back("hotbed's outputs (VTK, CSV time series, profiles, figures, diagnostics.json) have no counterpart; LIGGGHTS writes its thermo log and dump.hotbed");
  ex.not_carried.push_back("dem.sort_interval (hotbed's memory reordering; LIGGGHTS sorts with atom_modify sort) and hotbed's large-overlap report");
  ex.not_carried.push_back("time.allow_unstable_dt: hotbed refuses dt > 0.2 t_Rayleigh; LIGGGHTS only warns (fix check/timestep/gran in the thermo output)");

  // ---- the data file ----
  std::string data;
  data.reserve(arr.size() * 120 + 512);
  data += "LIGGGHTS data file written by hotbed export liggghts: scene " + name + "\n\n";
  data += std::to_string(arr.size()) + " atoms\n" + std::to_string(W) + " atom types\n\n";
  data += "0 " + g17(L[0]) + " xlo xhi\n0 " + g17(L[1]) + " ylo yhi\n0 " + g17(L[2]) + " zlo zhi\n\n";
  data += "Atoms\n\n";
  char buf[256];
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const int type = arr.class_index.empty() ? 1 : arr.class_index[i] + 1;
    const auto& x = arr.position[i];
    std::snprintf(buf, sizeof buf, "%zu %d %.17g %.17g %.17g %.17g %.17g\n", i + 1, type, arr.diameter[i], rho, x[0], x[1], x[2]);
    data += buf;
  }
  if (!arr.velocity.empty()) {
    data += "\nVelocities\n\n";
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const auto& v = arr.velocity[i];
      std::snprintf(buf, sizeof buf, "%zu %.17g %.17g %.17g 0 0 0\n", i + 1, v[0], v[1], v[2]);
      data += buf;
    }
  }

  // ---- the input deck ----
  std::ostringstream in;
  auto per_type = [&](double particle, double wall) {
    std::string s;
    for (int t = 1; t <= K; ++t) s.append(" ").append(g17(particle));
    return s.append(" ").append(g17(wall));
  };
  auto per_pair = [&](double pp, double pw) {
    std::string s(" ");
    s.append(std::to_string(W));
    for (int i = 1; i <= W; ++i)
      for (int j = 1; j <= W; ++j) s.append(" ").append(g17(i <= K && j <= K ? pp : pw));
    return s;
  };
  const char* axis_name[3] = {"xplane", "yplane", "zplane"};
  std::string bnd;
  for (int a = 0; a < 3; ++a) bnd += std::string(a ? " " : "") + (face_wall[a][0] ? "f" : "m") + (face_wall[a][1] ? "f" : "m");
  in << "# LIGGGHTS 3.8 input deck written by `hotbed export liggghts` (see README.md beside it).\n"
     << "# scene: " << name << " (" << source << ")\n";
  if (!descr.empty()) in << "# " << descr << "\n";
  in << "# The DEM part only: what hotbed simulates that LIGGGHTS does not get is listed in README.md.\n"
     << "#   serial:      liggghts -in in.hotbed\n"
     << "#   N MPI ranks: mpirun -np N liggghts -in in.hotbed\n"
     << "#   overrides:   -var nsteps STEPS  -var dumpevery STEPS  -var px NX -var py NY -var pz NZ\n\n"
     << "variable nsteps    index " << ex.steps << "      # time.end / time.dt_dem\n"
     << "variable dumpevery index " << ex.dump_every << "      # output.interval / time.dt_dem\n"
     << "variable px index *\nvariable py index *\nvariable pz index *\n\n"
     << "atom_style      granular\n"
     << "atom_modify     map array\n"
     << "boundary        " << bnd << "      # f: a box face with a wall; m: an open face (the box follows the particles)\n"
     << "newton          off\n"
     << "communicate     single vel yes\n"
     << "units           si\n"
     << "processors      ${px} ${py} ${pz}   # processors * * *: any number of MPI ranks\n"
     << "soft_particles  yes                 # allows Young's moduli below LIGGGHTS' 5e6 Pa sanity limit\n\n"
     << "read_data       data.hotbed\n\n"
     << "neighbor        " << g17(params.skin) << " bin   # dem.skin\n"
     << "neigh_modify    delay 0\n\n"
     << "# materials: atom types 1.." << K << " = particle classes";
  for (int t = 0; t < K; ++t) in << (t ? ", " : " (") << liggghts_comment_text(classes[static_cast<std::size_t>(t)]);
  in << "), type " << W << " = walls\n"
     << "fix m1 all property/global youngsModulus peratomtype" << per_type(pm.young_modulus, wm.young_modulus) << "\n"
     << "fix m2 all property/global poissonsRatio peratomtype" << per_type(pm.poisson_ratio, wm.poisson_ratio) << "\n"
     << "fix m3 all property/global coefficientRestitution peratomtypepair" << per_pair(pm.restitution, wm.restitution) << "\n"
     << "fix m4 all property/global coefficientFriction peratomtypepair" << per_pair(pm.friction, wm.friction) << "\n";
  if (model == "hooke")
    in << "fix m5 all property/global characteristicVelocity scalar " << g17(params.characteristic_velocity) << "\n";
  in << "\npair_style      gran model " << model << " tangential history   # contact.model = " << scene.string("contact.model") << "\n"
     << "pair_coeff      * *\n\n"
     << "timestep        " << g17(params.dt) << "   # time.dt_dem\n\n"
     << "# walls (dem.box_walls, dem.planes)\n";
  for (const auto& P : planes)
    in << "fix " << P.fix_name << " all wall/gran model " << model << " tangential history primitive type " << W << " "
       << axis_name[P.axis] << " " << g17(P.position) << "\n";
  in << "\n";
  if (gravity) {
    const double gm = std::sqrt(dem::dot(params.gravity, params.gravity));
    if (gm > 0.0)
      in << "fix gravi all gravity " << g17(gm) << " vector " << g17(params.gravity.x / gm) << " " << g17(params.gravity.y / gm) << " "
         << g17(params.gravity.z / gm) << "   # physics.gravity\n";
  }
  in << (rotation ? "fix integr all nve/sphere\n" : "fix integr all nve          # effect rotation not named: no angular update\n")
     << "fix tscheck all check/timestep/gran " << ex.dump_every << " 0.2 0.2\n\n"
     << "compute rke   all erotate/sphere\n"
     << "compute cont  all contact/atom\n"
     << "compute cavg  all reduce ave c_cont\n"
     << "compute rad   all property/atom radius\n"
     << "variable ztop atom z+c_rad\n"
     << "compute ztop  all reduce max v_ztop\n"
     << "thermo_style    custom step atoms ke c_rke c_cavg c_ztop f_tscheck[1] f_tscheck[2] cpu\n"
     << "thermo_modify   norm no format float %.10g\n"
     << "thermo          ${dumpevery}\n\n"
     << "dump            dmp all custom ${dumpevery} dump.hotbed id type x y z vx vy vz radius\n"
     << "dump_modify     dmp sort id format \"%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"\n\n"
     << "run             ${nsteps}\n";

  // ---- README ----
  std::ostringstream md;
  md << "# LIGGGHTS case of the hotbed scene " << name << "\n\n"
     << "Written by `hotbed export liggghts` from `" << source << "`" << (descr.empty() ? "" : " (" + descr + ")") << ". "
     << "The DEM part of the scene as a LIGGGHTS 3.8 case: " << arr.size() << " particles, " << ex.steps << " steps of "
     << g6(params.dt) << " s.\n\n"
     << "| file | what |\n|---|---|\n"
     << "| `in.hotbed` | the input deck |\n"
     << "| `data.hotbed` | the particles (read_data: Atoms id type diameter density x y z" << (arr.velocity.empty() ? "" : "; Velocities") << ") |\n"
     << "| `dump.hotbed` | written by the run: id type x y z vx vy vz radius every " << ex.dump_every << " steps, %.17g |\n\n"
     << "## Run\n\n"
     << "From this directory (Debian: `apt-get install liggghts openmpi-bin`):\n\n"
     << "```sh\n"
     << "liggghts -in in.hotbed                      # serial\n"
     << "mpirun -np 4 liggghts -in in.hotbed         # 4 MPI ranks (processors * * *: LIGGGHTS splits the box)\n"
     << "mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -np 2 liggghts -in in.hotbed\n"
     << "                                            # as root, on a machine with fewer free cores than ranks\n"
     << "liggghts -in in.hotbed -var nsteps 1000     # a shorter run\n"
     << "mpirun -np 4 liggghts -in in.hotbed -var px 4 -var py 1 -var pz 1   # choose the grid (a shallow bed: split along x)\n"
     << "```\n\n"
     << "`processors * * *` lets LIGGGHTS choose the grid from the box; for a bed much lower than its box it "
        "may split along z and leave the upper ranks empty once the bed has settled: give the grid (`-var px`, "
        "`-var py`, `-var pz`) so that every rank holds part of the bed.\n\n"
     << "Back into hotbed: a scene with `arrangement.type = \"liggghts_dump\"`, `arrangement.file = \"dump.hotbed\"` "
     << "(`arrangement.timestep = -1`: the last snapshot) starts from the particles LIGGGHTS ended with.\n\n"
     << "## Carried over\n\n";
  for (const auto& c : ex.carried) md << "- " << c << "\n";
  md << "\n## Not carried over (hotbed simulates or writes it, this LIGGGHTS case does not)\n\n";
  for (const auto& c : ex.not_carried) md << "- " << c << "\n";
  md << "\n## Known differences\n\n"
     << "- LIGGGHTS' primitive plane walls act on both sides, hotbed's on the side the normal points to: the same while no "
        "particle centre crosses a wall (checked at export for the start).\n"
     << "- Floating-point sums run in a different order (and differ with the rank count), so a chaotic collapse of a bed "
        "diverges particle by particle after a few thousand steps; bulk measures (coordination, bed height, kinetic energy "
        "in the deterministic phase) agree: docs/scale-out.md gives the measured figures.\n";

  ex.files.push_back({"in.hotbed", in.str()});
  ex.files.push_back({"data.hotbed", data});
  ex.files.push_back({"README.md", md.str()});
  return ex;
}

void write_export_directory(const std::vector<ExportFile>& files, const std::string& dir, bool overwrite) {
  namespace fs = std::filesystem;
  require_output_directory(dir, "DIR");
  fs::path target = fs::path(dir);
  if (target.filename().empty()) target = target.parent_path();  // "out/" -> "out"
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(target, ec));
  if (exists && !overwrite)
    throw InputError(target.string() + ": the export directory exists (allowed: a new directory, or --overwrite to replace it)");
  if (exists && !fs::is_directory(fs::symlink_status(target, ec)))
    throw InputError(target.string() + ": exists and is not a directory (allowed: a directory path)");
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  make_directories(parent.string());
  const std::string stem = target.filename().string();
  const fs::path tmp = parent / ("." + stem + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp, ec);
  if (!fs::create_directory(tmp, ec) || ec)
    throw InputError(tmp.string() + ": cannot create the temporary export directory: " + ec.message());
  try {
    for (const auto& f : files) {
      const fs::path rel(f.name);
      HOTBED_VERIFY(!rel.is_absolute() && std::find(rel.begin(), rel.end(), fs::path("..")) == rel.end(),
                    "export file name outside the directory: " + f.name);
      if (rel.has_parent_path()) fs::create_directories(tmp / rel.parent_path());
      write_file_atomic((tmp / rel).string(), f.content);
      if (f.executable)
        fs::permissions(tmp / rel, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                                       fs::perms::others_exec);
    }
    if (exists) {
      const fs::path old = parent / ("." + stem + ".old-" + std::to_string(::getpid()));
      fs::remove_all(old, ec);
      fs::rename(target, old);
      try {
        fs::rename(tmp, target);
      } catch (...) {
        fs::rename(old, target, ec);  // put the old one back
        throw;
      }
      fs::remove_all(old, ec);
    } else {
      fs::rename(tmp, target);
    }
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(tmp, ec);
    throw InputError(target.string() + ": cannot write the export directory: " + e.code().message());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace hotbed::interop
