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
  S.add({.path = "coupling.smoothing_length", .type = KeyType::real, .unit = "m",
         .help = "diffusion smoothing of everything mapped to the grid and interpolated back, over this length "
                 "(a Gaussian of this standard deviation; 0: off). Conserves exactly (docs/coupling.md)",
         .default_toml = "0.0", .range = Range::non_negative()});
  return true;
}();
}  // namespace
}  // namespace hotbed::coupling
