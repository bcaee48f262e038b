// Hard cases for the DEM alone (label hard): a 10 m/s impact of the paper's soft particles
// (E = 5e5 Pa) with its large overlaps detected and reported, and the objectivity of the
// tangential contact history (a pair turned as a rigid body, a sphere rolling over another).
//
// The objectivity cases drive the contact with prescribed kinematics: both particles are frozen
// (not integrated, still in contact) and their positions, velocities and spins are set before
// every step, so the relative tangential velocity at the contact is zero to round-off and the
// only thing that can change the spring xi is how the history follows the turning normal.
#define BOOST_TEST_MODULE hard_dem
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "lib/dem/system.h"

using hotbed::dem::DemParameters;
using hotbed::dem::DemSystem;
using hotbed::dem::Material;
using hotbed::dem::ParticleSet;
using hotbed::dem::Vec3;

namespace {

// The paper's particle (Mu et al., Table 4) and material.
constexpr double kD = 9.95e-4, kR = 0.5 * kD, kRho = 667.0, kY = 5.0e5, kNu = 0.45;

DemParameters paper_parameters(double e, double mu) {
  DemParameters p;
  p.gravity = {0.0, 0.0, 0.0};
  p.dt = 1.0e-5;  // the paper's DEM step
  p.sort_interval = 0;  // indices stay ids
  p.class_materials = {Material{kY, kNu, e, mu}};
  p.wall_material = Material{kY, kNu, e, mu};
  return p;
}

double particle_mass() { return kRho * std::numbers::pi / 6.0 * kD * kD * kD; }
// Y* and G* of two paper particles (docs/dem.md), written out here.
double y_eff() { return 1.0 / (2.0 * (1.0 - kNu * kNu) / kY); }
double g_eff() { return 1.0 / (2.0 * 2.0 * (2.0 - kNu) * (1.0 + kNu) / kY); }

// Hertz theory (Johnson 1985): the peak overlap of an elastic impact at relative speed v,
// delta_max = (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5).
double hertz_peak_overlap(double m_eff, double R_eff, double v) {
  return std::pow(15.0 * m_eff * v * v / (16.0 * y_eff() * std::sqrt(R_eff)), 0.4);
}

struct Impact {
  double peak_overlap = 0.0;      // [m], largest over the steps
  double speed_ratio = 0.0;       // rebound / approach (relative) speed
  hotbed::dem::LargeOverlaps overlaps;
};

// Two particles approaching head-on at relative speed v (or one particle onto the z_min wall),
// stepped until they separate.
Impact impact(double v, double e, bool wall) {
  ParticleSet ps;
  DemParameters p = paper_parameters(e, 0.3);
  if (wall) {
    ps.add({0.0, 0.0, kR + 1e-6}, kD, kRho);
    ps.velocity[0] = {0.0, 0.0, -v};
    p.walls = {hotbed::dem::Plane{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, "z_min"}};
  } else {
    ps.add({-kR - 1e-6, 0.0, 0.0}, kD, kRho);
    ps.add({kR + 1e-6, 0.0, 0.0}, kD, kRho);
    ps.velocity[0] = {0.5 * v, 0.0, 0.0};
    ps.velocity[1] = {-0.5 * v, 0.0, 0.0};
  }
  DemSystem sys(std::move(ps), p);
  Impact out;
  bool touched = false;
  for (int k = 0; k < 2000; ++k) {
    sys.step();
    const auto d = sys.diagnostics();
    out.peak_overlap = std::max(out.peak_overlap, d.max_overlap);
    if (d.max_overlap > 0.0) touched = true;
    if (touched && d.max_overlap == 0.0) break;
  }
  const auto& q = sys.particles();
  out.speed_ratio = wall ? q.velocity[0].z / v : (q.velocity[1].x - q.velocity[0].x) / v;
  out.overlaps = sys.large_overlaps();
  return out;
}

}  // namespace

// A 10 m/s impact of two paper particles (E = 5e5 Pa) at the paper's dt = 1e-5 s (Hertz contact
// time 1.19e-4 s: 12 steps per contact). Elastic (e = 1): the peak overlap is Hertz theory's
// 0.810 R (a strain far beyond Hertz's small-strain assumption: the law is used as a model) within
// 2 %, and the rebound speed equals the approach speed within 1 % (no energy gained). Damped
// (e = 0.6): the rebound speed ratio is 0.6 within 5 % and below 1. Every overlap beyond 10 % of
// the radius is detected: counted, the largest recorded with its time, step and particle ids,
// and described in one line naming them. At 0.1 m/s (2 % of R) nothing is reported.
BOOST_AUTO_TEST_CASE(impact_at_10_m_per_s_is_bounded_and_its_large_overlaps_reported) {
  const double m = particle_mass();
  const Impact el = impact(10.0, 1.0, false);
  const double theory = hertz_peak_overlap(0.5 * m, 0.5 * kR, 10.0);
  BOOST_TEST_MESSAGE("10 m/s pair, e = 1: peak overlap " << el.peak_overlap / kR << " R (Hertz " << theory / kR
                                                          << " R), rebound/approach " << el.speed_ratio);
  BOOST_TEST(std::fabs(el.peak_overlap / theory - 1.0) < 0.02);
  BOOST_TEST(el.speed_ratio <= 1.01);
  BOOST_TEST(el.speed_ratio >= 0.99);

  const Impact dm = impact(10.0, 0.6, false);
  BOOST_TEST_MESSAGE("10 m/s pair, e = 0.6: rebound/approach " << dm.speed_ratio << ", " << dm.overlaps.describe());
  BOOST_TEST(std::isfinite(dm.speed_ratio));
  BOOST_TEST(std::fabs(dm.speed_ratio / 0.6 - 1.0) < 0.05);
  BOOST_TEST(dm.speed_ratio < 1.0);
  // detection: every step of the contact with overlap above 0.1 R is counted
  const auto& L = dm.overlaps;
  BOOST_TEST(L.count >= 5);
  BOOST_TEST(L.limit_fraction == 0.1);
  BOOST_TEST(L.worst_fraction > 0.5);
  BOOST_TEST(L.worst_fraction <= dm.peak_overlap / kR + 1e-12);
  BOOST_TEST(std::fabs(L.worst_overlap - L.worst_fraction * kR) < 1e-15);
  BOOST_TEST(((L.id_a == 0 && L.id_b == 1) || (L.id_a == 1 && L.id_b == 0)));
  BOOST_TEST(L.first_step >= 1);
  BOOST_TEST(L.worst_step > L.first_step);
  BOOST_TEST(std::fabs(L.worst_time - L.worst_step * 1e-5) < 1e-12);
  const std::string s = L.describe();
  BOOST_TEST(s.find("overlap beyond 10% of the radius") != std::string::npos);
  BOOST_TEST(s.find("particles 0 and 1") != std::string::npos);
  BOOST_TEST(s.find("DEM step " + std::to_string(L.worst_step)) != std::string::npos);

  // onto a wall: R* = R, m* = m; Hertz gives 0.931 R
  const Impact w = impact(10.0, 0.6, true);
  BOOST_TEST_MESSAGE("10 m/s onto a wall, e = 0.6: rebound " << w.speed_ratio << ", " << w.overlaps.describe());
  BOOST_TEST(w.speed_ratio > 0.0);
  BOOST_TEST(w.speed_ratio < 1.0);
  BOOST_TEST(w.overlaps.count >= 5);
  BOOST_TEST(w.overlaps.id_b == -1);
  BOOST_TEST(w.overlaps.wall == "z_min");
  BOOST_TEST(w.overlaps.describe().find("particle 0 on wall z_min") != std::string::npos);

  // a slow impact stays below the threshold: nothing reported
  const Impact slow = impact(0.1, 0.6, false);
  BOOST_TEST(slow.peak_overlap / kR < 0.1);
  BOOST_TEST(slow.overlaps.count == 0);
  BOOST_TEST(slow.overlaps.describe().find("in 0 contact evaluations") != std::string::npos);
}

namespace {

// Prescribed kinematics of a contact between particle 0 and particle 1 (both frozen).
struct Pose {
  Vec3 x[2], v[2], w[2];
};

class DrivenPair {
 public:
  explicit DrivenPair(double mu) : sys_(make(mu)) {}
  /// Place, move and spin both particles as `p` says, then take one DEM step (two force
  /// evaluations at that pose).
  void step(const Pose& p) {
    auto& ps = sys_.mutable_particles();
    for (int k = 0; k < 2; ++k) {
      ps.position[k] = p.x[k];
      ps.velocity[k] = p.v[k];
      ps.angular_velocity[k] = p.w[k];
    }
    sys_.particles_moved();
    sys_.step();
  }
  Vec3 normal() const {
    const auto& ps = sys_.particles();
    const Vec3 d = ps.position[0] - ps.position[1];
    return (1.0 / norm(d)) * d;
  }
  /// Contact force on particle 0, split into its normal value and its tangential vector.
  double normal_force() const { return dot(sys_.particles().force[0], normal()); }
  Vec3 tangential_force() const {
    const Vec3 F = sys_.particles().force[0], n = normal();
    return F - dot(F, n) * n;
  }
  double tangential_energy() const { return sys_.diagnostics().elastic_tangential; }

 private:
  static DemSystem make(double mu) {
    ParticleSet ps;
    ps.add({0.0, 0.0, 0.0}, kD, kRho);
    ps.add({-kD, 0.0, 0.0}, kD, kRho);
    ps.set_frozen(0, true);
    ps.set_frozen(1, true);
    return DemSystem(std::move(ps), paper_parameters(0.6, mu));
  }
  DemSystem sys_;
};

constexpr double kDelta = 0.02 * kR;  // overlap held throughout [m]
constexpr double kDist = 2.0 * kR - kDelta;

Vec3 en_of(double th) { return {std::cos(th), 0.0, std::sin(th)}; }
Vec3 t_of(double th) { return {-std::sin(th), 0.0, std::cos(th)}; }

// Rigid pair turning about -y through its centre at rate Om (the normal turns from x toward z):
// v = Om x r, both spins -Om y, so the relative velocity at the contact point is zero.
Pose rigid(double th, double Om) {
  Pose p;
  const Vec3 n = en_of(th), t = t_of(th);
  p.x[0] = 0.5 * kDist * n;
  p.x[1] = -0.5 * kDist * n;
  p.v[0] = 0.5 * kDist * Om * t;
  p.v[1] = -0.5 * kDist * Om * t;
  p.w[0] = p.w[1] = Vec3{0.0, -Om, 0.0};
  return p;
}

// Particle 0 rolling without slip over particle 1, which is held still at the origin: its centre
// moves on the circle of radius r = 2R - delta at rate Om, its spin is r Om / c_0 (c_0 = R - delta/2,
// the lever arm the DEM uses), so the contact point does not slip.
Pose rolling(double th, double Om) {
  Pose p;
  const Vec3 n = en_of(th), t = t_of(th);
  p.x[0] = kDist * n;
  p.x[1] = Vec3{};
  p.v[0] = kDist * Om * t;
  p.v[1] = Vec3{};
  p.w[0] = Vec3{0.0, -kDist * Om / (kR - 0.5 * kDelta), 0.0};
  p.w[1] = Vec3{};
  return p;
}

struct TurnResult {
  double error = 0.0;          // |F_t(end) - Q F_t0| / |F_t0|, Q the rotation by the total angle
  double gain = 0.0;           // max over steps of |F_t| / |F_t0| - 1
  double energy_gain = 0.0;    // max over steps of E_t / E_t0 - 1
  double normal_error = 0.0;   // max over steps of |F_n / (k_n delta) - 1|
};

// Load the tangential spring at theta = 0 by a slow slip (along z and y), then turn by `angle`
// in `n` steps with the pose `pose` (rigid or rolling), comparing with the spring turned with the
// pair: xi0 = a t(0) + b y  ->  a t(angle) + b y.
template <class PoseFn>
TurnResult turn(PoseFn pose, double angle, int n) {
  DrivenPair c(0.3);
  const double dt = 1.0e-5;
  Pose load = pose(0.0, 0.0);
  load.v[0] += Vec3{0.0, 1.0e-3, 1.0e-3};  // slip 1 mm/s: xi grows by 1e-8 m per evaluation
  for (int k = 0; k < 50; ++k) c.step(load);
  c.step(pose(0.0, 0.0));  // at rest: F_t = -k_t xi, no damping part
  const Vec3 Ft0 = c.tangential_force();
  const double E0 = c.tangential_energy();
  const double a = dot(Ft0, t_of(0.0)), b = Ft0.y;
  // Hertz normal force at the held overlap, written out: 4/3 Y* sqrt(R* delta) delta
  const double Fn = 4.0 / 3.0 * y_eff() * std::sqrt(0.5 * kR * kDelta) * kDelta;
  // sliding must not start: k_t |xi| well below mu F_n (k_t = 8 G* sqrt(R* delta))
  BOOST_TEST(norm(Ft0) < 0.8 * 0.3 * Fn);
  BOOST_TEST(norm(Ft0) > 0.2 * 0.3 * Fn);
  // the spring holds the slip: 50 steps of two force evaluations each, sqrt(2) 1e-8 m per evaluation
  const double xi0 = 100.0 * std::sqrt(2.0) * 1.0e-8;
  BOOST_TEST(std::fabs(norm(Ft0) / (8.0 * g_eff() * std::sqrt(0.5 * kR * kDelta) * xi0) - 1.0) < 1e-9);
  TurnResult r;
  const double Om = angle / (n * dt);
  for (int k = 1; k <= n; ++k) {
    c.step(pose(angle * k / n, Om));
    const Vec3 Ft = c.tangential_force();
    r.gain = std::max(r.gain, norm(Ft) / norm(Ft0) - 1.0);
    r.energy_gain = std::max(r.energy_gain, c.tangential_energy() / E0 - 1.0);
    r.normal_error = std::max(r.normal_error, std::fabs(c.normal_force() / Fn - 1.0));
  }
  const Vec3 expect = a * t_of(angle) + Vec3{0.0, b, 0.0};
  r.error = norm(c.tangential_force() - expect) / norm(Ft0);
  return r;
}

void check_turn(const std::string& what, double angle, TurnResult coarse, TurnResult fine, int n) {
  // The DEM projects the spring onto the new tangent plane at every evaluation (docs/dem.md): the
  // component along the turning direction shrinks by cos(d theta) per step, so after n steps the
  // error is at most 1 - cos(angle/n)^n <= angle^2 / (2 n), first order in the step angle; a
  // spring left fixed in space (no projection) ends with an error of order one.
  const double bound = angle * angle / (2.0 * n);
  BOOST_TEST_MESSAGE(what << ": error " << coarse.error << " (n = " << n << ", bound " << bound << "), " << fine.error
                          << " (n = " << 2 * n << "), ratio " << coarse.error / fine.error << "; gain " << coarse.gain
                          << ", energy gain " << coarse.energy_gain << ", normal force error " << coarse.normal_error);
  BOOST_TEST(coarse.error <= bound);
  BOOST_TEST(fine.error <= 0.5 * bound);
  BOOST_TEST(coarse.error / fine.error > 1.9);  // the error vanishes with the step angle
  BOOST_TEST(coarse.error / fine.error < 2.1);
  BOOST_TEST(coarse.gain <= 1e-12);         // no spurious tangential force
  BOOST_TEST(coarse.energy_gain <= 1e-12);  // nor energy
  BOOST_TEST(coarse.normal_error <= 1e-9);  // the spring never leaks into the normal force
}

}  // namespace

// Two particles in sustained contact (overlap 2 % of R, spring loaded to about half the friction
// limit along the turning direction and along the axis) turned together as a rigid body by 90
// degrees: the tangential force stays in the tangent plane (the normal force stays Hertz's to
// 1e-9), turns with the pair (error <= angle^2/(2n), halving with the step), and neither the
// force nor the spring energy grows.
BOOST_AUTO_TEST_CASE(rigid_rotation_keeps_the_spring_in_the_tangent_plane) {
  const double angle = 0.5 * std::numbers::pi;
  const int n = 200;
  check_turn("rigid rotation by 90 deg", angle, turn(rigid, angle, n), turn(rigid, angle, 2 * n), n);
}

// One sphere rolling without slip over another held still, from its side to its top (90 deg): the
// same as the rigid rotation for the history, with a different spin and a fixed partner.
BOOST_AUTO_TEST_CASE(rolling_over_a_sphere_keeps_the_spring_in_the_tangent_plane) {
  const double angle = 0.5 * std::numbers::pi;
  const int n = 200;
  check_turn("rolling over a sphere by 90 deg", angle, turn(rolling, angle, n), turn(rolling, angle, 2 * n), n);
  // rolling with an unloaded spring: no tangential force appears (the slip velocity is zero to
  // round-off, so the spring grows by at most round-off times v dt per evaluation)
  DrivenPair c(0.3);
  const double Om = angle / (n * 1.0e-5);
  for (int k = 0; k <= n; ++k) c.step(rolling(angle * k / n, Om));
  const double Fn = 4.0 / 3.0 * y_eff() * std::sqrt(0.5 * kR * kDelta) * kDelta;
  BOOST_TEST(norm(c.tangential_force()) < 1e-12 * Fn);
}

// A rigid turn of the pair about its line of centres (spin about the normal): the normal does not
// move, the contact point does not slip, and the spring keeps its magnitude and stays in the
// tangent plane exactly. It does not turn with the pair about the normal: the history follows
// the normal only (as LIGGGHTS' and LAMMPS' tangential history do); docs/dem.md states it.
BOOST_AUTO_TEST_CASE(spin_about_the_normal_keeps_the_spring_magnitude) {
  DrivenPair c(0.3);
  Pose load = rigid(0.0, 0.0);
  load.v[0] += Vec3{0.0, 1.0e-3, 1.0e-3};
  for (int k = 0; k < 50; ++k) c.step(load);
  Pose still = rigid(0.0, 0.0);
  c.step(still);
  const Vec3 Ft0 = c.tangential_force();
  Pose spin = still;
  spin.w[0] = spin.w[1] = Vec3{100.0, 0.0, 0.0};  // 100 rad/s about the normal (x)
  for (int k = 0; k < 200; ++k) c.step(spin);
  const Vec3 Ft = c.tangential_force();
  BOOST_TEST(std::fabs(norm(Ft) / norm(Ft0) - 1.0) < 1e-12);
  BOOST_TEST(std::fabs(Ft.x) < 1e-12 * norm(Ft0));
  BOOST_TEST_MESSAGE("spin of 0.2 rad about the normal: the spring turned by "
                     << std::acos(std::min(1.0, dot(Ft, Ft0) / (norm(Ft) * norm(Ft0)))) << " rad");
}
