// Scene keys of the simulation driver: which physics runs, and gravity.
#include "lib/core/scene.h"
#include "lib/sim/effects.h"

namespace hotbed::sim {
namespace {
const bool registered = [] {
  auto& S = SceneSchema::instance();
  S.add({.path = "physics.effects", .type = KeyType::string_array,
         .help = "the effects this scene simulates; nothing else runs (see 'hotbed run --explain')",
         .default_toml = "[\"particle_motion\", \"gravity\", \"contacts\", \"rotation\"]",
         .allowed_fn = effect_names});
  return true;
}();
}  // namespace
}  // namespace hotbed::sim
