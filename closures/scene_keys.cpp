// Scene keys of the closure library: which drag, Nusselt and conductivity closure a scene uses,
// and what happens when a closure is called outside its declared validity. The allowed names
// come from the closure registries, so a scene naming a closure that does not exist is refused
// with the list of valid names.
#include "closures/closure.h"
#include "lib/core/scene.h"

namespace hotbed::closures {
namespace {

bool declare_closure_keys() {
  auto& S = SceneSchema::instance();
  for (const auto& f : families()) {
    auto names = f.names;
    auto contains = f.contains;
    S.add({.path = "closures." + f.key, .type = KeyType::string,
           .help = f.title + " closure by name (see docs/closures_catalogue.md); canonical output " +
                   f.output.substr(0, f.output.find(';')),
           .default_toml = "\"" + f.default_name + "\"", .allowed_fn = [names] { return names(); },
           .accepts_fn = [contains](const std::string& v) { return contains(v); },
           .section = "closures"});
  }
  S.add({.path = "closures.validity_policy", .type = KeyType::string,
         .help = "closure called outside its declared validity: strict (refuse), warn (evaluate, warn once per "
                 "closure, count), clamp (evaluate at the nearest valid input, warn once, count)",
         .default_toml = std::string("\"") + kDefaultValidityPolicy + "\"", .allowed = {"strict", "warn", "clamp"}, .section = "closures"});
  return true;
}

const bool registered = declare_closure_keys();

}  // namespace
}  // namespace hotbed::closures
