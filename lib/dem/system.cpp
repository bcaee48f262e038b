// hotbed DEM — DemSystem: integration, neighbour search, contact history, diagnostics.
//
// Neighbour search (docs/dem.md): a linked-cell grid of edge 2 R_max + skin over the bounding box
// of the particles gives a half Verlet list (pairs i < j closer than R_i + R_j + skin) stored as
// CSR (nb_start_, nb_j_), with the tangential history of each pair (nb_shear_) in the same slot.
// The list is rebuilt when some particle has moved more than skin/2 since the last build. At
// every sort_interval-th rebuild the particles are first reordered by cell index (spatial sort).
// On every rebuild the history of touching pairs is carried over: the old entries are mapped to
// the new indices (through the sort permutation, if any), sorted by pair, and merged into the
// new (per-i sorted) list. Walls: a candidate list per wall (particles within R + skin), with a
// dense history array wall_shear_[w n + i] that is permuted with the particles.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <type_traits>

#include "lib/core/error.h"
#include "lib/dem/contact.h"
#include "lib/dem/system.h"
#include "lib/dem/threads.h"
#include "lib/io/binary.h"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace hotbed::dem {

namespace {
#if defined(_OPENMP)
int omp_thread() { return omp_get_thread_num(); }
#else
int omp_thread() { return 0; }
#endif

/// Runs body(i0, i1) over [0, n): in one call with one thread, else on nt threads, each taking one
/// contiguous range (thread t the t-th). The loop stays a plain loop inside body, so it is
/// optimised (and vectorised) as the serial code is; OpenMP only splits the range.
template <class Body>
void for_ranges(std::size_t n, int nt, Body&& body) {
  if (nt <= 1) {
    body(std::size_t{0}, n, 0);
    return;
  }
#pragma omp parallel num_threads(nt)
  {
    const std::size_t t = static_cast<std::size_t>(omp_thread()), T = static_cast<std::size_t>(nt);
    body(n * t / T, n * (t + 1) / T, static_cast<int>(t));
  }
}
}  // namespace

const char* contact_model_name(ContactModel m) {
  switch (m) {
    case ContactModel::hertz_mindlin: return "hertz_mindlin";
    case ContactModel::linear_spring_dashpot: return "linear_spring_dashpot";
  }
  return "?";
}

std::vector<std::string> contact_model_names() { return {"hertz_mindlin", "linear_spring_dashpot"}; }

ContactModel contact_model_from_name(const std::string& name) {
  if (name == "hertz_mindlin") return ContactModel::hertz_mindlin;
  if (name == "linear_spring_dashpot") return ContactModel::linear_spring_dashpot;
  throw InputError("unknown contact model '" + name + "' (allowed: hertz_mindlin, linear_spring_dashpot)");
}

std::vector<Plane> box_walls(const Vec3& lo, const Vec3& hi) {
  return {{lo, {1, 0, 0}, "x_min"}, {hi, {-1, 0, 0}, "x_max"}, {lo, {0, 1, 0}, "y_min"},
          {hi, {0, -1, 0}, "y_max"}, {lo, {0, 0, 1}, "z_min"}, {hi, {0, 0, -1}, "z_max"}};
}

Json TimeStepLimits::to_json() const {
  Json j = Json::object();
  j["dt_s"] = dt;
  j["rayleigh_time_s"] = rayleigh_time;
  j["hertz_time_s"] = hertz_time;
  j["hertz_velocity_m_per_s"] = hertz_velocity;
  j["dt_over_rayleigh"] = dt_over_rayleigh();
  j["dt_over_hertz"] = dt_over_hertz();
  j["max_dt_over_rayleigh"] = kMaxDtOverRayleigh;
  return j;
}

std::string LargeOverlaps::describe() const {
  std::ostringstream os;
  os.precision(4);
  os << "overlap beyond " << 100.0 * limit_fraction << "% of the radius in " << count << " contact evaluations";
  if (count == 0) return os.str();
  os << ", first at t = " << first_time << " s (DEM step " << first_step << "); largest " << worst_overlap << " m = "
     << 100.0 * worst_fraction << "% of the radius at t = " << worst_time << " s (DEM step " << worst_step << "), ";
  if (id_b >= 0) os << "particles " << id_a << " and " << id_b;
  else os << "particle " << id_a << " on wall " << wall;
  os << " (the Hertz law assumes overlaps small against the radius; a stiffer material or slower impacts keep them small)";
  return os.str();
}

Json LargeOverlaps::to_json() const {
  Json j = Json::object();
  j["limit_fraction_of_radius"] = limit_fraction;
  j["count"] = count;
  if (count > 0) {
    j["first_time_s"] = first_time;
    j["first_step"] = first_step;
    j["worst_fraction_of_radius"] = worst_fraction;
    j["worst_overlap_m"] = worst_overlap;
    j["worst_time_s"] = worst_time;
    j["worst_step"] = worst_step;
    j["particle_a"] = id_a;
    if (id_b >= 0) j["particle_b"] = id_b;
    else j["wall"] = wall;
  }
  return j;
}

Json Diagnostics::to_json() const {
  Json j = Json::object();
  j["time_s"] = time;
  j["step"] = step;
  j["kinetic_translational_J"] = kinetic_translational;
  j["kinetic_rotational_J"] = kinetic_rotational;
  j["potential_gravity_J"] = potential_gravity;
  j["elastic_normal_J"] = elastic_normal;
  j["elastic_tangential_J"] = elastic_tangential;
  j["total_energy_J"] = total_energy();
  j["contacts_particle"] = contacts_particle;
  j["contacts_wall"] = contacts_wall;
  j["coordination"] = coordination;
  j["max_overlap_m"] = max_overlap;
  j["max_speed_m_per_s"] = max_speed;
  j["bed_height_m"] = bed_height;
  j["neighbour_builds"] = neighbour_builds;
  j["contact_evaluations"] = contact_evaluations;
  j["sorts"] = sorts;
  j["large_overlaps"] = large_overlaps.to_json();
  return j;
}

// ------------------------------------------------------------------------------------------------

struct ContactBatch;  // scratch of the contact kernel (below)

/// A contact beyond the overlap threshold, kept for the serial search of the worst (rare).
struct OverRecord {
  std::uint32_t i, j;
  double delta, rmin;
};

class DemEngine {
 public:
  DemEngine(ParticleSet p, DemParameters par);

  ParticleSet ps;
  DemParameters par;
  std::vector<DemSystem::ForceHook> hooks;
  double time = 0.0;
  long steps = 0;

  int nclass = 1;
  std::vector<PairMaterial> pair_pp;  // nclass * nclass
  std::vector<PairMaterial> pair_pw;  // nclass
  std::vector<double> radius, inv_mass, inv_inertia;
  TimeStepLimits limits;

  // Verlet list (half, CSR) with the tangential history of each pair
  std::vector<std::uint32_t> nb_start, nb_j;
  std::vector<Vec3> nb_shear;
  std::vector<std::uint8_t> nb_touch;  // 1 if the pair touched in the last force evaluation
  std::vector<Vec3> x_build;
  // walls
  std::vector<std::uint32_t> wall_start, wall_i;  // candidates of wall w: wall_i[wall_start[w] .. wall_start[w+1])
  std::vector<Vec3> wall_shear;                   // dense: [w * n + i]

  bool lists_valid = false, forces_valid = false;
  bool external = false;      // integrate ps.external_force
  long contact_evals = 0;
  bool have_history = false;  // the list slots (and their history) belong to the current particle order
  long builds = 0, sorts = 0, last_sort_step = std::numeric_limits<long>::min() / 2;
  long contacts_pp = 0, contacts_w = 0;
  double max_disp2 = 0.0;
  LargeOverlaps large;  // overlaps beyond par.overlap_warning_fraction of the radius

  // scratch of the cell grid
  std::vector<std::uint32_t> cell_of, cell_start, cell_items;
  // Derived from the list (index_lists(): after each build and on restore): the row i of every
  // slot.
  std::vector<std::uint32_t> nb_row;
  // Centre and radius packed, refreshed at every force evaluation: one 32-byte load per neighbour.
  struct alignas(32) PackedXR {
    double x, y, z, r;
  };
  std::vector<PackedXR> xr;
  // Threaded force sums: the contacts of each thread whose particle j belongs to a later thread
  // (force on i and the torque part c_j (en x F_t) on j), added after the parallel loop.
  struct Spill {
    std::uint32_t j;
    Vec3 f, tj;
  };
  std::vector<std::vector<Spill>> spills;
  // Thread t owns the particles [own[t], own[t + 1]) in every threaded loop of a step (packing,
  // forces, walls, both integration halves), so each core keeps working on the same data:
  // runs of rows with about equal numbers of list slots (set_ownership, after each list build).
  std::vector<std::uint32_t> own;
  long own_stamp = -1;  // the list build (builds) own was set for
  void set_ownership(int nt);
  void ensure_ownership(int nt) {
    if (own.size() != static_cast<std::size_t>(nt) + 1 || own.back() != ps.size() || own_stamp != builds) {
      set_ownership(nt);
      own_stamp = builds;
    }
  }
  template <class Body>
  void for_owned(int nt, Body&& body) {
    for_ranges(static_cast<std::size_t>(nt), nt, [&](std::size_t, std::size_t, int th) {
      body(std::size_t{own[static_cast<std::size_t>(th)]}, std::size_t{own[static_cast<std::size_t>(th) + 1]}, th);
    });
  }
  std::vector<std::shared_ptr<ContactBatch>> batches;  // scratch of each thread (a copy may share it)

  void refresh_derived();
  void compute_limits();
  void build_lists();
  void index_lists();
  void compute_forces();
  /// Record `over` contacts beyond the overlap threshold found in one force evaluation, the worst
  /// at overlap/radius `worst` between particle i and particle j (wall < 0) or wall `wall`.
  void note_overlaps(long over, double worst, std::uint32_t i, std::uint32_t j, int wall);
  template <class Law, bool kSingleClass> void pair_forces(const Law& law);
  template <class Law, bool kSingleClass>
  std::size_t pair_block(const Law& law, struct ContactBatch& b, std::size_t k0, std::size_t k1, std::vector<OverRecord>& overs);
  template <class Law> void wall_forces(const Law& law);
  template <class Law> void energies(const Law& law, Diagnostics& d) const;
  void step();
  template <bool kExternal, bool kRotation> void kick_drift();
  template <bool kExternal, bool kRotation> void finish_kick();
};

DemEngine::DemEngine(ParticleSet p, DemParameters parameters) : ps(std::move(p)), par(std::move(parameters)) {
  ps.check_consistent();
  auto bad = [](const std::string& what, double v, const std::string& allowed) {
    std::ostringstream os;
    os << "DEM parameter " << what << " = " << v << ": " << allowed;
    throw InputError(os.str());
  };
  if (!(par.dt > 0.0)) bad("dt [s]", par.dt, "must be > 0");
  if (!(par.skin >= 0.0)) bad("skin [m]", par.skin, "must be >= 0");
  if (par.sort_interval < 0) bad("sort_interval", par.sort_interval, "must be >= 0");
  if (!(par.overlap_warning_fraction > 0.0)) bad("overlap_warning_fraction", par.overlap_warning_fraction, "must be > 0");
  large.limit_fraction = par.overlap_warning_fraction;
  if (par.model == ContactModel::linear_spring_dashpot && !(par.characteristic_velocity > 0.0))
    bad("characteristic_velocity [m/s]", par.characteristic_velocity, "must be > 0");
  if (par.class_materials.empty()) throw InputError("DEM parameters: class_materials is empty (need one material per particle class)");
  auto check_material = [&](const Material& m, const std::string& who) {
    if (!(m.young_modulus > 0.0)) bad(who + " young_modulus [Pa]", m.young_modulus, "must be > 0");
    if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5)) bad(who + " poisson_ratio", m.poisson_ratio, "must be in (-1, 0.5)");
    if (!(m.restitution > 0.0 && m.restitution <= 1.0)) bad(who + " restitution", m.restitution, "must be in (0, 1]");
    if (!(m.friction >= 0.0)) bad(who + " friction", m.friction, "must be >= 0");
  };
  for (std::size_t c = 0; c < par.class_materials.size(); ++c) check_material(par.class_materials[c], "class " + std::to_string(c));
  check_material(par.wall_material, "wall");
  nclass = static_cast<int>(par.class_materials.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.class_index[i] >= nclass) bad("class index of particle " + std::to_string(ps.id[i]), ps.class_index[i],
                                         "must be < the number of class materials (" + std::to_string(nclass) + ")");
  for (auto& w : par.walls) {
    const double l = norm(w.normal);
    if (!(l > 0.0) || !std::isfinite(l)) throw InputError("wall '" + w.name + "': normal of zero length");
    w.normal *= 1.0 / l;
  }
  pair_pp.resize(nclass * nclass);
  pair_pw.resize(nclass);
  for (int a = 0; a < nclass; ++a) {
    const Material& A = par.class_materials[a];
    for (int b = 0; b < nclass; ++b) {
      const Material& B = par.class_materials[b];
      const double e = a == b ? A.restitution : 0.5 * (A.restitution + B.restitution);
      const double mu = a == b ? A.friction : 0.5 * (A.friction + B.friction);
      pair_pp[a * nclass + b] = pair_material(A, B, e, mu);
    }
    pair_pw[a] = pair_material(A, par.wall_material, par.wall_material.restitution, par.wall_material.friction);
  }
  refresh_derived();
  compute_limits();
}

void DemEngine::refresh_derived() {
  const std::size_t n = ps.size();
  radius.resize(n);
  inv_mass.resize(n);
  inv_inertia.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    radius[i] = 0.5 * ps.diameter[i];
    inv_mass[i] = 1.0 / ps.mass[i];
    inv_inertia[i] = 1.0 / ps.inertia[i];
  }
  wall_shear.assign(par.walls.size() * n, Vec3{});
  lists_valid = have_history = forces_valid = false;
}

void DemEngine::compute_limits() {
  limits = TimeStepLimits{};
  limits.dt = par.dt;
  limits.rayleigh_time = std::numeric_limits<double>::infinity();
  limits.hertz_time = std::numeric_limits<double>::infinity();
  double vmax = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) vmax = std::max(vmax, norm(ps.velocity[i]));
  limits.hertz_velocity = 2.0 * std::max(vmax, par.characteristic_velocity);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Material& m = par.class_materials[ps.class_index[i]];
    const double R = radius[i], rho = ps.mass[i] / ps.volume(i);
    limits.rayleigh_time = std::min(limits.rayleigh_time, rayleigh_time(R, rho, m.young_modulus, m.poisson_ratio));
    const double Y = pair_pp[ps.class_index[i] * (nclass + 1)].Y_eff;
    limits.hertz_time = std::min(limits.hertz_time, hertz_time(ps.mass[i], 0.5 * R, Y, limits.hertz_velocity));
  }
}

// ---- neighbour lists --------------------------------------------------------------------------

namespace {
struct HistoryEntry {
  std::uint32_t a, b;
  Vec3 shear;
};
}  // namespace

void DemEngine::build_lists() {
  const std::size_t n = ps.size();
  const std::size_t nw = par.walls.size();
  ++builds;
  // 1. The history of the old list, as (a < b, shear) in the old index space.
  std::vector<HistoryEntry> hist;
  if (have_history) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = nb_start[i]; k < nb_start[i + 1]; ++k) {
        const Vec3& s = nb_shear[k];
        if (s.x != 0.0 || s.y != 0.0 || s.z != 0.0) hist.push_back({static_cast<std::uint32_t>(i), nb_j[k], s});
      }
  }
  // 2. Cell grid over the bounding box.
  Vec3 lo{1e308, 1e308, 1e308}, hi{-1e308, -1e308, -1e308};
  double rmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = ps.position[i];
    if (!(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z))) {
      std::ostringstream os;
      os << "run stopped at t = " << time << " s (DEM step " << steps << "): particle " << ps.id[i]
         << " has a non-finite position: the run is unstable (a smaller time.dt_dem, or check the forces on it)";
      throw CheckFailed(os.str());
    }
    lo.x = std::min(lo.x, x.x); lo.y = std::min(lo.y, x.y); lo.z = std::min(lo.z, x.z);
    hi.x = std::max(hi.x, x.x); hi.y = std::max(hi.y, x.y); hi.z = std::max(hi.z, x.z);
    rmax = std::max(rmax, radius[i]);
  }
  if (n == 0) lo = hi = Vec3{};
  double cell = 2.0 * rmax + par.skin;
  long nx = 1, ny = 1, nz = 1;
  for (;;) {
    nx = std::max(1L, static_cast<long>((hi.x - lo.x) / cell));
    ny = std::max(1L, static_cast<long>((hi.y - lo.y) / cell));
    nz = std::max(1L, static_cast<long>((hi.z - lo.z) / cell));
    if (static_cast<double>(nx) * ny * nz <= 4.0 * static_cast<double>(n) + 64.0) break;
    cell *= 1.25;  // particles spread far apart: coarser cells keep the grid small
  }
  const double sx = nx / std::max(hi.x - lo.x, 1e-300), sy = ny / std::max(hi.y - lo.y, 1e-300),
               sz = nz / std::max(hi.z - lo.z, 1e-300);
  auto cell_index = [&](const Vec3& x, long& cx, long& cy, long& cz) {
    cx = std::min(nx - 1, static_cast<long>((x.x - lo.x) * sx));
    cy = std::min(ny - 1, static_cast<long>((x.y - lo.y) * sy));
    cz = std::min(nz - 1, static_cast<long>((x.z - lo.z) * sz));
    return static_cast<std::uint32_t>((cz * ny + cy) * nx + cx);
  };
  const std::size_t ncell = static_cast<std::size_t>(nx * ny * nz);
  cell_of.resize(n);
  cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    long cx, cy, cz;
    cell_of[i] = cell_index(ps.position[i], cx, cy, cz);
    ++cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start[c + 1] += cell_start[c];
  cell_items.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_items[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  // 3. Spatial sort: reorder the particles by cell (the counting sort above is the order).
  const bool do_sort = par.sort_interval > 0 && steps - last_sort_step >= par.sort_interval;
  if (do_sort) {
    ++sorts;
    last_sort_step = steps;
    std::vector<std::size_t> order(cell_items.begin(), cell_items.end());
    std::vector<std::uint32_t> inv(n);
    for (std::size_t k = 0; k < n; ++k) inv[order[k]] = static_cast<std::uint32_t>(k);
    ps.permute(order);
    auto permute_vec = [&](auto& a) {
      auto b = a;
      for (std::size_t k = 0; k < n; ++k) b[k] = a[order[k]];
      a.swap(b);
    };
    permute_vec(radius);
    permute_vec(inv_mass);
    permute_vec(inv_inertia);
    permute_vec(cell_of);
    for (std::size_t w = 0; w < nw; ++w) {
      std::vector<Vec3> b(n);
      for (std::size_t k = 0; k < n; ++k) b[k] = wall_shear[w * n + order[k]];
      std::copy(b.begin(), b.end(), wall_shear.begin() + static_cast<std::ptrdiff_t>(w * n));
    }
    std::iota(cell_items.begin(), cell_items.end(), 0u);
    for (auto& h : hist) {
      h.a = inv[h.a];
      h.b = inv[h.b];
    }
  }
  for (auto& h : hist)
    if (h.a > h.b) {  // the pair is stored under its lower index; the history is xi_a - xi_b
      std::swap(h.a, h.b);
      h.shear = -h.shear;
    }
  std::sort(hist.begin(), hist.end(), [](const HistoryEntry& p, const HistoryEntry& q) {
    return p.a != q.a ? p.a < q.a : p.b < q.b;
  });
  // 4. The half list, each row sorted by j, with the history merged in.
  nb_start.assign(n + 1, 0);
  nb_j.clear();
  nb_shear.clear();
  nb_touch.clear();
  nb_j.reserve(8 * n);
  std::size_t h = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = ps.position[i];
    const double ri = radius[i];
    long cx, cy, cz;
    cell_index(xi, cx, cy, cz);
    const std::size_t row = nb_j.size();
    for (long z = std::max(0L, cz - 1); z <= std::min(nz - 1, cz + 1); ++z)
      for (long y = std::max(0L, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
        for (long x = std::max(0L, cx - 1); x <= std::min(nx - 1, cx + 1); ++x) {
          const std::size_t c = static_cast<std::size_t>((z * ny + y) * nx + x);
          for (std::uint32_t q = cell_start[c]; q < cell_start[c + 1]; ++q) {
            const std::uint32_t j = cell_items[q];
            if (j <= i) continue;
            const double cut = ri + radius[j] + par.skin;
            if (norm2(xi - ps.position[j]) < cut * cut) nb_j.push_back(j);
          }
        }
    std::sort(nb_j.begin() + static_cast<std::ptrdiff_t>(row), nb_j.end());
    nb_shear.resize(nb_j.size());
    nb_touch.resize(nb_j.size());
    while (h < hist.size() && hist[h].a < i) ++h;  // pairs that left the list (no longer close)
    for (std::size_t k = row; k < nb_j.size() && h < hist.size() && hist[h].a == i; ++k) {
      while (h < hist.size() && hist[h].a == i && hist[h].b < nb_j[k]) ++h;
      if (h < hist.size() && hist[h].a == i && hist[h].b == nb_j[k]) {
        nb_shear[k] = hist[h++].shear;
        nb_touch[k] = 1;
      }
    }
    nb_start[i + 1] = static_cast<std::uint32_t>(nb_j.size());
  }
  // 5. Wall candidates.
  wall_start.assign(nw + 1, 0);
  wall_i.clear();
  for (std::size_t w = 0; w < nw; ++w) {
    const Plane& P = par.walls[w];
    for (std::size_t i = 0; i < n; ++i) {
      const double hgt = dot(ps.position[i] - P.point, P.normal);
      if (hgt < radius[i] + par.skin) wall_i.push_back(static_cast<std::uint32_t>(i));
      else wall_shear[w * n + i] = Vec3{};
    }
    wall_start[w + 1] = static_cast<std::uint32_t>(wall_i.size());
  }
  x_build = ps.position;
  max_disp2 = 0.0;
  lists_valid = have_history = true;
  index_lists();
}

void DemEngine::index_lists() {
  const std::size_t n = ps.size();
  const std::size_t nslot = nb_j.size();
  nb_row.resize(nslot);
  if (nb_start.size() != n + 1) return;  // no list yet
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = nb_start[i]; k < nb_start[i + 1]; ++k) nb_row[k] = static_cast<std::uint32_t>(i);
}

// ---- forces ------------------------------------------------------------------------------------

// The pair forces run over the list in blocks of kBlock slots, in four passes per block:
//   1. the contact test for every slot (packed centres and radii, no square root, no division);
//   2. compaction: the slots in contact, in order, and the history of contacts that ended cleared;
//   3. the inputs of those contacts copied into a structure of arrays (ContactBatch), the kernel
//      over it (one loop the compiler turns into SIMD code), and the history copied back;
//   4. the results summed straight into the particles (f_i += F, f_j -= F, as a row loop
//      would); with threads, each thread owns a run of rows and records the few contacts whose j
//      belongs to a later thread, added after the loop in thread order (pair_forces). One thread
//      count always gives the same bits; different counts differ in the order of those additions.
namespace {
constexpr std::size_t kBlock = 256;
constexpr std::size_t kParallelMin = 2048;  // fewer particles: one thread (no fork overhead)
}  // namespace

struct ContactBatch {
  alignas(64) double dx[kBlock], dy[kBlock], dz[kBlock], r2[kBlock];
  alignas(64) double Ri[kBlock], Rj[kBlock], mi[kBlock], mj[kBlock];
  alignas(64) double vx[kBlock], vy[kBlock], vz[kBlock];
  alignas(64) double wix[kBlock], wiy[kBlock], wiz[kBlock], wjx[kBlock], wjy[kBlock], wjz[kBlock];
  alignas(64) double sx[kBlock], sy[kBlock], sz[kBlock];
  alignas(64) double fx[kBlock], fy[kBlock], fz[kBlock];
  alignas(64) double tix[kBlock], tiy[kBlock], tiz[kBlock];  // c_i (en x F_t), c_i = R_i - delta/2
  alignas(64) double tjx[kBlock], tjy[kBlock], tjz[kBlock];  // c_j (en x F_t)
  alignas(64) double delta[kBlock];
  alignas(64) std::int32_t pmi[kBlock];
  alignas(64) std::uint32_t slot[kBlock];
  alignas(64) std::uint8_t in[kBlock];
};

template <class Law, bool kSingleClass>
std::size_t DemEngine::pair_block(const Law& law, ContactBatch& b, std::size_t k0, std::size_t k1, std::vector<OverRecord>& overs) {
  const PackedXR* __restrict P = xr.data();
  const double* __restrict P4 = reinterpret_cast<const double*>(xr.data());  // x, y, z, R of particle i at 4 i .. 4 i + 3
  const std::uint32_t* __restrict row = nb_row.data();
  const std::uint32_t* __restrict nbj = nb_j.data();
  const std::size_t len = k1 - k0;
  // 1. contact test
  for (std::size_t q = 0; q < len; ++q) {
    const std::size_t ia = 4 * std::size_t{row[k0 + q]}, ic = 4 * std::size_t{nbj[k0 + q]};
    const double dx = P4[ia] - P4[ic], dy = P4[ia + 1] - P4[ic + 1], dz = P4[ia + 2] - P4[ic + 2];
    const double r2 = dx * dx + dy * dy + dz * dz, rs = P4[ia + 3] + P4[ic + 3];
    b.in[q] = r2 < rs * rs;
  }
  // 2. compaction; a contact that ended loses its history
  Vec3* __restrict shear = nb_shear.data();
  std::uint8_t* __restrict touch = nb_touch.data();
  std::size_t nc = 0;
  for (std::size_t q = 0; q < len; ++q) {
    const std::size_t k = k0 + q;
    const std::uint8_t in = b.in[q];
    if (touch[k] && !in) shear[k] = Vec3{};
    touch[k] = in;
    b.slot[nc] = static_cast<std::uint32_t>(k);
    nc += in;
  }
  if (nc == 0) return 0;
  // 3. gather, kernel, history back
  const Vec3* __restrict x = ps.position.data();
  const Vec3* __restrict v = ps.velocity.data();
  const Vec3* __restrict w = ps.angular_velocity.data();
  const double* __restrict m = ps.mass.data();
  const std::int32_t* __restrict cls = ps.class_index.data();
  for (std::size_t c = 0; c < nc; ++c) {
    const std::uint32_t k = b.slot[c], i = row[k], j = nbj[k];
    const Vec3 d = x[i] - x[j];
    b.dx[c] = d.x;
    b.dy[c] = d.y;
    b.dz[c] = d.z;
    b.r2[c] = norm2(d);
    b.Ri[c] = P[i].r;
    b.Rj[c] = P[j].r;
    b.mi[c] = m[i];
    b.mj[c] = m[j];
    const Vec3 vr = v[i] - v[j];
    b.vx[c] = vr.x;
    b.vy[c] = vr.y;
    b.vz[c] = vr.z;
    b.wix[c] = w[i].x;
    b.wiy[c] = w[i].y;
    b.wiz[c] = w[i].z;
    b.wjx[c] = w[j].x;
    b.wjy[c] = w[j].y;
    b.wjz[c] = w[j].z;
    b.sx[c] = shear[k].x;
    b.sy[c] = shear[k].y;
    b.sz[c] = shear[k].z;
    if constexpr (!kSingleClass) b.pmi[c] = cls[i] * nclass + cls[j];
  }
  const PairMaterial* __restrict pm = pair_pp.data();
  const double dt = par.dt, thr = par.overlap_warning_fraction;
  long over = 0;
#pragma omp simd reduction(+ : over)
  for (std::size_t c = 0; c < nc; ++c) {
    const double Ri = b.Ri[c], Rj = b.Rj[c], rs = Ri + Rj;
    const double r = std::sqrt(b.r2[c]), rinv = 1.0 / r, delta = rs - r;
    const double rmin = Ri < Rj ? Ri : Rj;
    over += delta > thr * rmin ? 1 : 0;
    const Vec3 en{rinv * b.dx[c], rinv * b.dy[c], rinv * b.dz[c]};
    const Vec3 vr{b.vx[c], b.vy[c], b.vz[c]};
    const double vn = dot(vr, en);
    const double cri = Ri - 0.5 * delta, crj = Rj - 0.5 * delta;
    const Vec3 wi{b.wix[c], b.wiy[c], b.wiz[c]}, wj{b.wjx[c], b.wjy[c], b.wjz[c]};
    const Vec3 vtr = vr - vn * en - cross(cri * wi + crj * wj, en);
    const double mi = b.mi[c], mj = b.mj[c], msum = mi + mj;
    const double inv = 1.0 / (rs * msum);  // one division for R* = Ri Rj / rs and m* = mi mj / msum
    Vec3 xi{b.sx[c], b.sy[c], b.sz[c]}, F, Ft;
    contact_force(law, pm[kSingleClass ? 0 : b.pmi[c]], Ri * Rj * msum * inv, mi * mj * rs * inv, delta, en, vn,
                  vtr, dt, xi, F, Ft);
    const Vec3 tor = cross(en, Ft);
    b.sx[c] = xi.x;
    b.sy[c] = xi.y;
    b.sz[c] = xi.z;
    b.fx[c] = F.x;
    b.fy[c] = F.y;
    b.fz[c] = F.z;
    b.tix[c] = cri * tor.x;  // stored products: both sums below add exactly these
    b.tiy[c] = cri * tor.y;
    b.tiz[c] = cri * tor.z;
    b.tjx[c] = crj * tor.x;
    b.tjy[c] = crj * tor.y;
    b.tjz[c] = crj * tor.z;
    b.delta[c] = delta;
  }
  for (std::size_t c = 0; c < nc; ++c) shear[b.slot[c]] = Vec3{b.sx[c], b.sy[c], b.sz[c]};
  if (over > 0) [[unlikely]] {
    for (std::size_t c = 0; c < nc; ++c) {
      const double rmin = b.Ri[c] < b.Rj[c] ? b.Ri[c] : b.Rj[c];
      if (b.delta[c] > thr * rmin) overs.push_back({row[b.slot[c]], nbj[b.slot[c]], b.delta[c], rmin});
    }
  }
  return nc;
}

void DemEngine::set_ownership(int nt) {
  const std::size_t n = ps.size(), T = static_cast<std::size_t>(nt);
  own.assign(T + 1, 0);
  own[T] = static_cast<std::uint32_t>(n);
  const bool listed = par.contacts && nb_start.size() == n + 1 && !nb_j.empty();
  for (std::size_t t = 1; t < T; ++t) {
    std::uint32_t r = static_cast<std::uint32_t>(n * t / T);  // no list: equal runs of particles
    if (listed) {
      const std::size_t target = nb_j.size() * t / T;
      const auto it = std::upper_bound(nb_start.begin(), nb_start.end(), static_cast<std::uint32_t>(target));
      r = static_cast<std::uint32_t>(std::max<std::ptrdiff_t>(0, (it - nb_start.begin()) - 1));
    }
    own[t] = std::min(static_cast<std::uint32_t>(n), std::max(own[t - 1], r));
  }
}

template <class Law, bool kSingleClass>
void DemEngine::pair_forces(const Law& law) {
  const std::size_t n = ps.size();
  xr.resize(n);
  const int nt = n >= kParallelMin ? thread_count() : 1;
  long contacts_t[64] = {};
  std::vector<std::vector<OverRecord>> overs_t(static_cast<std::size_t>(nt));
  if (batches.size() < static_cast<std::size_t>(nt)) batches.resize(static_cast<std::size_t>(nt));
  for (auto& p : batches)
    if (!p) p = std::make_shared<ContactBatch>();
  if (spills.size() < static_cast<std::size_t>(nt)) spills.resize(static_cast<std::size_t>(nt));
  const Vec3* __restrict x = ps.position.data();
  PackedXR* __restrict P = xr.data();
  const double* __restrict R = radius.data();
  for_owned(nt, [&](std::size_t i0, std::size_t i1, int) {
    for (std::size_t i = i0; i < i1; ++i) P[i] = PackedXR{x[i].x, x[i].y, x[i].z, R[i]};
  });
  // Thread t takes the rows it owns, [own[t], own[t + 1]) (about nslot / nt slots), and adds
  // f_i (its rows) and f_j for j among its rows straight into them, as the serial loop does. A
  // contact whose j lies beyond its rows (near the end of its run, the rows being spatially
  // sorted) is recorded and added after the loop, thread by thread in list order. With one thread
  // that is the serial loop itself.
  for_ranges(static_cast<std::size_t>(nt), nt, [&](std::size_t, std::size_t, int th) {
    ContactBatch& bt = *batches[static_cast<std::size_t>(th)];
    std::vector<OverRecord>& mine = overs_t[static_cast<std::size_t>(th)];
    std::vector<Spill>& spill = spills[static_cast<std::size_t>(th)];
    spill.clear();
    long ncontact = 0;
    const std::uint32_t* __restrict row = nb_row.data();
    const std::uint32_t* __restrict nbj = nb_j.data();
    Vec3* __restrict f = ps.force.data();
    Vec3* __restrict t = ps.torque.data();
    const std::uint32_t r0 = own[static_cast<std::size_t>(th)], r1 = own[static_cast<std::size_t>(th) + 1];
    const std::size_t s0 = n > 0 ? nb_start[r0] : 0, s1 = n > 0 ? nb_start[r1] : 0;
    std::uint32_t cur = r0;  // the row being summed and its sum so far
    Vec3 fi{}, ti{};
    // The last run (all of it with one thread) has no later thread to spill to: its loop is the
    // serial one, without the test.
    auto sweep = [&](auto spilling) {
      for (std::size_t k0 = s0; k0 < s1; k0 += kBlock) {
        const std::size_t k1 = std::min(s1, k0 + kBlock);
        const std::size_t nc = pair_block<Law, kSingleClass>(law, bt, k0, k1, mine);
        ncontact += static_cast<long>(nc);
        // Row by row as the loop over i would: the row's own sum is added to f_i when the row ends.
        for (std::size_t c = 0; c < nc; ++c) {
          const std::uint32_t k = bt.slot[c], i = row[k], j = nbj[k];
          if (i != cur) {
            f[cur] += fi;
            t[cur] += ti;
            fi = ti = Vec3{};
            cur = i;
          }
          const Vec3 F{bt.fx[c], bt.fy[c], bt.fz[c]};
          fi += F;
          ti -= Vec3{bt.tix[c], bt.tiy[c], bt.tiz[c]};
          if (decltype(spilling)::value && j >= r1) {
            spill.push_back({j, F, Vec3{bt.tjx[c], bt.tjy[c], bt.tjz[c]}});
          } else {
            f[j] -= F;
            t[j] -= Vec3{bt.tjx[c], bt.tjy[c], bt.tjz[c]};
          }
        }
      }
    };
    if (r1 == n) sweep(std::false_type{});
    else sweep(std::true_type{});
    if (r0 < r1) {
      f[cur] += fi;
      t[cur] += ti;
    }
    contacts_t[th] = ncontact;
  });
  {
    Vec3* __restrict f = ps.force.data();
    Vec3* __restrict t = ps.torque.data();
    for (int th = 0; th < nt; ++th)
      for (const Spill& sp : spills[static_cast<std::size_t>(th)]) {
        f[sp.j] -= sp.f;
        t[sp.j] -= sp.tj;
      }
  }
  long contacts = 0;
  std::vector<OverRecord> overs;
  for (int th = 0; th < nt; ++th) {
    contacts += contacts_t[th];
    overs.insert(overs.end(), overs_t[static_cast<std::size_t>(th)].begin(), overs_t[static_cast<std::size_t>(th)].end());
  }
  contacts_pp = contacts;
  // The worst overlap, searched in list order as one loop would (the threshold is rarely passed).
  double worst = 0.0;
  std::uint32_t wi_a = 0, wi_b = 0;
  for (const OverRecord& o : overs)
    if (o.delta > worst * o.rmin) {
      worst = o.delta / o.rmin;
      wi_a = o.i;
      wi_b = o.j;
    }
  note_overlaps(static_cast<long>(overs.size()), worst, wi_a, wi_b, -1);
}

void DemEngine::note_overlaps(long over, double worst, std::uint32_t i, std::uint32_t j, int wall) {
  if (over == 0) return;
  if (large.count == 0) {
    large.first_time = time;
    large.first_step = steps;
  }
  large.count += over;
  if (worst > large.worst_fraction) {
    large.worst_fraction = worst;
    large.worst_overlap = worst * (wall < 0 ? std::min(radius[i], radius[j]) : radius[i]);
    large.worst_time = time;
    large.worst_step = steps;
    large.id_a = ps.id[i];
    large.id_b = wall < 0 ? ps.id[j] : -1;
    large.wall = wall < 0 ? std::string() : par.walls[static_cast<std::size_t>(wall)].name;
  }
}

template <class Law>
void DemEngine::wall_forces(const Law& law) {
  const std::size_t n = ps.size();
  const double dt = par.dt, thr = par.overlap_warning_fraction;
  const int nt = n >= kParallelMin ? thread_count() : 1;
  long contacts = 0;
  for (std::size_t wl = 0; wl < par.walls.size(); ++wl) {
    long over = 0;
    const Plane& P = par.walls[wl];
    Vec3* shear = wall_shear.data() + wl * n;
    const std::uint32_t q0 = wall_start[wl], q1 = wall_start[wl + 1];
    // a particle is a candidate of a wall once: the threads touch distinct particles
    long contacts_t[64] = {}, over_t[64] = {};
    // The candidates are in ascending particle order: each thread takes those it owns.
    const int ntw = q1 - q0 >= kParallelMin / 4 ? nt : 1;
    for_ranges(static_cast<std::size_t>(ntw), ntw, [&](std::size_t, std::size_t, int th) {
      std::size_t a = 0, b = q1 - q0;
      if (ntw > 1) {
        const auto lo = wall_i.begin() + q0, hi = wall_i.begin() + q1;
        a = static_cast<std::size_t>(std::lower_bound(lo, hi, own[static_cast<std::size_t>(th)]) - lo);
        b = static_cast<std::size_t>(std::lower_bound(lo, hi, own[static_cast<std::size_t>(th) + 1]) - lo);
      }
      const Vec3* __restrict x = ps.position.data();
      const Vec3* __restrict v = ps.velocity.data();
      const Vec3* __restrict w = ps.angular_velocity.data();
      Vec3* __restrict f = ps.force.data();
      Vec3* __restrict t = ps.torque.data();
      const Vec3 en = P.normal, p0 = P.point;
      long c = 0, o = 0;
      for (std::size_t q = q0 + a; q < q0 + b; ++q) {
        const std::uint32_t i = wall_i[q];
        const double R = radius[i];
        const double delta = R - dot(x[i] - p0, en);
        if (delta <= 0.0) {
          shear[i] = Vec3{};
          continue;
        }
        ++c;
        if (delta > thr * R) ++o;
        const Vec3 vr = v[i];
        const double vn = dot(vr, en);
        const double cr = R - 0.5 * delta;
        const Vec3 vtr = vr - vn * en - cross(cr * w[i], en);
        Vec3 F, Ft;
        contact_force(law, pair_pw[ps.class_index[i]], R, ps.mass[i], delta, en, vn, vtr, dt, shear[i], F, Ft);
        f[i] += F;
        t[i] -= cr * cross(en, Ft);
      }
      contacts_t[th] = c;
      over_t[th] = o;
    });
    for (int th = 0; th < nt; ++th) {
      contacts += contacts_t[th];
      over += over_t[th];
    }
    double worst = 0.0;
    std::uint32_t worst_i = 0;
    if (over > 0) [[unlikely]] {  // the worst, in candidate order (positions are unchanged)
      for (std::uint32_t q = q0; q < q1; ++q) {
        const std::uint32_t i = wall_i[q];
        const double R = radius[i];
        const double delta = R - dot(ps.position[i] - P.point, P.normal);
        if (delta > thr * R && delta > worst * R) {
          worst = delta / R;
          worst_i = i;
        }
      }
    }
    note_overlaps(over, worst, worst_i, 0, static_cast<int>(wl));
  }
  contacts_w = contacts;
}

void DemEngine::compute_forces() {
  if (par.contacts && !lists_valid) build_lists();
  const std::size_t n = ps.size();
  const int nt = n >= kParallelMin ? thread_count() : 1;
  ensure_ownership(nt);
  Vec3* __restrict f = ps.force.data();
  Vec3* __restrict tq = ps.torque.data();
  if (nt == 1) {
    std::fill(ps.force.begin(), ps.force.end(), Vec3{});
    std::fill(ps.torque.begin(), ps.torque.end(), Vec3{});
  } else {
    for_owned(nt, [&](std::size_t i0, std::size_t i1, int) {
      std::fill(f + i0, f + i1, Vec3{});
      std::fill(tq + i0, tq + i1, Vec3{});
    });
  }
  if (!par.contacts) {  // effect `contacts` not named: no neighbour search, no contact forces
    for (auto& hook : hooks) hook(ps, time);
    forces_valid = true;
    return;
  }
  ++contact_evals;
  if (par.model == ContactModel::hertz_mindlin) {
    const HertzLaw law;
    if (nclass == 1) pair_forces<HertzLaw, true>(law);
    else pair_forces<HertzLaw, false>(law);
    wall_forces(law);
  } else {
    const LinearLaw law{par.characteristic_velocity};
    if (nclass == 1) pair_forces<LinearLaw, true>(law);
    else pair_forces<LinearLaw, false>(law);
    wall_forces(law);
  }
  for (auto& hook : hooks) hook(ps, time);
  forces_valid = true;
}

void DemEngine::step() {
  if (!forces_valid) compute_forces();
  // The four integrators differ only in which terms they carry (an external force, rotation):
  // instantiated separately so that the DEM alone runs exactly the arithmetic it always did.
  if (external) {
    if (par.rotation) kick_drift<true, true>(); else kick_drift<true, false>();
  } else {
    if (par.rotation) kick_drift<false, true>(); else kick_drift<false, false>();
  }
  time += par.dt;
  ++steps;
  const double half_skin = 0.5 * par.skin;
  if (par.contacts && max_disp2 > half_skin * half_skin) lists_valid = false;
  compute_forces();  // may rebuild the lists and reorder the particles: fetch the arrays again
  if (external) {
    if (par.rotation) finish_kick<true, true>(); else finish_kick<true, false>();
  } else {
    if (par.rotation) finish_kick<false, true>(); else finish_kick<false, false>();
  }
}

template <bool kExternal, bool kRotation>
void DemEngine::kick_drift() {
  const std::size_t n = ps.size();
  const double dt = par.dt, hdt = 0.5 * dt;
  const Vec3 g = par.gravity;
  Vec3* __restrict x = ps.position.data();
  Vec3* __restrict v = ps.velocity.data();
  Vec3* __restrict w = ps.angular_velocity.data();
  const Vec3* __restrict f = ps.force.data();
  const Vec3* __restrict fe = ps.external_force.data();
  const Vec3* __restrict t = ps.torque.data();
  const Vec3* __restrict xb = x_build.data();
  const bool track = par.contacts && !x_build.empty();
  const std::uint32_t* __restrict flags = ps.flags.data();
  const double* __restrict im = inv_mass.data();
  const double* __restrict iI = inv_inertia.data();
  const int nt = n >= kParallelMin ? thread_count() : 1;
  double md2_t[64];  // per thread; max is exact, so the order of joining does not matter
  ensure_ownership(nt);
  for_owned(nt, [&](std::size_t i0, std::size_t i1, int th) {
    double md2 = 0.0;
    for (std::size_t i = i0; i < i1; ++i) {
      if (flags[i] & kFrozen) continue;
      if constexpr (kExternal) v[i] += hdt * (im[i] * (f[i] + fe[i]) + g);
      else v[i] += hdt * (im[i] * f[i] + g);
      if constexpr (kRotation) w[i] += (hdt * iI[i]) * t[i];
      x[i] += dt * v[i];
      if (track) md2 = std::max(md2, norm2(x[i] - xb[i]));
    }
    md2_t[th] = md2;
  });
  for (int th = 0; th < nt; ++th) max_disp2 = std::max(max_disp2, md2_t[th]);
}

template <bool kExternal, bool kRotation>
void DemEngine::finish_kick() {
  const std::size_t n = ps.size();
  const double hdt = 0.5 * par.dt;
  const Vec3 g = par.gravity;
  Vec3* __restrict v = ps.velocity.data();
  Vec3* __restrict w = ps.angular_velocity.data();
  const Vec3* __restrict f = ps.force.data();
  const Vec3* __restrict fe = ps.external_force.data();
  const Vec3* __restrict t = ps.torque.data();
  const std::uint32_t* __restrict flags = ps.flags.data();
  const double* __restrict im = inv_mass.data();
  const double* __restrict iI = inv_inertia.data();
  const int nt = n >= kParallelMin ? thread_count() : 1;
  ensure_ownership(nt);
  for_owned(nt, [&](std::size_t i0, std::size_t i1, int) {
    for (std::size_t i = i0; i < i1; ++i) {
      if (flags[i] & kFrozen) continue;
      if constexpr (kExternal) v[i] += hdt * (im[i] * (f[i] + fe[i]) + g);
      else v[i] += hdt * (im[i] * f[i] + g);
      if constexpr (kRotation) w[i] += (hdt * iI[i]) * t[i];
    }
  });
}

template <class Law>
void DemEngine::energies(const Law& law, Diagnostics& d) const {
  const std::size_t n = ps.size();
  for (std::size_t i = 0; i < n && have_history; ++i)
    for (std::uint32_t k = nb_start[i]; k < nb_start[i + 1]; ++k) {
      const std::uint32_t j = nb_j[k];
      const double rs = radius[i] + radius[j];
      const double r = norm(ps.position[i] - ps.position[j]);
      if (r >= rs) continue;
      const double delta = rs - r;
      const double Reff = radius[i] * radius[j] / rs, meff = ps.mass[i] * ps.mass[j] / (ps.mass[i] + ps.mass[j]);
      const PairMaterial& pm = pair_pp[ps.class_index[i] * nclass + ps.class_index[j]];
      ++d.contacts_particle;
      d.max_overlap = std::max(d.max_overlap, delta);
      d.elastic_normal += law.normal_energy(pm, Reff, meff, delta);
      d.elastic_tangential += 0.5 * law(pm, Reff, meff, delta).kt * norm2(nb_shear[k]);
    }
  for (std::size_t wl = 0; wl < par.walls.size(); ++wl) {
    const Plane& P = par.walls[wl];
    for (std::size_t i = 0; i < n; ++i) {
      const double delta = radius[i] - dot(ps.position[i] - P.point, P.normal);
      if (delta <= 0.0) continue;
      const PairMaterial& pm = pair_pw[ps.class_index[i]];
      ++d.contacts_wall;
      d.max_overlap = std::max(d.max_overlap, delta);
      d.elastic_normal += law.normal_energy(pm, radius[i], ps.mass[i], delta);
      d.elastic_tangential += 0.5 * law(pm, radius[i], ps.mass[i], delta).kt * norm2(wall_shear[wl * n + i]);
    }
  }
}

// ------------------------------------------------------------------------------------------------

DemSystem::DemSystem(ParticleSet particles, DemParameters parameters)
    : engine_(std::make_unique<DemEngine>(std::move(particles), std::move(parameters))) {
  check_time_step();
}
DemSystem::~DemSystem() = default;
DemSystem::DemSystem(DemSystem&&) noexcept = default;
DemSystem& DemSystem::operator=(DemSystem&&) noexcept = default;

const DemParameters& DemSystem::parameters() const { return engine_->par; }

TimeStepLimits DemSystem::time_step_limits() const {
  engine_->compute_limits();
  return engine_->limits;
}

void DemSystem::check_time_step() const {
  const TimeStepLimits L = time_step_limits();
  if (L.dt_over_rayleigh() > kMaxDtOverRayleigh && !engine_->par.allow_unstable_dt) {
    std::ostringstream os;
    os.precision(4);
    os << "DEM time step dt = " << L.dt << " s exceeds " << kMaxDtOverRayleigh
       << " of the Rayleigh time t_R = " << L.rayleigh_time << " s (dt/t_R = " << L.dt_over_rayleigh()
       << " > " << kMaxDtOverRayleigh << "); use dt <= " << kMaxDtOverRayleigh * L.rayleigh_time
       << " s (time.dt_dem) or set time.allow_unstable_dt = true";
    throw StabilityError(os.str());
  }
}

void DemSystem::add_force_hook(ForceHook hook) {
  engine_->hooks.push_back(std::move(hook));
  engine_->forces_valid = false;
}

void DemSystem::step() { engine_->step(); }
void DemSystem::advance(long n) {
  for (long k = 0; k < n; ++k) engine_->step();
}
double DemSystem::time() const { return engine_->time; }
long DemSystem::step_count() const { return engine_->steps; }
const ParticleSet& DemSystem::particles() const { return engine_->ps; }
ParticleSet& DemSystem::mutable_particles() { return engine_->ps; }

void DemSystem::enable_external_forces(bool on) { engine_->external = on; }

void DemSystem::particles_moved() {
  DemEngine& e = *engine_;
  e.ps.check_consistent();
  const std::size_t n = e.ps.size();
  // Same particle count: keep the contact history (the rebuild carries it over). Otherwise the
  // old list no longer matches the particles and the history starts afresh.
  const bool same = e.radius.size() == n && e.wall_shear.size() == e.par.walls.size() * n;
  std::vector<Vec3> ws = same ? e.wall_shear : std::vector<Vec3>{};
  const bool had = e.have_history && same;
  e.refresh_derived();
  if (same) e.wall_shear = std::move(ws);
  e.have_history = had;
  if (e.par.contacts) e.build_lists();
  e.forces_valid = false;
}

Diagnostics DemSystem::diagnostics() const {
  const DemEngine& e = *engine_;
  const ParticleSet& ps = e.ps;
  Diagnostics d;
  d.time = e.time;
  d.step = e.steps;
  d.bed_height = ps.empty() ? 0.0 : -1e308;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double v2 = norm2(ps.velocity[i]);
    d.kinetic_translational += 0.5 * ps.mass[i] * v2;
    d.kinetic_rotational += 0.5 * ps.inertia[i] * norm2(ps.angular_velocity[i]);
    d.potential_gravity -= ps.mass[i] * dot(e.par.gravity, ps.position[i]);
    d.max_speed = std::max(d.max_speed, std::sqrt(v2));
    d.bed_height = std::max(d.bed_height, ps.position[i].z + e.radius[i]);
  }
  if (e.par.model == ContactModel::hertz_mindlin) e.energies(HertzLaw{}, d);
  else e.energies(LinearLaw{e.par.characteristic_velocity}, d);
  d.coordination = ps.empty() ? 0.0 : 2.0 * static_cast<double>(d.contacts_particle) / static_cast<double>(ps.size());
  d.neighbour_builds = e.builds;
  d.contact_evaluations = e.contact_evals;
  d.sorts = e.sorts;
  d.large_overlaps = e.large;
  return d;
}

const LargeOverlaps& DemSystem::large_overlaps() const { return engine_->large; }

std::array<double, 2> DemSystem::pair_contact(std::int64_t id_a, std::int64_t id_b) const {
  const DemEngine& e = *engine_;
  const ParticleSet& ps = e.ps;
  std::size_t a = ps.size(), b = ps.size();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.id[i] == id_a) a = i;
    if (ps.id[i] == id_b) b = i;
  }
  HOTBED_VERIFY(a < ps.size() && b < ps.size() && a != b, "pair_contact: ids " << id_a << ", " << id_b << " not found");
  const Vec3 dvec = ps.position[a] - ps.position[b];
  const double r = norm(dvec), rs = e.radius[a] + e.radius[b];
  if (r >= rs) return {0.0, 0.0};
  const double delta = rs - r;
  const Vec3 en = (1.0 / r) * dvec;
  const double vn = dot(ps.velocity[a] - ps.velocity[b], en);
  const double Reff = e.radius[a] * e.radius[b] / rs, meff = ps.mass[a] * ps.mass[b] / (ps.mass[a] + ps.mass[b]);
  const PairMaterial& pm = e.pair_pp[ps.class_index[a] * e.nclass + ps.class_index[b]];
  const ContactCoefficients c = e.par.model == ContactModel::hertz_mindlin
                                    ? HertzLaw{}(pm, Reff, meff, delta)
                                    : LinearLaw{e.par.characteristic_velocity}(pm, Reff, meff, delta);
  return {delta, c.kn * delta - c.gn * vn};
}

// ---- checkpoints ------------------------------------------------------------------------------

void DemSystem::save(BinaryWriter& w) const {
  const DemEngine& e = *engine_;
  w.tag("dem ");
  w.put<std::uint64_t>(e.ps.size());
  w.put<std::uint64_t>(e.par.walls.size());
  w.put(e.time);
  w.put(e.steps);
  w.put_vector(e.nb_start);
  w.put_vector(e.nb_j);
  w.put_vector(e.nb_shear);
  w.put_vector(e.nb_touch);
  w.put_vector(e.x_build);
  w.put_vector(e.wall_start);
  w.put_vector(e.wall_i);
  w.put_vector(e.wall_shear);
  w.put_bool(e.lists_valid);
  w.put_bool(e.forces_valid);
  w.put_bool(e.have_history);
  w.put(e.contact_evals);
  w.put(e.builds);
  w.put(e.sorts);
  w.put(e.last_sort_step);
  w.put(e.contacts_pp);
  w.put(e.contacts_w);
  w.put(e.max_disp2);
  const LargeOverlaps& L = e.large;
  w.put(L.count);
  w.put(L.first_time);
  w.put(L.first_step);
  w.put(L.worst_fraction);
  w.put(L.worst_overlap);
  w.put(L.worst_time);
  w.put(L.worst_step);
  w.put(L.id_a);
  w.put(L.id_b);
  w.put_string(L.wall);
}

void DemSystem::restore(BinaryReader& r) {
  DemEngine& e = *engine_;
  r.tag("dem ");
  const std::size_t n = e.ps.size(), nw = e.par.walls.size();
  const auto n_saved = r.get<std::uint64_t>(), nw_saved = r.get<std::uint64_t>();
  if (n_saved != n) r.fail("the DEM state is for " + std::to_string(n_saved) + " particles, the particles are " + std::to_string(n));
  if (nw_saved != nw) r.fail("the DEM state is for " + std::to_string(nw_saved) + " walls, the scene has " + std::to_string(nw));
  DemEngine t(e);  // restored into a copy: e stays as it was if the data do not fit
  t.time = r.get<double>();
  t.steps = r.get<long>();
  r.get_vector_any(t.nb_start, "neighbour list rows", n + 1);
  r.get_vector_any(t.nb_j, "neighbour list");
  r.get_vector(t.nb_shear, t.nb_j.size(), "tangential contact history");
  r.get_vector(t.nb_touch, t.nb_j.size(), "contact flags");
  r.get_vector_any(t.x_build, "positions at the last list build", n);
  r.get_vector_any(t.wall_start, "wall candidate rows", nw + 1);
  r.get_vector_any(t.wall_i, "wall candidates");
  r.get_vector(t.wall_shear, nw * n, "wall contact history");
  t.lists_valid = r.get_bool();
  t.forces_valid = r.get_bool();
  t.have_history = r.get_bool();
  t.contact_evals = r.get<long>();
  t.builds = r.get<long>();
  t.sorts = r.get<long>();
  t.last_sort_step = r.get<long>();
  t.contacts_pp = r.get<long>();
  t.contacts_w = r.get<long>();
  t.max_disp2 = r.get<double>();
  LargeOverlaps& L = t.large;
  L.count = r.get<long>();
  L.first_time = r.get<double>();
  L.first_step = r.get<long>();
  L.worst_fraction = r.get<double>();
  L.worst_overlap = r.get<double>();
  L.worst_time = r.get<double>();
  L.worst_step = r.get<long>();
  L.id_a = r.get<std::int64_t>();
  L.id_b = r.get<std::int64_t>();
  L.wall = r.get_string(4096);
  // The lists must index these particles: rows of a half list (i < j < n), ascending offsets.
  if (!t.nb_start.empty()) {
    if (t.nb_start.size() != n + 1 || t.nb_start[0] != 0 || t.nb_start[n] != t.nb_j.size())
      r.fail("the neighbour list rows do not match the list");
    // Every row first (ascending offsets ending at the list's length keep each row inside it),
    // then the entries: a later row that descends must not let an earlier one read past the end.
    for (std::size_t i = 0; i < n; ++i)
      if (t.nb_start[i + 1] < t.nb_start[i]) r.fail("the neighbour list rows are not ascending");
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = t.nb_start[i]; k < t.nb_start[i + 1]; ++k)
        if (t.nb_j[k] <= i || t.nb_j[k] >= n) r.fail("a neighbour list entry is out of range");
  } else if (!t.nb_j.empty()) {
    r.fail("a neighbour list without rows");
  }
  for (std::uint8_t b : t.nb_touch)
    if (b > 1) r.fail("a contact flag is neither 0 nor 1");
  if (!t.wall_start.empty()) {
    if (t.wall_start.size() != nw + 1 || t.wall_start[0] != 0 || t.wall_start[nw] != t.wall_i.size())
      r.fail("the wall candidate rows do not match the candidates");
    for (std::size_t w = 0; w < nw; ++w)
      if (t.wall_start[w + 1] < t.wall_start[w]) r.fail("the wall candidate rows are not ascending");
    for (std::uint32_t i : t.wall_i)
      if (i >= n) r.fail("a wall candidate is out of range");
  } else if (!t.wall_i.empty()) {
    r.fail("wall candidates without rows");
  }
  if ((t.lists_valid || t.have_history) && (t.nb_start.size() != n + 1 || t.wall_start.size() != nw + 1 ||
                                            t.x_build.size() != n))
    r.fail("the neighbour lists are marked valid but are incomplete");
  if (!t.x_build.empty() && t.x_build.size() != n) r.fail("positions of the last list build for a different particle count");
  t.index_lists();
  e = std::move(t);
}

}  // namespace hotbed::dem
