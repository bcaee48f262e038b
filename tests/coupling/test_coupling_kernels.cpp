// Coupling kernels (lib/coupling/kernel.h): what a particle gives to the grid is exactly what it
// has, and interpolation back is the transpose of spreading.
//   * conservation for every kernel, on a grid with walls, one periodic in x and a 2-D one
//     (ny = 1): weights >= 0 summing to 1 per particle (cells; faces of every coupled axis, only
//     on the faces the gas solves), scattered volume and momentum equal to the particle sums,
//     gather == scatter^T for cells and faces;
//   * the layering trap: a simple cubic lattice whose planes fall on cell faces gives, with the
//     centroid kernel, a porosity that alternates layer by layer; trilinear and satellite do not.
#define BOOST_TEST_MODULE coupling_kernels
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/coupling/kernel.h"
#include "lib/dem/vec3.h"
#include "lib/grid/grid.h"

using hotbed::coupling::KernelType;
using hotbed::coupling::ParticleGridMap;
using hotbed::coupling::Stencil;
using hotbed::dem::Vec3;
using hotbed::grid::Axis;
using hotbed::grid::Field;
using hotbed::grid::Grid;
using hotbed::grid::Location;

namespace {

const std::array<KernelType, 3> kKernels = {KernelType::centroid, KernelType::trilinear, KernelType::satellite};

struct GridCase {
  std::string name;
  Grid grid;
  std::array<bool, 3> periodic;
};

// Non-cubic cells (1, 1.2, 1.5 mm) and an origin away from 0, so that an axis mix-up or a missing
// origin shift shows.
std::vector<GridCase> grid_cases() {
  const std::array<double, 3> size{5.0e-3, 4.8e-3, 9.0e-3}, origin{-1.0e-3, 0.5e-3, 2.0e-3};
  return {
      {"walls", Grid({5, 4, 6}, size, origin), {false, false, false}},
      {"periodic_x", Grid({5, 4, 6}, size, origin), {true, false, false}},
      {"two_d_walls", Grid({5, 1, 6}, size, origin), {false, false, false}},
  };
}

struct Particles {
  std::vector<Vec3> x;
  std::vector<double> d;
};

double& comp(Vec3& v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

// Random particles (fixed seed) of diameters 0.4-0.9 mm: a third anywhere inside, a third touching
// one or more walls (on a periodic axis: within a radius of, or exactly on, the boundary), a third
// within half a diameter of an interior cell face (some exactly on it), plus a few exactly on cell
// centres and in corners.
Particles random_particles(const GridCase& gc, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const Grid& g = gc.grid;
  const auto& o = g.origin();
  const auto& L = g.size();
  Particles P;
  for (std::size_t p = 0; p < n; ++p) {
    const double d = 0.4e-3 + 0.5e-3 * U(rng), r = 0.5 * d;
    Vec3 x;
    for (int a = 0; a < 3; ++a) {  // start anywhere inside (touching no wall)
      const double lo = o[a] + r, hi = o[a] + L[a] - r;
      comp(x, a) = lo < hi ? lo + (hi - lo) * U(rng) : o[a] + 0.5 * L[a];
    }
    const int kind = static_cast<int>(p % 5);
    const int a = static_cast<int>(rng() % 3);
    const int n_a = g.cells()[a];
    const bool hi_side = rng() % 2 == 1;
    const double lo_a = o[a], hi_a = o[a] + L[a];
    if (kind == 1 || kind == 4) {  // at a boundary of axis a (kind 4: of all three axes, a corner)
      for (int b = 0; b < 3; ++b) {
        if (kind == 1 && b != a) continue;
        const double lo_b = o[b], hi_b = o[b] + L[b];
        const bool hs = b == a ? hi_side : rng() % 2 == 1;
        if (gc.periodic[b]) {
          const double t = (p % 7 == 0) ? 0.0 : r * U(rng);  // exactly on the boundary, or within r of it
          comp(x, b) = hs ? hi_b - t : lo_b + t;
        } else {
          comp(x, b) = hs ? hi_b - r : lo_b + r;  // touching the wall
        }
      }
    } else if (kind == 2 && n_a >= 2) {  // within half a diameter of an interior face of axis a
      const int f = 1 + static_cast<int>(rng() % static_cast<unsigned>(n_a - 1));
      const double t = (p % 3 == 0) ? 0.0 : r * (2.0 * U(rng) - 1.0);
      comp(x, a) = std::min(std::max(g.face(static_cast<Axis>(a), f) + t, lo_a + r), hi_a - r);
    } else if (kind == 3 && p % 2 == 0) {  // exactly on a cell centre
      const auto c = g.locate({x.x, x.y, x.z});
      for (int b = 0; b < 3; ++b) {
        const double cc = g.center(static_cast<Axis>(b), c[b]);
        if (cc - r >= o[b] && cc + r <= o[b] + L[b]) comp(x, b) = cc;
      }
    }
    P.x.push_back(x);
    P.d.push_back(d);
  }
  return P;
}

// Along-axis index of flat index `f` of a field with extent e.
int along(std::size_t f, const std::array<int, 3>& e, int a) {
  const int i = static_cast<int>(f % e[0]), j = static_cast<int>((f / e[0]) % e[1]), k = static_cast<int>(f / (static_cast<std::size_t>(e[0]) * e[1]));
  return a == 0 ? i : a == 1 ? j : k;
}

// The faces of axis a whose velocity the gas solves: interior faces, and faces 0..n-1 of a periodic axis.
bool solved_face(const GridCase& gc, int a, int q) {
  const int n = gc.grid.cells()[a];
  return gc.periodic[a] ? q < n : (q > 0 && q < n);
}

bool coupled_axis(const GridCase& gc, int a) { return gc.periodic[a] || gc.grid.cells()[a] >= 2; }

void check_stencil(const Stencil& st, std::size_t n, std::size_t lattice_size, const std::array<int, 3>& e, int axis,
                   const GridCase& gc, bool expect_weights) {
  BOOST_REQUIRE_EQUAL(st.start.size(), n + 1);
  std::size_t bad_sign = 0, bad_sum = 0, bad_index = 0, bad_empty = 0;
  double worst_sum = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    double s = 0.0;
    for (std::uint32_t k = st.start[p]; k < st.start[p + 1]; ++k) {
      if (!(st.weight[k] >= 0.0)) ++bad_sign;
      s += st.weight[k];
      if (st.index[k] >= lattice_size) ++bad_index;
      else if (axis >= 0 && !solved_face(gc, axis, along(st.index[k], e, axis))) ++bad_index;
    }
    if (expect_weights) {
      worst_sum = std::max(worst_sum, std::fabs(s - 1.0));
      if (std::fabs(s - 1.0) > 1e-14) ++bad_sum;
    } else if (st.start[p + 1] != st.start[p]) {
      ++bad_empty;
    }
  }
  BOOST_TEST(bad_sign == 0u);
  BOOST_TEST(bad_sum == 0u, "worst |sum w - 1| = " << worst_sum);
  BOOST_TEST(bad_index == 0u, "weights on faces the gas does not solve, or outside the lattice");
  BOOST_TEST(bad_empty == 0u, "an axis with one cell and walls must have an empty stencil");
}

}  // namespace

// 1. Conservation and transpose, every kernel, every grid case.
BOOST_AUTO_TEST_CASE(kernels_conserve_volume_and_momentum_and_gather_is_the_transpose) {
  const std::size_t N = 500;
  for (const auto& gc : grid_cases())
    for (KernelType kt : kKernels) {
      BOOST_TEST_CONTEXT("grid " << gc.name << ", kernel " << hotbed::coupling::to_string(kt)) {
        const Grid& g = gc.grid;
        const Particles P = random_particles(gc, N, 20240607u);
        ParticleGridMap map(g, kt, gc.periodic);
        map.update(P.x, P.d);
        BOOST_REQUIRE_EQUAL(map.particles(), N);

        // weights: >= 0, sum 1, only on cells / solved faces
        check_stencil(map.cells(), N, g.count(Location::cell), g.extent(Location::cell), -1, gc, true);
        for (int a = 0; a < 3; ++a) {
          const Location loc = hotbed::grid::face_location(static_cast<Axis>(a));
          BOOST_TEST_CONTEXT("faces of axis " << a) {
            check_stencil(map.faces(a), N, g.count(loc), g.extent(loc), a, gc, coupled_axis(gc, a));
            BOOST_TEST(map.axis_coupled(a) == coupled_axis(gc, a));
          }
        }

        // volume: sum over cells of the scattered volumes == sum of particle volumes
        std::vector<double> V(N);
        double Vsum = 0.0;
        for (std::size_t p = 0; p < N; ++p) Vsum += V[p] = std::numbers::pi * P.d[p] * P.d[p] * P.d[p] / 6.0;
        Field solid(g, Location::cell, 0.0);
        map.scatter_cells(V, solid);
        double Vgrid = 0.0;
        for (double v : solid.data()) Vgrid += v;
        BOOST_TEST(std::fabs(Vgrid - Vsum) <= 1e-12 * Vsum, "scattered " << Vgrid << " vs " << Vsum << " m^3");
        BOOST_TEST(solid.min() >= 0.0);

        std::mt19937_64 rng(99);
        std::uniform_real_distribution<double> S(-1.0, 1.0);
        // momentum: m_p v_p,a scattered to the faces of axis a and summed over the solved faces
        for (int a = 0; a < 3; ++a) {
          BOOST_TEST_CONTEXT("momentum along axis " << a) {
            const Location loc = hotbed::grid::face_location(static_cast<Axis>(a));
            std::vector<double> mv(N);
            double sum = 0.0, sum_abs = 0.0;
            for (std::size_t p = 0; p < N; ++p) {
              mv[p] = 667.0 * V[p] * 0.3 * S(rng);
              sum += mv[p];
              sum_abs += std::fabs(mv[p]);
            }
            Field f(g, loc, 0.0);
            map.scatter_faces(a, mv, f);
            const auto e = f.extent();
            double grid_sum = 0.0, off_solved = 0.0, wrap_mismatch = 0.0;
            const int n = g.cells()[a];
            for (std::size_t q = 0; q < f.size(); ++q) {
              const int c = along(q, e, a);
              if (solved_face(gc, a, c)) grid_sum += f[q];
              else if (gc.periodic[a]) wrap_mismatch = std::max(wrap_mismatch, std::fabs(f[q] - f[q - static_cast<std::size_t>(n) * (a == 0 ? 1 : a == 1 ? e[0] : e[0] * e[1])]));
              else off_solved = std::max(off_solved, std::fabs(f[q]));
            }
            if (coupled_axis(gc, a)) {
              BOOST_TEST(std::fabs(grid_sum - sum) <= 1e-12 * sum_abs, "faces " << grid_sum << " vs particles " << sum);
            } else {
              BOOST_TEST(grid_sum == 0.0);  // empty axis: the gas receives nothing (walls take it)
            }
            BOOST_TEST(off_solved == 0.0, "boundary faces received " << off_solved);
            BOOST_TEST(wrap_mismatch == 0.0, "periodic face n differs from face 0 by " << wrap_mismatch);
          }
        }

        // gather == scatter^T: sum_p a_p gather(F)_p == sum_c scatter(a)_c F_c
        std::vector<double> amp(N);
        double amp_abs = 0.0;
        for (auto& v : amp) amp_abs += std::fabs(v = S(rng));
        {
          Field F(g, Location::cell), sa(g, Location::cell, 0.0);
          for (auto& v : F.data()) v = S(rng);
          map.scatter_cells(amp, sa);
          std::vector<double> gF;
          map.gather_cells(F, gF);
          BOOST_REQUIRE_EQUAL(gF.size(), N);
          double lhs = 0.0, rhs = 0.0, single = 0.0;
          for (std::size_t p = 0; p < N; ++p) {
            lhs += amp[p] * gF[p];
            single = std::max(single, std::fabs(gF[p] - map.gather_cell(p, F)));
          }
          for (std::size_t c = 0; c < F.size(); ++c) rhs += sa[c] * F[c];
          BOOST_TEST(std::fabs(lhs - rhs) <= 1e-13 * amp_abs, "cells: " << lhs << " vs " << rhs);
          BOOST_TEST(single == 0.0);
          // partition of unity: a constant field is gathered exactly
          Field one(g, Location::cell, 1.0);
          map.gather_cells(one, gF);
          double worst = 0.0;
          for (double v : gF) worst = std::max(worst, std::fabs(v - 1.0));
          BOOST_TEST(worst <= 1e-14);
        }
        for (int a = 0; a < 3; ++a) {
          BOOST_TEST_CONTEXT("transpose on faces of axis " << a) {
            const Location loc = hotbed::grid::face_location(static_cast<Axis>(a));
            Field F(g, loc), sa(g, loc, 0.0);
            for (auto& v : F.data()) v = S(rng);
            map.scatter_faces(a, amp, sa);
            std::vector<double> gF;
            map.gather_faces(a, F, gF);
            BOOST_REQUIRE_EQUAL(gF.size(), N);
            double lhs = 0.0, rhs = 0.0, single = 0.0;
            for (std::size_t p = 0; p < N; ++p) {
              lhs += amp[p] * gF[p];
              single = std::max(single, std::fabs(gF[p] - map.gather_face(a, p, F)));
            }
            const auto e = F.extent();
            for (std::size_t q = 0; q < F.size(); ++q)
              if (solved_face(gc, a, along(q, e, a))) rhs += sa[q] * F[q];
            BOOST_TEST(std::fabs(lhs - rhs) <= 1e-13 * amp_abs, "faces: " << lhs << " vs " << rhs);
            BOOST_TEST(single == 0.0);
          }
        }
      }
    }
}

// Centres outside the box (beyond half a diameter) on a wall axis are refused; on a periodic axis
// they wrap.
BOOST_AUTO_TEST_CASE(particle_outside_a_wall_axis_is_refused_but_wraps_on_a_periodic_axis) {
  const Grid g({4, 4, 4}, {4e-3, 4e-3, 4e-3});
  const std::vector<double> d{1e-3};
  ParticleGridMap walls(g, KernelType::trilinear, {false, false, false});
  BOOST_CHECK_THROW(walls.update({Vec3{-0.6e-3, 2e-3, 2e-3}}, d), hotbed::Error);
  ParticleGridMap per(g, KernelType::trilinear, {true, false, false});
  per.update({Vec3{-0.6e-3, 2e-3, 2e-3}}, d);
  double s = 0.0;
  for (double w : per.cells().weight) s += w;
  BOOST_TEST(s == 1.0, boost::test_tools::tolerance(1e-14));
}

// 2. The layering trap. A simple cubic lattice of spacing a = 1 mm (d = 0.995 mm) fills the box
// 8 x 8 x 20 mm: 8 x 8 x 20 sites at (i + 1/2) a, written as lib/dem/arrangement writes them. The
// grid has 2.5 mm cells along z, so the lattice planes z = 2.5, 7.5, 12.5, 17.5 mm lie on cell
// faces (every 5 mm) and a cell holds alternately 2 or 3 whole planes with the centroid kernel.
// (Horizontally the cells are 2 mm: an 8 mm box does not divide into 2.5 mm cells, and 4 x 4
// columns change no plane average.) The true porosity is 1 - pi/6 (0.995)^3 = 0.484216. The
// paper's bubbling scene starts in exactly this state (1 mm lattice from z = 0, 2.5 mm cells).
namespace {
const double kA = 1.0e-3, kD = 0.995e-3;
const Grid& trap_grid() {
  static const Grid g({4, 4, 8}, {8e-3, 8e-3, 20e-3});
  return g;
}
double trap_eps_true() { return 1.0 - std::numbers::pi / 6.0 * std::pow(kD / kA, 3); }

// Plane-averaged porosity of each z layer of cells.
std::vector<double> trap_layers(KernelType kt, double smoothing = 0.0) {
  const Grid& g = trap_grid();
  std::vector<Vec3> x;
  for (int k = 0; k < 20; ++k)
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) x.push_back({i * kA + kA / 2, j * kA + kA / 2, k * kA + kA / 2});
  const std::vector<double> dv(x.size(), kD);
  const std::vector<double> V(x.size(), std::numbers::pi * kD * kD * kD / 6.0);
  ParticleGridMap map(g, kt, {false, false, false}, smoothing);
  map.update(x, dv);
  Field solid(g, Location::cell, 0.0);
  map.scatter_cells(V, solid);
  const double layer_volume = g.cell_volume() * g.nx() * g.ny();
  std::vector<double> eps(g.nz(), 1.0);
  for (int k = 0; k < g.nz(); ++k) {
    double s = 0.0;
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) s += solid(i, j, k);
    eps[k] = 1.0 - s / layer_volume;
  }
  std::ostringstream os;
  os.precision(4);
  for (double e : eps) os << " " << e;
  BOOST_TEST_MESSAGE("layer porosity, " << hotbed::coupling::to_string(kt) << ":" << os.str());
  return eps;
}

// max |eps_k - eps_true| over the interior layers k = 1 .. nz-2.
double interior_deviation(const std::vector<double>& e) {
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < e.size(); ++k) worst = std::max(worst, std::fabs(e[k] - trap_eps_true()));
  return worst;
}
}  // namespace

BOOST_AUTO_TEST_CASE(layering_trap_centroid_alternates) {
  BOOST_TEST(trap_eps_true() == 0.484216, boost::test_tools::tolerance(1e-6));
  // Measured: 0.5874 (2 planes) and 0.3811 (3 planes), alternating from the bottom cell up; exactly
  // 1 - 0.515784 * {2, 3} / 2.5 (the plane on a face goes to the upper cell: lround of s = j + 1/2).
  const auto c = trap_layers(KernelType::centroid);
  const double cmin = *std::min_element(c.begin(), c.end()), cmax = *std::max_element(c.begin(), c.end());
  BOOST_TEST_MESSAGE("centroid: min " << cmin << ", max " << cmax << " (true " << trap_eps_true() << ")");
  BOOST_TEST(cmin < 0.40);
  BOOST_TEST(cmax > 0.57);
  for (std::size_t k = 1; k + 1 < c.size(); ++k)  // strictly alternating: every interior layer is a local extremum
    BOOST_TEST((c[k] - c[k - 1]) * (c[k + 1] - c[k]) < 0.0, "layer " << k);
}

BOOST_AUTO_TEST_CASE(layering_trap_trilinear_is_exact_in_the_interior) {
  // Measured: max |eps - 0.484216| = 2.2e-16 over layers 1-6 (every layer, walls included, reads
  // 0.4842): the hat weights of the five planes around a cell centre, 0.1 + 0.5 + 0.9 + 0.7 + 0.3 (or
  // mirrored), sum to exactly 2.5 planes per cell. Asserted: 1e-9.
  const double worst = interior_deviation(trap_layers(KernelType::trilinear));
  BOOST_TEST_MESSAGE("trilinear: max |eps - eps_true| over interior layers = " << worst);
  BOOST_TEST(worst < 1e-9);
}

// The 19 satellite points sit on three planes z - d/3, z, z + d/3 carrying 5/19, 9/19, 5/19 of the
// volume, each put in its nearest cell. With the particle centres on a cell face the middle plane
// lies on the face: the kernel shares such a point half and half (lib/coupling/kernel.cpp). Before
// that rule the 9/19 all went to the upper cell and the layering came back at 9/19 of the
// centroid's amplitude (measured 0.5331 / 0.4354, max |eps - 0.484216| = 0.0489). Measured now:
// 7.8e-16 in every layer. Asserted: the band of a smooth kernel, 0.02, and at least twice better
// than the centroid.
BOOST_AUTO_TEST_CASE(layering_trap_satellite_stays_near_the_true_porosity) {
  const auto s = trap_layers(KernelType::satellite);
  const auto c = trap_layers(KernelType::centroid);
  const double worst = interior_deviation(s);
  BOOST_TEST_MESSAGE("satellite: max |eps - eps_true| over interior layers = " << worst);
  // Always asserted: the satellite kernel is at least better than the centroid (amplitude ratio 9/19).
  BOOST_TEST(worst < 0.5 * interior_deviation(c));
  BOOST_TEST(worst < 0.02);
}

// Diffusion smoothing (coupling.smoothing_length): every scatter and gather of the map passes
// through m explicit diffusion passes that conserve the sum and are symmetric, so conservation and
// the transpose property hold as without it, and a smoothing length of one cell flattens the
// centroid kernel's layering on the paper's lattice. Measured: centroid alternation 0.103 -> 0.014
// with L = 2.5 mm (m = 8 passes); conservation 1e-15; transpose 1e-16 (relative).
BOOST_AUTO_TEST_CASE(smoothing_conserves_and_stays_the_transpose) {
  for (const auto& gc : grid_cases()) {
    const Particles P = random_particles(gc, 300, 11u);
    ParticleGridMap map(gc.grid, KernelType::trilinear, gc.periodic, 1.5e-3);
    BOOST_TEST(map.smoothing_passes() > 0);
    map.update(P.x, P.d);
    std::vector<double> a(P.x.size());
    double total = 0.0;
    for (std::size_t p = 0; p < a.size(); ++p) total += a[p] = 1.0 + 0.001 * static_cast<double>(p % 17);
    Field c(gc.grid, Location::cell, 0.0);
    map.scatter_cells(a, c);
    double sum = 0.0;
    for (double v : c.data()) sum += v;
    BOOST_TEST(std::fabs(sum / total - 1.0) < 1e-12, gc.name << ": cell sum " << sum << " vs " << total);
    // transpose: sum_p a_p gather(F)_p == sum_c scatter(a)_c F_c
    Field F(gc.grid, Location::cell, 0.0);
    for (std::size_t k = 0; k < F.size(); ++k) F[k] = std::sin(0.7 * static_cast<double>(k)) + 2.0;
    std::vector<double> gF;
    map.gather_cells(F, gF);
    double lhs = 0.0, rhs = 0.0;
    for (std::size_t p = 0; p < a.size(); ++p) lhs += a[p] * gF[p];
    for (std::size_t k = 0; k < F.size(); ++k) rhs += c[k] * F[k];
    BOOST_TEST(std::fabs(lhs - rhs) <= 1e-12 * std::fabs(rhs), gc.name << ": " << lhs << " vs " << rhs);
    for (int ax = 0; ax < 3; ++ax) {
      if (!map.axis_coupled(ax)) continue;
      Field f(gc.grid, hotbed::grid::face_location(static_cast<Axis>(ax)), 0.0);
      map.scatter_faces(ax, a, f);
      const auto e = f.extent();
      const int n = gc.grid.cells()[ax];
      double fs = 0.0;
      for (std::size_t k = 0; k < f.size(); ++k)
        if (along(k, e, ax) < n) fs += f[k];  // face n of a periodic axis is face 0 again
      BOOST_TEST(std::fabs(fs / total - 1.0) < 1e-12, gc.name << " faces " << ax << ": " << fs << " vs " << total);
    }
  }
}

BOOST_AUTO_TEST_CASE(smoothing_flattens_the_centroid_layering) {
  const double raw = interior_deviation(trap_layers(KernelType::centroid));
  const double smoothed = interior_deviation(trap_layers(KernelType::centroid, 2.5e-3));
  BOOST_TEST_MESSAGE("centroid layering: " << raw << " raw, " << smoothed << " with 2.5 mm smoothing");
  BOOST_TEST(smoothed < 0.2 * raw);
}
