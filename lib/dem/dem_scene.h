// hotbed DEM — building a DemSystem from a scene file.
//
// Scene keys read (declared in lib/core/scene_keys.cpp and lib/dem/scene_keys.cpp):
//   contact.model ("hertz_mindlin" | "linear_spring_dashpot"), contact.characteristic_velocity [m/s]
//   particles.young_modulus [Pa], particles.poisson_ratio, particles.restitution, particles.friction
//   walls.young_modulus [Pa], walls.poisson_ratio, walls.restitution, walls.friction
//   domain.size [m] (the box [0, Lx] x [0, Ly] x [0, Lz]), dem.box_walls (which faces are walls),
//   dem.planes.NAME.point [m] / dem.planes.NAME.normal (extra plane walls)
//   dem.skin [m], dem.sort_interval, time.dt_dem [s], time.allow_unstable_dt
//   physics.gravity [m/s^2] (declared in lib/core)
// Every particle class (classes.NAME, in the sorted order of scene.children("classes")) gets the
// particles.* material; class index k is the k-th class name.
#pragma once

#include <string>
#include <vector>

#include "lib/core/scene.h"
#include "lib/dem/system.h"

namespace hotbed::dem {

/// The DEM parameters a scene asks for. Throws InputError (via Scene::error) for inconsistent
/// values (e.g. a plane normal of zero length).
DemParameters dem_parameters_from_scene(const Scene& scene);

/// Class names of the scene in class-index order (empty scene classes: {"default"}).
std::vector<std::string> dem_class_names(const Scene& scene);

/// A DemSystem for `particles` (e.g. from lib/dem/arrangement.h) with the scene's parameters.
/// Refuses (StabilityError, exit code 2) a time step above 0.2 t_Rayleigh unless
/// time.allow_unstable_dt = true.
DemSystem build_dem_system(const Scene& scene, ParticleSet particles);
/// The same with parameters the caller has adjusted (effects: contacts, rotation, gravity); the
/// time-step message still names the scene file and time.dt_dem.
DemSystem build_dem_system(const Scene& scene, ParticleSet particles, DemParameters parameters);

}  // namespace hotbed::dem
