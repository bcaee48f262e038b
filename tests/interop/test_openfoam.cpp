// hotbed -> OpenFOAM DPMFoam (docs/scale-out.md): the exported case, and the proof that DPMFoam
// runs it and computes the same pressure drop.
//
//   export_case  (unit)      export_openfoam: what the files say, the positions to the bit, the
//                            drag and contact mapping, the refusals, the README's "not carried"
//   mapping      (unit)      tsuji_alpha against an independent integration of the damped Hertz
//                            collision; openfoam_drag_coefficient against hotbed's closures
//   dpmfoam/*    (interop)   the small fixed bed (tests/interop/data/fixed_bed_small.toml) in
//                            DPMFoam (serial, and on 2 MPI ranks), in hotbed, and Ergun's equation
//                            evaluated here: the pressure gradient in the bed; a small moving bed
//                            with contacts runs in DPMFoam without edits. Exit 77 (skipped, with a
//                            message) when DPMFoam or blockMesh is not installed (or mpirun, for
//                            the 2-rank test).
#define BOOST_TEST_MODULE openfoam
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include "closures/drag.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/dem/arrangement.h"
#include "lib/interop/openfoam_export.h"
#include "lib/sim/check.h"
#include "lib/sim/simulation.h"
#include "lib/sim/state.h"
#include "tests/interop/interop_test_util.h"

using namespace hotbed;
using namespace hotbed::interop_test;
namespace fs = std::filesystem;

namespace {

const std::string& file(const interop::OpenFoamExport& ex, const std::string& name) {
  for (const auto& f : ex.files)
    if (f.name == name) return f.content;
  BOOST_FAIL("the export has no file " << name);
  static const std::string none;
  return none;
}

/// Exit 77 (ctest SKIP_RETURN_CODE) with a message when the OpenFOAM programs are missing.
void require_openfoam(bool mpi = false) {
  std::string missing;
  for (const char* p : {"blockMesh", "DPMFoam"})
    if (!have(p)) missing += std::string(missing.empty() ? "" : ", ") + p;
  if (mpi && missing.empty() && !(have("mpirun") && have("decomposePar") &&
                                  std::system("mpirun --allow-run-as-root --oversubscribe -np 2 true > /dev/null 2>&1") == 0))
    missing = "mpirun (2 ranks) or decomposePar";
  if (!missing.empty()) {
    std::cout << "SKIPPED: " << missing << " not available (apt-get install openfoam" << (mpi ? " openmpi-bin" : "")
              << "); the DPMFoam comparison did not run\n";
    std::cout.flush();
    std::_Exit(77);
  }
}

/// Export `scene` into dir/case and run it there: blockMesh, then DPMFoam serially or on `ranks`
/// MPI ranks (decomposePar, mpirun, reconstructPar), with the environment the README names.
fs::path export_and_run(const Scene& scene, const fs::path& dir, int ranks) {
  const auto ex = interop::export_openfoam(scene, ranks);
  const fs::path c = dir / "case";
  interop::write_export_directory(ex.files, c.string(), false);
  std::string cmd = "cd '" + c.string() + "' && export WM_PROJECT_DIR=/usr/share/openfoam && blockMesh > log.blockMesh 2>&1 && ";
  if (ranks > 1)
    cmd += "decomposePar > log.decomposePar 2>&1 && mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -np " +
           std::to_string(ranks) + " DPMFoam -parallel > log.DPMFoam 2>&1 && reconstructPar > log.reconstructPar 2>&1";
  else
    cmd += "DPMFoam > log.DPMFoam 2>&1";
  const int rc = std::system(cmd.c_str());
  std::string log = read(c / "log.DPMFoam");
  BOOST_REQUIRE_MESSAGE(rc == 0, "DPMFoam case failed (" << rc << "): " << read(c / "log.blockMesh").substr(0, 2000)
                                                        << log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
  BOOST_REQUIRE_MESSAGE(log.find("nProcs : " + std::to_string(ranks)) != std::string::npos, "DPMFoam did not run on " << ranks << " rank(s)");
  BOOST_REQUIRE_MESSAGE(log.find("\nEnd\n") != std::string::npos, "DPMFoam did not reach its end: " << log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
  return c;
}

/// The cell values of an ascii OpenFOAM volScalarField file (uniform: n copies).
std::vector<double> read_scalar_field(const fs::path& p, std::size_t n) {
  std::istringstream in(read(p));
  std::string w;
  while (in >> w && w != "internalField") {
  }
  in >> w;
  std::vector<double> v;
  if (w == "uniform") {
    double x;
    in >> x;
    v.assign(n, x);
    return v;
  }
  BOOST_REQUIRE_EQUAL(w, "nonuniform");
  in >> w;  // List<scalar>
  std::size_t count = 0;
  in >> count;
  char paren;
  in >> paren;
  v.resize(count);
  for (auto& x : v) in >> x;
  BOOST_REQUIRE_EQUAL(count, n);
  return v;
}

/// The latest time directory of a case.
fs::path latest_time(const fs::path& c) {
  double best = -1.0;
  fs::path out;
  for (const auto& e : fs::directory_iterator(c)) {
    if (!e.is_directory()) continue;
    char* end = nullptr;
    const std::string s = e.path().filename().string();
    const double t = std::strtod(s.c_str(), &end);
    if (end && *end == '\0' && !s.empty() && t > best) best = t, out = e.path();
  }
  return out;
}

/// Ergun's pressure gradient, written out here (independent of the closure and of both codes).
double ergun_gradient(double eps, double U, double rho, double mu, double d) {
  return 150.0 * mu * (1 - eps) * (1 - eps) * U / (eps * eps * eps * d * d) + 1.75 * rho * (1 - eps) * U * U / (eps * eps * eps * d);
}

/// Plane-averaged pressure [Pa] per z layer of the DPMFoam p field (kinematic, times rho); cells
/// of one blockMesh block are numbered x fastest, then y, then z.
std::vector<double> dpmfoam_pressure_profile(const fs::path& c, const int n[3], double rho) {
  const std::size_t cells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  const auto p = read_scalar_field(latest_time(c) / "p", cells);
  std::vector<double> prof(static_cast<std::size_t>(n[2]), 0.0);
  for (std::size_t i = 0; i < cells; ++i) prof[i / (static_cast<std::size_t>(n[0]) * n[1])] += rho * p[i] / (n[0] * n[1]);
  return prof;
}

/// The fixed bed in DPMFoam and in hotbed against Ergun (docs/scale-out.md says why the tolerance).
void fixed_bed(int ranks) {
  const Scene scene = Scene::from_file(kData + "fixed_bed_small.toml");
  const double rho = scene.real("gas.density"), mu = scene.real("gas.viscosity"), d = scene.real("particles.diameter");
  const double U = scene.real("boundary.z_min.velocity");
  const double eps = 1.0 - std::numbers::pi / 6.0;  // simple cubic lattice, spacing = d
  const double ergun = ergun_gradient(eps, U, rho, mu, d);
  const fs::path dir = fresh_dir("openfoam_fixed" + std::to_string(ranks));
  const fs::path c = export_and_run(scene, dir, ranks);
  const auto ex = interop::export_openfoam(scene, ranks);
  const auto pf = dpmfoam_pressure_profile(c, ex.cells, rho);
  // cell layers 3..11 (z = 7-23 mm): inside the 30 mm bed, away from its ends
  const int k0 = 3, k1 = 11;
  const double h = scene.reals("domain.size")[2] / ex.cells[2];
  const double grad_of = (pf[k0] - pf[k1]) / ((k1 - k0) * h);
  // hotbed: the same scene, the same number of gas steps
  const sim::Pipeline pipe = sim::check_scene(scene);
  sim::Simulation sim(scene, pipe, nullptr);
  while (sim.steps() < ex.steps) sim.step();
  const auto ph = sim.state().gas->flow->pressure_profile(grid::Axis::z);
  const double grad_h = (ph[k0] - ph[k1]) / ((k1 - k0) * h);
  // DPMFoam's parcels must not have moved (the fixed bed's density factor): the cloud's last
  // momentum report over its mass is the parcels' mean velocity; times the run's duration it
  // bounds their mean displacement (the velocity grows from 0).
  const std::string log = read(c / "log.DPMFoam");
  double mass = 0.0, momentum = 0.0;
  std::sscanf(log.c_str() + log.find('=', log.rfind("Current mass in system")) + 1, "%lf", &mass);
  std::sscanf(log.c_str() + log.find('=', log.rfind("|Linear momentum|")) + 1, "%lf", &momentum);
  const double shift = momentum / mass * scene.real("time.end");
  std::printf("  DPMFoam's parcels: mean velocity %.3g m/s at the end, mean displacement < %.3g m\n", momentum / mass, shift);
  BOOST_CHECK_GT(mass, 0.0);
  BOOST_CHECK_LT(shift, 1e-6 * d);
  const double e_of = grad_of / ergun - 1.0, e_h = grad_h / ergun - 1.0, e_oh = grad_of / grad_h - 1.0;
  std::printf("fixed bed, DPMFoam on %d rank(s), %ld steps: -dp/dz DPMFoam %.6f Pa/m, hotbed %.6f Pa/m, Ergun %.6f Pa/m (eps %.6f, U %.3g m/s)\n"
              "  relative: DPMFoam/Ergun - 1 = %+.3e, hotbed/Ergun - 1 = %+.3e, DPMFoam/hotbed - 1 = %+.3e (tolerance 1e-3)\n",
              ranks, ex.steps, grad_of, grad_h, ergun, eps, U, e_of, e_h, e_oh);
  std::printf("  pressure over the whole column: DPMFoam %.4f Pa, hotbed %.4f Pa (bottom layer centre to top layer centre)\n",
              pf.front() - pf.back(), ph.front() - ph.back());
  std::fflush(stdout);
  BOOST_CHECK_LE(std::abs(e_of), 1e-3);
  BOOST_CHECK_LE(std::abs(e_h), 1e-3);
  BOOST_CHECK_LE(std::abs(e_oh), 1e-3);
  fs::remove_all(dir);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(export_case)

BOOST_AUTO_TEST_CASE(fixed_bed_files) {
  const Scene scene = Scene::from_file(kData + "fixed_bed_small.toml");
  const auto ex = interop::export_openfoam(scene, 3);
  BOOST_CHECK_EQUAL(ex.particles, 960);
  BOOST_CHECK_EQUAL(ex.steps, 20);
  BOOST_CHECK(ex.frozen);
  BOOST_CHECK_EQUAL(ex.drag_model, "ErgunWenYuDrag");
  const std::string& bm = file(ex, "system/blockMeshDict");
  for (const char* s : {"hex (0 1 2 3 4 5 6 7) (4 2 20) simpleGrading (1 1 1)", "(0.0080000000000000002 0.0040000000000000001 0.040000000000000001)",
                        "z_min\n    {\n        type patch;\n        faces ((0 3 2 1));"})
    BOOST_CHECK_MESSAGE(bm.find(s) != std::string::npos, "blockMeshDict lacks: " << s);
  const std::string& U = file(ex, "0/U.gas");
  BOOST_CHECK_NE(U.find("type            interstitialInletVelocity;   // superficial velocity / alpha.gas\n        inletVelocity   uniform (0 0 0.20000000000000001)"),
                 std::string::npos);
  BOOST_CHECK_NE(U.find("x_min\n    {\n        type            slip;"), std::string::npos);
  BOOST_CHECK_NE(file(ex, "0/p").find("z_max\n    {\n        type            fixedValue;\n        value           uniform 0;"), std::string::npos);
  BOOST_CHECK_NE(file(ex, "system/controlDict").find("deltaT          0.0001;"), std::string::npos);
  BOOST_CHECK_NE(file(ex, "system/decomposeParDict").find("numberOfSubdomains 3;"), std::string::npos);
  BOOST_CHECK_NE(file(ex, "constant/transportProperties").find("nu              1.5e-05;"), std::string::npos);
  const std::string& kc = file(ex, "constant/kinematicCloudProperties");
  for (const char* s : {"ErgunWenYuDrag   // closures.drag = ergun_1952", "rho0            2500000000;", "collisionModel  none;",
                        "positionsFile   \"kinematicCloudPositions.0\";   // 960 particles", "value   0.001;"})
    BOOST_CHECK_MESSAGE(kc.find(s) != std::string::npos, "kinematicCloudProperties lacks: " << s);
  BOOST_CHECK_EQUAL(kc.find("gravity;"), std::string::npos);  // a fixed bed: no gravity force
  // The positions file read back: every centre, to the bit.
  const auto arr = dem::build_arrangement(scene);
  std::istringstream pos(file(ex, "constant/kinematicCloudPositions.0"));
  std::string line;
  while (std::getline(pos, line) && line != "(") {
  }
  std::size_t n = 0, exact = 0;
  while (std::getline(pos, line) && line != ")") {
    double x, y, z;
    BOOST_REQUIRE(std::sscanf(line.c_str(), "(%lf %lf %lf)", &x, &y, &z) == 3);
    exact += x == arr.position[n][0] && y == arr.position[n][1] && z == arr.position[n][2];
    ++n;
  }
  BOOST_CHECK_EQUAL(n, 960u);
  BOOST_CHECK_EQUAL(exact, 960u);
  const std::string& md = file(ex, "README.md");
  for (const char* s : {"## Not carried over", "export WM_PROJECT_DIR=/usr/share/openfoam", "fixed particles:", "mpirun -np 3 DPMFoam -parallel",
                        "DPMFoam has no energy equation"})
    BOOST_CHECK_MESSAGE(md.find(s) != std::string::npos, "README lacks: " << s);
}

BOOST_AUTO_TEST_CASE(paper_bed_lists_heat_and_maps_contacts) {
  const Scene scene = Scene::from_file(std::string(HOTBED_SOURCE_DIR) + "/scenes/paper/bubbling_h05_u05.toml", {"time.end=0.0004"});
  const auto ex = interop::export_openfoam(scene);
  BOOST_CHECK(!ex.frozen);
  BOOST_CHECK_EQUAL(ex.steps, 2);
  BOOST_CHECK_EQUAL(ex.drag_model, "ErgunWenYuDrag");
  std::string all;
  for (const auto& s : ex.not_carried) all += s + "\n";
  for (const char* e : {"gas_energy:", "particle_energy:", "interphase_heat:", "heat_production:", "tangential contact:", "time.dt_dem:",
                        "coupling.kernel = trilinear"})
    BOOST_CHECK_MESSAGE(all.find(e) != std::string::npos, "not listed: " << e);
  std::string carried;
  for (const auto& s : ex.carried) carried += s + "\n";
  BOOST_CHECK_NE(carried.find("beetstra_2007 -> ErgunWenYuDrag: a different law"), std::string::npos);
  const std::string& kc = file(ex, "constant/kinematicCloudProperties");
  char alpha[80];
  std::snprintf(alpha, sizeof alpha, "alpha               %.17g;", interop::tsuji_alpha(0.6));
  for (const std::string& s : {std::string("pairModel pairSpringSliderDashpot;"), std::string("wallModel wallSpringSliderDashpot;"), std::string(alpha),
                              std::string("b                   1.5;"), std::string("gravity;"), std::string("rho0            667;")})
    BOOST_CHECK_MESSAGE(kc.find(s) != std::string::npos, "kinematicCloudProperties lacks: " << s);
  // walls: x faces no_slip particle walls -> wall patches with the collision wall model
  BOOST_CHECK_NE(file(ex, "system/blockMeshDict").find("x_min\n    {\n        type wall;"), std::string::npos);
  BOOST_CHECK_NE(file(ex, "0/U.gas").find("x_min\n    {\n        type            noSlip;"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(refusals) {
  const std::string f = kData + "fixed_bed_small.toml";
  auto msg = [&](const std::string& scene_file, std::vector<std::string> sets) {
    return input_error([&] { interop::export_openfoam(Scene::from_file(scene_file, sets)); });
  };
  BOOST_CHECK_NE(msg(kData + "settle_small.toml", {}).find("the scene has no gas (physics.effects does not name gas_flow)"), std::string::npos);
  BOOST_CHECK_NE(msg(f, {"boundary.z_min.ramp_time=0.1"}).find("a ramped inlet"), std::string::npos);
  BOOST_CHECK_NE(msg(f, {"physics.effects=[\"gas_flow\",\"porosity\",\"drag\",\"particle_motion\",\"contacts\"]",
                         "dem.planes.shelf.point=[0,0,0.035]", "dem.planes.shelf.normal=[0,0,-1]"})
                     .find("plane wall 'shelf' inside the box"),
                 std::string::npos);
  BOOST_CHECK_NE(input_error([&] { interop::export_openfoam(Scene::from_file(f), 0); }).find("--ranks = 0"), std::string::npos);
  // the message names the file and the key (Scene::error)
  const std::string m = msg(kData + "settle_small.toml", {});
  BOOST_CHECK_NE(m.find("settle_small.toml"), std::string::npos);
  BOOST_CHECK_NE(m.find("physics.effects"), std::string::npos);
}

/// Scene text reaches only README.md, sanitized: an OpenFOAM dictionary runs code with #calc and
/// #include, so the dictionaries hold numbers and names from the scene schema's allowed lists only.
BOOST_AUTO_TEST_CASE(scene_text_cannot_reach_a_dictionary) {
  const auto ex = interop::export_openfoam(Scene::from_file(
      kData + "fixed_bed_small.toml", {"scene.name=\"x #calc \\\"system(touch /tmp/pwned)\\\";\"", "scene.description=\"#include \\\"/etc/passwd\\\"\""}));
  for (const auto& f : ex.files) {
    BOOST_CHECK_MESSAGE(f.content.find("#calc") == std::string::npos && f.content.find("#include") == std::string::npos,
                        f.name << " holds scene text as a directive");
    if (f.name != "README.md") BOOST_CHECK_MESSAGE(f.content.find("pwned") == std::string::npos, f.name << " holds scene text");
  }
  BOOST_CHECK_NE(file(ex, "README.md").find("x _calc _system(touch /tmp/pwned)_;"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(written_whole) {
  const fs::path dir = fresh_dir("openfoam_whole");
  const auto ex = interop::export_openfoam(Scene::from_file(kData + "fixed_bed_small.toml"));
  interop::write_export_directory(ex.files, (dir / "case").string(), false);
  for (const auto& f : ex.files) BOOST_CHECK_EQUAL(read(dir / "case" / f.name), f.content);
  BOOST_CHECK((fs::status(dir / "case" / "Allrun").permissions() & fs::perms::owner_exec) != fs::perms::none);
  // an existing case is refused without --overwrite and left as it was
  BOOST_CHECK_NE(input_error([&] { interop::write_export_directory(ex.files, (dir / "case").string(), false); }).find("exists"), std::string::npos);
  // (a failure half-way leaves nothing behind: export_deck/whole_or_nothing in test_interop.cpp)
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(mapping)

/// The damped Hertz collision x'' = -x^(3/2) - alpha x^(1/4) x' (DPMFoam's normal law scaled:
/// delta = delta_0 x, t = sqrt(m / (k delta_0^(1/2))) tau), integrated here with RK4 from x = 0,
/// x' = 1 until x returns to 0: the restitution is -x'_end. tsuji_alpha(e) must give e back.
BOOST_AUTO_TEST_CASE(tsuji_alpha_gives_the_restitution) {
  for (double e : {0.1, 0.3, 0.6, 0.9, 0.99}) {
    const double a = interop::tsuji_alpha(e);
    auto rhs = [a](double x, double v) { return x > 0 ? -std::pow(x, 1.5) - a * std::pow(x, 0.25) * v : 0.0; };
    double x = 0.0, v = 1.0;
    const double h = 1e-5;
    while (true) {
      const double k1x = v, k1v = rhs(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = rhs(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = rhs(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = rhs(x + h * k3x, v + h * k3v);
      const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x), vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      if (xn <= 0.0 && vn < 0.0) {
        v = vn;  // the overshoot of one step of 1e-5 changes v by < 1e-5 (|x''| <= ~1 near x = 0)
        break;
      }
      x = xn;
      v = vn;
    }
    BOOST_TEST_CONTEXT("e = " << e << ", alpha = " << a) { BOOST_CHECK_SMALL(-v / e - 1.0, 1e-4); }
  }
}

/// DPMFoam's drag (its v1912 formulas, transcribed in the exporter) is the whole fluid force;
/// hotbed's closures give the drag-only force, and in a fixed bed drag + pressure-gradient force
/// is c_drag / eps (closures/drag.h). Ergun (eps < 0.8), Wen-Yu and Gidaspow are the same law.
BOOST_AUTO_TEST_CASE(drag_laws_agree_where_they_are_the_same) {
  const double rho = 1.2, mu = 1.8e-5, d = 1e-3;
  struct Case {
    std::string closure, model;
    double eps;
  };
  for (const auto& c : {Case{"ergun_1952", "ErgunWenYuDrag", 0.4}, Case{"ergun_1952", "ErgunWenYuDrag", 0.7}, Case{"gidaspow_1994", "ErgunWenYuDrag", 0.45},
                        Case{"gidaspow_1994", "ErgunWenYuDrag", 0.9}, Case{"wen_yu_1966", "WenYuDrag", 0.85}, Case{"wen_yu_1966", "WenYuDrag", 0.99}})
    for (double slip : {0.01, 0.5, 5.0, 50.0}) {
      const auto cl = Registry<closures::DragClosure>::instance().create(c.closure);
      const double hot = closures::drag_particle_coefficient(cl->F(c.eps, rho * d * c.eps * slip / mu), c.eps, mu, d) / c.eps;
      const double of = interop::openfoam_drag_coefficient(c.model, c.eps, slip, rho, mu, d);
      BOOST_TEST_CONTEXT(c.closure << " eps " << c.eps << " slip " << slip) { BOOST_CHECK_SMALL(of / hot - 1.0, 1e-12); }
    }
  // Beetstra is not in DPMFoam: the exporter says how far ErgunWenYuDrag is from it (here ~10-40 %).
  const auto b = Registry<closures::DragClosure>::instance().create("beetstra_2007");
  const double eps = 0.45, slip = 0.5;
  const double ratio = interop::openfoam_drag_coefficient("ErgunWenYuDrag", eps, slip, rho, mu, d) /
                       (closures::drag_particle_coefficient(b->F(eps, rho * d * eps * slip / mu), eps, mu, d) / eps);
  BOOST_TEST_MESSAGE("ErgunWenYuDrag / beetstra_2007 at eps 0.45, slip 0.5 m/s: " << ratio);
  BOOST_CHECK(std::abs(ratio - 1.0) > 0.01);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(dpmfoam)

BOOST_AUTO_TEST_CASE(fixed_bed_serial) {
  require_openfoam();
  fixed_bed(1);
}

BOOST_AUTO_TEST_CASE(fixed_bed_mpi2) {
  require_openfoam(true);
  fixed_bed(2);
}

/// A small bed with everything DPMFoam gets (moving parcels, gravity, Hertz contacts with the
/// walls, Beetstra -> ErgunWenYuDrag, no-slip walls) runs without edits; the parcels stay in the
/// box and none is lost.
BOOST_AUTO_TEST_CASE(moving_bed_runs) {
  require_openfoam();
  const Scene scene = Scene::from_file(
      kData + "fixed_bed_small.toml",
      {"physics.effects=[\"gas_flow\",\"gravity\",\"porosity\",\"drag\",\"pressure_gradient_force\",\"particle_motion\",\"contacts\",\"rotation\"]",
       "closures.drag=\"beetstra_2007\"", "particles.diameter=0.995e-3", "particles.density=667", "arrangement.jitter=2e-6",
       "arrangement.region_max=[0.008,0.004,0.01]", "boundary.x_min.type=\"no_slip\"", "boundary.x_max.type=\"no_slip\"",
       "boundary.z_min.velocity=0.3", "time.dt_gas=1e-4", "time.end=0.001", "coupling.kernel=\"trilinear\""});
  const fs::path dir = fresh_dir("openfoam_moving");
  const fs::path c = export_and_run(scene, dir, 1);
  const std::string log = read(c / "log.DPMFoam");
  BOOST_CHECK_NE(log.find("Selecting particle force ErgunWenYuDrag"), std::string::npos);
  BOOST_CHECK_NE(log.find("Selecting particle force gravity"), std::string::npos);
  BOOST_CHECK_NE(log.find("pairSpringSliderDashpot"), std::string::npos);
  // the last report of the cloud: all 320 parcels still there
  const auto at = log.rfind("Current number of parcels");
  BOOST_REQUIRE(at != std::string::npos);
  long parcels = 0;
  std::sscanf(log.c_str() + log.find('=', at) + 1, "%ld", &parcels);
  BOOST_CHECK_EQUAL(parcels, 320);
  std::cout << "moving bed: DPMFoam ran 10 steps, " << parcels << " parcels at the end\n";
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()
