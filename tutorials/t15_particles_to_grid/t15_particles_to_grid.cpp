// hotbed tutorial t15 — particles to grid: the porosity of paper Eq. 3 and the mapping kernel D.
//
// What it shows
//   The gas never sees a particle, only what the mapping kernel D of paper Eqs. 3 and 8 spreads
//   onto its cells: the porosity
//       eps_c = 1 - sum_p V_p D(x_c - x_p) / V_cell,      sum_c D(x_c - x_p) = 1 for every particle,
//   and, with the same weights, the drag and the heat. hotbed has three kernels (scene key
//   coupling.kernel; lib/coupling/kernel.h): centroid (all of a particle to the cell holding its
//   centre), trilinear (cloud-in-cell, the default) and satellite (19 points inside the sphere, each
//   to its cell). The tutorial builds the grid and the particles from a scene
//   (particles_to_grid.toml beside this file) and maps them with the library's ParticleGridMap:
//    1. conservation: sum_c (1 - eps_c) V_cell = sum_p V_p to round-off, every kernel, every grid;
//    2. one particle moved across a cell face: the share each kernel gives the cell ahead, against
//       the kernel's own formula and against the true share (the spherical cap beyond the face);
//    3. cell size against particle size: the scatter of porosity over the cells of a random packing
//       as the cells shrink to a particle diameter, beside that of independently placed particles;
//    4. the lattice trap: a simple cubic lattice of touching spheres has eps = 1 - pi/6 = 0.4764
//       everywhere, but a kernel sampling it on cells aliases the lattice: stripes. Three ratios of
//       cell size to lattice pitch (commensurate, the paper's 2.5, incommensurate), each kernel's
//       stripe amplitude against 1 - pi/6, and each cell's porosity against its analytic value
//       (counting lattice planes for the centroid and satellite kernels; the Poisson sum of the
//       hat function, in closed form, for trilinear).
//   Builds on: t00 (scene files), t07 (packing). A bridge to t08 (the coupling), with t14.
//
// Sample runs
//   t15_particles_to_grid                      all four parts; CSV and figures in t15-out/
//   t15_particles_to_grid --check              what CTest runs (the same): exit 1 on a failed check
//   t15_particles_to_grid --set arrangement.spacing=1.1e-3       a looser lattice
//   t15_particles_to_grid --set coupling.smoothing_length=2.5e-3 diffusion smoothing: the stripes go
//                                              (the analytic per-cell check is then skipped)
//
// Equations
//   porosity (Eq. 3)        eps_c = 1 - sum_p V_p w_pc / V_cell
//   true share beyond a face at distance s from the centre (cap of height R + s):
//                           f = (R + s)^2 (2R - s) / (4 R^3),  -R <= s <= R
//   lattice of pitch a, cells of h = r a, per axis "planes seen by cell i" N(i):
//     centroid:  the number of plane centres in [i h, (i+1) h)
//     trilinear: N = r + (1/r) [B(x) - B(x + r)/2 - B(x - r)/2],  B(y) = {y}^2 - {y} + 1/6
//                ({y} the fractional part, x the phase of the cell centre on the lattice):
//                the Poisson sum of the hat, sum_m sinc^2(m r) cos(2 pi m x), in closed form
//     eps_ijk = 1 - V_p N_x(i) N_y(j) N_z(k) / V_cell   (the lattice and these kernels factor by axis)
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/coupling/kernel.h"
#include "lib/dem/arrangement.h"
#include "lib/gas/gas_scene.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "tutorials/common/scene_cli.h"

using namespace hotbed;
using coupling::KernelType;

namespace {

// ---- Set up: a scene's grid and particles, mapped ---------------------------------------------------
// What the porosity effect does at the start of every step (lib/sim/simulation.cpp), with the
// library's own pieces: the grid of the scene, its particles, a ParticleGridMap with the chosen
// kernel (and the scene's smoothing), and the particles' volumes scattered to the cells.
struct Mapped {
  grid::Grid grid;
  grid::Field eps;            // porosity of every cell [-]
  double particle_volume = 0; // sum_p V_p [m^3]
  double mapped_volume = 0;   // sum_c (1 - eps_c) V_cell [m^3]
  std::size_t n = 0;
};

std::array<bool, 3> periodic_axes(const Scene& scene) {
  const char* lo[3] = {"boundary.x_min.type", "boundary.y_min.type", "boundary.z_min.type"};
  std::array<bool, 3> p{};
  for (int a = 0; a < 3; ++a) p[a] = scene.string(lo[a]) == "periodic";
  return p;
}

Mapped map_particles(const Scene& scene, KernelType kernel, const std::vector<dem::Vec3>* moved = nullptr) {
  dem::ParticleSet ps = dem::particles_from_scene(scene);
  if (moved) ps.position = *moved;
  Mapped m{gas::grid_from_scene(scene), {}, 0.0, 0.0, ps.size()};
  coupling::ParticleGridMap map(m.grid, kernel, periodic_axes(scene), scene.real("coupling.smoothing_length"));
  map.update(ps.position, ps.diameter);
  std::vector<double> V(ps.size());
  for (std::size_t p = 0; p < ps.size(); ++p) m.particle_volume += V[p] = ps.volume(p);
  grid::Field solid(m.grid, grid::Location::cell, 0.0);
  map.scatter_cells(V, solid);
  m.eps = grid::Field(m.grid, grid::Location::cell, 1.0);
  const double Vc = m.grid.cell_volume();
  for (std::size_t c = 0; c < solid.size(); ++c) {
    m.eps[c] = 1.0 - solid[c] / Vc;
    m.mapped_volume += solid[c];
  }
  return m;
}

Scene scene_with(const tutorials::SceneCli& cli, const std::vector<std::string>& part) {
  std::vector<std::string> sets = cli.sets;
  sets.insert(sets.end(), part.begin(), part.end());
  return Scene::from_file(cli.scene_file, sets);
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string cells_set(int nx, int ny, int nz) {
  return "grid.cells=[" + std::to_string(nx) + ", " + std::to_string(ny) + ", " + std::to_string(nz) + "]";
}

// ---- The analytic lattice -------------------------------------------------------------------------
// Planes of a lattice of pitch a from the wall, at (j + 1/2) a, j = 0 .. M-1 (the lattice
// arrangement's sites), and cells of size h = L / n. Everything in units of a.
double B2(double y) {
  const double f = y - std::floor(y);
  return f * f - f + 1.0 / 6.0;
}
// centroid (offset o = 0) and the satellite's shifted planes (o = +-d/3): how many plane points
// (j + 1/2) a + o lie in cell i; a point on a face counts half to each side (the satellite rule;
// the centroid puts it in the upper cell, lround of s = j + 1/2: `upper_on_face`).
double count_planes(int i, double h, double a, int M, double o, bool upper_on_face) {
  double n = 0.0;
  for (int j = 0; j < M; ++j) {
    const double s = ((j + 0.5) * a + o) / h;  // in cells
    const double k = std::floor(s), f = s - k;
    if (std::fabs(f) < 1e-9 || std::fabs(f - 1.0) < 1e-9) {  // on a face
      const long face = std::lround(s);
      if (upper_on_face) n += face == i ? 1.0 : 0.0;
      else n += (face == i || face == i + 1) ? 0.5 : 0.0;
    } else if (static_cast<long>(k) == i) {
      n += 1.0;
    }
  }
  return n;
}
// trilinear, an interior cell (its hat lies inside the lattice): the closed form of the header.
double hat_planes(int i, double h, double a) {
  const double r = h / a, x = ((i + 0.5) * h - 0.5 * a) / a;
  return r + (B2(x) - 0.5 * B2(x + r) - 0.5 * B2(x - r)) / r;
}

// The centroid's count once more, in closed form: the planes (j + 1/2) a in [i h, (i+1) h) number
// ceil((i+1) r - 1/2) - ceil(i r - 1/2), r = h / a (a plane on a face belongs to the upper cell).
// Over the interior cells of each axis it takes two values at most; the interior is a product of
// the axes' interior ranges, so the densest and the loosest interior cell are the products of the
// axes' extremes: the centroid's stripe amplitude in closed form.
double centroid_stripes(const grid::Grid& g, double a, double d, double eps_true) {
  const double h[3] = {g.dx(), g.dy(), g.dz()};
  double lo = 1.0, hi = 1.0;
  for (int ax = 0; ax < 3; ++ax) {
    const double r = h[ax] / a;
    double mn = 1e9, mx = -1e9;
    for (int i = 1; i < g.cells()[ax] - 1; ++i) {
      const double n = std::ceil((i + 1) * r - 0.5 - 1e-9) - std::ceil(i * r - 0.5 - 1e-9);
      mn = std::min(mn, n);
      mx = std::max(mx, n);
    }
    lo *= mn;
    hi *= mx;
  }
  const double Vp = std::numbers::pi * d * d * d / 6.0, Vc = g.cell_volume();
  return std::max(std::fabs(1.0 - Vp * hi / Vc - eps_true), std::fabs(1.0 - Vp * lo / Vc - eps_true));
}

// The analytic porosity of cell (i, j, k) of the lattice for a kernel.
double lattice_eps(KernelType kt, const std::array<int, 3>& c, const grid::Grid& g, double a, double d, const std::array<int, 3>& M) {
  const double Vp = std::numbers::pi * d * d * d / 6.0, Vc = g.cell_volume();
  const double h[3] = {g.dx(), g.dy(), g.dz()};
  if (kt == KernelType::trilinear) {
    double N = 1.0;
    for (int ax = 0; ax < 3; ++ax) N *= hat_planes(c[ax], h[ax], a);
    return 1.0 - Vp * N / Vc;
  }
  if (kt == KernelType::centroid) {
    double N = 1.0;
    for (int ax = 0; ax < 3; ++ax) N *= count_planes(c[ax], h[ax], a, M[ax], 0.0, true);
    return 1.0 - Vp * N / Vc;
  }
  // satellite: the 3 x 3 x 3 offsets (-d/3, 0, d/3) per axis without the 8 corners, 1/19 each
  double sum = 0.0;
  for (int oz = -1; oz <= 1; ++oz)
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        if (std::abs(ox) + std::abs(oy) + std::abs(oz) == 3) continue;
        const int o[3] = {ox, oy, oz};
        double N = 1.0;
        for (int ax = 0; ax < 3; ++ax) N *= count_planes(c[ax], h[ax], a, M[ax], o[ax] * d / 3.0, false);
        sum += N;
      }
  return 1.0 - Vp * sum / 19.0 / Vc;
}

bool interior(const grid::Grid& g, int i, int j, int k) {
  return i > 0 && j > 0 && k > 0 && i < g.nx() - 1 && j < g.ny() - 1 && k < g.nz() - 1;
}

// The true share of a sphere of radius R beyond a plane at distance s ahead of its centre.
double cap_share(double s, double R) {
  const double hc = std::clamp(R + s, 0.0, 2.0 * R);
  return hc * hc * (3.0 * R - hc) / (4.0 * R * R * R);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options --------------------------------------------------------------------------------
    CLI::App app{"t15: particles to grid, porosity (paper Eq. 3) and the mapping kernels"};
    tutorials::SceneCli cli;
    tutorials::add_scene_options(app, cli, T15_SCENE_FILE,
                                 "exit 1 unless volume is conserved (1e-12), the face crossing and every lattice cell "
                                 "follow their analytic values (1e-12) and the stripes are as predicted");
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t15", {});
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    const std::string output = cli.output.empty() ? scene.string("output.directory") : cli.output;
    make_directories(output);
    WallTimer wall;
    char line[400];
    bool ok = true;
    std::vector<KernelType> kernels;
    for (const auto& k : coupling::kernel_names()) kernels.push_back(coupling::parse_kernel(k));
    const double smoothing = scene.real("coupling.smoothing_length");

    // ---- 4 (first, it is the scene as it is): the lattice trap ------------------------------------
    const auto L = scene.reals("domain.size");
    const double a = scene.real("arrangement.spacing"), d = scene.real("particles.diameter");
    const double eps_true = 1.0 - std::numbers::pi / 6.0 * std::pow(d / a, 3);
    const auto c0 = scene.integers("grid.cells");
    // three grids: the scene's and, for its 20 x 10 x 20 mm box, the paper's 2.5 mm cells (h = 2.5 a on
    // the scene's 1 mm lattice) and 20/7 mm (h = 2.857 a: incommensurate)
    struct Ratio {
      std::string name;
      std::array<int, 3> cells;
    };
    const std::vector<Ratio> ratios = {
        {"the scene's grid", {static_cast<int>(c0[0]), static_cast<int>(c0[1]), static_cast<int>(c0[2])}},
        {"2.5 mm cells (the paper's)", {8, 4, 8}},
        {"2.857 mm cells", {7, 3, 7}}};
    std::printf("4. the lattice trap: %.0f x %.0f x %.0f mm of a simple cubic lattice, a = %.3g mm, d = %.3g mm: eps = 1 - pi/6 (d/a)^3 = %.6f\n",
                L[0] * 1e3, L[1] * 1e3, L[2] * 1e3, a * 1e3, d * 1e3, eps_true);
    std::cout << "   grid                          h/a (x, y, z)          kernel      eps range (interior)   stripe amplitude   |eps - analytic|\n";
    std::vector<MapFigure> maps;
    std::vector<Figure> profiles;
    double worst_lattice = 0.0, conservation = 0.0, worst_stripes = 0.0;
    std::string csv = "# t15 part 4: porosity of every cell of the lattice, by grid and kernel\ngrid,kernel,i,j,k,eps,eps_analytic\n";
    for (std::size_t r = 0; r < ratios.size(); ++r) {
      const auto& R = ratios[r];
      const Scene s = scene_with(cli, {cells_set(R.cells[0], R.cells[1], R.cells[2])});
      Figure prof;
      prof.title = R.name + ": eps along z (interior column)";
      prof.xlabel = "z [mm]";
      prof.ylabel = "eps_g";
      prof.key_position = "bottom right";
      prof.yrange = {0.0, 0.8};
      for (KernelType kt : kernels) {
        const Mapped m = map_particles(s, kt);
        conservation = std::max(conservation, std::fabs(m.mapped_volume / m.particle_volume - 1.0));
        const grid::Grid& g = m.grid;
        // sites per axis, as the lattice arrangement fills the box (count = 0)
        const std::array<int, 3> M = {static_cast<int>(std::floor(L[0] / a + 1e-9)), static_cast<int>(std::floor(L[1] / a + 1e-9)),
                                      static_cast<int>(std::floor(L[2] / a + 1e-9))};
        double lo = 1e9, hi = -1e9, dev = 0.0, amp = 0.0;
        for (int k = 0; k < g.nz(); ++k)
          for (int j = 0; j < g.ny(); ++j)
            for (int i = 0; i < g.nx(); ++i) {
              if (!interior(g, i, j, k)) continue;
              const double e = m.eps(i, j, k), ea = lattice_eps(kt, {i, j, k}, g, a, d, M);
              lo = std::min(lo, e);
              hi = std::max(hi, e);
              amp = std::max(amp, std::fabs(e - eps_true));
              dev = std::max(dev, std::fabs(e - ea));
              std::snprintf(line, sizeof line, "%zu,%s,%d,%d,%d,%.15g,%.15g\n", r, coupling::to_string(kt).c_str(), i, j, k, e, ea);
              csv += line;
            }
        if (kt == KernelType::centroid && smoothing == 0.0) {
          const double pred = centroid_stripes(g, a, d, eps_true);
          std::printf("   %-28s  centroid stripes in closed form (the densest and the loosest interior cell): %.6f, measured %.6f\n",
                      R.name.c_str(), pred, amp);
          worst_stripes = std::max(worst_stripes, std::fabs(pred - amp));
        }
        if (smoothing == 0.0) worst_lattice = std::max(worst_lattice, dev);
        char devs[40];
        std::snprintf(devs, sizeof devs, "%.1e", dev);
        std::snprintf(line, sizeof line, "   %-28s  %.3f, %.3f, %.3f    %-10s  %.4f - %.4f        %.2e           %s\n",
                      R.name.c_str(), g.dx() / a, g.dy() / a, g.dz() / a, coupling::to_string(kt).c_str(), lo, hi, amp,
                      smoothing == 0.0 ? devs : "(smoothing: not predicted)");
        std::cout << line;
        // the map: the x-z plane of the interior layer j = ny / 2
        MapFigure mf;
        mf.kind = MapFigure::Kind::image;
        std::snprintf(line, sizeof line, "%s, %s: stripes +-%.3f", coupling::to_string(kt).c_str(), R.name.c_str(), amp);
        mf.title = line;
        mf.xlabel = "x [mm]";
        mf.ylabel = "z [mm]";
        mf.cblabel = "eps_g";
        mf.palette = "voidage";
        mf.cbrange = {0.0, 0.8};
        mf.xrange = {0.0, L[0] * 1e3};
        mf.yrange = {0.0, L[2] * 1e3};
        const int jm = g.ny() / 2;
        std::vector<double> pz, pe;
        for (int k = 0; k < g.nz(); ++k) {
          for (int i = 0; i < g.nx(); ++i) {
            mf.x.push_back((i + 0.5) * g.dx() * 1e3);
            mf.y.push_back((k + 0.5) * g.dz() * 1e3);
            mf.v.push_back(m.eps(i, jm, k));
          }
          pz.push_back((k + 0.5) * g.dz() * 1e3);
          pe.push_back(m.eps(g.nx() / 2, jm, k));
        }
        maps.push_back(mf);
        prof.series.push_back({coupling::to_string(kt), pz, pe, "linespoints"});
      }
      prof.series.push_back({"1 - pi/6 (d/a)^3", {0.0, L[2] * 1e3}, {eps_true, eps_true}, "lines", 2});
      profiles.push_back(prof);
    }
    write_file_atomic(output + "/lattice_porosity.csv", csv);
    render_maps_png(maps, static_cast<int>(ratios.size()), static_cast<int>(kernels.size()), output + "/lattice_porosity_maps.png", 1500, 1500);
    render_png_multiplot(profiles, 1, static_cast<int>(profiles.size()), output + "/lattice_profiles.png", 1600, 520);

    // ---- 1. conservation, on a random packing ----------------------------------------------------
    // The same box filled by random sequential addition (arrangement.type = random) to the scene's
    // arrangement.solids_fraction; particles touch the walls, so the kernels' wall folds are in play.
    // Every kernel, cells from 5 d down to 1 d; the lattice grids above are counted too.
    std::cout << "\n1. conservation: sum_c (1 - eps_c) V_cell against sum_p V_p, random packing (arrangement.type = random)\n";
    const std::vector<int> ncell = {4, 5, 8, 10, 16, 20};  // along x and z of a cubic box
    struct Scatter {
      std::vector<double> h_over_d, sigma_poisson, min_centroid;
      std::vector<std::vector<double>> sigma;  // [kernel][grid]
    } sc;
    sc.sigma.resize(kernels.size());
    std::size_t n_random = 0;
    double phi = 0.0;
    for (int n : ncell) {
      const Scene s = scene_with(cli, {"arrangement.type=\"random\"", "domain.size=[0.02, 0.02, 0.02]", cells_set(n, n, n)});
      for (std::size_t q = 0; q < kernels.size(); ++q) {
        const Mapped m = map_particles(s, kernels[q]);
        conservation = std::max(conservation, std::fabs(m.mapped_volume / m.particle_volume - 1.0));
        n_random = m.n;
        phi = m.particle_volume / (0.02 * 0.02 * 0.02);
        // ---- 3. (the same maps) the scatter of eps over the cells
        double mean = 0.0, var = 0.0, mn = 1e9;
        for (double e : m.eps.data()) mean += e, mn = std::min(mn, e);
        mean /= static_cast<double>(m.eps.size());
        for (double e : m.eps.data()) var += (e - mean) * (e - mean);
        sc.sigma[q].push_back(std::sqrt(var / static_cast<double>(m.eps.size())));
        if (kernels[q] == KernelType::centroid) sc.min_centroid.push_back(mn);
      }
      const double h = 0.02 / n, Vp = std::numbers::pi * std::pow(s.real("particles.diameter"), 3) / 6.0;
      sc.h_over_d.push_back(h / s.real("particles.diameter"));
      sc.sigma_poisson.push_back(std::sqrt(phi * Vp / (h * h * h)));
    }
    std::printf("   %zu particles, solids fraction %.4f; largest |mapped / particle volume - 1| over every kernel and grid "
                "(lattice ones included): %.2e (tolerance 1e-12)\n", n_random, phi, conservation);
    const bool ok1 = conservation <= 1e-12;
    ok = ok && ok1;

    // ---- 2. one particle across a cell face ----------------------------------------------------------
    // One particle in a row of four cells of the paper's 2.5 d (one cell across y and z), moved from
    // the centre of cell 1 to the centre of cell 2, across the face between them. The share of its
    // volume in cell 2, f = (1 - eps_2) V_cell / V_p, against each kernel's own formula:
    //   centroid   f = 1 once the centre is past the face (a centre on it goes to cell 2)
    //   trilinear  f = (x - x_1) / h, linear between the cell centres x_1 and x_2
    //   satellite  f = (5 [x + d/3 > face] + 9 [x > face] + 5 [x - d/3 > face]) / 19 (three planes of points)
    // and against the truth, the spherical cap beyond the face.
    std::cout << "\n2. one particle (d = " << d * 1e3 << " mm) across the face between two cells of 2.5 d\n";
    const double hx = 2.5 * d;
    const Scene one = scene_with(cli, {"domain.size=[" + num(4 * hx) + ", " + num(hx) + ", " + num(hx) + "]",
                                       "grid.cells=[4, 1, 1]", "arrangement.type=\"lattice\"", "arrangement.count=1",
                                       "arrangement.region_min=[0.0, 0.0, 0.0]", "arrangement.spacing=" + num(d)});
    const double face = 2.0 * hx, x1 = 1.5 * hx;
    std::vector<double> xs;
    for (int k = 0; k < 200; ++k) xs.push_back(x1 + (k + 0.5) * hx / 200.0);  // none exactly on the face or a satellite tie
    std::vector<std::vector<double>> share(kernels.size());
    std::vector<double> truth, pos_d;
    double worst_formula = 0.0;
    std::vector<double> worst_truth(kernels.size(), 0.0);
    const double Vc1 = hx * hx * hx, Vp = std::numbers::pi * d * d * d / 6.0;
    for (double x : xs) {
      std::vector<dem::Vec3> p = {{x, 0.5 * hx, 0.5 * hx}};
      pos_d.push_back((x - face) / d);
      truth.push_back(cap_share(x - face, 0.5 * d));
      for (std::size_t q = 0; q < kernels.size(); ++q) {
        const Mapped m = map_particles(one, kernels[q], &p);
        const double f = (1.0 - m.eps(2, 0, 0)) * Vc1 / Vp, f1 = (1.0 - m.eps(1, 0, 0)) * Vc1 / Vp;
        double formula = 0.0;
        if (kernels[q] == KernelType::centroid) formula = x >= face ? 1.0 : 0.0;
        if (kernels[q] == KernelType::trilinear) formula = (x - x1) / hx;
        if (kernels[q] == KernelType::satellite)
          formula = (5.0 * (x + d / 3 > face) + 9.0 * (x > face) + 5.0 * (x - d / 3 > face)) / 19.0;
        if (smoothing == 0.0) worst_formula = std::max({worst_formula, std::fabs(f - formula), std::fabs(f1 - (1.0 - formula))});
        worst_truth[q] = std::max(worst_truth[q], std::fabs(f - truth.back()));
        share[q].push_back(f);
      }
    }
    for (std::size_t q = 0; q < kernels.size(); ++q)
      std::printf("   %-10s largest |share in the cell ahead - true cap share| %.3f\n", coupling::to_string(kernels[q]).c_str(),
                  worst_truth[q]);
    std::printf("   largest |f - formula| over the 200 positions, both cells, every kernel: %.2e (tolerance 1e-12)\n", worst_formula);
    std::printf("   a particle of %.3g mm^3 in cells of %.3g mm^3: the porosity of each cell moves between %.4f and 1\n",
                Vp * 1e9, Vc1 * 1e9, 1.0 - Vp / Vc1);
    const bool ok2 = worst_formula <= 1e-12;
    ok = ok && ok2;
    {
      Figure f;
      f.title = "one particle across a face: its share in the cell ahead";
      f.xlabel = "(x_p - x_face) / d";
      f.ylabel = "share of V_p in the cell ahead = (1 - eps) V_cell / V_p";
      f.key_position = "top left";
      for (std::size_t q = 0; q < kernels.size(); ++q) f.series.push_back({coupling::to_string(kernels[q]), pos_d, share[q], "lines"});
      f.series.push_back({"true (spherical cap)", pos_d, truth, "lines", 2});
      Figure g = f;
      g.title = "the porosity of the two cells (cells of 2.5 d)";
      g.ylabel = "eps_g";
      g.key_position = "bottom right";
      g.yrange = {1.0 - 2.0 * Vp / Vc1, 1.002};  // room below the curves for the key
      g.series.clear();
      for (std::size_t q = 0; q < kernels.size(); ++q) {
        std::vector<double> e1, e2;
        for (double fv : share[q]) e2.push_back(1.0 - fv * Vp / Vc1), e1.push_back(1.0 - (1.0 - fv) * Vp / Vc1);
        g.series.push_back({coupling::to_string(kernels[q]) + ", cell behind", pos_d, e1, "lines", 0, static_cast<int>(q) + 1});
        g.series.push_back({coupling::to_string(kernels[q]) + ", cell ahead", pos_d, e2, "lines", 2, static_cast<int>(q) + 1});
      }
      render_png_multiplot({f, g}, 1, 2, output + "/face_crossing.png", 1400, 540);
    }

    // ---- 3. cell size against particle size --------------------------------------------------------
    // The random packing of part 1: the standard deviation of eps over the cells. Beside it, that of
    // particles placed independently (Poisson counts): sqrt(phi V_p / V_cell). A packing scatters
    // less (no two particles overlap), a smooth kernel less again; all grow as the cells shrink.
    std::cout << "\n3. scatter of eps over the cells of the random packing (phi = " << phi << ")\n   h/d    Poisson";
    for (KernelType kt : kernels) std::cout << "   " << coupling::to_string(kt);
    std::cout << "   (centroid: smallest eps)\n";
    bool ok3 = true;
    for (std::size_t n = 0; n < ncell.size(); ++n) {
      std::printf("   %4.2f   %.4f", sc.h_over_d[n], sc.sigma_poisson[n]);
      for (std::size_t q = 0; q < kernels.size(); ++q) std::printf("    %.4f", sc.sigma[q][n]);
      std::printf("     %.3f\n", sc.min_centroid[n]);
      for (std::size_t q = 0; q < kernels.size(); ++q) ok3 = ok3 && sc.sigma[q][n] < sc.sigma_poisson[n];
    }
    {
      Figure f;
      f.title = "scatter of eps_g over the cells of a random packing";
      f.xlabel = "cell size h / d";
      f.ylabel = "standard deviation of eps_g";
      f.logx = f.logy = true;
      f.xrange = {0.8, 6.0};
      for (std::size_t q = 0; q < kernels.size(); ++q) f.series.push_back({coupling::to_string(kernels[q]), sc.h_over_d, sc.sigma[q], "linespoints"});
      f.series.push_back({"independent particles: sqrt(phi V_p / V_cell)", sc.h_over_d, sc.sigma_poisson, "lines", 2});
      render_png(f, output + "/scatter_vs_cell_size.png");
    }

    // ---- Check ------------------------------------------------------------------------------------
    // Part 4: every interior cell on its analytic porosity, and the centroid's stripe amplitude on
    // its closed form, on every grid (without smoothing: the analysis does not include it).
    const bool ok4 = smoothing > 0.0 || (worst_lattice <= 1e-12 && worst_stripes <= 1e-12);
    ok = ok && ok4 && ok3;
    std::printf("\nwall time %.2f s; files in %s/ (lattice_porosity_maps.png, lattice_profiles.png, face_crossing.png, "
                "scatter_vs_cell_size.png, lattice_porosity.csv)\n", wall.seconds(), output.c_str());
    std::printf("check: volume conserved to %.1e (1e-12) %s\n", conservation, ok1 ? "ok" : "FAIL");
    std::printf("check: face crossing, every kernel on its formula to %.1e (1e-12)%s %s\n", worst_formula,
                smoothing > 0.0 ? " (smoothing: not checked)" : "", ok2 ? "ok" : "FAIL");
    std::printf("check: scatter below that of independent particles at every cell size %s\n", ok3 ? "ok" : "FAIL");
    std::printf("check: lattice cells on their analytic porosity to %.1e (1e-12), centroid stripes on their closed form to %.1e "
                "(1e-12)%s %s\n", worst_lattice, worst_stripes, smoothing > 0.0 ? " (smoothing: not checked)" : "", ok4 ? "ok" : "FAIL");
    return cli.check && !ok ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t15_particles_to_grid: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t15_particles_to_grid: internal error: " << e.what() << "\n";
    return 3;
  }
}
