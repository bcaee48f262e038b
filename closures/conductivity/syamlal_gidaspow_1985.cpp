#include "closures/conductivity/syamlal_gidaspow_1985.h"

#include <cmath>

#include "lib/core/registry.h"

namespace hotbed::closures {

double SyamlalGidaspow1985::formula(double eps, double /*ks_over_kg*/) {
  return (1.0 - std::sqrt(1.0 - eps)) / eps;
}

std::string SyamlalGidaspow1985::citation() const {
  return "M. Syamlal, D. Gidaspow, Hydrodynamics of fluidization: prediction of wall to bed heat transfer "
         "coefficients, AIChE J. 31(1) (1985) 127-135, doi:10.1002/aic.690310115";
}

std::string SyamlalGidaspow1985::definition() const {
  return "k_eff/k_g = (1 - sqrt(1 - eps))/eps (paper Eq. 7), so eps k_eff = (1 - sqrt(phi)) k_g; no k_s dependence";
}

}  // namespace hotbed::closures

HOTBED_REGISTER(hotbed::closures::ConductivityClosure, hotbed::closures::SyamlalGidaspow1985, "syamlal_gidaspow_1985")
// The paper (and the first versions of hotbed) spell the author "Syamal".
HOTBED_REGISTER_ALIAS(hotbed::closures::ConductivityClosure, "syamal_gidaspow_1985", "syamlal_gidaspow_1985")
