// The coupled Simulation (lib/sim) on tiny scenes:
//   3. zero coupling (drag_scale = 0) is bit-identical to the DEM alone;
//   4. every named effect is called once per step at each of its stages, no other effect at all;
//      a fixed bed runs no DEM; --explain tells the two pipelines apart;
//   5. mutable access to the DEM particles between steps does not change the trajectory;
//   6. momentum exchanged by drag in a periodic box is conserved to round-off;
//   7. heat exchanged between frozen hot particles and cold gas in a closed box is conserved.
#define BOOST_TEST_MODULE coupling_pipeline
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/dem/particles.h"
#include "lib/dem/system.h"
#include "lib/sim/check.h"
#include "lib/sim/effects.h"
#include "lib/sim/simulation.h"

using hotbed::Scene;
using hotbed::dem::ParticleSet;
using hotbed::dem::Vec3;
using hotbed::sim::Pipeline;
using hotbed::sim::Simulation;
using hotbed::sim::Stage;

namespace {

/// A scene, its pipeline and a Simulation (kept together: the Simulation refers to the pipeline).
struct Run {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Pipeline> pipeline;
  std::unique_ptr<Simulation> sim;
  explicit Run(const std::string& toml, const std::string& name = "test_coupling_pipeline.toml")
      : scene(std::make_unique<Scene>(Scene::from_string(toml, name))),
        pipeline(std::make_unique<Pipeline>(hotbed::sim::check_scene(*scene))),
        sim(std::make_unique<Simulation>(*scene, *pipeline, nullptr)) {}
  const ParticleSet& particles() const { return sim->state().particles->dem->particles(); }
  ParticleSet& mutable_particles() { return sim->state().particles->dem->mutable_particles(); }
};

std::string effects_toml(const std::vector<std::string>& effects) {
  std::string s = "[physics]\neffects = [";
  for (std::size_t i = 0; i < effects.size(); ++i) s += (i ? ", \"" : "\"") + effects[i] + "\"";
  return s + "]\n";
}

/// A small bed: a box of 8 x 8 x 20 mm (2 x 2 x 2.5 mm cells), `count` paper particles on the 1 mm
/// lattice from the bottom with 2 um jitter, the paper's time steps, the default boundaries
/// (no-slip x, free-slip y, 0.5 m/s inlet at the bottom, outlet at the top).
std::string bed_scene(const std::vector<std::string>& effects, long count, const std::string& extra = "") {
  std::ostringstream s;
  s << "[scene]\nname = \"coupling_test_bed\"\n"
    << "[domain]\nsize = [0.008, 0.008, 0.02]\n"
    << "[grid]\ncells = [4, 4, 8]\n"
    << effects_toml(effects)
    << "[arrangement]\ntype = \"lattice\"\ncount = " << count << "\nspacing = 1.0e-3\njitter = 2.0e-6\n"
    << "[dem]\nsort_interval = 100\n"
    << "[time]\ndt_gas = 2.0e-4\ndt_dem = 1.0e-5\n"
    << extra;
  return s.str();
}

/// Indices of the particles in id order.
std::vector<std::size_t> by_id(const ParticleSet& ps) {
  std::vector<std::size_t> o(ps.size());
  for (std::size_t i = 0; i < o.size(); ++i) o[i] = i;
  std::sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return ps.id[a] < ps.id[b]; });
  return o;
}

bool same_bits(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

/// Number of particles whose position or (with `velocities`) velocity or angular velocity differ,
/// bit for bit (compared in id order; the sets must hold the same ids).
std::size_t count_differences(const ParticleSet& a, const ParticleSet& b, bool velocities = true) {
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  const auto oa = by_id(a), ob = by_id(b);
  std::size_t diff = 0;
  for (std::size_t k = 0; k < oa.size(); ++k) {
    BOOST_REQUIRE_EQUAL(a.id[oa[k]], b.id[ob[k]]);
    if (!same_bits(a.position[oa[k]], b.position[ob[k]]) ||
        (velocities && (!same_bits(a.velocity[oa[k]], b.velocity[ob[k]]) ||
                        !same_bits(a.angular_velocity[oa[k]], b.angular_velocity[ob[k]]))))
      ++diff;
  }
  return diff;
}

std::array<double, 3> operator+(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

}  // namespace

// 3. The same particles, once as the DEM alone (outer step = dt_dem) and once with a gas and drag
// whose coefficient is scaled by 0 (outer step dt_gas = 20 dt_dem): after the same simulated time
// every particle has the same position and velocity, bit for bit. The same run with drag_scale = 1
// differs (the seam is the only thing that switches the coupling off).
BOOST_AUTO_TEST_CASE(zero_coupling_is_bit_identical_to_the_dem_alone) {
  const std::vector<std::string> dem = {"particle_motion", "gravity", "contacts", "rotation"};
  std::vector<std::string> coupled = dem;
  coupled.insert(coupled.begin(), "gas_flow");
  coupled.push_back("drag");
  const long gas_steps = 25;

  Run A(bed_scene(dem, 500));
  Run B(bed_scene(coupled, 500));
  Run C(bed_scene(coupled, 500));
  BOOST_REQUIRE(!A.sim->state().gas);
  BOOST_REQUIRE(B.sim->state().gas && B.sim->state().map);
  BOOST_TEST(A.sim->dt() == 1.0e-5);
  BOOST_TEST(B.sim->dt() == 2.0e-4);
  const long sub = B.sim->state().clock.substeps;
  BOOST_REQUIRE_EQUAL(sub, 20);
  B.sim->state().drag_scale = 0.0;  // before the first step
  BOOST_REQUIRE_EQUAL(count_differences(A.particles(), B.particles()), 0u);
  const ParticleSet initial = A.particles();

  for (long k = 0; k < gas_steps * sub; ++k) A.sim->step();
  for (long k = 0; k < gas_steps; ++k) {
    B.sim->step();
    C.sim->step();
  }
  BOOST_TEST(A.sim->state().particles->dem->step_count() == gas_steps * sub);
  BOOST_TEST(B.sim->state().particles->dem->step_count() == gas_steps * sub);
  BOOST_TEST(A.sim->state().particles->dem->time() == B.sim->state().particles->dem->time());

  // not trivial: the particles moved, the DEM sorted them, the gas flows and would drag them
  BOOST_TEST(count_differences(initial, A.particles()) == A.particles().size());
  BOOST_TEST(A.sim->state().particles->dem->diagnostics().sorts >= 1);
  BOOST_TEST(std::fabs(B.sim->gas_momentum()[2]) > 0.0);
  const std::size_t differ_C = count_differences(A.particles(), C.particles());
  BOOST_TEST_MESSAGE("drag_scale = 1: " << differ_C << " of 500 particles differ from the DEM alone");
  BOOST_TEST(differ_C == A.particles().size());

  const std::size_t differ = count_differences(A.particles(), B.particles());
  BOOST_TEST(differ == 0u, differ << " of " << A.particles().size() << " particles differ in position or velocity");
  BOOST_TEST(B.sim->state().total.drag_to_particles[2] == 0.0);
}

// 4. Call counts and what is built. A fixed bed (no particle_motion: the particles are frozen) and
// a bubbling bed (every effect), both tiny, three outer steps each.
BOOST_AUTO_TEST_CASE(effects_are_called_once_per_step_at_their_stages_and_no_other) {
  const std::vector<std::string> fixed = {"gas_flow", "porosity", "gas_energy", "particle_energy", "interphase_heat"};
  const std::vector<std::string> all = hotbed::sim::effect_names();
  BOOST_REQUIRE_EQUAL(all.size(), 12u);
  const std::string hot = "[gas]\ninitial_temperature = 330.0\n[particles]\ninitial_temperature = 345.0\n"
                          "heat_production = 6.67e5\n";
  Run F(bed_scene(fixed, 100, hot));
  Run Bb(bed_scene(all, 100, hot));
  const ParticleSet initial = F.particles();
  const int steps = 3;
  for (int k = 0; k < steps; ++k) {
    F.sim->step();
    Bb.sim->step();
  }
  for (Run* r : {&F, &Bb}) {
    const auto& named = r->pipeline->effects();
    BOOST_TEST_CONTEXT((r == &F ? "fixed bed" : "bubbling bed")) {
      for (const auto& e : all) {
        const auto proto = hotbed::Registry<hotbed::sim::Effect>::instance().create(e);
        const auto declared = proto->stages();
        const bool is_named = std::find(named.begin(), named.end(), e) != named.end();
        for (int s = 0; s < hotbed::sim::kStageCount; ++s) {
          const Stage st = static_cast<Stage>(s);
          const bool here = is_named && std::find(declared.begin(), declared.end(), st) != declared.end();
          BOOST_TEST(r->sim->calls(e, st) == (here ? steps : 0),
                     "effect " << e << " at stage " << hotbed::sim::stage_name(st));
        }
      }
    }
  }
  BOOST_TEST(F.pipeline->effects().size() == fixed.size());
  BOOST_TEST(Bb.pipeline->effects().size() == all.size());
  BOOST_TEST(Bb.sim->calls("particle_motion", Stage::dem_substeps) == steps);

  // the fixed bed: no DEM step, no neighbour search, no contact force, nothing moved
  const auto dF = F.sim->state().particles->dem->diagnostics();
  BOOST_TEST(dF.neighbour_builds == 0);
  BOOST_TEST(dF.contact_evaluations == 0);
  BOOST_TEST(F.sim->state().particles->dem->step_count() == 0);
  BOOST_TEST(count_differences(initial, F.particles()) == 0u);
  // ... while the bubbling bed does run them
  const auto dB = Bb.sim->state().particles->dem->diagnostics();
  BOOST_TEST(dB.contact_evaluations > 0);
  BOOST_TEST(Bb.sim->state().particles->dem->step_count() == steps * Bb.sim->state().clock.substeps);

  const std::string eF = F.pipeline->explain(), eB = Bb.pipeline->explain();
  BOOST_TEST(eF != eB);
  BOOST_TEST(eF.find("no DEM integration") != std::string::npos, eF);
  BOOST_TEST(eB.find("no DEM integration") == std::string::npos, eB);
}

// 5. Mutable access between steps invalidates nothing: two identical settling beds with friction
// and contacts, one of which has its temperatures (and a named array) written through
// mutable_particles() before every step, stay bit-identical for 200 steps, across Verlet-list
// rebuilds and spatial sorts; what was written moves with the particles when they are sorted.
BOOST_AUTO_TEST_CASE(mutable_particle_access_between_steps_does_not_change_the_trajectory) {
  auto bed = [] {
    ParticleSet ps;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 6; ++i) {
          const std::size_t q = ps.add({(i + 0.5) * 1.0e-3 + 2e-5 * U(rng), (j + 0.5) * 1.0e-3 + 2e-5 * U(rng), (k + 0.5) * 1.0e-3},
                                       0.995e-3, 667.0, 0, 300.0);
          ps.velocity[q] = {0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng)};
        }
    ps.add_array("tag", -1.0);
    return ps;
  };
  hotbed::dem::DemParameters p;
  p.walls = hotbed::dem::box_walls({0, 0, 0}, {6e-3, 3e-3, 0.02});
  p.sort_interval = 20;
  hotbed::dem::DemSystem a(bed(), p), b(bed(), p);
  BOOST_REQUIRE(p.contacts && p.class_materials.front().friction > 0.0);
  const std::size_t tag = b.particles().array_index("tag");
  auto value = [](std::int64_t id, int step) { return 300.0 + step + 1e-3 * static_cast<double>(id); };
  std::size_t moved_wrong = 0;
  for (int s = 0; s < 200; ++s) {
    ParticleSet& ps = b.mutable_particles();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (s > 0 && (ps.temperature[i] != value(ps.id[i], s - 1) || ps.array(tag)[i] != static_cast<double>(ps.id[i])))
        ++moved_wrong;
      ps.temperature[i] = value(ps.id[i], s);
      ps.array(tag)[i] = static_cast<double>(ps.id[i]);
    }
    a.step();
    b.step();
  }
  const auto da = a.diagnostics(), db = b.diagnostics();
  BOOST_TEST_MESSAGE("200 steps: " << da.neighbour_builds << " list builds, " << da.sorts << " sorts, "
                                   << da.contacts_particle << " particle contacts");
  BOOST_TEST(da.sorts >= 1);  // the particles were reordered at least once
  BOOST_TEST(da.neighbour_builds >= 2);
  BOOST_TEST(da.contacts_particle + da.contacts_wall > 0);
  BOOST_TEST(moved_wrong == 0u, "temperatures or named arrays did not follow their particles");
  BOOST_TEST(db.neighbour_builds == da.neighbour_builds);
  BOOST_TEST(db.contact_evaluations == da.contact_evaluations);
  const std::size_t differ = count_differences(a.particles(), b.particles());
  BOOST_TEST(differ == 0u, differ << " particles differ in position or velocity");
}

// 6. Momentum exchanged by drag is conserved: a fully periodic box (gas and particles: no walls, no
// gravity, no porosity), 100 particles moving at about 0.2 m/s through a water-like fluid at rest
// (1000 kg/m^3, 1e-3 Pa s: the phases then carry comparable momentum; measured: 77 % of the
// particles' momentum is in the fluid after the 10 ms run). After 50 gas steps
// gas_momentum + particle_momentum equals its initial value to 1e-12 sum m|v| per component
// (measured: <= 5.2e-16), and the impulse the gas received is minus the impulse the particles
// received (measured: |sum| <= 8.5e-22 N s against 5.4e-6 N s exchanged).
// The particles keep the default dem.box_walls: the scene schema refuses an empty array
// (dem.box_walls = [] -> "expected an array of strings with at least one value"), and without the
// effect `contacts` the DEM evaluates no wall (or any) contact, so the particles cross the box
// faces freely and the map wraps them on the periodic axes (asserted below).
BOOST_AUTO_TEST_CASE(drag_conserves_momentum_in_a_periodic_box) {
  std::ostringstream s;
  s << "[scene]\nname = \"coupling_test_periodic\"\n"
    << "[domain]\nsize = [0.008, 0.008, 0.008]\n[grid]\ncells = [4, 4, 4]\n"
    << effects_toml({"gas_flow", "drag", "particle_motion"})
    << "[arrangement]\ntype = \"lattice\"\ncount = 100\nspacing = 1.6e-3\n"
    << "[gas]\ndensity = 1000.0\nviscosity = 1.0e-3\n"  // a liquid: the phases carry comparable momentum
    << "[time]\ndt_gas = 2.0e-4\ndt_dem = 1.0e-5\n";
  for (const char* side : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
    s << "[boundary." << side << "]\ntype = \"periodic\"\n";
  Run R(s.str());
  BOOST_REQUIRE(R.sim->state().map);
  ParticleSet& ps = R.mutable_particles();
  BOOST_REQUIRE_EQUAL(ps.size(), 100u);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (auto& v : ps.velocity) v = {0.2 + 0.1 * U(rng), -0.1 + 0.1 * U(rng), 0.3 * U(rng)};  // nonzero mean in x, y
  double scale = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) scale += ps.mass[i] * norm(ps.velocity[i]);
  const auto m0 = R.sim->gas_momentum() + R.sim->particle_momentum();
  BOOST_TEST(R.sim->gas_momentum() == (std::array<double, 3>{0.0, 0.0, 0.0}));

  for (int k = 0; k < 50; ++k) R.sim->step();
  const auto mg = R.sim->gas_momentum(), mp = R.sim->particle_momentum();
  const auto& T = R.sim->state().total;
  for (int c = 0; c < 3; ++c) {
    BOOST_TEST_CONTEXT("component " << c) {
      const double drift = std::fabs(mg[c] + mp[c] - m0[c]);
      BOOST_TEST_MESSAGE("component " << c << ": gas " << mg[c] << ", particles " << mp[c] << ", initial " << m0[c]
                                      << " kg m/s; |drift| / sum m|v| = " << drift / scale
                                      << "; drag to gas + to particles = " << T.drag_to_gas[c] + T.drag_to_particles[c]
                                      << " N s (to particles " << T.drag_to_particles[c] << ")");
      BOOST_TEST(drift <= 1e-12 * scale);
      BOOST_TEST(std::fabs(T.drag_to_gas[c] + T.drag_to_particles[c]) <= 1e-12 * scale);
      // the bookkeeping matches the phases: the gas holds what it received
      BOOST_TEST(std::fabs(mg[c] - T.drag_to_gas[c]) <= 1e-12 * scale);
    }
  }
  BOOST_TEST(R.sim->state().particles->dem->diagnostics().contact_evaluations == 0);
  double outside = 0;  // particles whose centre has crossed a (periodic) box face
  for (const auto& x : R.particles().position)
    if (std::min({x.x, x.y, x.z}) < 0.0 || std::max({x.x, x.y, x.z}) > 0.008) ++outside;
  BOOST_TEST_MESSAGE(outside << " particles have crossed a periodic face");
  BOOST_TEST(outside > 0);
  // not trivial: a good part of the particle momentum went to the gas
  BOOST_TEST(std::fabs(mg[0]) > 0.05 * std::fabs(m0[0]));
  BOOST_TEST(std::fabs(mg[1]) > 0.05 * std::fabs(m0[1]));
}

// 7. Heat exchanged is conserved: a closed box (every side no-slip, adiabatic), frozen particles at
// 400 K in gas at 300 K, porosity from the particles, 100 gas steps. Measured: heat content
// 23.3248 J, |change| / initial = 5.0e-14 (asserted 1e-10); exchanged -0.01516 J with a mismatch of
// 3.5e-18 J (asserted 1e-10 of the exchange); T_p 400 -> 399.74 K mean, T_g 300 -> 320.4 K mean.
BOOST_AUTO_TEST_CASE(interphase_heat_conserves_energy_in_a_closed_box) {
  std::ostringstream s;
  s << "[scene]\nname = \"coupling_test_closed\"\n"
    << "[domain]\nsize = [0.008, 0.004, 0.016]\n[grid]\ncells = [4, 2, 8]\n"
    << effects_toml({"gas_flow", "porosity", "gas_energy", "particle_energy", "interphase_heat"})
    << "[arrangement]\ntype = \"lattice\"\ncount = 100\nspacing = 1.0e-3\njitter = 2.0e-6\n"
    << "[gas]\ninitial_temperature = 300.0\n[particles]\ninitial_temperature = 400.0\n"
    << "[time]\ndt_gas = 2.0e-4\ndt_dem = 1.0e-5\n";
  for (const char* side : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
    s << "[boundary." << side << "]\ntype = \"no_slip\"\n";
  Run R(s.str());
  const auto b0 = R.sim->energy_balance();
  BOOST_REQUIRE(b0.initial > 0.0);
  for (int k = 0; k < 100; ++k) R.sim->step();
  const auto b = R.sim->energy_balance();
  const auto& T = R.sim->state().total;
  BOOST_TEST_MESSAGE("heat content " << b.initial << " -> " << b.current << " J: |change| / initial = "
                                     << std::fabs(b.current - b.initial) / b.initial << "; exchanged "
                                     << T.heat_to_particles << " J, mismatch " << b.exchange_mismatch
                                     << " J; boundary_in " << b.boundary_in << " J");
  BOOST_TEST(std::fabs(b.current - b.initial) <= 1e-10 * b.initial);
  BOOST_TEST(b.exchange_mismatch <= 1e-10 * std::fabs(T.heat_to_particles));
  BOOST_TEST(b.production == 0.0);
  BOOST_TEST(T.heat_to_particles < 0.0);  // the particles gave heat to the gas

  // temperatures moved toward each other, without crossing
  const ParticleSet& ps = R.particles();
  double Tp_mean = 0.0, Tp_min = 1e300;
  for (double t : ps.temperature) {
    Tp_mean += t;
    Tp_min = std::min(Tp_min, t);
  }
  Tp_mean /= static_cast<double>(ps.size());
  const auto& Tg = R.sim->state().gas->T;
  double Tg_mean = 0.0;
  for (double t : Tg.data()) Tg_mean += t;
  Tg_mean /= static_cast<double>(Tg.size());
  BOOST_TEST_MESSAGE("T_p mean " << Tp_mean << " K (min " << Tp_min << "), T_g mean " << Tg_mean << " K (max "
                                 << Tg.max() << ")");
  BOOST_TEST(Tp_mean < 400.0 - 1e-3);
  BOOST_TEST(Tg_mean > 300.0 + 1e-3);
  BOOST_TEST(Tp_mean > Tg_mean);
  // bounded by the initial values (no overshoot; the gas is still and the walls adiabatic)
  const double Tp_max = *std::max_element(ps.temperature.begin(), ps.temperature.end());
  BOOST_TEST(Tp_max <= 400.0);
  BOOST_TEST(Tg.min() >= 300.0 - 1e-9);
  BOOST_TEST(Tg.max() <= Tp_max);
  BOOST_TEST(Tp_min >= Tg.min());
}
