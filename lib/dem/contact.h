// hotbed DEM — the contact laws (LIGGGHTS `hertz` and `hooke`, each with `tangential history`).
//
// Each formula lives here once (docs/theory.md §3.2, LIGGGHTS-PUBLIC src/global_properties.cpp,
// normal_model_hertz.h, normal_model_hooke.h, tangential_model_history.h,
// surface_model_default.h). The same inline kernel serves particle-particle and particle-wall
// contacts (a wall is a particle of infinite radius and mass: R* = R_i, m* = m_i).
//
// Symbols (SI): Y Young's modulus [Pa], nu Poisson ratio [-], e restitution [-], mu friction [-],
// R* effective radius [m], m* effective mass [kg], delta overlap [m] (> 0 in contact),
// en unit normal from j to i, v_n = (v_i - v_j).en [m/s] (< 0 approaching),
// xi accumulated tangential displacement [m] (the contact history), dt time step [s].
//
//   Y* = 1/((1-nu_i^2)/Y_i + (1-nu_j^2)/Y_j)
//   G* = 1/(2(2-nu_i)(1+nu_i)/Y_i + 2(2-nu_j)(1+nu_j)/Y_j)
//   beta = ln e / sqrt(ln^2 e + pi^2)                    (<= 0)
//   Hertz:  S_n = 2 Y* sqrt(R* delta), S_t = 8 G* sqrt(R* delta)
//           k_n = 4/3 Y* sqrt(R* delta),  k_t = S_t
//           g_n = -2 sqrt(5/6) beta sqrt(S_n m*),  g_t = -2 sqrt(5/6) beta sqrt(S_t m*)
//   Linear: k_n = 16/15 sqrt(R*) Y* (15 m* V_char^2 / (16 sqrt(R*) Y*))^(1/5),  k_t = k_n
//           g_n = g_t = 2 |beta| sqrt(m* k_n)  (= sqrt(4 m* k_n / (1 + (pi/ln e)^2)))
//   Normal:     F_n = k_n delta - g_n v_n   (not limited to F_n >= 0: LIGGGHTS' default)
//   Tangential: xi += v_t,rel dt;  xi -= (xi.en) en;  F_t = -k_t xi
//               if |F_t| > mu |F_n|: F_t *= mu|F_n|/|F_t|, xi = -F_t/k_t   (sliding, no damping)
//               else F_t -= g_t v_t,rel
//   v_t,rel = v_t - (c_i w_i + c_j w_j) x en,  c = R - delta/2 (contact lever arm; walls too)
//   Force on i: F_n en + F_t; torque on i: -c_i en x F_t; on j the opposite force, torque -c_j en x F_t.
#pragma once

#include <cmath>
#include <numbers>

#include "lib/dem/system.h"
#include "lib/dem/vec3.h"

namespace hotbed::dem {

/// Material constants of one pair of materials (a class pair, or a class and the walls).
struct PairMaterial {
  double Y_eff = 0.0;  ///< Y* [Pa]
  double G_eff = 0.0;  ///< G* [Pa]
  double beta = 0.0;   ///< ln e / sqrt(ln^2 e + pi^2) [-], <= 0
  double friction = 0.0;  ///< mu [-]
  double restitution = 1.0;  ///< e [-] (for reports)
  // derived once per pair (hot-loop constants): Hertz damping g = hertz_damp_n sqrt(sqrt(R* delta) m*)
  double hertz_damp_n = 0.0;  ///< -2 sqrt(5/6) beta sqrt(2 Y*)
  double hertz_damp_t = 0.0;  ///< -2 sqrt(5/6) beta sqrt(8 G*)
};

/// beta(e) = ln e / sqrt(ln^2 e + pi^2); beta(1) = 0.
inline double beta_from_restitution(double e) {
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

/// Pair constants of materials a and b with pair restitution e and friction mu.
inline PairMaterial pair_material(const Material& a, const Material& b, double e, double mu) {
  PairMaterial p;
  p.Y_eff = 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus +
                   (1.0 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus);
  p.G_eff = 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.young_modulus +
                   2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.young_modulus);
  p.beta = beta_from_restitution(e);
  p.friction = mu;
  p.restitution = e;
  constexpr double two_sqrt_5_6 = 2.0 * 0.91287092917527685576;  // 2 sqrt(5/6)
  p.hertz_damp_n = -two_sqrt_5_6 * p.beta * std::sqrt(2.0 * p.Y_eff);
  p.hertz_damp_t = -two_sqrt_5_6 * p.beta * std::sqrt(8.0 * p.G_eff);
  return p;
}

/// Stiffness and damping of one contact.
struct ContactCoefficients {
  double kn, kt;  ///< [N/m]
  double gn, gt;  ///< [N s/m], >= 0
};

/// The two normal laws as policies for the kernel templates (one per contact model; the kernel
/// is instantiated for each, so the contact loop has no branch on the model).
struct HertzLaw {
  static constexpr ContactModel model = ContactModel::hertz_mindlin;
  double v_char = 0.0;  // unused
  ContactCoefficients operator()(const PairMaterial& p, double R_eff, double m_eff, double delta) const {
    // g_n = -2 sqrt(5/6) beta sqrt(S_n m*) with S_n = 2 Y* sqrt(R* delta), written as
    // hertz_damp_n sqrt(sqrt(R* delta) m*) (one square root serves g_n and g_t)
    const double sqrtval = std::sqrt(R_eff * delta);
    const double s = std::sqrt(sqrtval * m_eff);
    return {4.0 / 3.0 * p.Y_eff * sqrtval, 8.0 * p.G_eff * sqrtval, p.hertz_damp_n * s, p.hertz_damp_t * s};
  }
  /// Elastic energy stored by the normal spring at overlap delta [J]: 8/15 Y* sqrt(R*) delta^(5/2).
  double normal_energy(const PairMaterial& p, double R_eff, double, double delta) const {
    return 8.0 / 15.0 * p.Y_eff * std::sqrt(R_eff) * delta * delta * std::sqrt(delta);
  }
};

struct LinearLaw {
  static constexpr ContactModel model = ContactModel::linear_spring_dashpot;
  double v_char = 1.0;  ///< characteristic impact velocity [m/s]
  double stiffness(const PairMaterial& p, double R_eff, double m_eff) const {
    const double sr = std::sqrt(R_eff);
    return 16.0 / 15.0 * sr * p.Y_eff *
           std::pow(15.0 * m_eff * v_char * v_char / (16.0 * sr * p.Y_eff), 0.2);
  }
  ContactCoefficients operator()(const PairMaterial& p, double R_eff, double m_eff, double) const {
    const double kn = stiffness(p, R_eff, m_eff);
    const double g = -2.0 * p.beta * std::sqrt(m_eff * kn);
    return {kn, kn, g, g};
  }
  double normal_energy(const PairMaterial& p, double R_eff, double m_eff, double delta) const {
    return 0.5 * stiffness(p, R_eff, m_eff) * delta * delta;
  }
};

/// The contact kernel: force (normal + tangential) on i and the tangential part alone, given the
/// geometry and relative velocities; updates the tangential history xi. Returns F_n (signed).
/// Written without branches (the sliding test selects, it does not jump) so that a loop over
/// contacts compiles to SIMD code; the selected values are bit for bit those of the two branches
/// of the law above (the ratio of the sliding case is computed for every contact and discarded
/// where the contact sticks).
template <class Law>
inline double contact_force(const Law& law, const PairMaterial& p, double R_eff, double m_eff,
                            double delta, const Vec3& en, double vn, const Vec3& vtr, double dt,
                            Vec3& xi, Vec3& F, Vec3& Ft) {
  const ContactCoefficients c = law(p, R_eff, m_eff, delta);
  const double Fn = c.kn * delta - c.gn * vn;
  xi += dt * vtr;
  xi -= dot(xi, en) * en;
  const Vec3 Fs = -c.kt * xi;  // spring force
  const double xi2 = norm2(xi);
  const double Ft_friction = p.friction * std::fabs(Fn);
  // |F_t| = k_t |xi| > mu |F_n|: sliding (then xi2 > 0: the xi2 = 0 guard keeps F_t = 0 finite)
  const bool slide = c.kt * c.kt * xi2 > Ft_friction * Ft_friction;
  const bool scale = slide && xi2 != 0.0;
  const double ratio = Ft_friction / (c.kt * std::sqrt(xi2));
  Ft.x = scale ? Fs.x * ratio : (slide ? 0.0 : Fs.x - c.gt * vtr.x);
  Ft.y = scale ? Fs.y * ratio : (slide ? 0.0 : Fs.y - c.gt * vtr.y);
  Ft.z = scale ? Fs.z * ratio : (slide ? 0.0 : Fs.z - c.gt * vtr.z);
  xi.x = scale ? xi.x * ratio : xi.x;  // = -F_t / k_t
  xi.y = scale ? xi.y * ratio : xi.y;
  xi.z = scale ? xi.z * ratio : xi.z;
  F = Fn * en + Ft;
  return Fn;
}

// ---- time-step estimates (docs/theory.md §3.3, LIGGGHTS fix_check_timestep_gran.cpp) ----

/// Rayleigh time t_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = Y / (2 (1 + nu)) [s].
inline double rayleigh_time(double R, double rho, double Y, double nu) {
  const double G = Y / (2.0 * (1.0 + nu));
  return std::numbers::pi * R * std::sqrt(rho / G) / (0.1631 * nu + 0.8766);
}

/// Hertz contact time t_H = 2.87 (m^2 / (R_eff Y*^2 v))^(1/5) [s] (LIGGGHTS passes m_eff = m,
/// R_eff = R/2, v = 2 v_max: conservative).
inline double hertz_time(double m_eff, double R_eff, double Y_eff, double v) {
  return 2.87 * std::pow(m_eff * m_eff / (R_eff * Y_eff * Y_eff * v), 0.2);
}

}  // namespace hotbed::dem
