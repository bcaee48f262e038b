// hotbed — small helpers shared by the effect implementations (no physics of their own).
#pragma once

#include <vector>

#include "lib/coupling/kernel.h"
#include "lib/dem/vec3.h"
#include "lib/grid/grid.h"

namespace hotbed::sim {

inline double& component(dem::Vec3& v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }
inline double component(const dem::Vec3& v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

/// Gather a face vector (one Field per axis) at every particle with the map's face stencils.
inline void gather_vector(const coupling::ParticleGridMap& map, const grid::FaceVector& f, std::vector<dem::Vec3>& out) {
  std::vector<double> c;
  out.resize(map.particles());
  for (int a = 0; a < 3; ++a) {
    map.gather_faces(a, f[static_cast<grid::Axis>(a)], c);
    for (std::size_t i = 0; i < c.size(); ++i) component(out[i], a) = c[i];
  }
}

/// The gradient of a cell field on the faces normal to each axis [unit/m]: interior faces, and
/// face 0 (= face n) of a periodic axis; boundary faces of other axes are 0 (no stencil uses them).
inline grid::FaceVector face_gradient(const grid::Grid& g, const grid::Field& p, const std::array<bool, 3>& periodic) {
  grid::FaceVector out(g);
  for (int a = 0; a < 3; ++a) {
    grid::Field& f = out[static_cast<grid::Axis>(a)];
    const auto e = f.extent();
    const int n = g.cells()[a];
    const double h = g.h(static_cast<grid::Axis>(a));
    for (int k = 0; k < e[2]; ++k)
      for (int j = 0; j < e[1]; ++j)
        for (int i = 0; i < e[0]; ++i) {
          int hi[3] = {i, j, k}, lo[3] = {i, j, k};
          const int q = hi[a];
          if (q > 0 && q < n) {
            lo[a] = q - 1;
          } else if (periodic[a] && n > 1) {
            hi[a] = 0;
            lo[a] = n - 1;
          } else {
            continue;
          }
          f(i, j, k) = (p(hi[0], hi[1], hi[2]) - p(lo[0], lo[1], lo[2])) / h;
        }
  }
  return out;
}

}  // namespace hotbed::sim
