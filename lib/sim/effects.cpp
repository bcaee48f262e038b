#include "lib/sim/effects.h"

#include <algorithm>
#include <sstream>

#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"

namespace hotbed::sim {

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::map_particles: return "map_particles";
    case Stage::gas_sources: return "gas_sources";
    case Stage::gas_flow: return "gas_flow";
    case Stage::gas_energy: return "gas_energy";
    case Stage::particle_coupling: return "particle_coupling";
    case Stage::particle_energy: return "particle_energy";
    case Stage::dem_substeps: return "dem_substeps";
  }
  return "?";
}

namespace {
std::vector<std::unique_ptr<Effect>> all_effects() {
  std::vector<std::unique_ptr<Effect>> v;
  for (const auto& n : Registry<Effect>::instance().names()) v.push_back(Registry<Effect>::instance().create(n));
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a->order() < b->order(); });
  return v;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
}  // namespace

std::vector<std::string> effect_names() {
  std::vector<std::string> n;
  for (const auto& e : all_effects()) n.push_back(e->name());
  return n;
}

Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;
Pipeline::~Pipeline() = default;

Pipeline Pipeline::from_scene(const Scene& scene) {
  const auto named = scene.strings("physics.effects");
  Pipeline p;
  for (auto& e : all_effects())
    if (std::find(named.begin(), named.end(), e->name()) != named.end()) {
      p.names_.push_back(e->name());
      p.info_.push_back(std::move(e));
    }
  if (p.names_.empty()) throw scene.error("physics.effects", "a scene must name at least one effect");
  for (const auto& e : p.info_) {
    std::vector<std::string> missing;
    for (const auto& need : e->needs())
      if (!p.has(need)) missing.push_back(need);
    if (!missing.empty())
      throw scene.error("physics.effects", "effect '" + e->name() + "' needs " + join(missing),
                        "add " + join(missing) + " to physics.effects, or remove " + e->name());
  }
  if (p.has("gravity") && !p.gas() && !p.moving())
    throw scene.error("physics.effects", "gravity acts on nothing: neither gas_flow nor particle_motion is named",
                      "add gas_flow or particle_motion, or remove gravity");
  return p;
}

bool Pipeline::has(const std::string& effect) const {
  return std::find(names_.begin(), names_.end(), effect) != names_.end();
}

bool Pipeline::particles() const {
  for (const char* e : {"particle_motion", "particle_energy", "porosity", "drag", "pressure_gradient_force",
                        "interphase_heat"})
    if (has(e)) return true;
  return false;
}

bool Pipeline::mapped() const {
  for (const char* e : {"porosity", "drag", "pressure_gradient_force", "interphase_heat"})
    if (has(e)) return true;
  return false;
}

std::vector<std::unique_ptr<Effect>> Pipeline::instantiate() const {
  std::vector<std::unique_ptr<Effect>> v;
  for (const auto& n : names_) v.push_back(Registry<Effect>::instance().create(n));
  return v;
}

std::string Pipeline::explain() const {
  std::ostringstream os;
  os << "every step runs, in this order:\n";
  int k = 1;
  for (int s = 0; s < kStageCount; ++s) {
    const Stage st = static_cast<Stage>(s);
    std::vector<const Effect*> here;
    for (const auto& e : info_) {
      const auto ss = e->stages();
      if (std::find(ss.begin(), ss.end(), st) != ss.end()) here.push_back(e.get());
    }
    const bool map_here = st == Stage::map_particles && mapped();
    if (here.empty() && !map_here) continue;
    os << "  " << k++ << ". " << stage_name(st) << "\n";
    if (map_here) os << "       (particle-to-grid weights at the current particle positions)\n";
    for (const Effect* e : here) {
      const std::string what = e->at_stage(st);
      os << "       " << e->name() << ": " << (what.empty() ? e->description() : what) << "\n";
      if (what.empty()) os << "         reads " << e->reads() << "; writes " << e->writes() << "\n";
    }
    if (st == Stage::dem_substeps)
      for (const auto& e : info_)
        if (e->stages().empty()) os << "       inside each sub-step, " << e->name() << ": " << e->configures() << "\n";
  }
  for (const auto& e : info_)
    if (e->stages().empty() && !moving())
      os << "  configured: " << e->name() << ": " << e->configures() << "\n";
  os << "not run (not named in physics.effects):";
  bool any = false;
  for (const auto& n : effect_names())
    if (!has(n)) {
      os << (any ? ", " : " ") << n;
      any = true;
    }
  if (!any) os << " (nothing)";
  os << "\n";
  if (!gas()) os << "  no gas grid is built and no pressure equation is solved.\n";
  if (particles() && !moving()) os << "  the particles are frozen: no DEM integration and no contact search.\n";
  if (moving() && !has("contacts")) os << "  no contact search runs (no neighbour lists, no contact forces).\n";
  if (moving() && !has("rotation")) os << "  no angular update: angular velocities stay as they are.\n";
  if (!has("gas_energy")) os << "  no gas energy equation is solved.\n";
  if (particles() && !has("particle_energy")) os << "  particle temperatures stay at their initial values.\n";
  if (gas() && particles() && !has("porosity")) os << "  the gas sees no particle volume (eps_g = 1).\n";
  if (gas() && moving() && !has("drag") && !has("pressure_gradient_force"))
    os << "  gas and particles exchange no momentum.\n";
  return os.str();
}

Json Pipeline::to_json() const {
  Json j = Json::object();
  j["effects"] = names_;
  std::vector<std::string> off;
  for (const auto& n : effect_names())
    if (!has(n)) off.push_back(n);
  j["not_run"] = off;
  Json stages = Json::array();
  for (int s = 0; s < kStageCount; ++s) {
    const Stage st = static_cast<Stage>(s);
    std::vector<std::string> here;
    for (const auto& e : info_) {
      const auto ss = e->stages();
      if (std::find(ss.begin(), ss.end(), st) != ss.end()) here.push_back(e->name());
    }
    if (here.empty() && !(st == Stage::map_particles && mapped())) continue;
    Json o = Json::object();
    o["stage"] = stage_name(st);
    o["effects"] = here;
    stages.push_back(o);
  }
  j["stages"] = stages;
  return j;
}

}  // namespace hotbed::sim
