// hotbed bench — the DEM throughput benchmark (`hotbed bench dem`, and the standalone
// executable hotbed_bench_dem built from bench/bench_dem_main.cpp).
//
// Settles the paper's H0/W = 0.5 bed, exactly the scene of the LIGGGHTS deck
// bench/liggghts/in.settle: 37,225 spheres of d = 0.995 mm, rho = 667 kg/m^3 on a
// simple-cubic lattice of spacing 1 mm (80 x 10 x 46 full layers + 425 sites; lib/dem/arrangement.h
// reproduces the deck's lattice and its `displace_atoms random` jitter bit for bit), box
// 0.08 x 0.01 x 0.2 m with six plane walls, Hertz-Mindlin with tangential history, E = 5e5 Pa,
// nu = 0.45, e = 0.6, mu = 0.3, gravity 9.81 m/s^2, dt = 1e-5 s, skin 0.2 mm. Reports
// particle-steps per second over the timed loop (the LIGGGHTS figure is N * steps / loop time),
// the throughput of each segment, and the end state: mean coordination number
// (particle-particle contacts per particle), bed height and kinetic energy.
#pragma once

#include <string>

#include "lib/core/json.h"

namespace hotbed::bench {

/// The paper's H0/W = 0.5 bed (the LIGGGHTS deck bench/liggghts/in.settle).
inline constexpr long kPaperBedParticles = 37225;

struct DemBenchOptions {
  long steps = 20000;       ///< time steps (the LIGGGHTS deck runs 20000 of 1e-5 s)
  long segment = 1000;      ///< steps per reported segment
  double jitter = 2.0e-6;   ///< largest horizontal lattice displacement [m]
  double skin = 2.0e-4;     ///< Verlet skin [m]
  int sort_interval = 1000; ///< spatial sort interval [steps], 0 = never
  std::string model = "hertz_mindlin";
  /// Particles: 37,225 is the paper's bed (the deck); another count widens the box in x at the
  /// same lattice, depth (10 sites) and fill height, so the bed is the same bed, longer.
  long particles = kPaperBedParticles;
  int threads = 0;          ///< DEM threads (0: HOTBED_THREADS, else the cores there are)
};

/// Run the benchmark; returns the JSON result and fills `text` with the human-readable table.
Json run_dem_bench(const DemBenchOptions& o, std::string& text_out);

}  // namespace hotbed::bench
