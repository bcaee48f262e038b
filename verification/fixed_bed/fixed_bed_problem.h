// hotbed — the dimensional heated fixed bed (paper Section 3, Eqs. 12-13 with rho_p in Eq. 13 and
// a uniform heat production q in the particles):
//     eps rho_g C_pg (dT_g/dt + u dT_g/dz) = h a_s (T_p - T_g)
//     (1 - eps) rho_p C_pp dT_p/dt       = h a_s (T_g - T_p) + (1 - eps) q
//     T_g(0, t) = T_in,  T_g = T_p = T0 at t = 0,  a_s = 6 (1 - eps) / d,  u = U / eps
// mapped onto the dimensionless solution of schumann.h.
#pragma once

#include <string>

#include "verification/fixed_bed/schumann.h"

namespace hotbed {
class Scene;
}

namespace hotbed::fixed_bed {

struct FixedBedProblem {
  double length = 0.5;            ///< bed length L [m]
  double porosity = 0.49579;      ///< voidage eps [-]
  double diameter = 3.95e-3;      ///< particle diameter d [m]
  double gas_density = 1000.0;    ///< rho_g [kg/m^3]
  double gas_heat_capacity = 4187.0;       ///< C_pg [J/(kg K)]
  double particle_density = 8400.0;        ///< rho_p [kg/m^3]
  double particle_heat_capacity = 385.0;   ///< C_pp [J/(kg K)]
  double superficial_velocity = 0.01;      ///< U [m/s]
  double h = 3089.0;              ///< gas-particle heat transfer coefficient [W/(m^2 K)]
  double inlet_temperature = 373.0;        ///< T_in [K]
  double initial_temperature = 273.0;      ///< T0 [K]
  double heat_production = 0.0;   ///< q per unit particle volume [W/m^3]

  /// Throws InputError naming the first parameter out of range.
  void validate() const;

  double specific_area() const;         ///< a_s = 6 (1 - eps) / d [1/m]
  double interstitial_velocity() const; ///< u = U / eps [m/s]
  double gas_capacity() const;          ///< eps rho_g C_pg [J/(m^3 K)]
  double particle_capacity() const;     ///< (1 - eps) rho_p C_pp [J/(m^3 K)]
  double gamma() const;                 ///< gas / particle heat capacity per bed volume [-]
  double xi(double z) const;            ///< h a_s z / (rho_g C_pg U) [-], z [m]
  double t_eta(double t) const;         ///< h a_s t / ((1 - eps) rho_p C_pp) [-], t [s]
  double eta(double z, double t) const; ///< t_eta(t - z/u) [-] (negative ahead of the gas front)
  double sigma() const;                 ///< q d / (6 h (T_in - T0)) [-] (needs T_in != T0)
  double particle_excess() const;       ///< q d / (6 h): steady T_p - T_g [K]
  double adiabatic_rise(double z) const;  ///< (1 - eps) q z / (rho_g C_pg U): steady T_g - T_in [K]
  double thermal_front_speed() const;   ///< dz/dt of the front eta = xi [m/s]

  /// Gas and particle temperature [K] at height z [m] and time t [s].
  struct Temperatures {
    double gas, particle;
  };
  Temperatures temperatures(double z, double t, const QuadratureOptions& q = {}) const;
};

/// The bed a scene describes (the keys of verification/fixed_bed/scene_keys.cpp): L = domain.size[2],
/// eps = fixed_bed.porosity, d, rho_p, C_pp, T0 and q from particles.*, rho_g and C_pg from gas.*, U
/// and T_in from boundary.z_min. Everything but h, which the caller sets (fixed_bed.h, or a Nusselt
/// closure at Re = rho_g d U / mu); not validated here, since h is still missing.
FixedBedProblem problem_from_scene(const Scene& scene);

}  // namespace hotbed::fixed_bed
