#include "lib/sim/diagnostics.h"

#include <algorithm>
#include <cmath>

namespace hotbed::sim {

double bed_height_99(const State& s) {
  const auto& ps = s.particles->dem->particles();
  if (ps.empty()) return 0.0;
  std::vector<double> z(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) z[i] = ps.position[i].z + ps.radius(i);
  const std::size_t k = std::min(z.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(z.size())));
  std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(k), z.end());
  return z[k];
}

double bed_voidage(const State& s, double* height) {
  const double H = bed_height_99(s);
  if (height) *height = H;
  const grid::Grid& g = s.gas->grid;
  double sum = 0.0;
  long n = 0;
  for (int k = 0; k < g.nz() && g.zc(k) <= H; ++k)
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) {
        sum += s.gas->eps(i, j, k);
        ++n;
      }
  return n ? sum / static_cast<double>(n) : 1.0;
}

double pressure_drop(const State& s) {
  const auto p = s.gas->flow->pressure_profile(grid::Axis::z);
  const double bottom = p.size() > 1 ? p[0] + 0.5 * (p[0] - p[1]) : p[0];
  return bottom - p.back();
}

double gas_column_weight(const State& s) {
  const grid::Grid& g = s.gas->grid;
  double col = 0.0;
  for (int k = 0; k < g.nz(); ++k) {
    double e = 0.0;
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) e += s.gas->eps(i, j, k);
    col += e / (g.nx() * g.ny()) * g.dz() * (k == g.nz() - 1 ? 0.5 : 1.0);
  }
  return s.gas->density * std::fabs(s.gas->gravity[2]) * col;
}

}  // namespace hotbed::sim
