// hotbed — gas-flow manufactured-solution runs (verification/mms), shared by the verify cases,
// the tests and tutorial t04.
//
// A run solves the 2-D (x-z, ny = 1) manufactured problem of mms_flow_generated.h on an n x 1 x n
// grid of [0,1] x [0,1/n] x [0,1] (or the same problem turned into the y-z or x-y plane) with the exact velocity prescribed on the four walls (x_min, x_max,
// z_min, z_max) and free slip on y_min / y_max, the exact porosity eps(x, t), the exact momentum
// source S(x, t) and a uniform implicit drag beta (u - v_p). Errors are taken against the exact
// fields at the end: velocity on every face (L2 over faces with weight h^2, and max), pressure in
// cells after removing the mean of both (the pressure is only defined up to a constant here).
#pragma once

#include <array>
#include <vector>

#include "lib/gas/gas_solver.h"
#include "verification/mms/mms_flow_generated.h"

namespace hotbed::verification {

struct FlowMmsSpec {
  int n = 16;                                   ///< cells per direction
  bool transient = false;
  gas::Convection convection = gas::Convection::central;
  mms_flow::FlowParams params{};
  double t_end = 0.2;                           ///< transient: end time [s]
  double dt = 0.0;                              ///< transient: time step [s] (0: 0.5 * stable dt)
  double steady_tolerance = 1.0e-6;             ///< steady: stop when max |du/dt| < this [m/s^2] (~1e-7 m/s from steady: far below the errors)
  long max_steps = 400000;
  /// Axis normal to the plane of the problem (one cell, free slip): 1 = y (the x-z plane, default);
  /// 0 = x (the MMS x runs along y); 2 = z (the MMS z runs along y). The errors must not depend on it.
  int normal_axis = 1;
};

struct FlowMmsResult {
  double u_l2 = 0.0, u_linf = 0.0, p_l2 = 0.0, p_linf = 0.0;  ///< [m/s], [Pa]
  double max_divergence = 0.0;   ///< max |div(eps u) + d eps/dt| at the end [1/s]
  double dt = 0.0;               ///< [s]
  long steps = 0;
  double wall_s = 0.0;
  double final_velocity_change = 0.0;  ///< steady: max |du/dt| at the last step [m/s^2]
  std::array<double, 3> where_u_linf{}, where_p_linf{};  ///< positions of the largest errors [m]
  /// u - u_exact on every face at the end [m/s], in a fixed order (the A faces, then the B faces),
  /// all of weight h^2: u_l2 is its root mean square. Two runs on one grid can be combined (the
  /// time-step case extrapolates two of them to dt = 0 to estimate the error left by space alone).
  std::vector<double> u_error;
};

FlowMmsResult run_flow_mms(const FlowMmsSpec& spec);

/// The 0.5 * stable time step of the transient problem at t = 0 on an n-cell grid [s].
double flow_mms_stable_dt(const FlowMmsSpec& spec);

}  // namespace hotbed::verification
