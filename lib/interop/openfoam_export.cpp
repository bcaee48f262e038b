// The cold-flow CFD-DEM part of a scene as an OpenFOAM v1912 DPMFoam case. See openfoam_export.h
// and docs/scale-out.md.
#include "lib/interop/openfoam_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <sstream>

#include "closures/drag.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/dem/arrangement.h"
#include "lib/dem/dem_scene.h"
#include "lib/gas/gas_scene.h"
#include "lib/interop/number_text.h"
#include "lib/sim/check.h"
#include "lib/sim/effects.h"

namespace hotbed::interop {
namespace {

/// The banner and FoamFile header every OpenFOAM dictionary starts with.
std::string foam_header(const std::string& cls, const std::string& location, const std::string& object) {
  std::string s =
      "/*--------------------------------*- C++ -*----------------------------------*\\\n"
      "  OpenFOAM v1912 case written by `hotbed export openfoam` (see README.md)\n"
      "\\*---------------------------------------------------------------------------*/\n"
      "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " +
      cls + ";\n";
  if (!location.empty()) s += "    location    \"" + location + "\";\n";
  s += "    object      " + object + ";\n}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
  return s;
}

const char* kSideNames[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};

/// The four vertices of each box face, ordered so that the normal points out of the box
/// (vertices 0-3 at z = 0 counter-clockwise from the origin, 4-7 above them).
const char* kFaces[6] = {"(0 4 7 3)", "(2 6 5 1)", "(1 5 4 0)", "(3 7 6 2)", "(0 3 2 1)", "(4 5 6 7)"};

/// What each effect means for the DPMFoam case when DPMFoam has no counterpart.
std::string omitted_effect_text(const std::string& e) {
  if (e == "gas_energy") return "gas_energy: no gas temperature (DPMFoam solves no energy equation; boundary temperatures and gas.heat_capacity, gas.conductivity are not used)";
  if (e == "particle_energy") return "particle_energy: no particle temperatures (DPMFoam's kinematic cloud has none; particles.initial_temperature and heat_capacity are not used)";
  if (e == "interphase_heat") return "interphase_heat: no gas-particle heat exchange (closures.nusselt is not used)";
  if (e == "heat_production") return "heat_production: no heat production in the particles (heat_production is not used)";
  return e + ": not expressed in DPMFoam";
}

/// The DPMFoam drag force closest to a hotbed drag closure, and how close.
struct DragChoice {
  std::string model, relation;
};

DragChoice drag_choice(const std::string& closure) {
  if (closure == "wen_yu_1966") return {"WenYuDrag", "the same law (Wen & Yu, C_d Re from Schiller-Naumann, eps^-2.65 on the drag-only force)"};
  if (closure == "gidaspow_1994") return {"ErgunWenYuDrag", "the same law (Ergun below eps = 0.8, Wen & Yu above; DPMFoam switches at eps < 0.8, hotbed at eps <= 0.8)"};
  if (closure == "ergun_1952") return {"ErgunWenYuDrag", "the same law for eps < 0.8 (Ergun); above, DPMFoam's model switches to Wen & Yu where hotbed stays with Ergun"};
  return {"ErgunWenYuDrag", "a different law: DPMFoam v1912's lagrangian library has no " + closure + "; ErgunWenYuDrag (Gidaspow's Ergun / Wen-Yu) is the nearest dense-bed drag it has"};
}

}  // namespace

double tsuji_alpha(double e) {
  const double l = std::log(e);
  return std::sqrt(5.0) * std::abs(l) / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

double openfoam_drag_coefficient(const std::string& model, double eps, double slip, double rho, double mu, double d) {
  // ErgunWenYuDragForce / WenYuDragForce::calcCoupled (OpenFOAM v1912): Sp = (mass / rho_p) * ...,
  // Re = rho d |u - v| / mu with the interstitial slip; CdRe(x) = 24 (1 + 0.15 x^0.687) (x < 1000),
  // 0.44 x otherwise, evaluated at x = eps Re.
  const double vp = std::numbers::pi * d * d * d / 6.0;
  const double Re = rho * d * slip / mu;
  auto wen_yu = [&] {
    const double x = eps * Re;
    const double CdRe = x < 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(x, 0.687)) : 0.44 * x;
    return vp * 0.75 * CdRe * mu * std::pow(eps, -2.65) / (eps * d * d);
  };
  if (model == "WenYuDrag") return wen_yu();
  HOTBED_VERIFY(model == "ErgunWenYuDrag", "unknown DPMFoam drag model " + model);
  if (eps < 0.8) return vp * (150.0 * (1.0 - eps) / eps + 1.75 * Re) * mu / (eps * d * d);
  return wen_yu();
}

OpenFoamExport export_openfoam(const Scene& scene, int ranks) {
  const sim::Pipeline pipe = sim::check_scene(scene);
  if (!pipe.gas())
    throw scene.error("physics.effects",
                      "the scene has no gas (physics.effects does not name gas_flow): a DPMFoam case is a gas flow carrying a particle "
                      "cloud, and without the gas there is nothing for it to solve; for the particles alone use `hotbed export liggghts`",
                      "physics.effects with gas_flow (and porosity, drag for the coupling)");
  const dem::Arrangement arr = dem::build_arrangement(scene);
  if (arr.size() == 0)
    throw scene.error("arrangement.count", "the arrangement holds no particles: DPMFoam's cloud would be empty",
                      "an arrangement with at least one particle");
  const gas::GasSetup gs = gas::gas_setup_from_scene(scene, pipe.has("gravity"));
  const double rho_g = gs.properties.density, mu_g = gs.properties.viscosity;
  const double rho_p = scene.real("particles.density");
  const bool moving = pipe.moving(), contacts = moving && pipe.has("contacts"), gravity = pipe.has("gravity");
  const dem::DemParameters params = dem::dem_parameters_from_scene(scene);
  if (moving) {
    // The checks `hotbed run` makes on the DEM (the time step against the Rayleigh limit, ...).
    dem::DemParameters p = params;
    p.contacts = contacts;
    p.rotation = pipe.has("rotation");
    if (!gravity) p.gravity = {0.0, 0.0, 0.0};
    (void)dem::build_dem_system(scene, dem::to_particle_set(arr, rho_p), p);
  }
  if (!(ranks >= 1 && ranks <= 100000))
    throw InputError("--ranks = " + std::to_string(ranks) + ": not a number of MPI ranks (allowed: 1 to 100000)");

  OpenFoamExport ex;
  ex.particles = static_cast<long>(arr.size());
  ex.dt = scene.real("time.dt_gas");
  ex.steps = sim::outer_step_count(scene, pipe, scene.real("time.end"), "time.end");
  ex.ranks = ranks;
  ex.frozen = !moving;
  ex.density_factor = ex.frozen ? 1.0e6 : 1.0;
  for (int a = 0; a < 3; ++a) ex.cells[a] = gs.grid.n(static_cast<grid::Axis>(a));
  const auto L = scene.reals("domain.size");

  // ---- the faces: gas boundary condition, particle wall, patch type ----
  const auto box_walls = scene.strings("dem.box_walls");
  struct Face {
    std::string name, patch_type;
    gas::BcType bc = gas::BcType::no_slip;
    double velocity = 0.0, pressure = 0.0;
    bool particle_wall = false;
  };
  std::vector<Face> faces(6);
  for (int s = 0; s < 6; ++s) {
    Face& f = faces[static_cast<std::size_t>(s)];
    f.name = kSideNames[s];
    const auto& b = gs.boundaries[static_cast<std::size_t>(s)];
    f.bc = b.type;
    f.velocity = b.superficial_velocity;
    f.pressure = b.pressure;
    f.particle_wall = std::find(box_walls.begin(), box_walls.end(), f.name) != box_walls.end();
    const std::string key = "boundary." + f.name;
    if (b.type == gas::BcType::velocity_inlet && b.ramp_time > 0.0)
      throw scene.error(key + ".ramp_time",
                        "a ramped inlet: DPMFoam's interstitialInletVelocity (the superficial-velocity inlet) takes a constant value",
                        "ramp_time = 0 (a constant inlet velocity)");
    if (b.type == gas::BcType::periodic)
      f.patch_type = "cyclic";
    else
      f.patch_type = f.particle_wall && contacts ? "wall" : "patch";
  }
  if (moving && !params.walls.empty())
    for (const auto& w : params.walls) {
      const bool box_face = w.name.size() == 5 && (w.name.substr(1) == "_min" || w.name.substr(1) == "_max");
      if (!box_face)
        throw scene.error("dem.planes." + w.name + ".normal",
                          "plane wall '" + w.name + "' inside the box: the walls of a DPMFoam case are the patches of its mesh "
                          "(the box faces); an extra plane has no counterpart",
                          "no dem.planes (particle walls on the box faces only: dem.box_walls)");
    }

  // ---- particles: one injector per diameter ----
  std::map<double, std::vector<std::size_t>> by_diameter;
  for (std::size_t i = 0; i < arr.size(); ++i) by_diameter[arr.diameter[i]].push_back(i);
  if (by_diameter.size() > 64)
    throw scene.error("arrangement.file",
                      "the particles have " + std::to_string(by_diameter.size()) +
                          " different diameters: the case writes one manualInjection per diameter (a positions file each)",
                      "at most 64 distinct diameters");
  std::array<double, 3> u0{0.0, 0.0, 0.0};
  bool uniform_velocity = true;
  if (!arr.velocity.empty()) {
    u0 = arr.velocity.front();
    for (const auto& v : arr.velocity) uniform_velocity = uniform_velocity && v == u0;
  }
  if (!uniform_velocity) u0 = {0.0, 0.0, 0.0};
  double dmax = 0.0, ztop = 0.0;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    dmax = std::max(dmax, arr.diameter[i]);
    ztop = std::max(ztop, arr.position[i][2] + 0.5 * arr.diameter[i]);
  }

  // ---- drag ----
  if (pipe.has("drag")) ex.drag_model = drag_choice(scene.string("closures.drag")).model;
  double drag_ratio = 0.0, eps_bed = 0.0, slip = 0.0;
  if (!ex.drag_model.empty()) {
    // How close: DPMFoam's per-particle coefficient against hotbed's drag plus pressure-gradient
    // force in a fixed bed (c_total = c_drag / eps, closures/drag.h), at the start's bed voidage and
    // the inlet's interstitial velocity.
    eps_bed = std::clamp(1.0 - arr.solid_volume() / (L[0] * L[1] * ztop), 0.05, 1.0);
    for (const auto& f : faces)
      if (f.bc == gas::BcType::velocity_inlet) slip = std::max(slip, std::abs(f.velocity) / eps_bed);
    const auto closure = Registry<closures::DragClosure>::instance().create(scene.string("closures.drag"));
    const double d = arr.diameter.front();
    const double c_h = closures::drag_particle_coefficient(closure->F(eps_bed, rho_g * d * eps_bed * slip / mu_g), eps_bed, mu_g, d) / eps_bed;
    drag_ratio = openfoam_drag_coefficient(ex.drag_model, eps_bed, slip, rho_g, mu_g, d) / c_h;
  }

  const std::string name = liggghts_comment_text(scene.string("scene.name"));
  const std::string descr = liggghts_comment_text(scene.string("scene.description"));
  const std::string source = liggghts_comment_text(scene.source_name());
  const dem::Material pm = params.class_materials.front(), wm = params.wall_material;
  const double alpha_pp = tsuji_alpha(pm.restitution), alpha_pw = tsuji_alpha(wm.restitution);

  // ---- what carries over, what does not ----
  ex.carried.push_back("mesh: one hex block [0, " + g6(L[0]) + "] x [0, " + g6(L[1]) + "] x [0, " + g6(L[2]) + "] m, " +
                       std::to_string(ex.cells[0]) + " x " + std::to_string(ex.cells[1]) + " x " + std::to_string(ex.cells[2]) +
                       " cells (grid.cells); patches x_min ... z_max");
  {
    std::string bl;
    for (const auto& f : faces) {
      bl += (bl.empty() ? "" : "; ") + f.name + ": ";
      switch (f.bc) {
        case gas::BcType::velocity_inlet: bl += "velocity_inlet " + g6(f.velocity) + " m/s superficial -> interstitialInletVelocity"; break;
        case gas::BcType::pressure_outlet: bl += "pressure_outlet " + g6(f.pressure) + " Pa -> p = " + g6(f.pressure / rho_g) + " m^2/s^2 (kinematic), pressureInletOutletVelocity"; break;
        case gas::BcType::no_slip: bl += "no_slip -> noSlip"; break;
        case gas::BcType::free_slip: bl += "free_slip -> slip"; break;
        case gas::BcType::periodic: bl += "periodic -> cyclic"; break;
      }
      bl += " (" + f.patch_type + ")";
    }
    ex.carried.push_back("gas boundaries: " + bl);
  }
  ex.carried.push_back("gas: rho = " + g6(rho_g) + " kg/m^3, nu = mu/rho = " + g6(mu_g / rho_g) + " m^2/s (laminar, incompressible); initial velocity [" +
                       g6(gs.initial_velocity[0]) + ", " + g6(gs.initial_velocity[1]) + ", " + g6(gs.initial_velocity[2]) + "] m/s");
  ex.carried.push_back(std::string("gravity: ") + (gravity ? "[" + g6(gs.properties.gravity[0]) + ", " + g6(gs.properties.gravity[1]) + ", " +
                                                                 g6(gs.properties.gravity[2]) + "] m/s^2 (constant/g" +
                                                                 (moving ? "; the particle force gravity, with buoyancy" : "") + ")"
                                                           : "off (effect gravity not named): g = 0"));
  ex.carried.push_back(std::to_string(arr.size()) + " particles (" + liggghts_comment_text(arr.description) + "), centres at %.17g in " +
                       std::to_string(by_diameter.size()) + " positions file(s), one per diameter; one particle per parcel (nParticle 1)" +
                       (arr.velocity.empty() ? "" : uniform_velocity ? "; velocity U0 = [" + g6(u0[0]) + ", " + g6(u0[1]) + ", " + g6(u0[2]) + "] m/s" : ""));
  if (!ex.drag_model.empty())
    ex.carried.push_back("drag: closures.drag = " + scene.string("closures.drag") + " -> " + ex.drag_model + ": " +
                         drag_choice(scene.string("closures.drag")).relation + "; at the start's bed voidage " + g6(eps_bed) +
                         " and interstitial slip " + g6(slip) + " m/s DPMFoam's force is " + g6(drag_ratio) +
                         " times hotbed's drag + pressure-gradient force (DPMFoam's drag is the whole fluid force: its gas feels -grad p "
                         "on the full volume, so there is no separate pressureGradient force)");
  else
    ex.carried.push_back("drag: off (effect drag not named): no particle force couples the cloud to the gas");
  if (contacts)
    ex.carried.push_back("contacts: pairCollision, pairSpringSliderDashpot and wallSpringSliderDashpot with b = 1.5 (Hertz, k_n = 4/3 E* sqrt(R*)), "
                         "E = " + g6(pm.young_modulus) + " Pa, nu = " + g6(pm.poisson_ratio) + ", mu = " + g6(pm.friction) +
                         " (walls: E = " + g6(wm.young_modulus) + " Pa, nu = " + g6(wm.poisson_ratio) + ", mu = " + g6(wm.friction) +
                         "); Tsuji damping alpha = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2) = " + g6(alpha_pp) + " (e = " + g6(pm.restitution) +
                         "), walls " + g6(alpha_pw) + " (e = " + g6(wm.restitution) + "): the normal law is hotbed's damped Hertz law");
  ex.carried.push_back("time: deltaT = time.dt_gas = " + g6(ex.dt) + " s, endTime = time.end = " + g6(scene.real("time.end")) + " s (" +
                       std::to_string(ex.steps) + " steps), fields written every output.interval = " + g6(scene.real("output.interval")) + " s");
  ex.carried.push_back("MPI: system/decomposeParDict, " + std::to_string(ranks) + " subdomains (method simple, split along x)");

  for (const auto& e : pipe.effects())
    if (e == "gas_energy" || e == "particle_energy" || e == "interphase_heat" || e == "heat_production") ex.not_carried.push_back(omitted_effect_text(e));
  if (ex.frozen)
    ex.not_carried.push_back("fixed particles: the scene does not name particle_motion, and DPMFoam has no switch that holds parcels still; the case "
                             "gives them density " + g6(ex.density_factor) + " x particles.density (rho0 = " + g6(ex.density_factor * rho_p) +
                             " kg/m^3), no gravity force and no collisions, so the drag accelerates them by a 1e-6 part of what it would; the "
                             "drag force per parcel does not depend on its density (it is V_p times the coefficient), so the gas sees the same bed");
  if (scene.real("coupling.smoothing_length") > 0.0)
    ex.not_carried.push_back("coupling.smoothing_length: DPMFoam does not smooth the volume fraction or the forces");
  if (!pipe.has("porosity"))
    ex.not_carried.push_back("porosity not named: hotbed's gas does not see the particle volume; DPMFoam always does (alpha.gas = 1 - parcel volume / cell volume)");
  else if (scene.string("coupling.kernel") != "centroid")
    ex.not_carried.push_back("coupling.kernel = " + scene.string("coupling.kernel") + ": DPMFoam counts a parcel's volume in the cell of its centre and puts its force there (hotbed's centroid kernel); "
                             "the gas velocity is interpolated to the parcel (cellPoint), like the kernel's interpolation back");
  if (pipe.has("drag") && !pipe.has("pressure_gradient_force"))
    ex.not_carried.push_back("pressure_gradient_force not named: hotbed's particles feel the drag-only force; DPMFoam's drag is the whole fluid force (drag + pressure gradient)");
  if (moving && !pipe.has("rotation")) ex.not_carried.push_back("rotation not named: DPMFoam's colliding parcels always rotate (torque from tangential contact forces)");
  if (contacts) {
    ex.not_carried.push_back("tangential contact: DPMFoam's spring k_t = 8 G* sqrt(R* delta) is hotbed's, but its tangential damping equals the normal one "
                             "(hotbed: sqrt(S_t / S_n) times it) and a sliding contact resets its spring to 0 (hotbed keeps it at the Coulomb limit)");
    if (params.model != dem::ContactModel::hertz_mindlin)
      ex.not_carried.push_back("contact.model = linear_spring_dashpot: DPMFoam's spring-slider-dashpot is written Hertzian (b = 1.5) with the scene's E and nu, "
                               "not hotbed's linear spring from contact.characteristic_velocity");
    ex.not_carried.push_back("time.dt_dem: DPMFoam sub-steps the collisions by itself (collisionResolutionSteps 12 steps per Hertz contact time at the "
                             "fastest parcel's speed)");
  }
  if (moving && !contacts) ex.not_carried.push_back("contacts not named: collisionModel none (parcels pass through each other and the walls)");
  if (!uniform_velocity)
    ex.not_carried.push_back("particle velocities: the arrangement's velocities differ from particle to particle; manualInjection gives one U0 per "
                             "injector, so the parcels start at rest");
  if (moving && !contacts)
    for (const auto& f : faces)
      if (f.particle_wall && f.bc != gas::BcType::periodic)
        ex.not_carried.push_back("particle wall " + f.name + " (dem.box_walls): without contacts DPMFoam's parcels rebound from the patch (localInteraction "
                                 "rebound, e and mu of walls.*)");
  if (!scene.children("classes").empty())
    ex.not_carried.push_back("particle classes: one cloud for all (the classes differ only in heat production here)");
  ex.not_carried.push_back("gas_solver.*: DPMFoam solves with PISO (2 correctors, GAMG for p to 1e-8); hotbed's projection method and its tolerances are not carried");
  ex.not_carried.push_back("hotbed's outputs (VTK, CSV time series, profiles, figures, statistics.*, diagnostics.json): DPMFoam writes its time directories");
  ex.not_carried.push_back("alphaMax 0.99: DPMFoam's lower bound on the gas fraction is 1 - alphaMax = 0.01");

  // ---- system/blockMeshDict ----
  std::ostringstream bm;
  bm << foam_header("dictionary", "system", "blockMeshDict") << "// the scene's box and grid (domain.size, grid.cells)\nscale 1;\n\nvertices\n(\n";
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 4; ++c) {
      const double x = (c == 1 || c == 2) ? L[0] : 0.0, y = (c >= 2) ? L[1] : 0.0, z = k ? L[2] : 0.0;
      bm << "    (" << g17(x) << " " << g17(y) << " " << g17(z) << ")\n";
    }
  bm << ");\n\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (" << ex.cells[0] << " " << ex.cells[1] << " " << ex.cells[2] << ") simpleGrading (1 1 1)\n);\n\n"
     << "edges\n(\n);\n\nboundary\n(\n";
  for (int s = 0; s < 6; ++s) {
    const Face& f = faces[static_cast<std::size_t>(s)];
    bm << "    " << f.name << "\n    {\n        type " << f.patch_type << ";\n";
    if (f.patch_type == "cyclic") bm << "        neighbourPatch " << kSideNames[s ^ 1] << ";\n";
    bm << "        faces (" << kFaces[s] << ");\n    }\n";
  }
  bm << ");\n\nmergePatchPairs\n(\n);\n";

  // ---- system/controlDict ----
  std::ostringstream cd;
  cd << foam_header("dictionary", "system", "controlDict") << "application     DPMFoam;\n\nstartFrom       latestTime;\nstartTime       0;\n"
     << "stopAt          endTime;\nendTime         " << g17(scene.real("time.end")) << ";   // time.end\n"
     << "deltaT          " << g17(ex.dt) << ";   // time.dt_gas\n\n"
     << "writeControl    adjustableRunTime;\nwriteInterval   " << g17(scene.real("output.interval")) << ";   // output.interval\n"
     << "purgeWrite      0;\nwriteFormat     ascii;\nwritePrecision  12;\nwriteCompression off;\ntimeFormat      general;\ntimePrecision   8;\n"
     << "runTimeModifiable no;\nadjustTimeStep  no;\n";

  // ---- system/fvSchemes, fvSolution ----
  const bool upwind = gs.options.convection == gas::Convection::upwind;
  std::ostringstream fs_;
  fs_ << foam_header("dictionary", "system", "fvSchemes") << "ddtSchemes\n{\n    default         Euler;\n}\n\n"
      << "gradSchemes\n{\n    default         Gauss linear;\n}\n\n"
      << "divSchemes\n{\n    default         none;\n    div(alphaPhi.gas,U.gas)    Gauss " << (upwind ? "upwind" : "linear")
      << ";   // gas_solver.convection = " << (upwind ? "upwind" : "central") << "\n"
      << "    div(((alpha.gas*nuEff.gas)*dev2(T(grad(U.gas))))) Gauss linear;\n}\n\n"
      << "laplacianSchemes\n{\n    default         Gauss linear corrected;\n}\n\n"
      << "interpolationSchemes\n{\n    default         linear;\n}\n\n"
      << "snGradSchemes\n{\n    default         corrected;\n}\n";
  std::ostringstream fv;
  fv << foam_header("dictionary", "system", "fvSolution") << "solvers\n{\n"
     << "    p\n    {\n        solver          GAMG;\n        tolerance       1e-08;\n        relTol          0.01;\n        smoother        GaussSeidel;\n    }\n"
     << "    pFinal\n    {\n        $p;\n        relTol          0;\n    }\n"
     << "    \"U.gas.*\"\n    {\n        solver          smoothSolver;\n        smoother        symGaussSeidel;\n        tolerance       1e-10;\n        relTol          0;\n    }\n"
     << "}\n\nPIMPLE\n{\n    nOuterCorrectors 1;\n    nCorrectors     2;\n    momentumPredictor yes;\n    nNonOrthogonalCorrectors 0;\n"
     << "    pRefCell        0;\n    pRefValue       0;\n}\n\nrelaxationFactors\n{\n}\n";

  // ---- system/decomposeParDict ----
  std::ostringstream dp;
  dp << foam_header("dictionary", "system", "decomposeParDict") << "// decomposePar; mpirun -np " << ranks
     << " DPMFoam -parallel (README.md). The bed lies on the bottom of a tall box, so the\n// subdomains split it along x: each rank holds part of the bed.\n"
     << "numberOfSubdomains " << ranks << ";\n\nmethod          simple;\n\ncoeffs\n{\n    n           (" << ranks << " 1 1);\n}\n";

  // ---- constant ----
  std::ostringstream tp;
  tp << foam_header("dictionary", "constant", "transportProperties") << "continuousPhase gas;\n\nrho.gas         " << g17(rho_g)
     << ";   // gas.density\n\ntransportModel  Newtonian;\n\nnu              " << g17(mu_g / rho_g) << ";   // gas.viscosity / gas.density\n";
  const std::string turb = foam_header("dictionary", "constant", "turbulenceProperties.gas") + "simulationType  laminar;\n";
  std::ostringstream gf;
  gf << foam_header("uniformDimensionedVectorField", "constant", "g") << "dimensions      [0 1 -2 0 0 0 0];\nvalue           (" << g17(gs.properties.gravity[0])
     << " " << g17(gs.properties.gravity[1]) << " " << g17(gs.properties.gravity[2]) << ");\n";

  const bool centroid = scene.string("coupling.kernel") == "centroid";
  std::ostringstream kc;
  kc << foam_header("dictionary", "constant", "kinematicCloudProperties") << "solution\n{\n    active          true;\n    coupled         true;\n"
     << "    transient       yes;\n    cellValueSourceCorrection off;\n\n    interpolationSchemes\n    {\n        rho.gas         cell;\n"
     << "        U.gas           " << (centroid ? "cell;        // coupling.kernel = centroid: the value of the parcel's cell"
                                                : "cellPoint;   // coupling.kernel = " + scene.string("coupling.kernel") + ": interpolated within the cell")
     << "\n        mu.gas          cell;\n    }\n\n    integrationSchemes\n    {\n        U               Euler;\n    }\n\n"
     << "    sourceTerms\n    {\n        schemes\n        {\n            U semiImplicit 1;\n        }\n    }\n}\n\n"
     << "constantProperties\n{\n    parcelTypeId    1;\n    rhoMin          1e-15;\n    minParcelMass   1e-15;\n"
     << "    rho0            " << g17(ex.density_factor * rho_p) << ";   // particles.density" << (ex.frozen ? " x 1e6: fixed bed (README.md)" : "") << "\n"
     << "    youngsModulus   " << g17(pm.young_modulus) << ";\n    poissonsRatio   " << g17(pm.poisson_ratio) << ";\n"
     << "    constantVolume  false;\n    alphaMax        0.99;\n}\n\nsubModels\n{\n    particleForces\n    {\n";
  if (!ex.drag_model.empty()) kc << "        " << ex.drag_model << "   // closures.drag = " << scene.string("closures.drag") << "\n        {\n            alphac alpha.gas;\n        }\n";
  if (gravity && moving) kc << "        gravity;\n";
  kc << "    }\n\n    injectionModels\n    {\n";
  int group = 0;
  for (const auto& [d, idx] : by_diameter) {
    kc << "        diameter" << group << "\n        {\n            type            manualInjection;\n            massTotal       0;\n"
       << "            parcelBasisType fixed;\n            nParticle       1;\n            SOI             0;\n"
       << "            positionsFile   \"kinematicCloudPositions." << group << "\";   // " << idx.size() << " particles\n"
       << "            U0              (" << g17(u0[0]) << " " << g17(u0[1]) << " " << g17(u0[2]) << ");\n"
       << "            sizeDistribution\n            {\n                type        fixedValue;\n                fixedValueDistribution\n"
       << "                {\n                    value   " << g17(d) << ";\n                }\n            }\n        }\n";
    ++group;
  }
  kc << "    }\n\n    dispersionModel none;\n\n    patchInteractionModel localInteraction;\n\n    localInteractionCoeffs\n    {\n        patches\n        (\n";
  for (const auto& f : faces) {
    if (f.patch_type == "cyclic") continue;
    if (f.particle_wall)
      kc << "            " << f.name << "\n            {\n                type rebound;\n                e    " << g17(wm.restitution)
         << ";\n                mu   " << g17(wm.friction) << ";\n            }\n";
    else
      kc << "            " << f.name << "\n            {\n                type escape;\n            }\n";
  }
  kc << "        );\n    }\n\n    heatTransferModel none;\n\n    surfaceFilmModel none;\n\n    stochasticCollisionModel none;\n\n"
     << "    collisionModel  " << (contacts ? "pairCollision" : "none") << ";\n\n";
  if (contacts)
    kc << "    pairCollisionCoeffs\n    {\n        maxInteractionDistance  " << g17(dmax) << ";\n        writeReferredParticleCloud no;\n\n"
       << "        pairModel pairSpringSliderDashpot;\n\n        pairSpringSliderDashpotCoeffs\n        {\n            useEquivalentSize   no;\n"
       << "            alpha               " << g17(alpha_pp) << ";   // Tsuji: sqrt(5) |ln e| / sqrt(ln^2 e + pi^2), e = particles.restitution\n"
       << "            b                   1.5;   // Hertz\n            mu                  " << g17(pm.friction) << ";\n"
       << "            cohesionEnergyDensity 0;\n            collisionResolutionSteps 12;\n        };\n\n"
       << "        wallModel wallSpringSliderDashpot;\n\n        wallSpringSliderDashpotCoeffs\n        {\n            useEquivalentSize no;\n"
       << "            collisionResolutionSteps 12;\n            youngsModulus   " << g17(wm.young_modulus) << ";\n"
       << "            poissonsRatio   " << g17(wm.poisson_ratio) << ";\n            alpha           " << g17(alpha_pw) << ";   // e = walls.restitution\n"
       << "            b               1.5;\n            mu              " << g17(wm.friction) << ";\n            cohesionEnergyDensity 0;\n        };\n\n"
       << "        U     U.gas;\n    }\n\n";
  kc << "    radiation off;\n}\n\ncloudFunctions\n{\n}\n";

  // ---- 0/U.gas, 0/p ----
  auto vec = [](double x, double y, double z) {
    std::string v = "(";
    v.append(g17(x)).append(" ").append(g17(y)).append(" ").append(g17(z)).append(")");
    return v;
  };
  std::ostringstream U, P;
  const auto& u_init = gs.initial_velocity;
  double p_out = 0.0;
  for (const auto& f : faces)
    if (f.bc == gas::BcType::pressure_outlet) p_out = f.pressure / rho_g;
  U << foam_header("volVectorField", "0", "U.gas") << "dimensions      [0 1 -1 0 0 0 0];\n\ninternalField   uniform " << vec(u_init[0], u_init[1], u_init[2])
    << ";   // gas.initial_velocity (interstitial)\n\nboundaryField\n{\n";
  P << foam_header("volScalarField", "0", "p") << "// kinematic pressure p / rho.gas [m^2/s^2]\ndimensions      [0 2 -2 0 0 0 0];\n\ninternalField   uniform "
    << g17(p_out) << ";\n\nboundaryField\n{\n";
  for (int s = 0; s < 6; ++s) {
    const Face& f = faces[static_cast<std::size_t>(s)];
    U << "    " << f.name << "\n    {\n";
    P << "    " << f.name << "\n    {\n";
    switch (f.bc) {
      case gas::BcType::velocity_inlet: {
        double n[3] = {0.0, 0.0, 0.0};
        n[s / 2] = (s % 2 == 0 ? 1.0 : -1.0) * f.velocity;  // into the domain
        U << "        type            interstitialInletVelocity;   // superficial velocity / alpha.gas\n        inletVelocity   uniform "
          << vec(n[0], n[1], n[2]) << ";\n        value           uniform " << vec(n[0], n[1], n[2])
          << ";\n        phi             phi.gas;\n        alpha           alpha.gas;\n";
        P << "        type            fixedFluxPressure;\n        value           $internalField;\n";
        break;
      }
      case gas::BcType::pressure_outlet:
        U << "        type            pressureInletOutletVelocity;\n        phi             phi.gas;\n        value           uniform (0 0 0);\n";
        P << "        type            fixedValue;\n        value           uniform " << g17(f.pressure / rho_g) << ";   // boundary." << f.name
          << ".pressure / rho.gas\n";
        break;
      case gas::BcType::no_slip:
        U << "        type            noSlip;\n";
        P << "        type            fixedFluxPressure;\n        value           $internalField;\n";
        break;
      case gas::BcType::free_slip:
        U << "        type            slip;\n";
        P << "        type            fixedFluxPressure;\n        value           $internalField;\n";
        break;
      case gas::BcType::periodic:
        U << "        type            cyclic;\n";
        P << "        type            cyclic;\n";
        break;
    }
    U << "    }\n";
    P << "    }\n";
  }
  U << "}\n";
  P << "}\n";

  // ---- Allrun ----
  std::ostringstream ar;
  ar << "#!/bin/sh\n# Run this DPMFoam case (written by `hotbed export openfoam`; README.md).\n"
     << "#   ./Allrun        serial\n#   ./Allrun -np N  on N MPI ranks (N = numberOfSubdomains of system/decomposeParDict, " << ranks << " as written)\n"
     << "# Debian's openfoam package (v1912) puts the programs in /usr/bin and the etc files in /usr/share/openfoam/etc;\n"
     << "# the programs find them through WM_PROJECT_DIR.\nset -e\ncd \"$(dirname \"$0\")\"\n"
     << ": \"${WM_PROJECT_DIR:=/usr/share/openfoam}\"\nexport WM_PROJECT_DIR\n"
     << "blockMesh > log.blockMesh 2>&1\n"
     << "if [ \"$1\" = \"-np\" ]; then\n"
     << "    decomposePar -force > log.decomposePar 2>&1\n"
     << "    mpirun -np \"$2\" DPMFoam -parallel > log.DPMFoam 2>&1\n"
     << "    reconstructPar > log.reconstructPar 2>&1\n"
     << "else\n    DPMFoam > log.DPMFoam 2>&1\nfi\n"
     << "echo \"DPMFoam finished: log.DPMFoam, time directories $(ls -d [0-9]* | tr '\\n' ' ')\"\n";

  // ---- README ----
  std::ostringstream md;
  md << "# DPMFoam case of the hotbed scene " << name << "\n\n"
     << "Written by `hotbed export openfoam` from `" << source << "`" << (descr.empty() ? "" : " (" + descr + ")") << ". "
     << "The cold-flow CFD-DEM part of the scene as an OpenFOAM v1912 DPMFoam case: " << arr.size() << " particles, "
     << ex.cells[0] << " x " << ex.cells[1] << " x " << ex.cells[2] << " cells, " << ex.steps << " steps of " << g6(ex.dt) << " s.\n\n"
     << "## Run\n\n"
     << "Debian 12: `apt-get install openfoam` (OpenFOAM v1912: DPMFoam, blockMesh, decomposePar in /usr/bin). "
     << "The package has no `openfoam1912` wrapper and no /usr/lib/openfoam tree: its etc files are in "
     << "/usr/share/openfoam/etc, which the programs find through `WM_PROJECT_DIR`. Without it they stop with "
     << "\"Could not find mandatory etc entry 'controlDict'\". Sourcing /usr/share/openfoam/etc/bashrc sets it "
     << "too (it prints harmless errors about foamEtcFile, which the package does not ship); setting the one "
     << "variable is enough:\n\n"
     << "```sh\n"
     << "export WM_PROJECT_DIR=/usr/share/openfoam\n"
     << "blockMesh                  # the mesh (system/blockMeshDict)\n"
     << "DPMFoam                    # serial\n"
     << "decomposePar               # " << ranks << " subdomains (system/decomposeParDict)\n"
     << "mpirun -np " << ranks << " DPMFoam -parallel\n"
     << "reconstructPar\n"
     << "```\n\n"
     << "or `./Allrun` (serial), `./Allrun -np " << ranks << "` (MPI; as root add `--allow-run-as-root` to mpirun). "
     << "For another rank count edit `numberOfSubdomains` and `n` in system/decomposeParDict, or export again with "
     << "`--ranks N`.\n\n"
     << "| file | what |\n|---|---|\n"
     << "| `system/blockMeshDict` | the box and grid |\n| `system/controlDict` | time step, end, output |\n"
     << "| `system/fvSchemes`, `fvSolution` | discretisation, PISO |\n| `system/decomposeParDict` | MPI subdomains |\n"
     << "| `constant/transportProperties`, `turbulenceProperties.gas`, `g` | the gas, laminar, gravity |\n"
     << "| `constant/kinematicCloudProperties` | the particle cloud |\n"
     << "| `constant/kinematicCloudPositions.N` | particle centres, one file per diameter |\n"
     << "| `0/U.gas`, `0/p` | initial and boundary conditions (p kinematic: Pa / rho) |\n\n"
     << "## Carried over\n\n";
  for (const auto& c : ex.carried) md << "- " << c << "\n";
  md << "\n## Not carried over (hotbed simulates or writes it, this DPMFoam case does not, or does it differently)\n\n";
  for (const auto& c : ex.not_carried) md << "- " << c << "\n";
  md << "\nDPMFoam has no energy equation for the gas or the particles: every heat effect of hotbed (gas_energy, "
        "particle_energy, interphase_heat, heat_production) stays in hotbed. docs/scale-out.md maps each hotbed "
        "closure and effect to its OpenFOAM counterpart.\n";

  ex.files.push_back({"system/blockMeshDict", bm.str()});
  ex.files.push_back({"system/controlDict", cd.str()});
  ex.files.push_back({"system/fvSchemes", fs_.str()});
  ex.files.push_back({"system/fvSolution", fv.str()});
  ex.files.push_back({"system/decomposeParDict", dp.str()});
  ex.files.push_back({"constant/transportProperties", tp.str()});
  ex.files.push_back({"constant/turbulenceProperties.gas", turb});
  ex.files.push_back({"constant/g", gf.str()});
  ex.files.push_back({"constant/kinematicCloudProperties", kc.str()});
  group = 0;
  for (const auto& [d, idx] : by_diameter) {
    std::string pos = foam_header("vectorField", "constant", "kinematicCloudPositions." + std::to_string(group));
    pos.reserve(pos.size() + idx.size() * 60);
    pos += "// particles of diameter " + g17(d) + " m\n" + std::to_string(idx.size()) + "\n(\n";
    char buf[200];
    for (std::size_t i : idx) {
      const auto& x = arr.position[i];
      std::snprintf(buf, sizeof buf, "(%.17g %.17g %.17g)\n", x[0], x[1], x[2]);
      pos += buf;
    }
    pos += ")\n";
    ex.files.push_back({"constant/kinematicCloudPositions." + std::to_string(group), pos});
    ++group;
  }
  ex.files.push_back({"0/U.gas", U.str()});
  ex.files.push_back({"0/p", P.str()});
  ex.files.push_back({"Allrun", ar.str(), true});
  ex.files.push_back({"README.md", md.str()});
  return ex;
}

}  // namespace hotbed::interop
