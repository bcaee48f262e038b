// hotbed — quantities of interest that a study computes from a run's files, not read from its
// summary.json (docs/study.md, "Derived metrics"). Each is named `derived.NAME`:
//
//   derived.u_mf_m_per_s    minimum-fluidization velocity read off the pressure-drop curve of a
//                           scene whose inlet velocity is ramped (boundary.z_min.ramp_time > 0)
//   derived.u_mf_vs_drag    that u_mf over the scene's own drag law's u_mf at the bed's initial
//                           voidage, minus 1 (exact value 0)
//
// The read-off (the classic construction): dp(t) of DIR/timeseries.csv minus its value at t = 0
// (the gas column: the bed is at rest and U = 0 then) against U(t) = U_max min(t / T_ramp, 1);
// the fixed-bed branch is a least-squares fit dp = a U + b U^2 (Ergun's form) to the points before
// dp first reaches 0.6 W with dp >= 0.1 W, W the buoyant weight of the bed per area,
// sum_p V_p (rho_p - rho_g) |g| / (L_x L_y), the particles of DIR/particles_final.csv; u_mf is
// where the branch reaches W. (The measured plateau is not used: in a narrow bed it swings by
// +-25 % with the slugs, and on a slow ramp its window holds the overshoot at the onset.)
// The drag law's own u_mf solves, by bisection,
//     18 mu (1 - eps) F(eps, Re) U / (eps d^2) = (1 - eps)(rho_p - rho_g) |g|,  Re = rho_g d U / mu,
// the drag on the particles per bed volume (with the pressure-gradient force) equal to their
// buoyant weight, at eps = the bed_voidage column at t = 0 (cells below the 99 % bed height).
#pragma once

#include <string>
#include <vector>

#include "lib/core/scene.h"

namespace hotbed::study {

/// The derived metrics, by name (with the "derived." prefix).
const std::vector<std::string>& derived_metrics();

/// True if `metric` starts with "derived." (then it must be one of derived_metrics()).
bool is_derived_metric(const std::string& metric);

/// Everything the metric needs from the scene and its run, checked before any run: an unknown
/// name, a scene without a ramped velocity inlet at z_min, no gas flow or drag, no CSV output, or an
/// end time before the end of the ramp, throw InputError naming the option or key.
void check_derived_metric(const std::string& metric, const Scene& scene, double end_time);

/// The metric of the run whose output is `run_dir` (its timeseries.csv), for `scene`. Throws
/// Error with a message that says what was missing (too few points on the plateau or the branch).
double derived_metric(const std::string& metric, const Scene& scene, const std::string& run_dir);

/// The drag law `drag`'s own minimum-fluidization velocity [m/s] at voidage eps (see above).
double drag_law_u_mf(const std::string& drag, double eps, double d, double rho_p, double rho_g, double mu, double g);

/// u_mf read off a ramp: U and dp (gas column removed) in time order, W the buoyant bed weight
/// per area. Throws Error when dp never reaches W or the fixed-bed branch has fewer than 3 points.
double read_off_u_mf(const std::vector<double>& U, const std::vector<double>& dp, double W);

}  // namespace hotbed::study
