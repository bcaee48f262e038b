// DEM threads (docs/performance.md, "Threads and determinism"): the same bed with the same thread
// count gives the same bits; different thread counts differ by rounding only (the order in which
// contacts across a boundary between two threads' particles are added), bounded below. A bed of
// 3,000 particles (above the size below which the DEM runs on one thread), random velocities, 2
// particle classes or 1, both contact laws, list rebuilds and spatial sorts within the run.
#define BOOST_TEST_MODULE dem_threads
#include <boost/test/unit_test.hpp>

#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/dem/system.h"
#include "lib/dem/threads.h"

using namespace hotbed::dem;

namespace {

struct Setup {
  ContactModel model = ContactModel::hertz_mindlin;
  int classes = 1;
};

// 20 x 6 x 25 sites of 1 mm, jittered, falling onto the floor and into each other.
ParticleSet run_bed(int threads, const Setup& s, long steps, Diagnostics* diag = nullptr) {
  set_thread_count(threads);
  ParticleSet ps;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 25; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 20; ++i) {
        const std::size_t q = ps.add({(i + 0.5) * 1.0e-3 + 5e-5 * U(rng), (j + 0.5) * 1.0e-3 + 5e-5 * U(rng), (k + 0.5) * 1.0e-3},
                                     0.995e-3, 667.0, s.classes == 1 ? 0 : static_cast<int>((i + j + k) % 2));
        ps.velocity[q] = {0.1 * U(rng), 0.1 * U(rng), 0.1 * U(rng)};
        ps.angular_velocity[q] = {50.0 * U(rng), 50.0 * U(rng), 50.0 * U(rng)};
      }
  DemParameters p;
  p.model = s.model;
  p.walls = box_walls({0, 0, 0}, {0.02, 0.006, 0.05});
  p.sort_interval = 150;
  p.class_materials = {Material{5.0e5, 0.45, 0.6, 0.3}};
  if (s.classes == 2) p.class_materials.push_back(Material{8.0e5, 0.3, 0.8, 0.5});
  DemSystem sys(std::move(ps), p);
  sys.advance(steps);
  if (diag) *diag = sys.diagnostics();
  set_thread_count(1);
  return sys.particles();
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void check_same(const ParticleSet& a, const ParticleSet& b, const std::string& what) {
  BOOST_TEST_CONTEXT(what) {
    BOOST_CHECK(same_bits(a.id, b.id));
    BOOST_CHECK(same_bits(a.position, b.position));
    BOOST_CHECK(same_bits(a.velocity, b.velocity));
    BOOST_CHECK(same_bits(a.angular_velocity, b.angular_velocity));
    BOOST_CHECK(same_bits(a.force, b.force));
    BOOST_CHECK(same_bits(a.torque, b.torque));
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(thread_count_option) {
  BOOST_REQUIRE_MESSAGE(max_threads() > 1, "built without OpenMP: only one thread");
  BOOST_CHECK_THROW(set_thread_count(0), hotbed::InputError);
  BOOST_CHECK_THROW(set_thread_count(max_threads() + 1), hotbed::InputError);
  set_thread_count(2);
  BOOST_CHECK_EQUAL(thread_count(), 2);
  BOOST_CHECK_EQUAL(resolve_thread_count(3), 3);
  set_thread_count(1);
}

BOOST_AUTO_TEST_CASE(same_threads_same_bits) {
  Diagnostics d;
  const ParticleSet a = run_bed(2, {}, 600, &d);
  const ParticleSet b = run_bed(2, {}, 600);
  // the run must exercise what it claims: contacts, rebuilds, sorts
  BOOST_TEST_MESSAGE("contacts " << d.contacts_particle << ", wall contacts " << d.contacts_wall << ", builds "
                                 << d.neighbour_builds << ", sorts " << d.sorts);
  BOOST_CHECK_GT(d.contacts_particle, 1000);
  BOOST_CHECK_GT(d.contacts_wall, 100);
  BOOST_CHECK_GT(d.neighbour_builds, 2);
  BOOST_CHECK_GT(d.sorts, 1);
  check_same(a, b, "2 threads twice");
}

// Different thread counts differ only in the order in which the contacts across a boundary
// between two threads' rows are added to their particle j (pair_forces): a rounding difference,
// which the chaos of a dense bed then amplifies. Measured on this bed (22 Dec 2026): after one
// step the forces of 1, 2 and 3 threads differ by at most 4.3e-17 of the largest force, after
// 300 steps the positions by at most 2.4e-15 m; the bounds below leave a factor of 230 and 400.
// Largest |a - b| over the particles matched by id (a spatial sort may order them differently).
double max_diff(const ParticleSet& pa, const std::vector<Vec3>& a, const ParticleSet& pb, const std::vector<Vec3>& b) {
  std::map<std::int64_t, std::size_t> at;
  for (std::size_t i = 0; i < pb.id.size(); ++i) at[pb.id[i]] = i;
  double d = 0.0;
  for (std::size_t i = 0; i < pa.id.size(); ++i) {
    const auto it = at.find(pa.id[i]);
    if (it == at.end()) return std::numeric_limits<double>::infinity();
    d = std::max(d, norm(a[i] - b[it->second]));
  }
  return d;
}
double max_norm(const std::vector<Vec3>& a) {
  double d = 0.0;
  for (const Vec3& v : a) d = std::max(d, norm(v));
  return d;
}

BOOST_AUTO_TEST_CASE(other_thread_counts_differ_by_rounding_only) {
  for (const Setup& s : {Setup{ContactModel::hertz_mindlin, 1}, Setup{ContactModel::hertz_mindlin, 2},
                         Setup{ContactModel::linear_spring_dashpot, 1}, Setup{ContactModel::linear_spring_dashpot, 2}}) {
    const std::string what = std::string(contact_model_name(s.model)) + ", " + std::to_string(s.classes) + " class(es)";
    const ParticleSet one1 = run_bed(1, s, 1), one = run_bed(1, s, 300);
    for (int nt : {2, 3}) {
      const ParticleSet a1 = run_bed(nt, s, 1), a = run_bed(nt, s, 300);
      BOOST_TEST_CONTEXT(what << ", 1 thread against " << nt) {
        BOOST_REQUIRE_EQUAL(one.size(), a.size());
        const double f1 = max_diff(one1, one1.force, a1, a1.force) / max_norm(one1.force);
        const double x300 = max_diff(one, one.position, a, a.position);
        BOOST_TEST_MESSAGE(what << ", " << nt << " threads: force difference after 1 step " << f1
                                << " of the largest; position difference after 300 steps " << x300 << " m");
        BOOST_CHECK_LE(f1, 1e-14);
        BOOST_CHECK_LE(x300, 1e-12);  // 1e-9 of the radius
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(one_thread_is_the_serial_loop) {
  // With one thread nothing is spilled: two runs, and the result does not depend on how many
  // threads an earlier run used.
  const ParticleSet a = run_bed(1, {}, 300);
  run_bed(3, {}, 10);
  check_same(a, run_bed(1, {}, 300), "1 thread, before and after a 3-thread run");
}
