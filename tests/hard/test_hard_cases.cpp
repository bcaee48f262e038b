// Hard cases for the coupled code: stiff exchange, strong heat production, dense cells with the
// strongest drag, a bed blown at ten times u_mf, a particle leaving through the outlet. Each run
// must stay finite, bounded (temperatures within what the maximum principle and the heat sources
// allow) and conservative, or stop with exit-1 semantics (CheckFailed) naming what happened.
#define BOOST_TEST_MODULE hard_cases
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>
#include <fstream>
#include <sstream>

#include <filesystem>

#include "closures/drag.h"
#include "hotbed_paper_scene.h"
#include "lib/core/registry.h"
#include "lib/core/error.h"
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

}  // namespace

// Stiff interphase heat: 20 um particles in air, gas step 1e3 times the particles' thermal
// relaxation time m C / (h A) (about 6e-4 s here: dt = 0.6 s) and far above the gas's, heat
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
  const double a = 1.16e-3, d = 1.0e-3;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        csv << (i + 0.25) * a << "," << (j + 0.25) * a << "," << (k + 0.25) * a << "\n";
        csv << (i + 0.75) * a << "," << (j + 0.75) * a << "," << (k + 0.75) * a << "\n";
      }
  const std::string file = std::filesystem::absolute("hard_bcc.csv").string();
  { std::ofstream(file) << csv.str(); }
  std::ostringstream s;
  s.precision(17);
  s << "[scene]\nname = \"hard_dense\"\n[domain]\nsize = [" << 6 * a << ", " << 6 * a << ", " << 12 * a << "]\n"
    << "[grid]\ncells = [3, 3, 6]\n[physics]\neffects = [\"gas_flow\", \"porosity\", \"drag\"]\n"
    << "[gas]\ndensity = 1.2\nviscosity = 1.8e-5\n[particles]\ndiameter = " << d << "\ndensity = 2500.0\n"
    << "[arrangement]\ntype = \"csv\"\nfile = \"" << file << "\"\nmax_overlap = 5.0e-4\n"
    << "[boundary.x_min]\ntype = \"periodic\"\n[boundary.x_max]\ntype = \"periodic\"\n"
    << "[boundary.y_min]\ntype = \"periodic\"\n[boundary.y_max]\ntype = \"periodic\"\n"
    << "[boundary.z_min]\ntype = \"velocity_inlet\"\nvelocity = 0.1\n[boundary.z_max]\ntype = \"pressure_outlet\"\n"
    << "[closures]\ndrag = \"tenneti_2011\"\n[coupling]\nkernel = \"trilinear\"\n[time]\ndt_gas = 1e-4\nend = 1e-3\n";
  CoupledRun run(s.str(), "hard_dense");
  const auto& G = *run.sim->state().gas;
  for (int k = 0; k < 10; ++k) run.sim->step();
  const double eps = G.eps(1, 1, 2);
  const auto p = G.flow->pressure_profile(hotbed::grid::Axis::z);
  const double grad = (p[2] - p[3]) / G.grid.dz();
  const auto c = hotbed::Registry<hotbed::closures::DragClosure>::instance().create("tenneti_2011");
  const double pred = 18.0 * 1.8e-5 * (1 - eps) * c->F(eps, 1.2 * d * 0.1 / 1.8e-5) * 0.1 / (eps * d * d);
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
