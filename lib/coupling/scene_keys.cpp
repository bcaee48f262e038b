// Scene keys of the gas-particle coupling.
#include "lib/core/scene.h"
#include "lib/coupling/kernel.h"

namespace hotbed::coupling {
namespace {
const bool registered = [] {
  auto& S = SceneSchema::instance();
  S.add({.path = "coupling.kernel", .type = KeyType::string,
         .help = "particle-to-grid kernel for porosity, drag and heat sources and the matching interpolation back "
                 "to the particles (docs/coupling.md)",
         .default_toml = "\"trilinear\"", .allowed_fn = kernel_names});
  return true;
}();
}  // namespace
}  // namespace hotbed::coupling
