// Hard cases for the coupled code: stiff exchange, strong heat production, dense cells with the
// strongest drag, a bed blown at ten times u_mf, particles on cell faces and walls, at the outlet,
// in one column of cells, every closure at the edges of its validity, time steps above their
// limits. Each run must stay finite, bounded (temperatures within what the maximum principle and
// the heat sources allow) and conservative, or stop with exit-1 semantics (CheckFailed) naming
// what happened, or be refused before it starts with a message naming the limit. The DEM-only
// cases (a 10 m/s impact, the objectivity of the contact history) are in test_hard_dem.cpp.
#define BOOST_TEST_MODULE hard_cases
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <fstream>
#include <sstream>

#include <filesystem>

#include "closures/drag.h"
#include "closures/evaluate.h"
#include "closures/nusselt.h"
#include "hotbed_paper_scene.h"
#include "lib/coupling/exchange.h"
#include "lib/core/registry.h"
#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/sim/diagnostics.h"
#include "verification/coupling/coupled_run.h"

using hotbed::verification::coupling_cases::CoupledRun;

namespace {

std::string box(const std::string& effects, const std::string& extra) {
  std::ostringstream s;
  s << "[scene]\nname = \"hard\"\n[domain]\nsize = [0.008, 0.008, 0.008]\n[grid]\ncells = [4, 4, 4]\n"
    << "[physics]\neffects = [" << effects << "]\n";
  for (const char* side : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
    s << "[boundary." << side << "]\ntype = \"no_slip\"\n";
  s << extra;
  return s.str();
}

// A bed of 1 mm spheres (rows of `file`) filling a 6a x 6a x 12a box of 3 x 3 x 6 cells (each 2a:
// a whole number of lattice periods, so the trilinear porosity is the same in every interior
// cell), periodic sides, air blown up at U = 0.1 m/s through the drag closure `drag`.
constexpr double kBedD = 1.0e-3, kBedU = 0.1, kAirMu = 1.8e-5, kAirRho = 1.2;
std::string lattice_bed_scene(const std::string& name, double a, const std::string& file, const std::string& drag) {
  std::ostringstream s;
  s.precision(17);
  s << "[scene]\nname = \"" << name << "\"\n[domain]\nsize = [" << 6 * a << ", " << 6 * a << ", " << 12 * a << "]\n"
    << "[grid]\ncells = [3, 3, 6]\n[physics]\neffects = [\"gas_flow\", \"porosity\", \"drag\"]\n"
    << "[gas]\ndensity = " << kAirRho << "\nviscosity = " << kAirMu << "\n[particles]\ndiameter = " << kBedD
    << "\ndensity = 2500.0\n[arrangement]\ntype = \"csv\"\nfile = \"" << file << "\"\nmax_overlap = 5.0e-4\n"
    << "[boundary.x_min]\ntype = \"periodic\"\n[boundary.x_max]\ntype = \"periodic\"\n"
    << "[boundary.y_min]\ntype = \"periodic\"\n[boundary.y_max]\ntype = \"periodic\"\n"
    << "[boundary.z_min]\ntype = \"velocity_inlet\"\nvelocity = " << kBedU << "\n[boundary.z_max]\ntype = \"pressure_outlet\"\n"
    << "[closures]\ndrag = \"" << drag << "\"\nvalidity_policy = \"warn\"\n[coupling]\nkernel = \"trilinear\"\n"
    << "[time]\ndt_gas = 1e-4\nend = 1e-3\n";
  return s.str();
}

/// After 10 gas steps: the porosity of a middle cell, the pressure gradient -dp/dz between the
/// middle layers [Pa/m] and the closure's own 18 mu (1 - eps) F(eps, Re) U / (eps d^2).
struct BedGradient {
  double eps, grad, pred;
};
BedGradient bed_gradient(CoupledRun& run, const std::string& drag) {
  const auto& G = *run.sim->state().gas;
  for (int k = 0; k < 10; ++k) run.sim->step();
  const double eps = G.eps(1, 1, 2);
  const auto p = G.flow->pressure_profile(hotbed::grid::Axis::z);
  const auto c = hotbed::Registry<hotbed::closures::DragClosure>::instance().create(drag);
  const double F = c->F(eps, kAirRho * kBedD * kBedU / kAirMu);
  return {eps, (p[2] - p[3]) / G.grid.dz(), 18.0 * kAirMu * (1 - eps) * F * kBedU / (eps * kBedD * kBedD)};
}

}  // namespace

// Stiff interphase heat: 20 um particles in air, gas step 230 times the particles' thermal
// relaxation time m C / (h A) (2.6e-3 s with Nu = 2: dt = 0.6 s; the case below reaches 1e3 times
// both phases' relaxation times) and 200 times the gas's, heat
// production 1e4 times the paper's 6.67e5 W/m^3. Exact relaxation and the implicit gas keep it
// bounded: no temperature below the initial minimum, none above the adiabatic bound
// T_max0 + (production so far) / (total heat capacity) + the particle-gas difference q d / (6 h);
// and the heat content grows by exactly the production (1e-10).
BOOST_AUTO_TEST_CASE(stiff_exchange_and_strong_heat_production_stay_bounded) {
  const double q = 6.67e9;
  std::ostringstream extra;
  extra << "[gas]\ndensity = 1.2\nviscosity = 1.8e-5\nheat_capacity = 1000.0\nconductivity = 0.026\ninitial_temperature = 300.0\n"
        << "[particles]\ndiameter = 2.0e-5\ndensity = 2500.0\nheat_capacity = 800.0\ninitial_temperature = 400.0\n"
        << "heat_production = " << q << "\n"
        << "[arrangement]\ntype = \"lattice\"\ncount = 0\nspacing = 2.0e-4\njitter = 0.0\n"
        << "[time]\ndt_gas = 0.6\nend = 12.0\nallow_unstable_dt = true\n";
  CoupledRun run(box("\"gas_flow\", \"porosity\", \"gas_energy\", \"particle_energy\", \"interphase_heat\", \"heat_production\"",
                     extra.str()),
                 "hard_stiff_heat");
  const auto& st = run.sim->state();
  const auto& ps = st.particles->dem->particles();
  double C = 0.0;
  for (double m : ps.mass) C += m * 800.0;
  double Cg = 0.0;
  for (std::size_t c = 0; c < st.gas->T.size(); ++c) Cg += 1.2 * 1000.0 * st.gas->eps[c] * st.gas->grid.cell_volume();
  const double H0 = run.sim->heat_content();
  for (int k = 0; k < 20; ++k) {
    run.sim->step();
    const auto b = run.sim->energy_balance();
    BOOST_TEST(std::fabs(b.residual) <= 1e-10 * b.current);
    const double rise = b.production / (C + Cg);
    const double h_min = 2.0 * 0.026 / 2.0e-5 * 0.9;  // Nu >= 1.8 at rest (Gunn, eps > 0.99)
    const double dTp = q * 2.0e-5 / (6.0 * h_min);
    for (double T : ps.temperature) {
      BOOST_TEST(T >= 300.0 - 1e-9);
      BOOST_TEST(T <= 400.0 + rise + dTp + 1e-6);
    }
    for (double T : st.gas->T.data()) {
      BOOST_TEST(T >= 300.0 - 1e-9);
      BOOST_TEST(T <= 400.0 + rise + 1e-6);
    }
  }
  BOOST_TEST(run.sim->heat_content() > H0);
}

// Dense cells with the strongest drag law there: a body-centred cubic lattice of 1 mm spheres
// (lattice constant 1.16 mm, just above touching at 2 d / sqrt(3): eps = 0.329, denser than any
// simple cubic stack), Tenneti's closure (its dense term grows like 1/eps^4), air at U = 0.1 m/s.
// The pressure gradient in the middle of the bed must be finite and equal the closure's own
// prediction -dp/dz = 18 mu (1 - eps) F(eps, Re) U / (eps d^2) within 2 %. (The CSV reader is
// told to let spheres reach up to half a diameter past a face: the lattice fills the box, and
// the sides are periodic.)
BOOST_AUTO_TEST_CASE(dense_bed_with_the_strongest_drag_is_finite_and_exact) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "x,y,z\n";
  const double a = 1.16e-3;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        csv << (i + 0.25) * a << "," << (j + 0.25) * a << "," << (k + 0.25) * a << "\n";
        csv << (i + 0.75) * a << "," << (j + 0.75) * a << "," << (k + 0.75) * a << "\n";
      }
  const std::string file = std::filesystem::absolute("hard_bcc.csv").string();
  { std::ofstream(file) << csv.str(); }
  CoupledRun run(lattice_bed_scene("hard_dense", a, file, "tenneti_2011"), "hard_dense");
  const auto [eps, grad, pred] = bed_gradient(run, "tenneti_2011");
  const auto& G = *run.sim->state().gas;
  BOOST_TEST_MESSAGE("dense bed: eps " << eps << " (cells " << G.eps.min() << " to " << G.eps.max() << "), -dp/dz "
                                       << grad << " Pa/m, Tenneti " << pred << " Pa/m");
  BOOST_TEST(eps > 0.30);
  BOOST_TEST(eps < 0.34);
  BOOST_TEST(std::isfinite(grad));
  BOOST_TEST(std::fabs(grad / pred - 1.0) < 0.02);
}

// Ten times u_mf through the paper's bed (narrow: 0.01 m, 4,653 particles): slugging, particles
// thrown to the top wall. For 0.03 s (150 gas steps): every value finite, no particle through a
// wall (the top of the domain is a DEM wall and the gas outlet lets no particle pass), porosity in
// (0, 1], and the energy balance closed to 1e-8.
BOOST_AUTO_TEST_CASE(ten_times_umf_stays_bounded) {
  CoupledRun run(kPaperBubblingScene, "hard_10umf",
                 {"domain.size=[0.01, 0.01, 0.1]", "grid.cells=[4, 4, 40]", "arrangement.count=4653",
                  "boundary.z_min.velocity=2.62", "time.dt_gas=1e-4", "time.end=0.03"});
  while (run.sim->time() < 0.03 - 1e-9) run.sim->step();
  const auto& st = run.sim->state();
  const auto& ps = st.particles->dem->particles();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    BOOST_TEST(ps.position[i].z >= 0.0);
    BOOST_TEST(ps.position[i].z <= 0.1 + 1e-12);
  }
  BOOST_TEST(st.gas->eps.min() > 0.0);
  BOOST_TEST(st.gas->eps.max() <= 1.0);
  BOOST_TEST(run.sim->energy_balance().relative <= 1e-8);
  BOOST_TEST_MESSAGE("10 u_mf: bed height " << hotbed::sim::bed_height_99(st) << " m, max speed "
                                            << st.particles->dem->diagnostics().max_speed << " m/s");
}

// A particle that leaves the gas (no contacts: no wall holds it; it falls out through the bottom)
// stops the run with CheckFailed naming the particle and what to change — never a silent loss.
BOOST_AUTO_TEST_CASE(a_particle_leaving_the_gas_stops_the_run) {
  std::ostringstream extra;
  extra << "[gas]\ndensity = 1.2\nviscosity = 1.8e-5\n[particles]\ndiameter = 1.0e-3\ndensity = 2500.0\n"
        << "[arrangement]\ntype = \"lattice\"\ncount = 1\nspacing = 1.0e-3\njitter = 0.0\nregion_min = [0.0035, 0.0035, 0.001]\n"
        << "[time]\ndt_gas = 1e-3\ndt_dem = 1e-4\nend = 0.2\n";
  CoupledRun run(box("\"gas_flow\", \"gravity\", \"drag\", \"particle_motion\"", extra.str()), "hard_leave");
  bool stopped = false;
  try {
    for (int k = 0; k < 200; ++k) run.sim->step();
  } catch (const hotbed::CheckFailed& e) {
    stopped = true;
    const std::string m = e.what();
    BOOST_TEST(m.find("run stopped at t = ") != std::string::npos);
    BOOST_TEST(m.find("outside the gas domain") != std::string::npos);
  }
  BOOST_TEST(stopped);
}

// Every closure policy at the edge of validity: one particle alone in a cell (eps -> 1, above
// Beetstra's declared 0.9). strict stops at the first step naming the closure, the input and its
// range; warn runs and counts every call outside; clamp runs, counts, and evaluates at eps = 0.9
// (so its drag differs from warn's).
BOOST_AUTO_TEST_CASE(closure_validity_policies_at_eps_near_one) {
  auto scene = [](const std::string& policy) {
    std::ostringstream extra;
    extra << "[gas]\ndensity = 1.2\nviscosity = 1.8e-5\n[particles]\ndiameter = 1.0e-3\ndensity = 2500.0\n"
          << "[arrangement]\ntype = \"lattice\"\ncount = 1\nspacing = 1.0e-3\njitter = 0.0\nregion_min = [0.0035, 0.0035, 0.004]\n"
          << "[closures]\ndrag = \"beetstra_2007\"\nvalidity_policy = \"" << policy << "\"\n"
          << "[time]\ndt_gas = 1e-3\ndt_dem = 1e-4\nend = 0.01\n";
    return box("\"gas_flow\", \"gravity\", \"porosity\", \"drag\", \"particle_motion\"", extra.str());
  };
  {
    CoupledRun strict(scene("strict"), "hard_strict");
    bool refused = false;
    try {
      strict.sim->step();
    } catch (const hotbed::InputError& e) {
      refused = true;
      const std::string m = e.what();
      BOOST_TEST(m.find("beetstra_2007") != std::string::npos);
      BOOST_TEST(m.find("eps = ") != std::string::npos);
      BOOST_TEST(m.find("[0.4, 0.9]") != std::string::npos);
    }
    BOOST_TEST(refused);
  }
  CoupledRun warn(scene("warn"), "hard_warn"), clamp(scene("clamp"), "hard_clamp");
  for (int k = 0; k < 10; ++k) {
    warn.sim->step();
    clamp.sim->step();
  }
  const hotbed::Json rw = warn.sim->report(), rc = clamp.sim->report();
  BOOST_TEST(rw.find("drag")->find("out_of_range")->number() == 10.0);
  BOOST_TEST(rc.find("drag")->find("out_of_range")->number() == 10.0);
  const double vw = warn.sim->state().particles->dem->particles().velocity[0].z;
  const double vc = clamp.sim->state().particles->dem->particles().velocity[0].z;
  BOOST_TEST(std::isfinite(vw));
  BOOST_TEST(vw != vc);  // clamping changed the drag: the policy does what it says
}

// Cells smaller than a particle (d = 1 mm in 0.4 mm cells): the centroid kernel puts a whole
// particle into one cell of a sixth of its volume, so the run is refused before the first step
// naming the porosity, the cell and the kernel; the satellite and trilinear kernels spread the
// particle over several cells and either run with eps in (0, 1] or are refused the same way.
BOOST_AUTO_TEST_CASE(cells_smaller_than_a_particle) {
  auto scene = [](const std::string& kernel) {
    std::ostringstream s;
    s << "[scene]\nname = \"hard_small_cells\"\n[domain]\nsize = [0.004, 0.004, 0.004]\n[grid]\ncells = [10, 10, 10]\n"
      << "[physics]\neffects = [\"gas_flow\", \"porosity\", \"drag\"]\n[gas]\ndensity = 1.2\nviscosity = 1.8e-5\n"
      << "[particles]\ndiameter = 1.0e-3\ndensity = 2500.0\n"
      << "[arrangement]\ntype = \"lattice\"\ncount = 8\nspacing = 2.0e-3\njitter = 0.0\n"
      << "[coupling]\nkernel = \"" << kernel << "\"\n[time]\ndt_gas = 1e-4\nend = 1e-3\n";
    for (const char* side : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
      s << "[boundary." << side << "]\ntype = \"no_slip\"\n";
    return s.str();
  };
  bool refused = false;
  try {
    CoupledRun run(scene("centroid"), "hard_small_cells_centroid");
  } catch (const hotbed::CheckFailed& e) {
    refused = true;
    const std::string m = e.what();
    BOOST_TEST(m.find("porosity eps_g = ") != std::string::npos);
    BOOST_TEST(m.find("kernel centroid") != std::string::npos);
  }
  BOOST_TEST(refused);
  for (const std::string k : {"trilinear", "satellite"}) {
    try {
      CoupledRun run(scene(k), "hard_small_cells");
      for (int s = 0; s < 5; ++s) run.sim->step();
      BOOST_TEST(run.sim->state().gas->eps.min() > 0.0);
      BOOST_TEST(run.sim->state().gas->eps.max() <= 1.0);
      BOOST_TEST_MESSAGE("cells of 0.4 d, " << k << ": runs, eps in [" << run.sim->state().gas->eps.min() << ", "
                                            << run.sim->state().gas->eps.max() << "]");
    } catch (const hotbed::CheckFailed& e) {
      BOOST_TEST(std::string(e.what()).find("porosity eps_g = ") != std::string::npos);
      BOOST_TEST_MESSAGE("cells of 0.4 d, " << k << ": refused: " << e.what());
    }
  }
}

namespace {

std::string write_csv(const std::string& name, const std::string& text) {
  const std::string file = std::filesystem::absolute(name).string();
  std::ofstream(file) << text;
  return file;
}

double max_abs(const std::array<double, 3>& a) { return std::max({std::fabs(a[0]), std::fabs(a[1]), std::fabs(a[2])}); }

// The particle and gas temperatures of a run, min and max [K].
std::array<double, 4> temperature_range(const hotbed::sim::State& st) {
  std::array<double, 4> r{1e300, -1e300, 1e300, -1e300};
  for (double T : st.particles->dem->particles().temperature) {
    r[0] = std::min(r[0], T);
    r[1] = std::max(r[1], T);
  }
  for (double T : st.gas->T.data()) {
    r[2] = std::min(r[2], T);
    r[3] = std::max(r[3], T);
  }
  return r;
}

}  // namespace

// Stiff heat exchange for both phases: 1,331 spheres of 20 um (solids fraction 0.09) in a closed
// 0.4 mm box of air, gas step dt = 3 s, which the test checks is >= 1e3 times the particles'
// thermal relaxation time tau_p = rho_p C_p d / (6 h) and >= 1e3 times the gas's
// tau_g = eps rho_g C_g d / (6 (1 - eps) h) in every cell (h = Nu k / d, Nu >= 2 for Gunn's law at
// Re = 0: 7 - 10 eps + 5 eps^2 >= 2 for eps <= 1; the gas is at rest in the closed box), with heat
// production 1e4 times the paper's (6.67e9 W/m^3).
// Bounds (maximum principle with a source): the exchange relaxes T_p and T_g toward each other
// (exactly, for the particle: T_p^{n+1} = T_g + (T_p^n - T_g) e^{-b} + P dt phi1(b) / (m C) with
// phi1 <= 1) and the gas at rest has only implicit diffusion and exchange (an M-matrix) and
// adiabatic walls, so no temperature falls below the initial minimum (300 K) and none rises
// faster than the particles' source alone allows: T <= T_max(0) + q t / (rho_p C_p).
// Energy: the heat content grows by exactly the production (1e-10 relative).
BOOST_AUTO_TEST_CASE(stiff_exchange_at_1e3_relaxation_times_of_both_phases) {
  const double q = 6.67e9, d = 2.0e-5, rho_p = 2500.0, Cp = 800.0, rho_g = 1.2, Cg = 1000.0, k = 0.026, dt = 3.0;
  std::ostringstream s;
  s << "[scene]\nname = \"hard_stiff_both\"\n[domain]\nsize = [4.0e-4, 4.0e-4, 4.0e-4]\n[grid]\ncells = [4, 4, 4]\n"
    << "[physics]\neffects = [\"gas_flow\", \"porosity\", \"gas_energy\", \"particle_energy\", \"interphase_heat\", "
       "\"heat_production\"]\n"
    << "[gas]\ndensity = " << rho_g << "\nviscosity = 1.8e-5\nheat_capacity = " << Cg << "\nconductivity = " << k
    << "\ninitial_temperature = 300.0\n"
    << "[particles]\ndiameter = " << d << "\ndensity = " << rho_p << "\nheat_capacity = " << Cp
    << "\ninitial_temperature = 400.0\nheat_production = " << q << "\n"
    << "[arrangement]\ntype = \"lattice\"\ncount = 0\nspacing = 3.47e-5\njitter = 0.0\n"
    << "[time]\ndt_gas = " << dt << "\nend = 30.0\nallow_unstable_dt = true\n";
  for (const char* side : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
    s << "[boundary." << side << "]\ntype = \"no_slip\"\n";
  CoupledRun run(s.str(), "hard_stiff_both");
  const auto& st = run.sim->state();
  BOOST_TEST(st.particles->dem->particles().size() == 1331u);
  const double h_min = 2.0 * k / d;
  const double tau_p = rho_p * Cp * d / (6.0 * h_min);
  double tau_g = 0.0;
  for (double e : st.gas->eps.data()) tau_g = std::max(tau_g, e * rho_g * Cg * d / (6.0 * (1.0 - e) * h_min));
  BOOST_TEST_MESSAGE("stiff both: dt / tau_p = " << dt / tau_p << ", dt / tau_g = " << dt / tau_g << " (eps "
                                                 << st.gas->eps.min() << " to " << st.gas->eps.max() << ")");
  BOOST_TEST(dt / tau_p >= 1e3);
  BOOST_TEST(dt / tau_g >= 1e3);
  for (int n = 1; n <= 10; ++n) {
    run.sim->step();
    const auto b = run.sim->energy_balance();
    BOOST_TEST(std::fabs(b.residual) <= 1e-10 * b.current);
    const auto r = temperature_range(st);
    const double bound = 400.0 + q * run.sim->time() / (rho_p * Cp);
    BOOST_TEST(r[0] >= 300.0 - 1e-9);
    BOOST_TEST(r[2] >= 300.0 - 1e-9);
    BOOST_TEST(r[1] <= bound * (1.0 + 1e-12));
    BOOST_TEST(r[3] <= bound * (1.0 + 1e-12));
    if (n == 10)
      BOOST_TEST_MESSAGE("stiff both at t = " << run.sim->time() << " s: T_p in [" << r[0] << ", " << r[1] << "], T_g in ["
                                              << r[2] << ", " << r[3] << "] K, bound " << bound << " K, residual "
                                              << b.residual / b.current);
  }
}

// The densest cells with the strongest drag law: a face-centred cubic lattice of 1 mm spheres
// (lattice constant 1.001 sqrt(2) d, just apart: eps = 0.2617, the closest packing of spheres is
// 0.2595) in periodic sides, air at U = 0.1 m/s, with whichever registered drag closure gives the
// largest F at this eps and Re (found here, from the registry, under policy warn since every law
// is outside its declared range there). The pressure gradient in the middle of the bed equals the
// closure's own -dp/dz = 18 mu (1 - eps) F(eps, Re) U / (eps d^2) within 2 %, and the drag
// impulse the gas receives is exactly minus what the (frozen) particles receive (1e-12).
BOOST_AUTO_TEST_CASE(densest_cells_with_the_strongest_drag_law) {
  const double d = kBedD, a = 1.001 * std::sqrt(2.0) * d;
  const double eps_lattice = 1.0 - 4.0 * std::numbers::pi / 6.0 * d * d * d / (a * a * a);
  auto& reg = hotbed::Registry<hotbed::closures::DragClosure>::instance();
  std::string strongest;
  double Fmax = 0.0;
  for (const auto& name : reg.names()) {
    const double F = reg.create(name)->F(eps_lattice, kAirRho * d * kBedU / kAirMu);
    if (F > Fmax) {
      Fmax = F;
      strongest = name;
    }
  }
  std::ostringstream csv;
  csv.precision(17);
  csv << "x,y,z\n";
  const double basis[4][3] = {{0.25, 0.25, 0.25}, {0.75, 0.75, 0.25}, {0.75, 0.25, 0.75}, {0.25, 0.75, 0.75}};
  for (int kk = 0; kk < 12; ++kk)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i)
        for (const auto& b : basis) csv << (i + b[0]) * a << "," << (j + b[1]) * a << "," << (kk + b[2]) * a << "\n";
  const std::string file = write_csv("hard_fcc.csv", csv.str());
  CoupledRun run(lattice_bed_scene("hard_fcc", a, file, strongest), "hard_fcc");
  const auto [eps, grad, pred] = bed_gradient(run, strongest);
  const auto& tot = run.sim->state().total;
  BOOST_TEST_MESSAGE("densest cells: strongest drag " << strongest << " (F = " << Fmax << "), eps " << eps << " (lattice "
                                                      << eps_lattice << "), -dp/dz " << grad << " Pa/m, closure " << pred
                                                      << " Pa/m; drag impulse particles " << tot.drag_to_particles[2]
                                                      << ", gas " << tot.drag_to_gas[2] << " N s");
  BOOST_TEST(std::fabs(eps - eps_lattice) < 1e-9);
  BOOST_TEST(std::isfinite(grad));
  BOOST_TEST(std::fabs(grad / pred - 1.0) < 0.02);
  BOOST_TEST(tot.drag_to_particles[2] > 0.0);
  for (int c = 0; c < 3; ++c)
    BOOST_TEST(std::fabs(tot.drag_to_particles[c] + tot.drag_to_gas[c]) <= 1e-12 * std::fabs(tot.drag_to_particles[2]));
}

// Particles exactly on cell faces, edges and corners, touching a wall, in a domain corner, and
// centred on a wall (half outside the gas, accepted from a particle file that allows it): with
// every kernel the solid volume the grid receives equals the particles' to 1e-12, eps stays in
// (0, 1], and for the trilinear kernel a particle on a face, an edge, a corner is shared
// equally by 2, 4, 8 cells (1e-12). Gas blown through them (frozen): the drag impulse is
// exchanged exactly (1e-12). Boundary faces get no weight (the kernel folds it onto the first
// solved face), so nothing is lost at a wall.
BOOST_AUTO_TEST_CASE(particles_on_cell_faces_edges_corners_and_walls) {
  const double d = 1.0e-3, h = 2.0e-3, Vp = std::numbers::pi / 6.0 * d * d * d, Vc = h * h * h;
  struct Spot {
    const char* what;
    double x, y, z;
    int shared;  // cells sharing it equally with the trilinear kernel (0: not checked)
  };
  const Spot spots[] = {{"face", 4e-3, 3e-3, 3e-3, 2},       {"edge", 4e-3, 4e-3, 3e-3, 4},
                        {"corner", 4e-3, 4e-3, 4e-3, 8},    {"touching a wall", 0.5e-3, 3e-3, 3e-3, 1},
                        {"domain corner", 0.5e-3, 0.5e-3, 0.5e-3, 1}, {"centred on a wall", 0.0, 5e-3, 5e-3, 1}};
  for (const std::string kernel : {"centroid", "trilinear", "satellite"})
    for (const Spot& sp : spots) {
      std::ostringstream csv;
      csv.precision(17);
      csv << "x,y,z\n" << sp.x << "," << sp.y << "," << sp.z << "\n";
      const std::string file = write_csv("hard_spot.csv", csv.str());
      std::ostringstream s;
      s << "[scene]\nname = \"hard_spot\"\n[domain]\nsize = [0.008, 0.008, 0.008]\n[grid]\ncells = [4, 4, 4]\n"
        << "[physics]\neffects = [\"gas_flow\", \"porosity\", \"drag\"]\n[gas]\ndensity = 1.2\nviscosity = 1.8e-5\n"
        << "[particles]\ndiameter = " << d << "\ndensity = 2500.0\n"
        << "[arrangement]\ntype = \"csv\"\nfile = \"" << file << "\"\nmax_overlap = 5.0e-4\n"
        << "[coupling]\nkernel = \"" << kernel << "\"\n[time]\ndt_gas = 1e-4\nend = 1e-3\n"
        << "[boundary.z_min]\ntype = \"velocity_inlet\"\nvelocity = 0.2\n[boundary.z_max]\ntype = \"pressure_outlet\"\n";
      for (const char* side : {"x_min", "x_max", "y_min", "y_max"}) s << "[boundary." << side << "]\ntype = \"no_slip\"\n";
      CoupledRun run(s.str(), "hard_spot");
      const auto& G = *run.sim->state().gas;
      double solid = 0.0;
      int touched = 0;
      double share_min = 1e300, share_max = 0.0;
      for (double e : G.eps.data()) {
        BOOST_TEST(e > 0.0);
        BOOST_TEST(e <= 1.0);
        solid += (1.0 - e) * Vc;
        if (e < 1.0) {
          ++touched;
          share_min = std::min(share_min, (1.0 - e) * Vc / Vp);
          share_max = std::max(share_max, (1.0 - e) * Vc / Vp);
        }
      }
      BOOST_TEST(std::fabs(solid / Vp - 1.0) < 1e-12, kernel << ", " << sp.what << ": solid volume " << solid / Vp);
      if (kernel == "trilinear") {
        BOOST_TEST(touched == sp.shared, sp.what << ": " << touched << " cells");
        BOOST_TEST(std::fabs(share_min * sp.shared - 1.0) < 1e-12);
        BOOST_TEST(std::fabs(share_max * sp.shared - 1.0) < 1e-12);
      }
      for (int n = 0; n < 3; ++n) run.sim->step();
      const auto& tot = run.sim->state().total;
      BOOST_TEST(max_abs(tot.drag_to_particles) > 0.0);
      for (int c = 0; c < 3; ++c)
        BOOST_TEST(std::fabs(tot.drag_to_particles[c] + tot.drag_to_gas[c]) <= 1e-12 * max_abs(tot.drag_to_particles),
                   kernel << ", " << sp.what << ", axis " << c);
    }
  // Centred on a wall is accepted only when the file allows the particle to reach that far out.
  const std::string file = write_csv("hard_spot.csv", "x,y,z\n0.0,0.005,0.005\n");
  std::ostringstream s;
  s << "[scene]\nname = \"hard_spot\"\n[domain]\nsize = [0.008, 0.008, 0.008]\n[grid]\ncells = [4, 4, 4]\n"
    << "[physics]\neffects = [\"gas_flow\", \"porosity\"]\n[particles]\ndiameter = " << d << "\n"
    << "[arrangement]\ntype = \"csv\"\nfile = \"" << file << "\"\n[time]\ndt_gas = 1e-4\nend = 1e-3\n";
  bool refused = false;
  try {
    CoupledRun run(s.str(), "hard_spot_refused");
  } catch (const hotbed::InputError& e) {
    refused = true;
    BOOST_TEST(std::string(e.what()).find("reaches outside the box") != std::string::npos, e.what());
  }
  BOOST_TEST(refused);
}

namespace {

// A column of gas (4 x 4 x 20 mm, 2 x 2 x 10 cells) with one paper particle near the top moving
// up at 1 m/s; dem.box_walls as given.
std::string outlet_scene(const std::string& box_walls) {
  const std::string file = write_csv("hard_outlet.csv", "x,y,z,vx,vy,vz\n0.002,0.002,0.018,0.0,0.0,1.0\n");
  std::ostringstream s;
  s << "[scene]\nname = \"hard_outlet\"\n[domain]\nsize = [0.004, 0.004, 0.02]\n[grid]\ncells = [2, 2, 10]\n"
    << "[physics]\neffects = [\"gas_flow\", \"gravity\", \"drag\", \"particle_motion\", \"contacts\"]\n"
    << "[gas]\ndensity = 1.49\nviscosity = 1.0e-5\n[particles]\ndiameter = 9.95e-4\ndensity = 667.0\n"
    << "[arrangement]\ntype = \"csv\"\nfile = \"" << file << "\"\n[dem]\nbox_walls = " << box_walls << "\n"
    << "[boundary.z_min]\ntype = \"velocity_inlet\"\nvelocity = 0.1\n[boundary.z_max]\ntype = \"pressure_outlet\"\n"
    << "[time]\ndt_gas = 1e-4\ndt_dem = 1e-5\nend = 0.01\n";
  for (const char* side : {"x_min", "x_max", "y_min", "y_max"}) s << "[boundary." << side << "]\ntype = \"no_slip\"\n";
  return s.str();
}

}  // namespace

// A particle reaching the outlet. The outlet lets the gas out but not the particles: with the
// default dem.box_walls (all six faces) the top of the domain is a DEM wall, and a particle
// thrown at it at 1 m/s is reflected (it comes back down, never above the top by more than its
// contact overlap, and the particle count stays). A scene that removes z_max from dem.box_walls
// lets the particle leave the gas, and the run stops (CheckFailed, exit 1) naming the time, the
// particle and the domain: particles are never removed silently (docs/coupling.md).
BOOST_AUTO_TEST_CASE(a_particle_at_the_outlet_is_reflected_or_the_run_stops) {
  const double R = 0.5 * 9.95e-4;
  {
    CoupledRun run(outlet_scene("[\"x_min\", \"x_max\", \"y_min\", \"y_max\", \"z_min\", \"z_max\"]"), "hard_outlet");
    double top = 0.0;
    for (int n = 0; n < 50; ++n) {
      run.sim->step();
      top = std::max(top, run.sim->state().particles->dem->particles().position[0].z);
    }
    const auto& ps = run.sim->state().particles->dem->particles();
    BOOST_TEST_MESSAGE("outlet, reflected: highest centre " << top << " m (top wall at 0.02 m, R = " << R
                                                            << "), velocity after " << ps.velocity[0].z << " m/s");
    BOOST_TEST(ps.size() == 1u);
    BOOST_TEST(top > 0.02 - R);        // it reached the top wall
    BOOST_TEST(top < 0.02 - 0.8 * R);  // and did not pass it (overlap well below R at 1 m/s)
    BOOST_TEST(ps.velocity[0].z < 0.0);
  }
  CoupledRun run(outlet_scene("[\"x_min\", \"x_max\", \"y_min\", \"y_max\", \"z_min\"]"), "hard_outlet_open");
  bool stopped = false;
  try {
    for (int n = 0; n < 50; ++n) run.sim->step();
  } catch (const hotbed::CheckFailed& e) {
    stopped = true;
    const std::string m = e.what();
    BOOST_TEST(m.find("run stopped at t = ") != std::string::npos, m);
    BOOST_TEST(m.find("outside the gas domain") != std::string::npos, m);
    BOOST_TEST(m.find("dem.box_walls") != std::string::npos, m);
  }
  BOOST_TEST(stopped);
}

namespace {

// The full paper physics in a narrow column (domain, cells, count and inlet as given).
std::string column_scene(const std::string& size, const std::string& cells, int count, double inlet,
                         double dt_gas = 2.0e-4) {
  std::ostringstream s;
  s << "[scene]\nname = \"hard_column\"\n[domain]\nsize = " << size << "\n[grid]\ncells = " << cells << "\n"
    << "[physics]\neffects = [\"gas_flow\", \"gravity\", \"porosity\", \"drag\", \"pressure_gradient_force\", "
       "\"particle_motion\", \"contacts\", \"rotation\", \"gas_energy\", \"particle_energy\", \"interphase_heat\", "
       "\"heat_production\"]\n"
    << "[gas]\ndensity = 1.49\nviscosity = 1.0e-5\nheat_capacity = 1670.0\nconductivity = 0.0209\ninitial_temperature = 345.0\n"
    << "[particles]\ndiameter = 9.95e-4\ndensity = 667.0\nheat_capacity = 1670.0\ninitial_temperature = 345.0\n"
    << "heat_production = 6.67e5\n"
    << "[arrangement]\ntype = \"lattice\"\ncount = " << count << "\nspacing = 1.0e-3\njitter = 2.0e-6\n"
    << "[boundary.x_min]\ntype = \"no_slip\"\n[boundary.x_max]\ntype = \"no_slip\"\n"
    << "[boundary.y_min]\ntype = \"free_slip\"\n[boundary.y_max]\ntype = \"free_slip\"\n"
    << "[boundary.z_min]\ntype = \"velocity_inlet\"\nvelocity = " << inlet << "\ntemperature = 330.0\n"
    << "[boundary.z_max]\ntype = \"pressure_outlet\"\n"
    << "[time]\ndt_gas = " << dt_gas << "\ndt_dem = 1.0e-5\nend = 1.0\n";
  return s.str();
}

// Bounded and conservative after every step: finite (the Simulation checks), particles inside
// the box (within the contact overlap), porosity in (0, 1], the energy balance closed to 1e-8,
// the z drag impulse exchanged exactly (1e-10 of the largest), temperatures within
// [330 K, 345 K + q t / (rho_p C_p)]: the inlet gas (330 K) and the initial 345 K bound every
// mixing, and the heat production can raise no particle faster than q / (rho_p C_p) (docs:
// stiff case above; the gas convection is TVD within its CFL limit, which the run enforces).
void check_bounded(const CoupledRun& run, const std::array<double, 3>& L) {
  const auto& st = run.sim->state();
  const auto& ps = st.particles->dem->particles();
  const double R = 0.5 * 9.95e-4;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto& x = ps.position[i];
    BOOST_TEST((x.x > 0.5 * R && x.x < L[0] - 0.5 * R && x.y > 0.5 * R && x.y < L[1] - 0.5 * R && x.z > 0.5 * R &&
                x.z < L[2] - 0.5 * R));
  }
  BOOST_TEST(st.gas->eps.min() > 0.0);
  BOOST_TEST(st.gas->eps.max() <= 1.0);
  BOOST_TEST(run.sim->energy_balance().relative <= 1e-8);
  BOOST_TEST(std::fabs(st.total.drag_to_particles[2] + st.total.drag_to_gas[2]) <=
             1e-10 * std::max(max_abs(st.total.drag_to_particles), 1e-300));
  const auto r = temperature_range(st);
  const double hi = 345.0 + 6.67e5 * run.sim->time() / (667.0 * 1670.0);
  BOOST_TEST(std::min(r[0], r[2]) >= 330.0 - 1e-9);
  BOOST_TEST(std::max(r[1], r[3]) <= hi + 1e-9);
}

}  // namespace

// All particles in one column of cells: a 4 x 4 x 40 mm column of 1 x 1 x 16 cells (one cell
// across: the gas has no solved x or y face, so it moves along z only and the particles' x and y
// drag goes to the walls), 160 paper particles fluidised at 0.5 m/s (about 2 u_mf) with the
// paper's physics, 0.05 s: bounded and conservative after every step (check_bounded), and the x,
// y drag the gas receives is zero.
BOOST_AUTO_TEST_CASE(all_particles_in_one_column_of_cells) {
  CoupledRun run(column_scene("[0.004, 0.004, 0.04]", "[1, 1, 16]", 160, 0.5), "hard_one_column");
  for (int n = 0; n < 250; ++n) {
    run.sim->step();
    if (n % 25 == 24) check_bounded(run, {0.004, 0.004, 0.04});
  }
  const auto& st = run.sim->state();
  BOOST_TEST(st.total.drag_to_gas[0] == 0.0);
  BOOST_TEST(st.total.drag_to_gas[1] == 0.0);
  BOOST_TEST_MESSAGE("one column: bed height " << hotbed::sim::bed_height_99(st) << " m, eps " << st.gas->eps.min()
                                               << " to " << st.gas->eps.max() << ", energy "
                                               << run.sim->energy_balance().relative);
}

// Ten times u_mf (2.62 m/s, above the particles' terminal velocity of about 2 m/s) through 64
// paper particles in a 4 x 4 x 12 mm column (2 x 2 x 6 cells), gas step 1e-4 s (the gas energy's
// CFL limit at this inlet is 1.2e-4 s): the bed is blown to the top in a few hundredths of a second. The top is the gas outlet and a DEM wall: the particles reach it
// and are held there (reflected, none lost, none through), and the run stays bounded and
// conservative (check_bounded) to the end.
BOOST_AUTO_TEST_CASE(slugging_at_ten_times_umf_particles_reach_the_outlet) {
  CoupledRun run(column_scene("[0.004, 0.004, 0.012]", "[2, 2, 6]", 64, 2.62, 1.0e-4), "hard_slug");
  double highest = 0.0;
  for (int n = 0; n < 250; ++n) {
    run.sim->step();
    for (const auto& x : run.sim->state().particles->dem->particles().position) highest = std::max(highest, x.z);
    if (n % 25 == 24) check_bounded(run, {0.004, 0.004, 0.012});
  }
  const auto& st = run.sim->state();
  const double R = 0.5 * 9.95e-4;
  BOOST_TEST(st.particles->dem->particles().size() == 64u);
  BOOST_TEST(highest > 0.012 - 1.05 * R);  // touching the top wall
  BOOST_TEST_MESSAGE("10 u_mf: highest centre " << highest << " m (top 0.012 m, R " << R << "), bed height "
                                                << hotbed::sim::bed_height_99(st) << " m, max speed "
                                                << st.particles->dem->diagnostics().max_speed << " m/s");
}

// Every registered closure (drag, Nusselt, conductivity) at the edges of each declared validity
// range and just outside them (1e-6 relative), under each policy, through the evaluation
// boundary every caller uses (ValidityMonitor) and, for drag and Nusselt, the hot-path guard of
// the coupling (RangeGuard). At an edge: no violation under strict, a finite positive value.
// Just outside: strict refuses naming the closure, the input and the range; warn evaluates as
// given and counts; clamp evaluates at the edge and counts. Where the edge is also the edge of
// the physical domain (eps = 1, Re = 0), just outside is refused under every policy.
BOOST_AUTO_TEST_CASE(every_closure_at_the_edges_of_its_validity_under_each_policy) {
  using namespace hotbed::closures;
  int edges = 0, outside = 0;
  for (const FamilyInfo& fam : families())
    for (const std::string& name : fam.names()) {
      const auto c = fam.create(name);
      ClosureInputs base;
      base.eps = 0.6;
      base.Re = 10.0;
      base.Pr = 0.7;
      base.ks_over_kg = 100.0;
      for (const auto& r : c->validity()) base.set(r.input, 0.5 * (r.min + r.max));
      auto eval = [&](ValidityMonitor& m, const ClosureInputs& in) {
        if (fam.key == "drag") return m.evaluate(static_cast<const DragClosure&>(*c), in.eps, in.Re);
        if (fam.key == "nusselt") return m.evaluate(static_cast<const NusseltClosure&>(*c), in.eps, in.Re, in.Pr);
        return m.evaluate(static_cast<const ConductivityClosure&>(*c), in.eps, in.ks_over_kg);
      };
      auto direct = [&](const ClosureInputs& in) {
        if (fam.key == "drag") return static_cast<const DragClosure&>(*c).F(in.eps, in.Re);
        if (fam.key == "nusselt") return static_cast<const NusseltClosure&>(*c).Nu(in.eps, in.Re, in.Pr);
        return static_cast<const ConductivityClosure&>(*c).k_eff_over_k_g(in.eps, in.ks_over_kg);
      };
      for (const auto& r : c->validity())
        for (int side = 0; side < 2; ++side) {
          const double edge = side == 0 ? r.min : r.max;
          ClosureInputs at = base;
          at.set(r.input, edge);
          ValidityMonitor strict(ValidityPolicy::strict);
          const Evaluation e = eval(strict, at);
          BOOST_TEST(e.in_range(), name << " at " << r.input << " = " << edge);
          BOOST_TEST(std::isfinite(e.value));
          BOOST_TEST(e.value > 0.0, name << " at " << r.input << " = " << edge << ": " << e.value);
          ++edges;
          const double out = side == 0 ? (edge == 0.0 ? -1e-6 : edge * (1.0 - 1e-6)) : edge * (1.0 + 1e-6);
          ClosureInputs beyond = base;
          beyond.set(r.input, out);
          const bool physical = !((r.input == "eps" && out > 1.0) || out < 0.0);
          for (ValidityPolicy pol : {ValidityPolicy::strict, ValidityPolicy::warn, ValidityPolicy::clamp}) {
            ValidityMonitor m(pol);
            std::string message;
            double value = 0.0;
            try {
              value = eval(m, beyond).value;
            } catch (const hotbed::InputError& x) {
              message = x.what();
            }
            if (!physical || pol == ValidityPolicy::strict) {
              BOOST_TEST(!message.empty(), name << ", " << r.input << " = " << out << " under " << to_string(pol));
              BOOST_TEST(message.find(name) != std::string::npos, message);
              BOOST_TEST(message.find(r.input) != std::string::npos, message);
              if (physical) BOOST_TEST(message.find(format_range(r.min, r.max)) != std::string::npos, message);
              continue;
            }
            BOOST_TEST(message.empty(), message);
            BOOST_TEST(m.out_of_range(name) == 1);
            BOOST_TEST(value == (pol == ValidityPolicy::warn ? direct(beyond) : direct(at)),
                       name << ", " << r.input << " = " << out << " under " << to_string(pol));
            ++outside;
          }
          if (!physical || fam.key == "conductivity") continue;
          // the coupling's hot-path guard agrees
          for (ValidityPolicy pol : {ValidityPolicy::strict, ValidityPolicy::warn, ValidityPolicy::clamp}) {
            hotbed::coupling::RangeGuard g(*c, pol, nullptr);
            ClosureInputs in = beyond;
            bool threw = false;
            try {
              g.check(in.eps, &in.Re, fam.key == "nusselt" ? &in.Pr : nullptr);
            } catch (const hotbed::InputError& x) {
              threw = true;
              BOOST_TEST(std::string(x.what()).find(name) != std::string::npos);
              BOOST_TEST(std::string(x.what()).find(r.input + " = ") != std::string::npos);
            }
            BOOST_TEST(threw == (pol == ValidityPolicy::strict));
            if (pol == ValidityPolicy::strict) continue;
            BOOST_TEST(g.out_of_range() == 1);
            BOOST_TEST(in.get(r.input) == (pol == ValidityPolicy::clamp ? edge : out));
          }
        }
    }
  BOOST_TEST_MESSAGE("closure edges: " << edges << " edges in range, " << outside << " evaluations just outside");
  BOOST_TEST(edges >= 40);
}

// Time steps above their stability limits are refused before the run starts, each naming its
// limit and the allowed step (exit 2 through the command); time.allow_unstable_dt lets them
// start. The DEM step against 0.2 of the Rayleigh time; the gas step against the convective
// (CFL) limit of the flow at the inlet velocity.
BOOST_AUTO_TEST_CASE(time_steps_above_their_limits_are_refused_naming_the_limit) {
  const std::string col = column_scene("[0.004, 0.004, 0.012]", "[2, 2, 6]", 64, 0.5);
  auto refused = [&](const std::vector<std::string>& sets) {
    try {
      CoupledRun run(col, "hard_refused", sets);
    } catch (const hotbed::StabilityError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // DEM: t_R = 1.023e-4 s for the paper's particle; 0.2 t_R = 2.05e-5 s < 2.5e-5 s
  const std::string dem = refused({"time.dt_dem=2.5e-5", "time.dt_gas=1.0e-4"});
  BOOST_TEST(dem.find("Rayleigh time") != std::string::npos, dem);
  BOOST_TEST(dem.find("time.dt_dem") != std::string::npos, dem);
  BOOST_TEST(dem.find("allow_unstable_dt") != std::string::npos, dem);
  // gas: 2 mm cells at 0.5 m/s: CFL dt = 4e-3 s; 1e-2 s is above it (dt_dem must divide it)
  const std::string gas = refused({"time.dt_gas=1.0e-2", "time.dt_dem=1.0e-5", "time.end=1.0"});
  BOOST_TEST(gas.find("time.dt_gas") != std::string::npos, gas);
  BOOST_TEST((gas.find("CFL") != std::string::npos || gas.find("convective") != std::string::npos), gas);
  BOOST_TEST(refused({"time.dt_dem=2.5e-5", "time.dt_gas=1.0e-4", "time.allow_unstable_dt=true"}).empty());
}

// A run (DEM only, through the Simulation as `hotbed run` builds it) in which two paper particles
// meet at 10 m/s: the first overlap beyond 10 % of the radius is reported once in the log,
// naming the time, the step and the particles, and the summary's particle_motion report counts
// them and holds the largest (docs/dem.md, "Large overlaps": reported, not refused).
BOOST_AUTO_TEST_CASE(a_run_reports_overlaps_beyond_ten_percent_of_the_radius) {
  const std::string file =
      write_csv("hard_impact.csv", "x,y,z,vx,vy,vz\n0.0035,0.002,0.002,5.0,0.0,0.0\n0.0045,0.002,0.002,-5.0,0.0,0.0\n");
  std::ostringstream s;
  s << "[scene]\nname = \"hard_impact\"\n[domain]\nsize = [0.008, 0.004, 0.004]\n"
    << "[physics]\neffects = [\"particle_motion\", \"contacts\", \"rotation\"]\n"
    << "[particles]\ndiameter = 9.95e-4\ndensity = 667.0\n[arrangement]\ntype = \"csv\"\nfile = \"" << file << "\"\n"
    << "[time]\ndt_dem = 1.0e-5\nend = 3.0e-4\n";
  const hotbed::Scene scene = hotbed::Scene::from_string(s.str(), "hard_impact");
  const hotbed::sim::Pipeline pipeline = hotbed::sim::check_scene(scene);
  std::ostringstream log;
  hotbed::sim::Simulation sim(scene, pipeline, &log);
  for (int n = 0; n < 30; ++n) sim.step();
  const std::string text = log.str();
  BOOST_TEST_MESSAGE("impact run log: " << text);
  const auto at = text.find("warning: overlap beyond 10% of the radius");
  BOOST_TEST(at != std::string::npos, text);
  BOOST_TEST(text.find("warning: overlap", at + 1) == std::string::npos);  // once
  BOOST_TEST(text.find("particles 0 and 1") != std::string::npos, text);
  BOOST_TEST(text.find("DEM step") != std::string::npos, text);
  const hotbed::Json r = sim.report();
  const hotbed::Json& L = *r.find("particle_motion")->find("large_overlaps");
  BOOST_TEST(L.find("count")->number() >= 5.0);
  BOOST_TEST(L.find("worst_fraction_of_radius")->number() > 0.5);
}
