// hotbed bench cfd-dem — what the coupling costs: the paper's bubbling bed coupled, and the same
// particles with the DEM alone, side by side in one process (docs/bench_cfd_dem.md).
//
// (a) coupled: the scene as given (default: the embedded scenes/paper/bubbling_h05_u05.toml,
//     H0/W = 0.5, u0 = 0.5 m/s, 37,225 particles, gas 32 x 4 x 80, dt_gas 2e-4 s, dt_dem 1e-5 s),
//     run through hotbed::sim::Simulation exactly as `hotbed run` does (no output files);
// (b) DEM alone: the same scene with physics.effects cut to the DEM effects it names
//     (particle_motion, gravity, contacts, rotation), stepped for the same number of DEM steps
//     (coupled: gas steps x dt_gas / dt_dem).
// The two runs alternate segment by segment (a, b, a, b, ...), so a change of load on a shared
// machine falls on both. Reported: particle-steps per second (particles x DEM steps / wall s) and
// per CPU second for each, their ratio (goal: coupled >= 0.7 x DEM alone), the throughput of every
// segment, the end state, and where the wall time went: every stage and effect, from
// Simulation::stage_seconds(), including the DEM sub-steps of each run by themselves. Only
// Simulation::step() is timed; construction is reported apart as setup.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "lib/core/json.h"

namespace hotbed::bench {

struct CfdDemBenchOptions {
  double end_time = 0.05;            ///< simulated time of each run [s]
  double segment = 0.01;             ///< simulated time per reported segment [s]
  std::string scene_file;            ///< empty: the embedded paper scene
  std::vector<std::string> sets;     ///< scene overrides "key.path=value", applied to both runs
  std::ostream* progress = nullptr;  ///< setup messages and one line per segment (stderr); may be null
};

/// The goal: the coupled run keeps at least this fraction of the DEM-alone particle-steps/s.
inline constexpr double kCfdDemGoalRatio = 0.7;

/// The DEM effects the DEM-alone run keeps (those of them the scene names).
inline const std::vector<std::string>& cfd_dem_bench_dem_effects() {
  static const std::vector<std::string> e = {"particle_motion", "gravity", "contacts", "rotation"};
  return e;
}

/// Run the benchmark; returns the JSON result and fills `text_out` with the readable table.
/// Throws InputError for a bad scene, a scene without gas_flow and particle_motion, or an end
/// time shorter than one gas step.
Json run_cfd_dem_bench(const CfdDemBenchOptions& o, std::string& text_out);

}  // namespace hotbed::bench
