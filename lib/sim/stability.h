// hotbed — the stability limits that apply to a scene, with the scene's margin against each
// (`hotbed run SCENE --explain`; docs/stability.md gives the formulas and the paper scene's
// margins).
//
//     const Pipeline p = check_scene(scene);
//     for (const StabilityLimit& l : stability_limits(scene, p)) ...   // l.margin = l.limit / l.step
//
// Only the limits of the effects the scene names are listed: the DEM step against the Rayleigh
// time and the Hertz contact duration (particle_motion with contacts), the gas step against the
// convective limits of the flow (gas_flow) and of the gas energy (gas_energy), and the time scales
// the exchanges relax over — the particle momentum response time (drag) and the particle and gas
// thermal relaxation times (interphase_heat). Enforced limits are the ones the run refuses
// (StabilityError, exit 2, before the first step or at the step that crosses them) unless
// time.allow_unstable_dt = true; advisory ones are stable at any step (exact relaxation,
// implicit exchange) and say what a step above them no longer resolves.
//
// The numbers come from the code that enforces them where there is one (dem::rayleigh_time,
// dem::hertz_time, dem::pair_material, GasSolver::stability_limits, the closures of the scene),
// evaluated on estimates of the state the scene will reach (bed voidage, inlet and bubble
// velocities), each stated in its explanation.
#pragma once

#include <string>
#include <vector>

#include "lib/core/json.h"
#include "lib/sim/effects.h"

namespace hotbed {
class Scene;
}

namespace hotbed::sim {

struct StabilityLimit {
  std::string name;         ///< e.g. "dem_rayleigh"
  std::string step_key;     ///< the step compared: "time.dt_dem" or "time.dt_gas"
  double step = 0.0;        ///< that step [s]
  double limit = 0.0;       ///< the largest step the limit allows (enforced) or advises [s]
  double time_scale = 0.0;  ///< the physical time behind it (t_R, t_c, tau, h/u) [s]
  double margin = 0.0;      ///< limit / step (< 1: the step is above the limit)
  bool enforced = false;    ///< refused unless time.allow_unstable_dt
  std::string explanation;  ///< the formula, its inputs and what the limit protects
};

/// Every limit that applies to the scene's named effects, DEM first, then gas, then exchange.
/// Builds the gas solver (cheap: no particles) to read its own start-of-run limit.
std::vector<StabilityLimit> stability_limits(const Scene& scene, const Pipeline& pipeline);

/// A table for `--explain`, one limit a line (plus its explanation), with a header saying what
/// margin and enforced mean and whether time.allow_unstable_dt is set.
std::string explain_stability(const std::vector<StabilityLimit>& limits, bool allow_unstable);

/// [{name, step_key, step_s, limit_s, time_scale_s, margin, enforced, explanation}, ...]
Json stability_json(const std::vector<StabilityLimit>& limits);

/// The bed voidage the estimates use [-]: lattice 1 - pi d^3 / (6 a^3); random
/// 1 - solids fraction (given, or count V_p / region volume); csv 0.4 (assumed, a packed bed).
double estimated_bed_voidage(const Scene& scene);

}  // namespace hotbed::sim
