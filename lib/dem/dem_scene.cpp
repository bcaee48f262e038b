#include "lib/dem/dem_scene.h"

#include <cmath>
#include <sstream>

namespace hotbed::dem {

std::vector<std::string> dem_class_names(const Scene& scene) {
  std::vector<std::string> names = scene.children("classes");
  if (names.empty()) names.push_back("default");
  return names;
}

DemParameters dem_parameters_from_scene(const Scene& scene) {
  DemParameters p;
  p.model = contact_model_from_name(scene.string("contact.model"));
  p.characteristic_velocity = scene.real("contact.characteristic_velocity");
  const auto g = scene.reals("physics.gravity");
  p.gravity = {g.at(0), g.at(1), g.at(2)};
  p.dt = scene.real("time.dt_dem");
  p.allow_unstable_dt = scene.boolean("time.allow_unstable_dt");
  p.skin = scene.real("dem.skin");
  p.sort_interval = static_cast<int>(scene.integer("dem.sort_interval"));
  Material m;
  m.young_modulus = scene.real("particles.young_modulus");
  m.poisson_ratio = scene.real("particles.poisson_ratio");
  m.restitution = scene.real("particles.restitution");
  m.friction = scene.real("particles.friction");
  p.class_materials.assign(dem_class_names(scene).size(), m);
  p.wall_material.young_modulus = scene.real("walls.young_modulus");
  p.wall_material.poisson_ratio = scene.real("walls.poisson_ratio");
  p.wall_material.restitution = scene.real("walls.restitution");
  p.wall_material.friction = scene.real("walls.friction");
  const auto L = scene.reals("domain.size");
  const auto box = box_walls({0.0, 0.0, 0.0}, {L.at(0), L.at(1), L.at(2)});
  for (const auto& face : scene.strings("dem.box_walls")) {
    for (const auto& w : box)
      if (w.name == face) p.walls.push_back(w);
  }
  for (const auto& name : scene.children("dem.planes")) {
    const std::string base = "dem.planes." + name;
    const auto x = scene.reals(base + ".point"), nrm = scene.reals(base + ".normal");
    Plane P{{x.at(0), x.at(1), x.at(2)}, {nrm.at(0), nrm.at(1), nrm.at(2)}, name};
    const double l = norm(P.normal);
    if (!(l > 0.0) || !std::isfinite(l))
      throw scene.error(base + ".normal", "plane normal of zero length", "a non-zero vector [nx, ny, nz]");
    p.walls.push_back(P);
  }
  return p;
}

DemSystem build_dem_system(const Scene& scene, ParticleSet particles) {
  return build_dem_system(scene, std::move(particles), dem_parameters_from_scene(scene));
}

DemSystem build_dem_system(const Scene& scene, ParticleSet particles, DemParameters p) {
  const bool allow = p.allow_unstable_dt;
  p.allow_unstable_dt = true;  // checked below, with the scene's file and line in the message
  DemSystem sys(std::move(particles), p);
  const TimeStepLimits L = sys.time_step_limits();
  if (!allow && L.dt_over_rayleigh() > kMaxDtOverRayleigh) {
    std::ostringstream os;
    os.precision(4);
    os << "DEM time step exceeds " << kMaxDtOverRayleigh << " of the Rayleigh time t_R = " << L.rayleigh_time
       << " s (dt/t_R = " << L.dt_over_rayleigh() << ")";
    std::ostringstream allowed;
    allowed.precision(4);
    allowed << "dt <= " << kMaxDtOverRayleigh * L.rayleigh_time << " s, or time.allow_unstable_dt = true";
    throw StabilityError(scene.error("time.dt_dem", os.str(), allowed.str()).what());
  }
  return sys;
}

}  // namespace hotbed::dem
