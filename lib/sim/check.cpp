#include "lib/sim/check.h"

#include <cmath>

#include "lib/core/particle_classes.h"
#include "lib/core/scene.h"

namespace hotbed::sim {

Pipeline check_scene(const Scene& scene) {
  Pipeline p = Pipeline::from_scene(scene);
  if (p.particles()) particle_classes(scene);
  if (p.gas() && p.moving()) {
    const double dt_gas = scene.real("time.dt_gas"), dt_dem = scene.real("time.dt_dem");
    const double ratio = dt_gas / dt_dem;
    if (dt_dem > dt_gas || std::fabs(ratio - std::round(ratio)) > 1e-6 * ratio)
      throw scene.error("time.dt_dem", "the DEM step must divide the gas step (dt_gas / dt_dem = " +
                                           std::to_string(ratio) + ")",
                        "dt_dem = dt_gas / n for a whole number n");
  }
  return p;
}

}  // namespace hotbed::sim
