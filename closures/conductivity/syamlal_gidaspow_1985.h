// hotbed — conductivity closure `syamlal_gidaspow_1985` (the default; paper Eq. 7).
//
// Syamlal & Gidaspow (1985), AIChE J. 31(1):127-135 (the paper spells the name "Syamal"; that
// spelling, syamal_gidaspow_1985, is accepted as an alias of the key):
//   k_eff / k_g = (1 - sqrt(1 - eps)) / eps,   i.e. the gas equation carries eps k_eff = (1 - sqrt(phi)) k_g
// This is the gas share of the Zehner-Schluender / Kuipers (1992) bed conductivity
// (closures/conductivity/zehner_schluender_1970.h). Independent of k_s / k_g.
#pragma once

#include "closures/conductivity.h"

namespace hotbed::closures {

class SyamlalGidaspow1985 final : public ConductivityClosure {
 public:
  static double formula(double eps, double ks_over_kg);
  std::string name() const override { return "syamlal_gidaspow_1985"; }
  std::string citation() const override;
  std::string definition() const override;
  std::vector<InputRange> validity() const override { return {}; }
  std::optional<double> single_particle_limit() const override { return 1.0; }
  double k_eff_over_k_g(double eps, double ks_over_kg) const override { return formula(eps, ks_over_kg); }
};

}  // namespace hotbed::closures
