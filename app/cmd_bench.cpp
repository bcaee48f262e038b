// hotbed bench — throughput benchmarks (speed lives here, never in tests).
//
//   hotbed bench dem                          settle the paper's H0/W = 0.5 bed, 20,000 steps
//   hotbed bench dem --steps 2000 --format json
//   hotbed bench dem --jitter 0               the perfect lattice (columns that never touch sideways)
//   hotbed bench dem --threads 2              two threads (default: HOTBED_THREADS, else the cores there are)
//   hotbed bench dem --particles 300000       a wider bed of the same particles (cost per particle-step against N)
//   hotbed bench cfd-dem                      the paper's bubbling bed, 0.05 s, coupled vs the DEM alone
//   hotbed bench cfd-dem --end-time 0.002 --format json
//
// The benchmarks themselves are bench/dem_bench.h (also built alone as hotbed_bench_dem) and
// bench/cfd_dem/cfd_dem_bench.h (docs/bench_cfd_dem.md).
#include <iostream>
#include <sstream>

#include "app/command.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "bench/cfd_dem/cfd_dem_bench.h"
#include "bench/dem_bench.h"
#include "lib/dem/threads.h"

namespace hotbed::app {
namespace {

class BenchCommand : public Command {
 public:
  std::string description() const override { return "throughput benchmarks: dem (the paper's bed settling), cfd-dem (the coupled bed against the DEM alone); particle-steps/s"; }
  int order() const override { return 80; }
  void setup(CLI::App& sub) override {
    sub.require_subcommand(1);
    dem_ = sub.add_subcommand("dem", "settle the paper's H0/W = 0.5 bed (37,225 particles, LIGGGHTS deck in.settle); prints particle_steps_per_s");
    dem_->add_option("--steps", steps_, "time steps to run (the LIGGGHTS deck runs 20000; each step is 1e-5 s)")->check(CLI::Range(1L, 100000000L));
    dem_->add_option("--jitter", jitter_, "largest random horizontal lattice displacement [m] (deck: 2e-6; 0 = perfect lattice)")->check(CLI::Range(0.0, 2.5e-6));
    dem_->add_option("--skin", skin_, "Verlet skin [m] (deck: 2e-4)")->check(CLI::Range(0.0, 1e-3));
    dem_->add_option("--sort-interval", sort_interval_, "spatial sort every this many steps (0 = never)")->check(CLI::Range(0, 1000000000));
    dem_->add_option("--model", model_, "contact law: hertz_mindlin | linear_spring_dashpot")->check(CLI::IsMember({"hertz_mindlin", "linear_spring_dashpot"}));
    dem_->add_option("--segment", segment_, "steps per reported segment (throughput is also given per segment)")->check(CLI::Range(1L, 100000000L));
    dem_->add_option("--particles", particles_, "particles: 37225 is the paper's bed; another count widens the box in x at the same depth and fill height")
        ->check(CLI::Range(100L, 20000000L));
    dem_->add_option("--threads", threads_, "threads of the DEM loops (default: HOTBED_THREADS, else the cores there are)")
        ->check(CLI::Range(1, dem::max_threads()));
    add_format_option(*dem_, format_);

    cfd_ = sub.add_subcommand("cfd-dem", "the paper's H0/W = 0.5, u0 = 0.5 m/s bubbling bed coupled, and the same particles with the "
                                         "DEM alone, side by side; prints both particle-steps/s and their ratio (goal >= 0.7)");
    cfd_->add_option("--end-time", cfd_opt_.end_time, "simulated time of each run [s], rounded to whole gas steps (2e-4 s in the paper scene)")
        ->check(positive_number());
    cfd_->add_option("--segment", cfd_opt_.segment, "simulated time per reported segment [s]; the two runs alternate by segment")
        ->check(positive_number());
    cfd_->add_option("--scene", cfd_opt_.scene_file, "scene file (TOML) instead of the embedded scenes/paper/bubbling_h05_u05.toml");
    cfd_->add_option("--threads", threads_, "threads of the DEM loops (default: HOTBED_THREADS, else the cores there are)")
        ->check(CLI::Range(1, dem::max_threads()));
    cfd_->add_option("--set", cfd_opt_.sets, "override a scene value in both runs: key.path=value (repeatable, validated)");
    add_format_option(*cfd_, format_);
  }

  int run(CLI::App&) override {
    if (cfd_->parsed()) {
      dem::apply_thread_count(threads_);
      bench::CfdDemBenchOptions o = cfd_opt_;
      o.progress = &std::cerr;
      std::string text;
      Json out = bench::run_cfd_dem_bench(o, text);
      out["options"] = options_used(*cfd_);
      emit(format_, out, text);
      return 0;
    }
    bench::DemBenchOptions o;
    o.steps = steps_;
    o.segment = segment_;
    o.jitter = jitter_;
    o.skin = skin_;
    o.sort_interval = sort_interval_;
    o.model = model_;
    o.particles = particles_;
    o.threads = threads_;
    std::string text;
    Json out = bench::run_dem_bench(o, text);
    out["options"] = options_used(*dem_);
    emit(format_, out, text);
    return 0;
  }

 private:
  CLI::App* dem_ = nullptr;
  CLI::App* cfd_ = nullptr;
  bench::CfdDemBenchOptions cfd_opt_;
  long steps_ = 20000, segment_ = 1000;
  double jitter_ = 2.0e-6, skin_ = 2.0e-4;
  int sort_interval_ = 1000, threads_ = 0;
  long particles_ = bench::kPaperBedParticles;
  std::string model_ = "hertz_mindlin";
  Format format_ = Format::text;
};

}  // namespace
}  // namespace hotbed::app

HOTBED_REGISTER(hotbed::app::Command, hotbed::app::BenchCommand, "bench")
