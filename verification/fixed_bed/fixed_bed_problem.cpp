#include "verification/fixed_bed/fixed_bed_problem.h"

#include <cmath>
#include <sstream>

#include "lib/core/error.h"
#include "lib/core/scene.h"

namespace hotbed::fixed_bed {
namespace {
void require(bool ok, const char* name, double value, const char* unit, const char* allowed) {
  if (ok) return;
  std::ostringstream v;
  v << value << " " << unit;
  throw InputError::at("", 0, name, v.str(), "out of range", allowed);
}
}  // namespace

void FixedBedProblem::validate() const {
  auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  require(pos(length), "bed length", length, "m", "> 0");
  require(std::isfinite(porosity) && porosity > 0.0 && porosity < 1.0, "porosity", porosity, "-", "(0, 1)");
  require(pos(diameter), "particle diameter", diameter, "m", "> 0");
  require(pos(gas_density), "gas density", gas_density, "kg/m^3", "> 0");
  require(pos(gas_heat_capacity), "gas heat capacity", gas_heat_capacity, "J/(kg K)", "> 0");
  require(pos(particle_density), "particle density", particle_density, "kg/m^3", "> 0");
  require(pos(particle_heat_capacity), "particle heat capacity", particle_heat_capacity, "J/(kg K)", "> 0");
  require(pos(superficial_velocity), "superficial velocity", superficial_velocity, "m/s",
          "> 0 (gas flows upwards from z = 0)");
  require(pos(h), "heat transfer coefficient h", h, "W/(m^2 K)", "> 0");
  require(pos(inlet_temperature), "inlet temperature", inlet_temperature, "K", "> 0");
  require(pos(initial_temperature), "initial temperature", initial_temperature, "K", "> 0");
  require(std::isfinite(heat_production) && heat_production >= 0.0, "heat production", heat_production,
          "W/m^3", ">= 0");
}

double FixedBedProblem::specific_area() const { return 6.0 * (1.0 - porosity) / diameter; }
double FixedBedProblem::interstitial_velocity() const { return superficial_velocity / porosity; }
double FixedBedProblem::gas_capacity() const { return porosity * gas_density * gas_heat_capacity; }
double FixedBedProblem::particle_capacity() const {
  return (1.0 - porosity) * particle_density * particle_heat_capacity;
}
double FixedBedProblem::gamma() const { return gas_capacity() / particle_capacity(); }
double FixedBedProblem::xi(double z) const {
  return h * specific_area() * z / (gas_density * gas_heat_capacity * superficial_velocity);
}
double FixedBedProblem::t_eta(double t) const { return h * specific_area() * t / particle_capacity(); }
double FixedBedProblem::eta(double z, double t) const { return t_eta(t - z / interstitial_velocity()); }
double FixedBedProblem::sigma() const {
  const double dT = inlet_temperature - initial_temperature;
  HOTBED_VERIFY(dT != 0.0, "sigma needs T_in != T0");
  return particle_excess() / dT;
}
double FixedBedProblem::particle_excess() const { return heat_production * diameter / (6.0 * h); }
double FixedBedProblem::adiabatic_rise(double z) const {
  return (1.0 - porosity) * heat_production * z / (gas_density * gas_heat_capacity * superficial_velocity);
}
double FixedBedProblem::thermal_front_speed() const {
  // eta = xi  <=>  t = z/u + z (1 - eps) rho_p C_pp / (rho_g C_pg U)
  return 1.0 / (1.0 / interstitial_velocity() +
                particle_capacity() / (gas_density * gas_heat_capacity * superficial_velocity));
}

FixedBedProblem::Temperatures FixedBedProblem::temperatures(double z, double t,
                                                            const QuadratureOptions& q) const {
  const double x = xi(z), e = eta(z, t);
  const ThetaParts p = fixed_bed_theta_parts(x, e, gamma(), heat_production != 0.0, q);
  const double dT = inlet_temperature - initial_temperature, dq = particle_excess();
  return {initial_temperature + dT * p.base.gas + dq * p.per_sigma.gas,
          initial_temperature + dT * p.base.particle + dq * p.per_sigma.particle};
}

FixedBedProblem problem_from_scene(const Scene& scene) {
  FixedBedProblem p;
  p.length = scene.reals("domain.size")[2];
  p.porosity = scene.real("fixed_bed.porosity");
  p.diameter = scene.real("particles.diameter");
  p.gas_density = scene.real("gas.density");
  p.gas_heat_capacity = scene.real("gas.heat_capacity");
  p.particle_density = scene.real("particles.density");
  p.particle_heat_capacity = scene.real("particles.heat_capacity");
  p.superficial_velocity = scene.real("boundary.z_min.velocity");
  p.inlet_temperature = scene.real("boundary.z_min.temperature");
  p.initial_temperature = scene.real("particles.initial_temperature");
  p.heat_production = scene.real("particles.heat_production");
  return p;
}

}  // namespace hotbed::fixed_bed
