// hotbed — gas flow solver: explicit momentum predictor, implicit drag, pressure correction.
// The discretisation is written out in docs/gas.md; the comments here name the pieces.
#include "lib/gas/gas_solver.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <type_traits>

#include "lib/core/error.h"
#include "lib/io/binary.h"

namespace hotbed::gas {

const char* bc_type_name(BcType t) {
  switch (t) {
    case BcType::velocity_inlet: return "velocity_inlet";
    case BcType::pressure_outlet: return "pressure_outlet";
    case BcType::no_slip: return "no_slip";
    case BcType::free_slip: return "free_slip";
    case BcType::periodic: return "periodic";
  }
  return "?";
}

bool parse_bc_type(const std::string& s, BcType* out) {
  for (BcType t : {BcType::velocity_inlet, BcType::pressure_outlet, BcType::no_slip,
                   BcType::free_slip, BcType::periodic})
    if (s == bc_type_name(t)) {
      *out = t;
      return true;
    }
  return false;
}

const char* convection_name(Convection c) { return c == Convection::upwind ? "upwind" : "central"; }

double StabilityLimits::limit(Convection c) const {
  return c == Convection::central ? std::min(combined, central) : combined;
}

std::string StabilityLimits::describe(Convection c) const {
  std::ostringstream os;
  os.precision(4);
  if (c == Convection::central && central < combined)
    os << "central-convection limit 2 nu / |u|^2 = " << central << " s";
  else
    os << "convection-diffusion limit 1 / (1/dt_conv + 1/dt_visc) = " << combined
       << " s (convective CFL limit dt_conv = " << convective << " s, viscous limit dt_visc = "
       << viscous << " s)";
  return os.str();
}

namespace {

using Idx = std::array<int, 3>;

inline Idx shifted(Idx q, int d, int s) {
  q[d] += s;
  return q;
}

/// A field with one ghost layer on every side; index -1 .. e[d] along each axis.
struct Padded {
  Idx e{0, 0, 0}, P{2, 2, 2};
  std::vector<double> a;
  void resize(const Idx& ext) {
    e = ext;
    for (int d = 0; d < 3; ++d) P[d] = e[d] + 2;
    a.assign(static_cast<std::size_t>(P[0]) * P[1] * P[2], 0.0);
  }
  std::size_t id(int i, int j, int k) const {
    return static_cast<std::size_t>(i + 1) +
           static_cast<std::size_t>(P[0]) *
               (static_cast<std::size_t>(j + 1) + static_cast<std::size_t>(P[1]) * (k + 1));
  }
  double& operator()(const Idx& q) { return a[id(q[0], q[1], q[2])]; }
  double operator()(const Idx& q) const { return a[id(q[0], q[1], q[2])]; }
  /// Flat offset of a shift by one along axis d.
  std::ptrdiff_t stride(int d) const {
    return d == 0 ? 1 : d == 1 ? static_cast<std::ptrdiff_t>(P[0]) : static_cast<std::ptrdiff_t>(P[0]) * P[1];
  }
};

/// Call f(q) for every index of extent e (i fastest).
template <class F>
void for_each(const Idx& e, F&& f) {
  for (int k = 0; k < e[2]; ++k)
    for (int j = 0; j < e[1]; ++j)
      for (int i = 0; i < e[0]; ++i) f(Idx{i, j, k});
}

/// Call f(q) for every index of the padded range -1 .. e (inclusive) except along `skip`,
/// where only index `fixed` is used.
template <class F>
void for_each_plane(const Idx& e, int axis, int fixed, F&& f) {
  Idx lo{-1, -1, -1}, hi{e[0], e[1], e[2]};
  lo[axis] = hi[axis] = fixed;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) f(Idx{i, j, k});
}

}  // namespace

namespace {

/// Modified incomplete Cholesky without fill, MIC(0), in natural ordering, for the symmetric
/// pressure-correction matrix A (both triangles stored): M = (D + L) D^{-1} (D + L^T) with L the
/// strict lower part of A and
///     d_i = a_ii - sum_{j<i} [a_ij^2 + tau a_ij (sum_{k>j, k != i} a_jk)] / d_j,   tau = 0.97,
/// (tau = 0: IC(0) exactly, for the 7-point stencil of the MAC grid), d_i = a_ii where that would
/// drop below a quarter of a_ii (Bridson, Fluid Simulation for Computer Graphics, 2008, ch. 4). Written out here
/// because Eigen's general IncompleteCholesky spends most of its time on permutation and scaling
/// around the two triangular sweeps (measured: 27 % of a coupled step); this has the same
/// iterations and sweeps over flat arrays. A pivot d_i <= 0 (not an M-matrix) falls back to a_ii.
class StencilIc0 {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };
  StencilIc0() = default;
  template <typename MatType>
  explicit StencilIc0(const MatType& m) { compute(m); }
  Eigen::Index rows() const { return static_cast<Eigen::Index>(inv_d_.size()); }
  Eigen::Index cols() const { return rows(); }
  template <typename MatType>
  StencilIc0& analyzePattern(const MatType&) { return *this; }
  template <typename MatType>
  StencilIc0& factorize(const MatType& A) {
    const Eigen::Index n = A.cols();
    lo_start_.assign(static_cast<std::size_t>(n) + 1, 0);
    up_start_.assign(static_cast<std::size_t>(n) + 1, 0);
    lo_idx_.clear(); lo_val_.clear(); up_idx_.clear(); up_val_.clear();
    std::vector<double> diag(static_cast<std::size_t>(n), 0.0);
    for (Eigen::Index j = 0; j < n; ++j) {  // column j = row j (symmetric)
      for (typename MatType::InnerIterator it(A, j); it; ++it) {
        const Eigen::Index i = it.index();
        if (i < j) { lo_idx_.push_back(static_cast<int>(i)); lo_val_.push_back(it.value()); }
        else if (i > j) { up_idx_.push_back(static_cast<int>(i)); up_val_.push_back(it.value()); }
        else diag[static_cast<std::size_t>(j)] = it.value();
      }
      lo_start_[static_cast<std::size_t>(j) + 1] = static_cast<int>(lo_idx_.size());
      up_start_[static_cast<std::size_t>(j) + 1] = static_cast<int>(up_idx_.size());
    }
    inv_d_.assign(static_cast<std::size_t>(n), 0.0);
    std::vector<double> up_sum(static_cast<std::size_t>(n), 0.0);
    for (Eigen::Index j = 0; j < n; ++j)
      for (int k = up_start_[j]; k < up_start_[j + 1]; ++k) up_sum[static_cast<std::size_t>(j)] += up_val_[k];
    for (Eigen::Index i = 0; i < n; ++i) {
      const double a = diag[static_cast<std::size_t>(i)];
      double d = a;
      for (int k = lo_start_[i]; k < lo_start_[i + 1]; ++k) {
        const int j = lo_idx_[k];
        const double aij = lo_val_[k];
        // IC(0), plus (modified IC) tau times the fill it drops, moved to the diagonal
        d -= (aij * aij + kTau * aij * (up_sum[static_cast<std::size_t>(j)] - aij)) * inv_d_[j];
      }
      if (!(d > kSafety * a)) d = a > 0.0 ? a : 1.0;
      inv_d_[static_cast<std::size_t>(i)] = 1.0 / d;
    }
    return *this;
  }
  template <typename MatType>
  StencilIc0& compute(const MatType& A) { return factorize(A); }
  template <typename Rhs, typename Dest>
  void _solve_impl(const Rhs& b, Dest& x) const {
    const int n = static_cast<int>(inv_d_.size());
    x.resize(n);
    for (int i = 0; i < n; ++i) {  // (D + L) y = b
      double s = b[i];
      for (int k = lo_start_[i]; k < lo_start_[i + 1]; ++k) s -= lo_val_[k] * x[lo_idx_[k]];
      x[i] = s * inv_d_[i];
    }
    for (int i = n - 1; i >= 0; --i) {  // (D + L^T) x = D y
      double s = 0.0;
      for (int k = up_start_[i]; k < up_start_[i + 1]; ++k) s += up_val_[k] * x[up_idx_[k]];
      x[i] -= s * inv_d_[i];
    }
  }
  template <typename Rhs>
  inline const Eigen::Solve<StencilIc0, Rhs> solve(const Eigen::MatrixBase<Rhs>& b) const {
    return Eigen::Solve<StencilIc0, Rhs>(*this, b.derived());
  }
  Eigen::ComputationInfo info() { return Eigen::Success; }

 private:
  static constexpr double kTau = 0.97, kSafety = 0.25;  // Bridson's MIC(0) parameters
  std::vector<int> lo_start_, up_start_, lo_idx_, up_idx_;
  std::vector<double> lo_val_, up_val_, inv_d_;
};

/// The pressure-correction matrix of a grid without periodic axes as a 7-point stencil, and a
/// conjugate-gradient solver preconditioned by MIC(0) on it. The same matrix and the same MIC(0)
/// factors as the sparse-matrix path (StencilIc0 over Eigen's CG), but every neighbour is a fixed
/// offset, so there is no index array to read and no triplet list to sort: about half the memory
/// traffic per iteration. Cell P = i + nx (j + ny k); the matrix is
///     (A phi)_P = d_P phi_P - sum over the six neighbours nb of c_(P,nb) phi_nb,
/// with c stored once per pair: cx[P] couples P and P + 1 (zero where there is no neighbour or
/// where the pinned cell 0 is involved), cy[P] P and P + nx, cz[P] P and P + nx ny.
class StencilPcg {
 public:
  std::vector<double> d, cx, cy, cz;

  void resize(const Idx& n) {
    n_ = n;
    sy_ = n[0];
    sz_ = static_cast<std::ptrdiff_t>(n[0]) * n[1];
    const std::size_t N = static_cast<std::size_t>(n[0]) * n[1] * n[2];
    d.assign(N, 0.0);
    cx.assign(N, 0.0);
    cy.assign(N, 0.0);
    cz.assign(N, 0.0);
    inv_d_.assign(N, 0.0);
  }

  /// MIC(0) in natural ordering (the formula of StencilIc0; the lower neighbours in ascending
  /// order, as there).
  void factorize() {
    const double* __restrict X = cx.data();
    const double* __restrict Y = cy.data();
    const double* __restrict Z = cz.data();
    auto up_sum = [&](std::ptrdiff_t j) { return ((0.0 + -X[j]) + -Y[j]) + -Z[j]; };
    auto drop = [&](std::ptrdiff_t j, double aij) {
      return (aij * aij + kTau * aij * (up_sum(j) - aij)) * inv_d_[static_cast<std::size_t>(j)];
    };
    std::ptrdiff_t P = 0;
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j)
        for (int i = 0; i < n_[0]; ++i, ++P) {
          const double a = d[static_cast<std::size_t>(P)];
          double dd = a;
          if (k > 0) dd -= drop(P - sz_, -Z[P - sz_]);
          if (j > 0) dd -= drop(P - sy_, -Y[P - sy_]);
          if (i > 0) dd -= drop(P - 1, -X[P - 1]);
          if (!(dd > kSafety * a)) dd = a > 0.0 ? a : 1.0;
          inv_d_[static_cast<std::size_t>(P)] = 1.0 / dd;
        }
    const std::size_t N = inv_d_.size();
    lo_x_.assign(N, 0.0);
    up_x_.assign(N, 0.0);
    for (std::size_t q = 0; q < N; ++q) {
      if (q > 0) lo_x_[q] = X[q - 1] * inv_d_[q];  // zero across a row end: X is zero there
      up_x_[q] = X[q] * inv_d_[q];
    }
  }

  /// y = A x.
  void apply(const double* __restrict x, double* __restrict y) const {
    const double* __restrict D = d.data();
    const double* __restrict X = cx.data();
    const double* __restrict Y = cy.data();
    const double* __restrict Z = cz.data();
    const int nx = n_[0];
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j) {
        const std::ptrdiff_t R = static_cast<std::ptrdiff_t>(j) * sy_ + k * sz_;
        double* __restrict yr = y + R;
        for (int i = 0; i < nx; ++i) yr[i] = D[R + i] * x[R + i];
        for (int i = 1; i < nx; ++i) yr[i] -= X[R + i - 1] * x[R + i - 1];
        for (int i = 0; i < nx - 1; ++i) yr[i] -= X[R + i] * x[R + i + 1];
        if (j > 0)
          for (int i = 0; i < nx; ++i) yr[i] -= Y[R + i - sy_] * x[R + i - sy_];
        if (j < n_[1] - 1)
          for (int i = 0; i < nx; ++i) yr[i] -= Y[R + i] * x[R + i + sy_];
        if (k > 0)
          for (int i = 0; i < nx; ++i) yr[i] -= Z[R + i - sz_] * x[R + i - sz_];
        if (k < n_[2] - 1)
          for (int i = 0; i < nx; ++i) yr[i] -= Z[R + i] * x[R + i + sz_];
      }
  }

  /// z = M^-1 r, M = (D + L) D^-1 (D + L^T). Row by row: the terms from the rows already swept
  /// first (a loop the compiler vectorises), then the recurrence along the row, one multiply and
  /// one add per cell with the products X id precomputed by factorize().
  void precondition(const double* __restrict r, double* __restrict z) const {
    const double* __restrict Y = cy.data();
    const double* __restrict Z = cz.data();
    const double* __restrict id = inv_d_.data();
    const double* __restrict lo = lo_x_.data();
    const double* __restrict up = up_x_.data();
    const int nx = n_[0], ny = n_[1], nz = n_[2];
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) {
        const std::ptrdiff_t R = static_cast<std::ptrdiff_t>(j) * sy_ + k * sz_;
        double* __restrict zr = z + R;
        if (k > 0 && j > 0)
          for (int i = 0; i < nx; ++i) zr[i] = (r[R + i] + Z[R + i - sz_] * z[R + i - sz_] + Y[R + i - sy_] * z[R + i - sy_]) * id[R + i];
        else if (k > 0)
          for (int i = 0; i < nx; ++i) zr[i] = (r[R + i] + Z[R + i - sz_] * z[R + i - sz_]) * id[R + i];
        else if (j > 0)
          for (int i = 0; i < nx; ++i) zr[i] = (r[R + i] + Y[R + i - sy_] * z[R + i - sy_]) * id[R + i];
        else
          for (int i = 0; i < nx; ++i) zr[i] = r[R + i] * id[R + i];
        for (int i = 1; i < nx; ++i) zr[i] += lo[R + i] * zr[i - 1];
      }
    for (int k = nz - 1; k >= 0; --k)
      for (int j = ny - 1; j >= 0; --j) {
        const std::ptrdiff_t R = static_cast<std::ptrdiff_t>(j) * sy_ + k * sz_;
        double* __restrict zr = z + R;
        if (k < nz - 1 && j < ny - 1)
          for (int i = 0; i < nx; ++i) zr[i] += (Y[R + i] * z[R + i + sy_] + Z[R + i] * z[R + i + sz_]) * id[R + i];
        else if (k < nz - 1)
          for (int i = 0; i < nx; ++i) zr[i] += Z[R + i] * z[R + i + sz_] * id[R + i];
        else if (j < ny - 1)
          for (int i = 0; i < nx; ++i) zr[i] += Y[R + i] * z[R + i + sy_] * id[R + i];
        for (int i = nx - 2; i >= 0; --i) zr[i] += up[R + i] * zr[i + 1];
      }
  }

  /// Preconditioned CG from the guess in x until |b - A x| <= tol |b| or max_it iterations, as
  /// Eigen's ConjugateGradient counts them. Returns whether it converged; iterations and the
  /// relative residual reached in *iters and *err.
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tol, int max_it, int* iters, double* err) const {
    const Eigen::Index N = b.size();
    Eigen::VectorXd r(N), z(N), p(N), q(N);
    apply(x.data(), q.data());
    r = b - q;
    const double bnorm2 = b.squaredNorm();
    *iters = 0;
    if (bnorm2 == 0.0) {
      x.setZero();
      *err = 0.0;
      return true;
    }
    const double threshold = std::max(tol * tol * bnorm2, std::numeric_limits<double>::min());
    double rnorm2 = r.squaredNorm();
    if (rnorm2 < threshold) {
      *err = std::sqrt(rnorm2 / bnorm2);
      return true;
    }
    precondition(r.data(), p.data());
    double rz = r.dot(p);
    int it = 0;
    while (it < max_it) {
      apply(p.data(), q.data());
      const double alpha = rz / p.dot(q);
      x += alpha * p;
      r -= alpha * q;
      rnorm2 = r.squaredNorm();
      if (rnorm2 < threshold) break;
      precondition(r.data(), z.data());
      const double rz_old = rz;
      rz = r.dot(z);
      p = z + (rz / rz_old) * p;
      ++it;
    }
    *iters = it;
    *err = std::sqrt(rnorm2 / bnorm2);
    return *err <= tol;
  }

 private:
  static constexpr double kTau = 0.97, kSafety = 0.25;  // as StencilIc0
  Idx n_{0, 0, 0};
  std::ptrdiff_t sy_ = 0, sz_ = 0;
  std::vector<double> inv_d_, lo_x_, up_x_;  // 1 / d; X[P-1] / d_P and X[P] / d_P (the row recurrences)
};

}  // namespace

struct GasSolver::Impl {
  // Working arrays (padded): velocity at t^n, mass flux eps_f u, porosity at t^n and t^{n+1},
  // modified pressure, velocity divergence.
  std::array<Padded, 3> U, M;
  Padded E0, E1, Pp, Div;
  FaceVector ustar;
  Field eps_next;
  bool has_next = false;
  // Pressure-correction matrix and solver (rebuilt when eps^{n+1}, beta or dt change).
  Eigen::SparseMatrix<double> A;
  std::unique_ptr<Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                                           StencilIc0>> cg_ic;
  std::unique_ptr<Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                                           Eigen::DiagonalPreconditioner<double>>> cg_jac;
  StencilPcg stencil;         // the same matrix as a stencil (grids without periodic axes)
  bool use_stencil = false;
  bool dirty = true;
  double matrix_dt = -1.0;
  bool has_outlet = false;
  Field div_residual;
  Eigen::VectorXd phi_prev;  // the last pressure correction: the initial guess of the next solve
};

GasSolver::GasSolver(const Grid& grid, GasProperties props, std::array<BoundaryCondition, 6> bcs,
                     GasSolverOptions options)
    : grid_(grid), props_(props), bc_(std::move(bcs)), opt_(options), u_(grid), beta_(grid),
      vp_(grid), src_(grid), p_(grid, Location::cell), eps_(grid, Location::cell, 1.0),
      eps_old_(grid, Location::cell, 1.0), impl_(std::make_unique<Impl>()) {
  HOTBED_VERIFY(props_.density > 0.0 && props_.viscosity > 0.0,
                "gas: density and viscosity must be positive");
  for (int a = 0; a < 3; ++a) {
    const bool lo = bc_[2 * a].type == BcType::periodic, hi = bc_[2 * a + 1].type == BcType::periodic;
    if (lo != hi)
      throw InputError(std::string("gas boundary: ") + grid::side_name(static_cast<Side>(2 * a)) +
                       " is " + bc_type_name(bc_[2 * a].type) + " but " +
                       grid::side_name(static_cast<Side>(2 * a + 1)) + " is " +
                       bc_type_name(bc_[2 * a + 1].type) +
                       " (allowed: periodic on both sides of an axis or on neither)");
  }
  // Reference point of the modified pressure: the centre of the first pressure-outlet side.
  for (Side s : grid::kSides)
    if (bc_[static_cast<int>(s)].type == BcType::pressure_outlet) {
      impl_->has_outlet = true;
      for (int d = 0; d < 3; ++d) x_ref_[d] = grid_.origin()[d] + 0.5 * grid_.length(static_cast<Axis>(d));
      const int a = static_cast<int>(grid::side_axis(s));
      x_ref_[a] = grid_.origin()[a] + (grid::side_is_max(s) ? grid_.length(grid::side_axis(s)) : 0.0);
      break;
    }
  if (!impl_->has_outlet) x_ref_ = grid_.origin();
  for (int c = 0; c < 3; ++c) {
    impl_->U[c].resize(grid_.extent(grid::face_location(static_cast<Axis>(c))));
    impl_->M[c].resize(grid_.extent(grid::face_location(static_cast<Axis>(c))));
  }
  impl_->E0.resize(grid_.cells());
  impl_->E1.resize(grid_.cells());
  impl_->Pp.resize(grid_.cells());
  impl_->Div.resize(grid_.cells());
  impl_->ustar = FaceVector(grid_);
  impl_->div_residual = Field(grid_, Location::cell);
  apply_boundary_conditions(0.0);
}

GasSolver::~GasSolver() = default;
GasSolver::GasSolver(GasSolver&&) noexcept = default;
GasSolver& GasSolver::operator=(GasSolver&&) noexcept = default;

double GasSolver::hydrostatic(const std::array<double, 3>& x) const {
  double s = 0.0;
  for (int d = 0; d < 3; ++d) s += props_.gravity[d] * (x[d] - x_ref_[d]);
  return props_.density * s;
}

Field GasSolver::pressure() const {
  Field p = p_;
  for_each(grid_.cells(), [&](const Idx& q) {
    p(q[0], q[1], q[2]) += hydrostatic(grid_.cell_center(q[0], q[1], q[2]));
  });
  return p;
}

void GasSolver::set_porosity(const Field& eps_next, bool reset) {
  HOTBED_VERIFY(eps_next.location() == Location::cell && eps_next.size() == eps_.size(),
                "gas: porosity field has the wrong shape");
  for (double e : eps_next.data())
    HOTBED_VERIFY(e > 0.0 && e <= 1.0 + 1e-12, "gas: porosity " << e << " outside (0, 1]");
  if (reset) {
    eps_ = eps_next;
    ++eps_version_;
    eps_old_ = eps_next;
    impl_->has_next = false;
    impl_->dirty = true;
    apply_boundary_conditions(time_);
    return;
  }
  if (!impl_->has_next || impl_->eps_next.data() != eps_next.data()) impl_->dirty = true;
  impl_->eps_next = eps_next;
  impl_->has_next = true;
}

void GasSolver::set_drag(const FaceVector& beta, const FaceVector& particle_velocity) {
  for (int c = 0; c < 3; ++c) {
    const Axis a = static_cast<Axis>(c);
    HOTBED_VERIFY(beta[a].size() == beta_[a].size() && particle_velocity[a].size() == vp_[a].size(),
                  "gas: drag fields have the wrong shape");
    for (double b : beta[a].data()) HOTBED_VERIFY(b >= 0.0, "gas: negative drag coefficient " << b);
  }
  beta_ = beta;
  vp_ = particle_velocity;
  impl_->dirty = true;
}

void GasSolver::set_drag_cells(const Field& beta_cells, const FaceVector& particle_velocity) {
  FaceVector b(grid_);
  for (int c = 0; c < 3; ++c) {
    const Axis a = static_cast<Axis>(c);
    const int n = grid_.n(a);
    const bool per = bc_[2 * c].type == BcType::periodic;
    for_each(grid_.extent(grid::face_location(a)), [&](const Idx& q) {
      Idx lo = shifted(q, c, -1), hi = q;
      if (lo[c] < 0) lo[c] = per ? n - 1 : 0;
      if (hi[c] >= n) hi[c] = per ? 0 : n - 1;
      b[a](q[0], q[1], q[2]) = 0.5 * (beta_cells(lo[0], lo[1], lo[2]) + beta_cells(hi[0], hi[1], hi[2]));
    });
  }
  set_drag(b, particle_velocity);
}

void GasSolver::clear_drag() {
  beta_ = FaceVector(grid_);
  vp_ = FaceVector(grid_);
  impl_->dirty = true;
}

FaceVector GasSolver::superficial_velocity() const {
  FaceVector s = u_;
  for (int c = 0; c < 3; ++c) {
    const Axis a = static_cast<Axis>(c);
    const int n = grid_.n(a);
    const bool per = bc_[2 * c].type == BcType::periodic;
    for_each(grid_.extent(grid::face_location(a)), [&](const Idx& q) {
      Idx lo = shifted(q, c, -1), hi = q;
      if (lo[c] < 0) lo[c] = per ? n - 1 : 0;
      if (hi[c] >= n) hi[c] = per ? 0 : n - 1;
      s[a](q[0], q[1], q[2]) *= 0.5 * (eps_(lo[0], lo[1], lo[2]) + eps_(hi[0], hi[1], hi[2]));
    });
  }
  return s;
}

namespace {

/// Porosity ghosts: zero normal gradient at walls, inlets and outlets; wrap-around if periodic.
void fill_cell_ghosts(Padded& P, const std::array<BoundaryCondition, 6>& bc) {
  for (int a = 0; a < 3; ++a) {
    const int n = P.e[a];
    const bool per = bc[2 * a].type == BcType::periodic;
    for_each_plane(P.e, a, -1, [&](const Idx& q) { P(q) = P(shifted(q, a, per ? n : 1)); });
    for_each_plane(P.e, a, n, [&](const Idx& q) { P(q) = P(shifted(q, a, per ? -n : -1)); });
  }
}

void copy_in(Padded& P, const Field& f) {
  for_each(P.e, [&](const Idx& q) { P(q) = f(q[0], q[1], q[2]); });
}

}  // namespace

void GasSolver::apply_boundary_conditions(double t) {
  for (int c = 0; c < 3; ++c) {
    const Axis a = static_cast<Axis>(c);
    Field& u = u_[a];
    const int n = grid_.n(a);
    for (int s = 0; s < 2; ++s) {
      const BoundaryCondition& b = bc_[2 * c + s];
      const int plane = s == 0 ? 0 : n;
      const int cell = s == 0 ? 0 : n - 1;
      const double inward = s == 0 ? 1.0 : -1.0;
      Idx e = grid_.extent(grid::face_location(a));
      e[c] = 1;
      for_each(e, [&](Idx q) {
        Idx qc = q;
        qc[c] = cell;
        q[c] = plane;
        double& v = u(q[0], q[1], q[2]);
        switch (b.type) {
          case BcType::velocity_inlet:
            if (b.velocity)
              v = b.velocity(grid_.face_center(a, q[0], q[1], q[2]), t)[c];
            else
              v = inward * b.superficial_at(t) / eps_(qc[0], qc[1], qc[2]);
            break;
          case BcType::no_slip:
          case BcType::free_slip: v = 0.0; break;
          case BcType::pressure_outlet:
          case BcType::periodic: break;  // computed by the step
        }
      });
    }
  }
}

StabilityLimits GasSolver::stability_limits() const {
  StabilityLimits L;
  const double nu = props_.viscosity / props_.density;
  const double hax[3] = {grid_.h(Axis::x), grid_.h(Axis::y), grid_.h(Axis::z)};
  double conv = 0.0, u2max = 0.0;
  {
    const Idx e = grid_.cells();
    const Field& fu = u_.u;
    const Field& fv = u_.v;
    const Field& fw = u_.w;
    for (int k = 0; k < e[2]; ++k)
      for (int j = 0; j < e[1]; ++j)
        for (int i = 0; i < e[0]; ++i) {
          const std::size_t iu = fu.index(i, j, k), iv = fv.index(i, j, k), iw = fw.index(i, j, k);
          const double um[3] = {std::max(std::abs(fu[iu]), std::abs(fu[iu + 1])),
                                std::max(std::abs(fv[iv]), std::abs(fv[iv + static_cast<std::size_t>(e[0])])),
                                std::max(std::abs(fw[iw]), std::abs(fw[iw + static_cast<std::size_t>(e[0]) * e[1]]))};
          double s = 0.0, u2 = 0.0;
          for (int d = 0; d < 3; ++d) {
            s += um[d] / hax[d];
            u2 += um[d] * um[d];
          }
          conv = std::max(conv, s);
          u2max = std::max(u2max, u2);
        }
  }
  const double big = std::numeric_limits<double>::max();
  L.convective = conv > 0.0 ? 1.0 / conv : big;
  L.central = u2max > 0.0 ? 2.0 * nu / u2max : big;
  // Viscous: Gershgorin bound of the explicit stress operator per face (docs/gas.md). It depends
  // on the porosity only, so it is kept until the porosity changes.
  if (visc_limit_version_ != eps_version_) {
    Padded E;
    E.resize(grid_.cells());
    copy_in(E, eps_);
    fill_cell_ghosts(E, bc_);
    auto trivially_zero = [&](int d) {  // one cell across d with shear-free sides: no d-derivatives
      const BcType lo = bc_[2 * d].type, hi = bc_[2 * d + 1].type;
      auto shear_free = [](BcType t) { return t == BcType::free_slip || t == BcType::periodic; };
      return grid_.n(static_cast<Axis>(d)) == 1 && shear_free(lo) && shear_free(hi);
    };
    const bool tz[3] = {trivially_zero(0), trivially_zero(1), trivially_zero(2)};
    const std::ptrdiff_t sE[3] = {E.stride(0), E.stride(1), E.stride(2)};
    const double* __restrict ea = E.a.data();
    double lam = 0.0;
    const double mu = props_.viscosity;
    for (int c = 0; c < 3; ++c) {
      const double hc = hax[c];
      const Idx fe = grid_.extent(grid::face_location(static_cast<Axis>(c)));
      for (int k = 0; k < fe[2]; ++k)
        for (int j = 0; j < fe[1]; ++j)
          for (int i = 0; i < fe[0]; ++i) {
            const std::ptrdiff_t ip = static_cast<std::ptrdiff_t>(E.id(i, j, k)), im = ip - sE[c];
            const double ecp = ea[ip], ecm = ea[im];
            const double ef = 0.5 * (ecp + ecm);
            double own = (4.0 / 3.0) * (ecp + ecm) / (hc * hc), cross = 0.0;
            for (int d = 0; d < 3; ++d) {
              if (d == c || tz[d]) continue;
              const double hd = hax[d];
              const double ep = 0.25 * (ecp + ecm + ea[ip + sE[d]] + ea[im + sE[d]]);
              const double em = 0.25 * (ecp + ecm + ea[ip - sE[d]] + ea[im - sE[d]]);
              own += (ep + em) / (hd * hd);
              cross += (2.0 * (ep + em) + (4.0 / 3.0) * (ecp + ecm)) / (hc * hd);
            }
            lam = std::max(lam, mu * (2.0 * own + cross) / (props_.density * ef));
          }
    }
    visc_limit_ = lam > 0.0 ? 2.0 / lam : big;
    visc_limit_version_ = eps_version_;
  }
  L.viscous = visc_limit_;
  L.combined = 1.0 / (1.0 / L.convective + 1.0 / L.viscous);
  return L;
}

bool GasSolver::check_time_step(double dt, bool allow_unstable, const std::string& what) const {
  const StabilityLimits L = stability_limits();
  const double lim = L.limit(opt_.convection);
  if (dt <= lim) return true;
  if (allow_unstable) return false;
  std::ostringstream os;
  os.precision(4);
  os << what << " = " << dt << " s exceeds the gas " << L.describe(opt_.convection) << " for "
     << convection_name(opt_.convection) << " convection on " << grid_.describe()
     << " (allowed: " << what << " <= " << lim
     << " s, or set time.allow_unstable_dt = true to run anyway)";
  throw StabilityError(os.str());
}

StepInfo GasSolver::step(double dt) {
  HOTBED_VERIFY(dt > 0.0 && std::isfinite(dt), "gas: time step " << dt << " s must be positive");
  Impl& m = *impl_;
  StepInfo info;
  info.dt = dt;
  {
    const StabilityLimits L = stability_limits();
    info.cfl = dt / L.convective;
    if (opt_.check_every_step && dt > L.limit(opt_.convection)) check_time_step(dt, opt_.allow_unstable_dt);
  }
  const Field& eps_np1 = m.has_next ? m.eps_next : eps_;
  const double rho = props_.density, mu = props_.viscosity;
  const double t1 = time_ + dt;
  const Idx nc = grid_.cells();
  auto per = [&](int a) { return bc_[2 * a].type == BcType::periodic; };

  // --- padded copies at t^n ------------------------------------------------------------------
  copy_in(m.E0, eps_);
  fill_cell_ghosts(m.E0, bc_);
  copy_in(m.E1, eps_np1);
  fill_cell_ghosts(m.E1, bc_);
  copy_in(m.Pp, p_);
  fill_cell_ghosts(m.Pp, bc_);  // only the periodic wrap is used
  for (int c = 0; c < 3; ++c) {
    const Axis ac = static_cast<Axis>(c);
    Padded& U = m.U[c];
    copy_in(U, u_[ac]);
    for (int a = 0; a < 3; ++a) {
      const int n = grid_.n(static_cast<Axis>(a));
      if (a == c) {  // normal direction: faces 0..n; ghosts -1 and n+1
        for_each_plane(U.e, a, -1, [&](const Idx& q) {
          U(q) = per(a) ? U(shifted(q, a, n)) : 2.0 * U(shifted(q, a, 1)) - U(shifted(q, a, 2));
        });
        for_each_plane(U.e, a, n + 1, [&](const Idx& q) {
          U(q) = per(a) ? U(shifted(q, a, -n)) : 2.0 * U(shifted(q, a, -1)) - U(shifted(q, a, -2));
        });
        continue;
      }
      for (int s = 0; s < 2; ++s) {  // tangential: cells 0..n-1; ghosts -1 and n
        const BoundaryCondition& b = bc_[2 * a + s];
        const int g = s == 0 ? -1 : n, in = s == 0 ? 0 : n - 1;
        for_each_plane(U.e, a, g, [&](const Idx& q) {
          const Idx qi = shifted(q, a, in - g);
          const double ui = U(qi);
          switch (b.type) {
            case BcType::periodic: U(q) = U(shifted(q, a, s == 0 ? n : -n)); break;
            case BcType::free_slip:
            case BcType::pressure_outlet: U(q) = ui; break;
            case BcType::no_slip: U(q) = -ui; break;
            case BcType::velocity_inlet: {
              double ub = 0.0;
              if (b.velocity) {
                const Idx qq{std::clamp(qi[0], 0, U.e[0] - 1), std::clamp(qi[1], 0, U.e[1] - 1),
                             std::clamp(qi[2], 0, U.e[2] - 1)};
                auto x = grid_.face_center(ac, qq[0], qq[1], qq[2]);
                x[a] = grid_.face(static_cast<Axis>(a), s == 0 ? 0 : n);
                ub = b.velocity(x, time_)[c];
              }
              U(q) = 2.0 * ub - ui;
              break;
            }
          }
        });
      }
    }
  }
  // Mass fluxes eps_f u at t^n on the padded range where both cells exist.
  for (int c = 0; c < 3; ++c) {
    Padded& U = m.U[c];
    Padded& M = m.M[c];
    for (int k = -1; k <= U.e[2]; ++k)
      for (int j = -1; j <= U.e[1]; ++j)
        for (int i = -1; i <= U.e[0]; ++i) {
          Idx q{i, j, k};
          Idx cm = shifted(q, c, -1), cp = q;
          cm[c] = std::clamp(cm[c], -1, nc[c]);
          cp[c] = std::clamp(cp[c], -1, nc[c]);
          M(q) = 0.5 * (m.E0(cm) + m.E0(cp)) * U(q);
        }
  }
  // Velocity divergence in cells (padded range) for the -2/3 mu div u part of the stress.
  for (int k = -1; k <= nc[2]; ++k)
    for (int j = -1; j <= nc[1]; ++j)
      for (int i = -1; i <= nc[0]; ++i) {
        const Idx q{i, j, k};
        double d = 0.0;
        for (int a = 0; a < 3; ++a)
          d += (m.U[a](shifted(q, a, 1)) - m.U[a](q)) / grid_.h(static_cast<Axis>(a));
        m.Div(q) = d;
      }

  // --- momentum predictor -------------------------------------------------------------------
  // Flat offsets into the padded arrays: a shift by one along axis d is a fixed stride of each
  // array, so the stencil below reads plain offsets (the arithmetic is that of the formulas as
  // written, term for term and in the same order).
  const bool central = opt_.convection == Convection::central;
  const double hax[3] = {grid_.h(Axis::x), grid_.h(Axis::y), grid_.h(Axis::z)};
  const bool perax[3] = {per(0), per(1), per(2)};
  const Padded& E0 = m.E0;
  const std::ptrdiff_t sE[3] = {E0.stride(0), E0.stride(1), E0.stride(2)};
  const double* __restrict e0 = m.E0.a.data();
  const double* __restrict e1 = m.E1.a.data();
  const double* __restrict pp = m.Pp.a.data();
  const double* __restrict dv = m.Div.a.data();
  for (int c = 0; c < 3; ++c) {
    const Axis ac = static_cast<Axis>(c);
    const double hc = hax[c];
    const int n = nc[c];
    const Padded& U = m.U[c];
    const double* __restrict u = U.a.data();
    const std::ptrdiff_t sU[3] = {U.stride(0), U.stride(1), U.stride(2)};
    const double* mflux[3] = {m.M[0].a.data(), m.M[1].a.data(), m.M[2].a.data()};
    std::ptrdiff_t sM[3][3], sUd[3][3];
    for (int d = 0; d < 3; ++d)
      for (int a = 0; a < 3; ++a) {
        sM[d][a] = m.M[d].stride(a);
        sUd[d][a] = m.U[d].stride(a);
      }
    Field& us = m.ustar[ac];
    const Field& bet = beta_[ac];
    const Field& src = src_[ac];
    const Field& vpf = vp_[ac];
    const Idx fe = grid_.extent(grid::face_location(ac));
    for (int k = 0; k < fe[2]; ++k)
      for (int j = 0; j < fe[1]; ++j)
        for (int i = 0; i < fe[0]; ++i) {
          const Idx f{i, j, k};
          const bool boundary = f[c] == 0 || f[c] == n;
          if (boundary && !(perax[c] && f[c] == 0)) continue;
          const std::ptrdiff_t iu = static_cast<std::ptrdiff_t>(U.id(i, j, k));
          const std::ptrdiff_t ip = static_cast<std::ptrdiff_t>(E0.id(i, j, k)), im = ip - sE[c];  // cells cp, cm
          // Convection: sum over the six faces of the staggered control volume of m * phi.
          const double u0 = u[iu];
          double conv = 0.0;
          for (int d = 0; d < 3; ++d) {
            const double hd = hax[d];
            const double* __restrict md = mflux[d];
            const std::ptrdiff_t imd = static_cast<std::ptrdiff_t>(m.M[d].id(i, j, k));
            double mp, mm, phip, phim, up, um;
            if (d == c) {
              mp = 0.5 * (md[imd] + md[imd + sM[d][c]]);
              mm = 0.5 * (md[imd - sM[d][c]] + md[imd]);
              up = u[iu + sU[c]];
              um = u[iu - sU[c]];
            } else {
              const std::ptrdiff_t imm = imd - sM[d][c];  // the flux array at cell cm's index
              mp = 0.5 * (md[imm + sM[d][d]] + md[imd + sM[d][d]]);
              mm = 0.5 * (md[imm] + md[imd]);
              up = u[iu + sU[d]];
              um = u[iu - sU[d]];
            }
            const bool bp = d != c && !perax[d] && f[d] == nc[d] - 1;  // "+" face on the boundary
            const bool bm = d != c && !perax[d] && f[d] == 0;
            if (central || bp) phip = 0.5 * (u0 + up);
            else phip = mp >= 0.0 ? u0 : up;
            if (central || bm) phim = 0.5 * (u0 + um);
            else phim = mm >= 0.0 ? um : u0;
            conv += (mp * phip - mm * phim) / hd;
          }
          // Viscous stress div(eps tau), tau = mu (grad u + grad u^T - 2/3 div u I).
          double visc = 0.0;
          {
            const double tp = e0[ip] * mu * (2.0 * (u[iu + sU[c]] - u0) / hc - (2.0 / 3.0) * dv[ip]);
            const double tm = e0[im] * mu * (2.0 * (u0 - u[iu - sU[c]]) / hc - (2.0 / 3.0) * dv[im]);
            visc += (tp - tm) / hc;
          }
          for (int d = 0; d < 3; ++d) {
            if (d == c) continue;
            const double hd = hax[d];
            const double* __restrict ud = m.U[d].a.data();
            const std::ptrdiff_t jp = static_cast<std::ptrdiff_t>(m.U[d].id(i, j, k)), jm = jp - sUd[d][c];
            const double ep = 0.25 * (e0[ip] + e0[im] + e0[ip + sE[d]] + e0[im + sE[d]]);
            const double em = 0.25 * (e0[ip] + e0[im] + e0[ip - sE[d]] + e0[im - sE[d]]);
            const double sp = ep * mu * ((u[iu + sU[d]] - u0) / hd + (ud[jp + sUd[d][d]] - ud[jm + sUd[d][d]]) / hc);
            const double sm = em * mu * ((u0 - u[iu - sU[d]]) / hd + (ud[jp] - ud[jm]) / hc);
            visc += (sp - sm) / hd;
          }
          const double ef0 = 0.5 * (e0[ip] + e0[im]);
          const double ef1 = 0.5 * (e1[ip] + e1[im]);
          const std::size_t fi = us.index(i, j, k);
          const double beta = bet[fi];
          const double gradp = (pp[ip] - pp[im]) / hc;
          const double rhs = rho * ef0 * u0 / dt - rho * conv + visc + src[fi] - ef1 * gradp + beta * vpf[fi];
          us[fi] = rhs / (rho * ef1 / dt + beta);
        }
    // Boundary faces at t^{n+1}.
    Idx e = grid_.extent(grid::face_location(ac));
    e[c] = 1;
    for (int s = 0; s < 2; ++s) {
      const BoundaryCondition& b = bc_[2 * c + s];
      const int plane = s == 0 ? 0 : n, cell = s == 0 ? 0 : n - 1;
      const double inward = s == 0 ? 1.0 : -1.0;
      for_each(e, [&](Idx q) {
        Idx qc = q;
        qc[c] = cell;
        q[c] = plane;
        double& v = us(q[0], q[1], q[2]);
        switch (b.type) {
          case BcType::velocity_inlet:
            v = b.velocity ? b.velocity(grid_.face_center(ac, q[0], q[1], q[2]), t1)[c]
                           : inward * b.superficial_at(t1) / eps_np1(qc[0], qc[1], qc[2]);
            break;
          case BcType::no_slip:
          case BcType::free_slip: v = 0.0; break;
          case BcType::pressure_outlet:
            v = n >= 2 ? us(q[0] + (c == 0 ? (s == 0 ? 1 : -1) : 0), q[1] + (c == 1 ? (s == 0 ? 1 : -1) : 0),
                            q[2] + (c == 2 ? (s == 0 ? 1 : -1) : 0))
                       : u_[ac](q[0], q[1], q[2]);
            break;
          case BcType::periodic:
            if (s == 1) v = us(q[0] - (c == 0 ? n : 0), q[1] - (c == 1 ? n : 0), q[2] - (c == 2 ? n : 0));
            break;
        }
      });
    }
  }

  // --- pressure correction: sum_f c_f (phi_P - phi_nb) = -(div(eps u*) + d eps/dt) V ---------
  const long N = grid_.num_cells();
  const double V = grid_.cell_volume();
  auto coef = [&](int c, const Idx& f, double dist) {  // eps_f^2 A / (a_f dist), a_f = rho eps/dt + beta
    const Idx cp = f, cm = shifted(f, c, -1);
    const double ef = 0.5 * (m.E1(cp) + m.E1(cm));
    const double af = rho * ef / dt + beta_[static_cast<Axis>(c)](f[0], f[1], f[2]);
    return ef * ef * grid_.face_area(static_cast<Axis>(c)) / (af * dist);
  };
  // Dirichlet value of phi on outlet faces: P_out(face) - P^n extrapolated to the face.
  auto outlet_phi = [&](int c, int s, const Idx& cell) {
    const BoundaryCondition& b = bc_[2 * c + s];
    auto x = grid_.cell_center(cell[0], cell[1], cell[2]);
    x[c] = grid_.face(static_cast<Axis>(c), s == 0 ? 0 : nc[c]);
    const double pout = b.pressure - hydrostatic(x);
    const double pc = p_(cell[0], cell[1], cell[2]);
    double pb = pc;
    if (nc[c] >= 2) {
      const Idx c2 = shifted(cell, c, s == 0 ? 1 : -1);
      pb = 1.5 * pc - 0.5 * p_(c2[0], c2[1], c2[2]);
    }
    return pout - pb;
  };
  const bool pin = !m.has_outlet;
  if (m.dirty || dt != m.matrix_dt) {
    m.use_stencil = opt_.preconditioner == PressurePreconditioner::incomplete_cholesky && !per(0) && !per(1) && !per(2);
  }
  if (m.use_stencil && (m.dirty || dt != m.matrix_dt)) {
    StencilPcg& S = m.stencil;
    S.resize(nc);
    double* const cpl[3] = {S.cx.data(), S.cy.data(), S.cz.data()};
    for_each(nc, [&](const Idx& q) {
      const std::size_t row = grid_.cell_index(q[0], q[1], q[2]);
      double diag = 0.0;
      for (int c = 0; c < 3; ++c) {  // the same terms in the same order as the triplets below
        const double h = grid_.h(static_cast<Axis>(c));
        for (int s = 0; s < 2; ++s) {
          const Idx f = s == 0 ? q : shifted(q, c, 1);
          const bool at_boundary = s == 0 ? q[c] == 0 : q[c] == nc[c] - 1;
          if (at_boundary) {
            if (bc_[2 * c + s].type == BcType::pressure_outlet) diag += coef(c, f, 0.5 * h);
            continue;
          }
          const double cf = coef(c, f, h);
          diag += cf;
          if (s == 1 && !(pin && row == 0)) cpl[c][row] = cf;
        }
      }
      S.d[row] = pin && row == 0 ? 1.0 : diag;
    });
    S.factorize();
    m.cg_ic.reset();
    m.cg_jac.reset();
    m.dirty = false;
    m.matrix_dt = dt;
  }
  if (!m.use_stencil && (m.dirty || dt != m.matrix_dt)) {
    std::vector<Eigen::Triplet<double>> T;
    T.reserve(static_cast<std::size_t>(N) * 7);
    for_each(nc, [&](const Idx& q) {
      const long row = static_cast<long>(grid_.cell_index(q[0], q[1], q[2]));
      double diag = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double h = grid_.h(static_cast<Axis>(c));
        for (int s = 0; s < 2; ++s) {
          const Idx f = s == 0 ? q : shifted(q, c, 1);  // face index of this side of the cell
          const bool at_boundary = s == 0 ? q[c] == 0 : q[c] == nc[c] - 1;
          if (at_boundary && !per(c)) {
            if (bc_[2 * c + s].type == BcType::pressure_outlet) diag += coef(c, f, 0.5 * h);
            continue;
          }
          Idx nb = shifted(q, c, s == 0 ? -1 : 1);
          nb[c] = (nb[c] + nc[c]) % nc[c];
          if (nb == q) continue;
          const double cf = coef(c, f, h);
          diag += cf;
          const long col = static_cast<long>(grid_.cell_index(nb[0], nb[1], nb[2]));
          if (pin && (row == 0 || col == 0)) continue;
          T.emplace_back(row, col, -cf);
        }
      }
      T.emplace_back(row, row, pin && row == 0 ? 1.0 : diag);
    });
    m.A.resize(N, N);
    m.A.setFromTriplets(T.begin(), T.end());
    if (opt_.preconditioner == PressurePreconditioner::incomplete_cholesky) {
      m.cg_ic = std::make_unique<std::remove_reference_t<decltype(*m.cg_ic)>>();
      m.cg_ic->compute(m.A);
    } else {
      m.cg_jac = std::make_unique<std::remove_reference_t<decltype(*m.cg_jac)>>();
      m.cg_jac->compute(m.A);
    }
    m.dirty = false;
    m.matrix_dt = dt;
  }
  Eigen::VectorXd b(N), scale(N);
  for_each(nc, [&](const Idx& q) {
    const long row = static_cast<long>(grid_.cell_index(q[0], q[1], q[2]));
    double flux = 0.0, absflux = 0.0;
    for (int c = 0; c < 3; ++c) {
      const Axis ac = static_cast<Axis>(c);
      const double A = grid_.face_area(ac);
      for (int s = 0; s < 2; ++s) {
        const Idx f = s == 0 ? q : shifted(q, c, 1);
        const Idx cm = shifted(f, c, -1);
        const double ef = 0.5 * (m.E1(f) + m.E1(cm));
        const double fl = (s == 0 ? -1.0 : 1.0) * ef * m.ustar[ac](f[0], f[1], f[2]) * A;
        flux += fl;
        absflux += std::abs(fl);
      }
    }
    const double store = (eps_np1(q[0], q[1], q[2]) - eps_(q[0], q[1], q[2])) / dt * V;
    double rhs = -(flux + store);
    // Outlet Dirichlet values of phi move to the right-hand side.
    for (int c = 0; c < 3; ++c)
      for (int s = 0; s < 2; ++s) {
        const bool at_boundary = s == 0 ? q[c] == 0 : q[c] == nc[c] - 1;
        if (at_boundary && !per(c) && bc_[2 * c + s].type == BcType::pressure_outlet) {
          const Idx f = s == 0 ? q : shifted(q, c, 1);
          rhs += coef(c, f, 0.5 * grid_.h(static_cast<Axis>(c))) * outlet_phi(c, s, q);
        }
      }
    b[row] = rhs;
    scale[row] = absflux + std::abs(store);
  });
  if (pin) {
    b.array() -= b.mean();
    b[0] = 0.0;
  }
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(N);
  const double bnorm = b.norm(), snorm = std::max(scale.norm(), std::numeric_limits<double>::min());
  if (bnorm > opt_.pressure_tolerance * snorm) {
    const double rel = opt_.pressure_tolerance * snorm / bnorm;
    bool ok = false;
    double err = 0.0;
    if (m.use_stencil) {
      if (m.phi_prev.size() == N) phi = m.phi_prev;
      ok = m.stencil.solve(b, phi, rel, opt_.pressure_max_iterations, &info.pressure_iterations, &err);
    } else if (m.cg_ic) {
      m.cg_ic->setTolerance(rel);
      m.cg_ic->setMaxIterations(opt_.pressure_max_iterations);
      phi = m.phi_prev.size() == N ? Eigen::VectorXd(m.cg_ic->solveWithGuess(b, m.phi_prev)) : Eigen::VectorXd(m.cg_ic->solve(b));
      ok = m.cg_ic->info() == Eigen::Success;
      info.pressure_iterations = static_cast<int>(m.cg_ic->iterations());
      err = m.cg_ic->error();
    } else {
      m.cg_jac->setTolerance(rel);
      m.cg_jac->setMaxIterations(opt_.pressure_max_iterations);
      phi = m.phi_prev.size() == N ? Eigen::VectorXd(m.cg_jac->solveWithGuess(b, m.phi_prev)) : Eigen::VectorXd(m.cg_jac->solve(b));
      ok = m.cg_jac->info() == Eigen::Success;
      info.pressure_iterations = static_cast<int>(m.cg_jac->iterations());
      err = m.cg_jac->error();
    }
    info.pressure_residual = err * bnorm / snorm;
    if (!ok) {
      char msg[400];
      std::snprintf(msg, sizeof msg,
                    "gas: the pressure solver did not converge in %d iterations (gas_solver.pressure_max_iterations "
                    "= %d): relative residual %.3g, tolerance gas_solver.pressure_tolerance = %.3g; raise "
                    "gas_solver.pressure_max_iterations, loosen the tolerance, or check the boundary conditions",
                    info.pressure_iterations, opt_.pressure_max_iterations, info.pressure_residual,
                    opt_.pressure_tolerance);
      throw CheckFailed(msg);
    }
  }

  m.phi_prev = phi;

  // --- velocity correction and pressure update ----------------------------------------------
  double dumax = 0.0;
  auto phi_at = [&](const Idx& q) { return phi[static_cast<long>(grid_.cell_index(q[0], q[1], q[2]))]; };
  for (int c = 0; c < 3; ++c) {
    const Axis ac = static_cast<Axis>(c);
    const double h = grid_.h(ac);
    const int n = nc[c];
    Field& us = m.ustar[ac];
    const std::ptrdiff_t sc = c == 0 ? 1 : c == 1 ? nc[0] : static_cast<std::ptrdiff_t>(nc[0]) * nc[1];  // phi
    const Field& bet = beta_[ac];
    const Field& uold = u_[ac];
    const double* __restrict e1 = m.E1.a.data();
    const std::ptrdiff_t sE1 = m.E1.stride(c);
    const Idx fe = grid_.extent(grid::face_location(ac));
    for (int k = 0; k < fe[2]; ++k)
      for (int j = 0; j < fe[1]; ++j)
        for (int i = 0; i < fe[0]; ++i) {
          const Idx f{i, j, k};
          const std::ptrdiff_t ip = static_cast<std::ptrdiff_t>(m.E1.id(i, j, k));
          const double ef = 0.5 * (e1[ip] + e1[ip - sE1]);
          const std::size_t fi = us.index(i, j, k);
          const double af = rho * ef / dt + bet[fi];
          double grad = 0.0;
          bool corrected = true;
          if (f[c] > 0 && f[c] < n) {
            const std::ptrdiff_t ci = static_cast<std::ptrdiff_t>(grid_.cell_index(i, j, k));
            grad = (phi[ci] - phi[ci - sc]) / h;
          } else if (per(c)) {
            const Idx cp = f, cm = shifted(f, c, -1);
            Idx w = cm;
            w[c] = n - 1;
            Idx e = cp;
            e[c] = 0;
            grad = (phi_at(e) - phi_at(w)) / h;
          } else {
            const int s = f[c] == 0 ? 0 : 1;
            if (bc_[2 * c + s].type == BcType::pressure_outlet) {
              const Idx cell = s == 0 ? f : shifted(f, c, -1);
              const double pb = outlet_phi(c, s, cell);
              grad = s == 0 ? (phi_at(cell) - pb) / (0.5 * h) : (pb - phi_at(cell)) / (0.5 * h);
            } else {
              corrected = false;
            }
          }
          double& v = us[fi];
          if (corrected) v -= ef / af * grad;
          dumax = std::max(dumax, std::abs(v - uold[fi]) / dt);
        }
  }
  for_each(nc, [&](const Idx& q) { p_(q[0], q[1], q[2]) += phi_at(q); });
  u_ = m.ustar;
  eps_old_ = eps_;
  if (m.has_next) {
    eps_ = m.eps_next;
    ++eps_version_;
  }
  m.has_next = false;
  time_ = t1;
  last_dt_ = dt;
  ++steps_;

  // --- divergence residual of the new state -------------------------------------------------
  double dmax = 0.0;
  {
    const FaceVector s = superficial_velocity();
    for_each(nc, [&](const Idx& q) {
      double d = (eps_(q[0], q[1], q[2]) - eps_old_(q[0], q[1], q[2])) / dt;
      for (int c = 0; c < 3; ++c) {
        const Axis ac = static_cast<Axis>(c);
        const Idx qp = shifted(q, c, 1);
        d += (s[ac](qp[0], qp[1], qp[2]) - s[ac](q[0], q[1], q[2])) / grid_.h(ac);
      }
      m.div_residual(q[0], q[1], q[2]) = d;
      dmax = std::max(dmax, std::abs(d));
    });
  }
  info.max_divergence = dmax;
  info.max_velocity_change = dumax;
  last_ = info;
  return info;
}

Field GasSolver::divergence_residual() const { return impl_->div_residual; }

void GasSolver::save(BinaryWriter& w) const {
  const Impl& m = *impl_;
  w.tag("gas ");
  for (const FaceVector* f : {&u_, &beta_, &vp_, &src_})
    for (int c = 0; c < 3; ++c) w.put_vector((*f)[static_cast<Axis>(c)].data());
  for (const Field* f : {&p_, &eps_, &eps_old_, &m.div_residual}) w.put_vector(f->data());
  w.put(time_);
  w.put(last_dt_);
  w.put(steps_);
  w.put(last_.dt);  // field by field: the struct's padding would make the bytes differ between runs
  w.put(last_.pressure_iterations);
  w.put(last_.pressure_residual);
  w.put(last_.max_divergence);
  w.put(last_.max_velocity_change);
  w.put(last_.cfl);
  w.put_bool(m.has_next);
  w.put_vector(m.eps_next.data());
  w.put_vector(std::vector<double>(m.phi_prev.data(), m.phi_prev.data() + m.phi_prev.size()));
}

void GasSolver::restore(BinaryReader& r) {
  Impl& m = *impl_;
  r.tag("gas ");
  for (FaceVector* f : {&u_, &beta_, &vp_, &src_})
    for (int c = 0; c < 3; ++c) {
      Field& x = (*f)[static_cast<Axis>(c)];
      r.get_vector(x.data(), x.size(), "a gas face field");
    }
  for (Field* f : {&p_, &eps_, &eps_old_, &m.div_residual}) r.get_vector(f->data(), f->size(), "a gas cell field");
  time_ = r.get<double>();
  last_dt_ = r.get<double>();
  steps_ = r.get<long>();
  last_.dt = r.get<double>();
  last_.pressure_iterations = r.get<int>();
  last_.pressure_residual = r.get<double>();
  last_.max_divergence = r.get<double>();
  last_.max_velocity_change = r.get<double>();
  last_.cfl = r.get<double>();
  m.has_next = r.get_bool();
  std::vector<double> v;
  r.get_vector_any(v, "the next porosity", eps_.size());
  if (m.has_next && v.size() != eps_.size()) r.fail("the next porosity has the wrong size");
  if (!v.empty()) {
    if (v.size() != eps_.size()) r.fail("the next porosity has the wrong size");
    m.eps_next = eps_;
    m.eps_next.data() = std::move(v);
  }
  std::vector<double> phi;
  r.get_vector_any(phi, "the last pressure correction", eps_.size());
  if (!phi.empty() && phi.size() != eps_.size()) r.fail("the last pressure correction has the wrong size");
  m.phi_prev = Eigen::Map<const Eigen::VectorXd>(phi.data(), static_cast<Eigen::Index>(phi.size()));
  m.dirty = true;  // the matrix is rebuilt from the restored eps, beta and dt: the same matrix
  ++eps_version_;
}

Diagnostics GasSolver::diagnostics() const {
  Diagnostics D;
  D.time = time_;
  D.steps = steps_;
  const FaceVector s = superficial_velocity();
  for (int c = 0; c < 3; ++c) {
    const Axis ac = static_cast<Axis>(c);
    const double A = grid_.face_area(ac);
    const int n = grid_.n(ac);
    if (bc_[2 * c].type == BcType::periodic) continue;
    Idx e = grid_.extent(grid::face_location(ac));
    e[c] = 1;
    for_each(e, [&](Idx q) {
      q[c] = 0;
      const double lo = s[ac](q[0], q[1], q[2]) * A;  // into the domain if positive
      q[c] = n;
      const double hi = s[ac](q[0], q[1], q[2]) * A;  // out of the domain if positive
      (lo >= 0.0 ? D.inflow : D.outflow) += std::abs(lo);
      (hi >= 0.0 ? D.outflow : D.inflow) += std::abs(hi);
    });
  }
  if (last_dt_ > 0.0) {
    double ds = 0.0;
    for (std::size_t n = 0; n < eps_.size(); ++n) ds += eps_[n] - eps_old_[n];
    D.storage_rate = ds * grid_.cell_volume() / last_dt_;
  }
  const double ref = std::max({D.inflow, D.outflow, std::abs(D.storage_rate), 1e-300});
  D.mass_imbalance = (D.inflow - D.outflow - D.storage_rate) / ref;
  D.max_divergence = impl_->div_residual.max_abs();
  for (int c = 0; c < 3; ++c) D.max_velocity = std::max(D.max_velocity, u_[static_cast<Axis>(c)].max_abs());
  const Field ux = cell_velocity(Axis::x), uy = cell_velocity(Axis::y), uz = cell_velocity(Axis::z);
  for (std::size_t n = 0; n < eps_.size(); ++n)
    D.kinetic_energy += 0.5 * props_.density * eps_[n] * (ux[n] * ux[n] + uy[n] * uy[n] + uz[n] * uz[n]);
  D.kinetic_energy *= grid_.cell_volume();
  return D;
}

Field GasSolver::cell_velocity(Axis c) const {
  Field out(grid_, Location::cell);
  const int ci = static_cast<int>(c);
  for_each(grid_.cells(), [&](const Idx& q) {
    const Idx qp = shifted(q, ci, 1);
    out(q[0], q[1], q[2]) = 0.5 * (u_[c](q[0], q[1], q[2]) + u_[c](qp[0], qp[1], qp[2]));
  });
  return out;
}

namespace {
std::vector<double> plane_average(const Grid& g, const Field& f, Axis a) {
  const int ai = static_cast<int>(a);
  std::vector<double> out(static_cast<std::size_t>(g.n(a)), 0.0);
  for_each(g.cells(), [&](const Idx& q) { out[static_cast<std::size_t>(q[ai])] += f(q[0], q[1], q[2]); });
  const double per_plane = static_cast<double>(g.num_cells()) / g.n(a);
  for (double& x : out) x /= per_plane;
  return out;
}
}  // namespace

std::vector<double> GasSolver::pressure_profile(Axis a) const { return plane_average(grid_, pressure(), a); }
std::vector<double> GasSolver::modified_pressure_profile(Axis a) const { return plane_average(grid_, p_, a); }

}  // namespace hotbed::gas
