// Scene keys of the DEM engine: the contact law (contact.*) and the neighbour search and walls
// (dem.*). Materials are particles.* and walls.* (lib/core/scene_keys.cpp); the time step is
// time.dt_dem with time.allow_unstable_dt.
#include "lib/core/scene.h"

namespace hotbed::dem {
namespace {

bool declare_dem_keys() {
  auto& S = SceneSchema::instance();
  const Range pos = Range::positive(), nonneg = Range::non_negative();
  S.add({.path = "contact.model", .type = KeyType::string, .help = "contact law: hertz_mindlin (LIGGGHTS hertz + tangential history) or linear_spring_dashpot (LIGGGHTS hooke + tangential history); damping from the restitution coefficient as LIGGGHTS does", .default_toml = "\"hertz_mindlin\"", .allowed = {"hertz_mindlin", "linear_spring_dashpot"}});
  S.add({.path = "contact.characteristic_velocity", .type = KeyType::real, .unit = "m/s", .help = "linear_spring_dashpot only: characteristic impact velocity V_char that sets the spring stiffness k_n = 16/15 sqrt(R*) Y* (15 m* V_char^2/(16 sqrt(R*) Y*))^(1/5) (LIGGGHTS characteristicVelocity)", .default_toml = "1.0", .range = pos});
  S.add({.path = "dem.skin", .type = KeyType::real, .unit = "m", .help = "Verlet-list skin: pairs closer than R_i + R_j + skin are listed; the list is rebuilt when a particle has moved more than skin/2 (LIGGGHTS deck: 2e-4)", .default_toml = "2.0e-4", .range = nonneg});
  S.add({.path = "dem.sort_interval", .type = KeyType::integer, .unit = "steps", .help = "reorder particles by neighbour-search cell (cache locality) at the first list rebuild after this many steps; 0 = never", .default_toml = "1000", .range = Range::closed(0, 1.0e9)});
  S.add({.path = "dem.box_walls", .type = KeyType::string_array, .help = "faces of the domain box that are plane walls for the particles (material walls.*)", .default_toml = "[\"x_min\", \"x_max\", \"y_min\", \"y_max\", \"z_min\", \"z_max\"]", .allowed = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"}, .allow_empty = true});
  S.add({.path = "dem.planes.*.point", .type = KeyType::real_array, .unit = "m", .help = "an extra plane wall: a point on it", .required = true, .range = Range::any(), .array_length = 3, .section = "dem"});
  S.add({.path = "dem.planes.*.normal", .type = KeyType::real_array, .unit = "-", .help = "an extra plane wall: its normal, pointing to the side where particles are (normalised)", .required = true, .range = Range::any(), .array_length = 3, .section = "dem"});
  return true;
}

const bool registered = declare_dem_keys();

}  // namespace
}  // namespace hotbed::dem
