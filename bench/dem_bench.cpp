#include "bench/dem_bench.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "lib/core/timer.h"
#include "lib/dem/arrangement.h"
#include "lib/dem/system.h"
#include "lib/dem/threads.h"

namespace hotbed::bench {

Json run_dem_bench(const DemBenchOptions& o, std::string& text_out) {
    using namespace hotbed::dem;
    WallTimer setup_timer;
    const int threads = apply_thread_count(o.threads);
    // Another particle count: the same 1 mm lattice, 10 sites deep, as many sites wide as keep
    // the 46.5 layers of the paper's bed (80 sites wide for 37,225 particles).
    const double width = o.particles == kPaperBedParticles
                             ? 0.08
                             : 1.0e-3 * std::max(2.0, std::ceil(80.0 * static_cast<double>(o.particles) /
                                                                 static_cast<double>(kPaperBedParticles)));
    LatticeSpec L;
    L.region = Region{{0.0, 0.0, 0.0}, {width, 0.01, 0.2}};
    L.spacing = 1.0e-3;
    L.diameter = 0.995e-3;
    L.count = o.particles;
    L.jitter = o.jitter;
    L.seed = 15485863;
    const Arrangement A = make_lattice(L);
    ParticleSet ps;
    ps.reserve(A.size());
    for (std::size_t i = 0; i < A.size(); ++i)
      ps.add({A.position[i][0], A.position[i][1], A.position[i][2]}, A.diameter[i], 667.0);
    DemParameters p;
    p.model = contact_model_from_name(o.model);
    p.dt = 1.0e-5;
    p.skin = o.skin;
    p.sort_interval = o.sort_interval;
    p.gravity = {0.0, 0.0, -9.81};
    p.class_materials = {Material{5.0e5, 0.45, 0.6, 0.3}};
    p.wall_material = Material{5.0e5, 0.45, 0.6, 0.3};
    p.walls = box_walls({0.0, 0.0, 0.0}, {width, 0.01, 0.2});
    DemSystem sys(std::move(ps), p);
    const double setup_s = setup_timer.seconds();
    const double n = static_cast<double>(sys.particles().size());

    Json segments = Json::array();
    std::ostringstream text;
    text << "hotbed bench dem: " << sys.particles().size() << " particles, " << o.steps << " steps of "
         << p.dt << " s, " << contact_model_name(p.model) << ", jitter " << o.jitter << " m, skin " << o.skin
         << " m, box " << width << " x 0.01 x 0.2 m, " << threads << (threads == 1 ? " thread\n" : " threads\n");
    text << "  segment   steps      t [s]   wall [s]   particle-steps/s   CPU [s]  particle-steps/CPU-s   coordination   bed height [m]\n";
    double timed = 0.0, cpu = 0.0;
    long done = 0;
    while (done < o.steps) {
      const long k = std::min(o.segment, o.steps - done);
      WallTimer t;
      const std::clock_t c0 = std::clock();
      sys.advance(k);
      const double s = t.seconds();
      const double cpu_seg = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      cpu += cpu_seg;
      timed += s;
      done += k;
      const Diagnostics d = sys.diagnostics();  // not timed
      Json seg = Json::object();
      seg["end_step"] = done;
      seg["wall_s"] = s;
      seg["particle_steps_per_s"] = n * static_cast<double>(k) / s;
      seg["cpu_s"] = cpu_seg;
      seg["particle_steps_per_cpu_s"] = n * static_cast<double>(k) / cpu_seg;
      seg["coordination"] = d.coordination;
      seg["bed_height_m"] = d.bed_height;
      segments.push_back(seg);
      char line[240];
      std::snprintf(line, sizeof line, "  %7zu %7ld %10.4f %10.3f %18.4g %9.3f %18.4g %14.4f %16.6f\n", segments.items().size(), done,
                    sys.time(), s, n * static_cast<double>(k) / s, cpu_seg, n * static_cast<double>(k) / cpu_seg, d.coordination, d.bed_height);
      text << line;
    }
    const Diagnostics d = sys.diagnostics();
    const double rate = n * static_cast<double>(o.steps) / timed;
    Json out = Json::object();
    out["benchmark"] = "dem";
    out["particles"] = static_cast<long>(n);
    out["threads"] = threads;
    Json box = Json::array();
    for (double e : {width, 0.01, 0.2}) box.push_back(e);
    out["box_m"] = box;
    struct rusage ru {};
    getrusage(RUSAGE_SELF, &ru);
    const double rss = 1024.0 * static_cast<double>(ru.ru_maxrss);  // Linux: kilobytes
    out["peak_rss_bytes"] = rss;
    out["peak_rss_bytes_per_particle"] = rss / n;
    out["cpu_s_per_particle_step"] = cpu / (n * static_cast<double>(o.steps));
    out["wall_s_per_particle_step"] = timed / (n * static_cast<double>(o.steps));
    out["steps"] = o.steps;
    out["dt_s"] = p.dt;
    out["model"] = contact_model_name(p.model);
    out["jitter_m"] = o.jitter;
    out["skin_m"] = o.skin;
    out["setup_s"] = setup_s;
    out["wall_s"] = timed;
    out["particle_steps_per_s"] = rate;
    out["cpu_s"] = cpu;
    out["particle_steps_per_cpu_s"] = n * static_cast<double>(o.steps) / cpu;
    out["coordination"] = d.coordination;
    out["bed_height_m"] = d.bed_height;
    out["kinetic_energy_J"] = d.kinetic_translational;
    out["rotational_energy_J"] = d.kinetic_rotational;
    out["max_overlap_m"] = d.max_overlap;
    out["neighbour_builds"] = d.neighbour_builds;
    out["sorts"] = d.sorts;
    out["time_step"] = sys.time_step_limits().to_json();
    out["segments"] = segments;
    text << "particle_steps_per_s = " << rate
         << "  (against LIGGGHTS measured side by side: bench/liggghts/compare.py)\nmean coordination = " << d.coordination << ", bed height = " << d.bed_height
         << " m, kinetic energy = " << d.kinetic_translational << " J (rotational " << d.kinetic_rotational
         << " J), neighbour builds = " << d.neighbour_builds << ", sorts = " << d.sorts << ", wall " << timed
         << " s (+ setup " << setup_s << " s); CPU time " << cpu << " s = "
         << n * static_cast<double>(o.steps) / cpu << " particle-steps per CPU second (the machine may be shared)\n";
    text_out = text.str();
  return out;
}

}  // namespace hotbed::bench
