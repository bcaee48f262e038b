// Scene keys of the gas energy equation (lib/thermal/gas_energy.h): prefix gas_energy.
#include "lib/core/scene.h"
#include "lib/thermal/gas_energy.h"

namespace hotbed::thermal {
namespace {
const bool registered = [] {
  auto& S = SceneSchema::instance();
  S.add({.path = "gas_energy.convection_scheme", .type = KeyType::string,
         .help = "convection of the gas temperature: first-order upwind, or a bounded second-order TVD scheme "
                 "(van Leer, Superbee or minmod limiter); explicit, limited by the convective CFL condition",
         .default_toml = "\"tvd_van_leer\"", .allowed = convection_scheme_names()});
  S.add({.path = "gas_energy.time_scheme", .type = KeyType::string,
         .help = "time integration of the explicit convection: ssp_rk2 (two Euler stages averaged, second order, "
                 "same stability limit) or euler (first order; steepens fronts with TVD); diffusion and "
                 "interphase exchange are backward Euler in both",
         .default_toml = "\"ssp_rk2\"", .allowed = {"ssp_rk2", "euler"}});
  S.add({.path = "gas_energy.isothermal_walls", .type = KeyType::string_array,
         .help = "wall sides (boundary type no_slip or free_slip) held at boundary.<side>.temperature instead of "
                 "adiabatic, e.g. [\"x_min\", \"x_max\"]; walls not listed are adiabatic",
         .allowed = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"}, .allow_empty = true});
  S.add({.path = "gas_energy.linear_tolerance", .type = KeyType::real, .unit = "-",
         .help = "relative residual |r|/|b| at which conjugate gradients stop in the implicit (diffusion + "
                 "interphase exchange) solve of each gas energy step",
         .default_toml = "1e-12", .range = {0.0, 1e-3, true, false}});
  return true;
}();
}  // namespace
}  // namespace hotbed::thermal
