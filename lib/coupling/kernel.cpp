#include "lib/coupling/kernel.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lib/core/error.h"

namespace hotbed::coupling {

std::vector<std::string> kernel_names() { return {"centroid", "satellite", "trilinear"}; }

std::string to_string(KernelType k) {
  switch (k) {
    case KernelType::centroid: return "centroid";
    case KernelType::trilinear: return "trilinear";
    case KernelType::satellite: return "satellite";
  }
  return "?";
}

KernelType parse_kernel(const std::string& name) {
  if (name == "centroid") return KernelType::centroid;
  if (name == "trilinear") return KernelType::trilinear;
  if (name == "satellite") return KernelType::satellite;
  throw InputError("unknown mapping kernel '" + name + "' (allowed: centroid, satellite, trilinear)");
}

const std::vector<dem::Vec3>& satellite_points() {
  static const std::vector<dem::Vec3> pts = [] {
    std::vector<dem::Vec3> p;
    for (int k = -1; k <= 1; ++k)
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i)
          if (std::abs(i) + std::abs(j) + std::abs(k) <= 2) p.push_back({i / 3.0, j / 3.0, k / 3.0});
    return p;  // 27 - 8 corners = 19 points, all within the unit-diameter sphere (|r| <= 0.4714)
  }();
  return pts;
}

ParticleGridMap::ParticleGridMap(const grid::Grid& g, KernelType kernel, std::array<bool, 3> periodic,
                                 double smoothing_length)
    : grid_(g), kernel_(kernel), periodic_(periodic) {
  set_smoothing(smoothing_length);
  for (int a = 0; a < 3; ++a) {
    const int n = g.cells()[a];
    if (periodic[a]) {
      active_lo_[a] = 0;
      active_hi_[a] = n - 1;
    } else {
      active_lo_[a] = 1;
      active_hi_[a] = n - 1;  // empty (hi < lo) when n == 1
    }
  }
}

// Nodes j = lo..hi sit at coordinate s = j (s in units of h, already shifted to the lattice).
void ParticleGridMap::weights_1d(double s, const Axis1D& ax, int* idx, double* w, int* count) const {
  if (ax.hi < ax.lo) {
    *count = 0;
    return;
  }
  if (kernel_ != KernelType::trilinear) {  // nearest node
    const double fl = std::floor(s);
    if (kernel_ == KernelType::satellite && std::fabs(s - fl - 0.5) < 1e-9) {
      // a satellite point on a cell face (a lattice plane on a face: the paper's bed) is shared
      // half and half, so the 9/19 of a particle's volume on its middle plane does not all go
      // one way and bring back the layering of the centroid kernel
      long j0 = static_cast<long>(fl), j1 = j0 + 1;
      if (ax.periodic) {
        j0 = ((j0 % ax.n) + ax.n) % ax.n;
        j1 = ((j1 % ax.n) + ax.n) % ax.n;
      } else {
        j0 = std::min<long>(std::max<long>(j0, ax.lo), ax.hi);
        j1 = std::min<long>(std::max<long>(j1, ax.lo), ax.hi);
      }
      if (j0 != j1) {
        idx[0] = static_cast<int>(j0);
        idx[1] = static_cast<int>(j1);
        w[0] = w[1] = 0.5;
        *count = 2;
        return;
      }
    }
    long j = std::lround(s);
    if (ax.periodic) j = ((j % ax.n) + ax.n) % ax.n;
    else j = std::min<long>(std::max<long>(j, ax.lo), ax.hi);
    idx[0] = static_cast<int>(j);
    w[0] = 1.0;
    *count = 1;
    return;
  }
  const double fl = std::floor(s);
  const double f = s - fl;
  long j0 = static_cast<long>(fl), j1 = j0 + 1;
  if (ax.periodic) {
    j0 = ((j0 % ax.n) + ax.n) % ax.n;
    j1 = ((j1 % ax.n) + ax.n) % ax.n;
    idx[0] = static_cast<int>(j0);
    idx[1] = static_cast<int>(j1);
    w[0] = 1.0 - f;
    w[1] = f;
    *count = j0 == j1 ? 1 : 2;
    if (j0 == j1) w[0] = 1.0;
    return;
  }
  if (j1 <= ax.lo || ax.lo == ax.hi) {  // at or below the first node: all weight there
    idx[0] = ax.lo;
    w[0] = 1.0;
    *count = 1;
  } else if (j0 >= ax.hi) {
    idx[0] = ax.hi;
    w[0] = 1.0;
    *count = 1;
  } else {
    idx[0] = static_cast<int>(j0);
    idx[1] = static_cast<int>(j1);
    w[0] = 1.0 - f;
    w[1] = f;
    *count = 2;
  }
}

void ParticleGridMap::build(Stencil& st, int fa, const std::vector<dem::Vec3>& x, const std::vector<double>& d) {
  const std::size_t n = x.size();
  st.start.assign(n + 1, 0);
  st.index.clear();
  st.weight.clear();
  const int per_pt = kernel_ == KernelType::trilinear ? 8 : 1;
  const auto& sat = satellite_points();
  const std::size_t npts = kernel_ == KernelType::satellite ? sat.size() : 1;
  st.index.reserve(n * per_pt * npts);
  st.weight.reserve(n * per_pt * npts);
  // The lattice: cells (fa < 0) or the faces normal to axis fa.
  const grid::Location loc = fa < 0 ? grid::Location::cell : grid::face_location(static_cast<grid::Axis>(fa));
  const auto ext = grid_.extent(loc);
  Axis1D ax[3];
  double offset[3];
  for (int a = 0; a < 3; ++a) {
    const int nc = grid_.cells()[a];
    if (a == fa) {
      ax[a] = {active_lo_[a], active_hi_[a], periodic_[a], nc};
      offset[a] = 0.0;  // faces at s = j
    } else {
      ax[a] = {0, nc - 1, periodic_[a], nc};
      offset[a] = 0.5;  // cell centres at s = j + 1/2
    }
  }
  const double inv_pts = 1.0 / static_cast<double>(npts);
  const auto& o = grid_.origin();
  const double h[3] = {grid_.dx(), grid_.dy(), grid_.dz()};
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t q = 0; q < npts; ++q) {
      dem::Vec3 y = x[p];
      if (kernel_ == KernelType::satellite) y += d[p] * sat[q];
      const double yy[3] = {y.x, y.y, y.z};
      int idx[3][2], cnt[3];
      double w[3][2];
      for (int a = 0; a < 3; ++a) {
        double s = (yy[a] - o[a]) / h[a] - offset[a];
        weights_1d(s, ax[a], idx[a], w[a], &cnt[a]);
      }
      for (int k = 0; k < cnt[2]; ++k)
        for (int j = 0; j < cnt[1]; ++j)
          for (int i = 0; i < cnt[0]; ++i) {
            st.index.push_back(static_cast<std::uint32_t>(
                idx[0][i] + static_cast<std::size_t>(ext[0]) * (idx[1][j] + static_cast<std::size_t>(ext[1]) * idx[2][k])));
            st.weight.push_back(w[0][i] * w[1][j] * w[2][k] * inv_pts);
          }
    }
    st.start[p + 1] = static_cast<std::uint32_t>(st.index.size());
  }
}

void ParticleGridMap::update(const std::vector<dem::Vec3>& x, const std::vector<double>& d) {
  HOTBED_VERIFY(x.size() == d.size(), "ParticleGridMap: positions and diameters differ in length");
  const auto& o = grid_.origin();
  const auto& L = grid_.size();
  for (std::size_t p = 0; p < x.size(); ++p) {
    const double c[3] = {x[p].x, x[p].y, x[p].z};
    for (int a = 0; a < 3; ++a) {
      const double r = 0.5 * d[p];
      if (!std::isfinite(c[a]) || (!periodic_[a] && (c[a] < o[a] - r || c[a] > o[a] + L[a] + r))) {
        std::ostringstream os;
        os << "a particle (index " << p << ") is outside the gas domain: position (" << x[p].x << ", " << x[p].y << ", "
           << x[p].z << ") m, domain [" << o[0] << ", " << o[0] + L[0] << "] x [" << o[1] << ", " << o[1] + L[1]
           << "] x [" << o[2] << ", " << o[2] + L[2]
           << "] m (without the contacts effect no wall holds the particles; with it, dem.box_walls may miss a face, or "
              "the run is unstable: a smaller time.dt_dem)";
        throw CheckFailed(os.str());
      }
    }
  }
  n_ = x.size();
  build(cells_, -1, x, d);
  for (int a = 0; a < 3; ++a) build(faces_[a], a, x, d);
}

void ParticleGridMap::set_smoothing(double length) {
  HOTBED_VERIFY(length >= 0.0 && std::isfinite(length), "smoothing length " << length << " m must be >= 0");
  smoothing_length_ = length;
  const double h = std::min({grid_.dx(), grid_.dy(), grid_.dz()}), nu = 0.125;
  passes_ = length > 0.0 ? static_cast<int>(std::ceil(length * length / (2.0 * nu * h * h))) : 0;
}

void ParticleGridMap::smooth(grid::Field& f, int fa) const {
  if (passes_ == 0) return;
  const double nu = 0.125;
  // active range of each axis on this lattice
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    if (a == fa) {
      lo[a] = active_lo_[a];
      hi[a] = active_hi_[a];
    } else {
      lo[a] = 0;
      hi[a] = grid_.cells()[a] - 1;
    }
  }
  if (fa >= 0 && hi[fa] < lo[fa]) return;
  grid::Field g = f;
  for (int pass = 0; pass < passes_; ++pass) {
    g = f;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const int q[3] = {i, j, k};
          double flux = 0.0;
          for (int a = 0; a < 3; ++a) {
            const int n = hi[a] - lo[a] + 1;
            if (n < 2) continue;
            for (int dir = -1; dir <= 1; dir += 2) {
              int r[3] = {i, j, k};
              r[a] += dir;
              if (r[a] < lo[a] || r[a] > hi[a]) {
                if (!periodic_[a]) continue;  // no flux through a boundary
                r[a] = r[a] < lo[a] ? hi[a] : lo[a];
              }
              flux += g(r[0], r[1], r[2]) - g(q[0], q[1], q[2]);
            }
          }
          f(i, j, k) = g(i, j, k) + nu * flux;
        }
  }
}

void ParticleGridMap::scatter_cells(const std::vector<double>& value, grid::Field& out) const {
  grid::Field raw(grid_, grid::Location::cell, 0.0);
  grid::Field& dst = passes_ ? raw : out;
  for (std::size_t p = 0; p < n_; ++p) {
    const double v = value[p];
    for (std::uint32_t k = cells_.start[p]; k < cells_.start[p + 1]; ++k) dst[cells_.index[k]] += cells_.weight[k] * v;
  }
  if (passes_) {
    smooth(raw, -1);
    for (std::size_t c = 0; c < out.size(); ++c) out[c] += raw[c];
  }
}

void ParticleGridMap::scatter_faces(int axis, const std::vector<double>& value, grid::Field& out) const {
  const Stencil& st = faces_[axis];
  grid::Field raw(grid_, grid::face_location(static_cast<grid::Axis>(axis)), 0.0);
  grid::Field& dst = passes_ ? raw : out;
  for (std::size_t p = 0; p < n_; ++p) {
    const double v = value[p];
    for (std::uint32_t k = st.start[p]; k < st.start[p + 1]; ++k) dst[st.index[k]] += st.weight[k] * v;
  }
  if (passes_) {
    smooth(raw, axis);
    for (std::size_t f = 0; f < out.size(); ++f) out[f] += raw[f];
  }
  if (periodic_[axis]) {  // face n is face 0
    const auto e = out.extent();
    const int n = grid_.cells()[axis];
    for (int k = 0; k < e[2]; ++k)
      for (int j = 0; j < e[1]; ++j)
        for (int i = 0; i < e[0]; ++i) {
          const int q[3] = {i, j, k};
          if (q[axis] != n) continue;
          int z[3] = {i, j, k};
          z[axis] = 0;
          out(i, j, k) = out(z[0], z[1], z[2]);
        }
  }
}

double ParticleGridMap::gather_cell(std::size_t p, const grid::Field& field) const {
  double s = 0.0;
  for (std::uint32_t k = cells_.start[p]; k < cells_.start[p + 1]; ++k) s += cells_.weight[k] * field[cells_.index[k]];
  return s;
}

void ParticleGridMap::gather_cells(const grid::Field& field, std::vector<double>& out) const {
  out.resize(n_);
  if (passes_) {
    grid::Field s = field;
    smooth(s, -1);
    for (std::size_t p = 0; p < n_; ++p) out[p] = gather_cell(p, s);
    return;
  }
  for (std::size_t p = 0; p < n_; ++p) out[p] = gather_cell(p, field);
}

double ParticleGridMap::gather_face(int axis, std::size_t p, const grid::Field& field) const {
  const Stencil& st = faces_[axis];
  double s = 0.0;
  for (std::uint32_t k = st.start[p]; k < st.start[p + 1]; ++k) s += st.weight[k] * field[st.index[k]];
  return s;
}

void ParticleGridMap::gather_faces(int axis, const grid::Field& field, std::vector<double>& out) const {
  out.resize(n_);
  if (passes_) {
    grid::Field s = field;
    smooth(s, axis);
    for (std::size_t p = 0; p < n_; ++p) out[p] = gather_face(axis, p, s);
    return;
  }
  for (std::size_t p = 0; p < n_; ++p) out[p] = gather_face(axis, p, field);
}

}  // namespace hotbed::coupling
