// hotbed coupling — particle-to-grid kernels (the discrete delta function D of paper Eqs. 3, 8).
//
// A ParticleGridMap holds, for every particle, the weights w_{p,c} >= 0 with which it is spread
// over the gas cells (porosity, heat source Q_p) and over the MAC faces of each axis (drag
// coefficient and momentum source of that velocity component). Interpolation back to the
// particle uses the same weights (the transpose), so everything the grid receives from a particle
// is exactly what the particle gives up:
//     grid:      X_c = sum_p w_{p,c} x_p            particle:  y_p = sum_c w_{p,c} Y_c
//     sum_c w_{p,c} = 1 for every particle (walls included: nothing is lost at a boundary).
//
// Kernels, chosen by name (scene key coupling.kernel):
//   centroid   all of a particle goes to the one cell (face) nearest its centre. Cheap, but a
//              lattice whose planes fall on cell faces gives a porosity that alternates layer by
//              layer (the known trap: tests/coupling).
//   trilinear  cloud-in-cell: linear weights to the 8 nearest cell centres (face centres), per axis
//              w = 1 - |s - j| for the two nodes j around s = (x - x0)/h - offset. Smooth (C0 in x).
//   satellite  "divided": the sphere is represented by 19 points of a 3x3x3 cube lattice of pitch
//              d/3 that lie inside it (the centre, 6 face and 12 edge points; CFDEM's divided
//              void fraction uses 29), each carrying 1/19, each put in its nearest cell (face); a
//              point exactly on a cell face (within 1e-9 h) is shared half and half.
//
// Faces: only faces whose velocity the gas solver computes receive weight — interior faces, and
// on a periodic axis faces 0..n-1 (face n is the same face as 0). A boundary face (wall, inlet,
// outlet) has a prescribed or extrapolated velocity, so the weight near a boundary is folded onto
// the first interior face. An axis with one cell and no periodicity has no such face: its
// component has an empty stencil (the particle sees zero gas velocity there and the gas receives
// nothing: the momentum of that component goes to the walls).
// Cells: near a wall the weight of a cell centre outside the domain is folded onto the boundary
// cell (mirror-free clamping), so a particle touching a wall still gives all its volume to the
// domain.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lib/dem/vec3.h"
#include "lib/grid/grid.h"

namespace hotbed::coupling {

enum class KernelType { centroid, trilinear, satellite };
/// "centroid", "trilinear", "satellite".
std::vector<std::string> kernel_names();
std::string to_string(KernelType k);
/// Throws InputError listing the allowed names.
KernelType parse_kernel(const std::string& name);

/// Weights of every particle on one lattice (cells, or the faces of one axis), CSR by particle.
struct Stencil {
  std::vector<std::uint32_t> start;  ///< particle p owns entries [start[p], start[p+1])
  std::vector<std::uint32_t> index;  ///< flat index into the lattice's Field
  std::vector<double> weight;        ///< sum over a particle's entries = 1 (or 0: empty axis)
};

class ParticleGridMap {
 public:
  /// periodic[a]: axis a is periodic for the gas (faces n and 0 coincide). smoothing_length L [m]
  /// > 0 adds diffusion smoothing to every scatter and gather (see set_smoothing).
  ParticleGridMap(const grid::Grid& g, KernelType kernel, std::array<bool, 3> periodic, double smoothing_length = 0.0);

  /// Diffusion smoothing of the mapped fields over a length L [m] (0: off): m explicit passes
  ///     X_c += nu sum_{c' nb of c} (X_c' - X_c),   nu = 1/8,   m = ceil(L^2 / (2 nu h_min^2)),
  /// over the neighbours on the same lattice (cells, or the solved faces of one axis; periodic axes
  /// wrap, boundaries pass no flux). Each pass conserves the sum exactly and is symmetric, so
  /// scatter becomes S W and gather W^T S: mapping and interpolation stay each other's transpose.
  /// The added variance per axis is 2 nu m h^2 >= L^2 (a Gaussian of standard deviation L).
  void set_smoothing(double length);
  double smoothing_length() const { return smoothing_length_; }
  int smoothing_passes() const { return passes_; }

  KernelType kernel() const { return kernel_; }
  const grid::Grid& grid() const { return grid_; }

  /// Recompute all weights for particles at x [m] with diameters d [m]. A particle centre
  /// outside the box (beyond half a diameter; periodic axes wrap) throws CheckFailed naming it:
  /// the run stops (exit 1), since it has left the gas.
  void update(const std::vector<dem::Vec3>& x, const std::vector<double>& d);
  std::size_t particles() const { return n_; }

  const Stencil& cells() const { return cells_; }
  const Stencil& faces(int axis) const { return faces_[axis]; }

  /// out[c] += sum_p w_pc value[p] (cells).
  void scatter_cells(const std::vector<double>& value, grid::Field& out) const;
  /// out[f] += sum_p w_pf value[p] for the faces of `axis`; on a periodic axis face n is then set
  /// equal to face 0.
  void scatter_faces(int axis, const std::vector<double>& value, grid::Field& out) const;
  /// sum_c w_pc field[c] for every particle.
  void gather_cells(const grid::Field& field, std::vector<double>& out) const;
  /// One particle's sum_c w_pc field[c], without smoothing (the vector forms smooth first).
  double gather_cell(std::size_t p, const grid::Field& field) const;
  void gather_faces(int axis, const grid::Field& field, std::vector<double>& out) const;
  /// One particle's face sum, without smoothing.
  double gather_face(int axis, std::size_t p, const grid::Field& field) const;
  /// True if the faces of `axis` have at least one active face (the component is coupled).
  bool axis_coupled(int axis) const { return active_hi_[axis] >= active_lo_[axis]; }

 private:
  struct Axis1D {
    int lo, hi;     // active node range
    bool periodic;  // wrap indices modulo n
    int n;
  };
  void weights_1d(double s, const Axis1D& ax, int* idx, double* w, int* count) const;
  void build(Stencil& st, int axis_of_faces, const std::vector<dem::Vec3>& x, const std::vector<double>& d);
  /// m passes of the smoothing on the lattice of cells (fa < 0) or of the faces of axis fa.
  void smooth(grid::Field& f, int fa) const;
  double smoothing_length_ = 0.0;
  int passes_ = 0;

  grid::Grid grid_;
  KernelType kernel_;
  std::array<bool, 3> periodic_;
  std::array<int, 3> active_lo_{}, active_hi_{};
  std::size_t n_ = 0;
  Stencil cells_;
  std::array<Stencil, 3> faces_;
};

/// The 19 satellite points of a unit-diameter sphere (offsets from the centre, in diameters).
const std::vector<dem::Vec3>& satellite_points();

}  // namespace hotbed::coupling
