// The coupling's scene keys do what they say, through a Scene and a Simulation:
//   coupling.smoothing_length  the mapped porosity of the paper's lattice in 2.5 mm cells with the
//                              centroid kernel is spread (its layer-to-layer spread shrinks), and the
//                              total solid volume stays the particles' volume;
//   boundary.z_min.ramp_time   the inlet flux rises linearly: at t = ramp / 2 it is half the
//                              velocity, after the ramp all of it.
#define BOOST_TEST_MODULE coupling_scene_keys
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "lib/core/scene.h"
#include "lib/sim/check.h"
#include "lib/sim/simulation.h"

using namespace hotbed;

namespace {

const char* kScene = R"(
[scene]
name = "keys"
[domain]
size = [0.005, 0.005, 0.02]
[grid]
cells = [2, 2, 8]
[physics]
effects = ["gas_flow", "porosity"]
[particles]
diameter = 9.95e-4
[arrangement]
type = "lattice"
count = 0
spacing = 1.0e-3
jitter = 0.0
[coupling]
kernel = "centroid"
[time]
dt_gas = 2.0e-4
end = 0.01
)";

struct Run {
  Scene scene;
  sim::Pipeline pipeline;
  sim::Simulation sim;
  explicit Run(const std::vector<std::string>& over)
      : scene(Scene::from_string(kScene, "keys.toml", over)), pipeline(sim::check_scene(scene)), sim(scene, pipeline) {}
};

// spread of the plane-averaged porosity over the interior layers
double layer_spread(const sim::State& s) {
  const auto& g = s.gas->grid;
  double lo = 1e9, hi = -1e9;
  for (int k = 1; k < g.nz() - 1; ++k) {
    double e = 0.0;
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) e += s.gas->eps(i, j, k);
    e /= g.nx() * g.ny();
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  return hi - lo;
}

double solid_volume(const sim::State& s) {
  double v = 0.0;
  for (double e : s.gas->eps.data()) v += (1.0 - e) * s.gas->grid.cell_volume();
  return v;
}

}  // namespace

BOOST_AUTO_TEST_CASE(smoothing_length_spreads_the_porosity) {
  Run raw({}), smooth({"coupling.smoothing_length=2.5e-3"});
  const double a = layer_spread(raw.sim.state()), b = layer_spread(smooth.sim.state());
  BOOST_TEST_MESSAGE("layer spread of eps: " << a << " without, " << b << " with 2.5 mm smoothing");
  BOOST_TEST(a > 0.1);
  BOOST_TEST(b < 0.5 * a);
  BOOST_TEST(smooth.sim.state().map->smoothing_passes() > 0);
  const double V = smooth.sim.state().particles->dem->particles().total_volume();
  BOOST_TEST(std::fabs(solid_volume(smooth.sim.state()) / V - 1.0) < 1e-12);
  BOOST_TEST(std::fabs(solid_volume(raw.sim.state()) / V - 1.0) < 1e-12);
}

BOOST_AUTO_TEST_CASE(ramp_time_ramps_the_inlet) {
  Run r({"physics.effects=[\"gas_flow\"]", "boundary.z_min.velocity=0.4", "boundary.z_min.ramp_time=0.004"});
  auto inflow = [&] { return r.sim.state().gas->flow->diagnostics().inflow / (0.005 * 0.005); };
  while (r.sim.time() < 0.002 - 1e-12) r.sim.step();
  BOOST_TEST(inflow() == 0.2, boost::test_tools::tolerance(1e-9));
  while (r.sim.time() < 0.006 - 1e-12) r.sim.step();
  BOOST_TEST(inflow() == 0.4, boost::test_tools::tolerance(1e-9));
}
