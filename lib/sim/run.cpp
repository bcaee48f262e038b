// hotbed run — a Simulation with progress, snapshots, time series, profiles and figures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "lib/core/error.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/dem/arrangement.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "lib/io/vtk.h"
#include "lib/sim/diagnostics.h"
#include "lib/sim/progress.h"
#include "lib/sim/simulation.h"
#include "lib/sim/statistics.h"

namespace hotbed::sim {
namespace {

std::string numbered(const std::string& stem, int k, const std::string& ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%05d", k);
  return stem + buf + ext;
}

/// True for "<stem>_<5 or more digits><ext>", the names numbered() makes.
bool is_numbered(const std::string& name, const std::string& stem, const std::string& ext) {
  const std::string pre = stem + "_";
  if (name.size() < pre.size() + 5 + ext.size() || name.compare(0, pre.size(), pre) != 0 ||
      name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
    return false;
  for (size_t i = pre.size(); i < name.size() - ext.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  return true;
}

/// Remove the snapshots an earlier run left in `dir` (particles_NNNNN.vtp, gas_NNNNN.vtr and their
/// collections particles.pvd, gas.pvd; regular files only), so the new series is not mixed with
/// stale files and no collection points at removed ones. Nothing else is touched.
void remove_stale_snapshots(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code ec2;
    if ((is_numbered(name, "particles", ".vtp") || is_numbered(name, "gas", ".vtr") || name == "particles.pvd" ||
         name == "gas.pvd") &&
        it->is_regular_file(ec2))
      stale.push_back(it->path());
  }
  for (const auto& f : stale) {
    std::error_code ec3;
    fs::remove(f, ec3);
    if (ec3) throw InputError("cannot remove the stale snapshot '" + f.string() + "' from an earlier run: " + ec3.message());
  }
}

struct ParticleOutput {
  std::string dir;
  std::vector<std::pair<double, std::string>> series;
  void write(const dem::DemSystem& sys, int k) {
    const auto& ps = sys.particles();
    const size_t n = ps.size();
    std::vector<double> x(n), y(n), z(n), vx(n), vy(n), vz(n), d(n), T(n), cls(n), id(n);
    for (size_t i = 0; i < n; ++i) {
      x[i] = ps.position[i].x; y[i] = ps.position[i].y; z[i] = ps.position[i].z;
      vx[i] = ps.velocity[i].x; vy[i] = ps.velocity[i].y; vz[i] = ps.velocity[i].z;
      d[i] = ps.diameter[i]; T[i] = ps.temperature[i];
      cls[i] = ps.class_index[i]; id[i] = static_cast<double>(ps.id[i]);
    }
    const std::string file = numbered("particles", k, ".vtp");
    write_vtk_particles(dir + "/" + file, x, y, z,
                        {{"diameter_m", &d}, {"temperature_K", &T}, {"class", &cls}, {"id", &id}},
                        {{"velocity_m_per_s", &vx, &vy, &vz}});
    series.emplace_back(sys.time(), file);
    write_pvd(dir + "/particles.pvd", series);
  }
};

/// Plane average of a cell field along z [same unit as the field].
std::vector<double> z_profile(const grid::Grid& g, const grid::Field& f) {
  std::vector<double> out(g.nz(), 0.0);
  for (int k = 0; k < g.nz(); ++k) {
    double s = 0.0;
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) s += f(i, j, k);
    out[k] = s / (g.nx() * g.ny());
  }
  return out;
}

struct GasOutput {
  std::string dir;
  std::vector<std::pair<double, std::string>> series;
  void write(const gas::GasSolver& gs, const grid::Field* T, const grid::Field& eps_field, int k) {
    const grid::Grid& g = gs.grid();
    const std::vector<double>& eps = eps_field.data();
    const grid::Field p = gs.pressure();
    const grid::Field ux = gs.cell_velocity(grid::Axis::x), uy = gs.cell_velocity(grid::Axis::y),
                      uz = gs.cell_velocity(grid::Axis::z);
    std::vector<VtkScalar> scalars = {{"eps_g", &eps}, {"pressure_Pa", &p.data()}};
    if (T) scalars.push_back({"T_g_K", &T->data()});
    const std::string file = numbered("gas", k, ".vtr");
    write_vtk_grid(dir + "/" + file, g.nx(), g.ny(), g.nz(), g.dx(), g.dy(), g.dz(), g.origin().data(), scalars,
                   {{"u_g_m_per_s", &ux.data(), &uy.data(), &uz.data()}});
    series.emplace_back(gs.time(), file);
    write_pvd(dir + "/gas.pvd", series);
  }
};


void temperature_stats(const dem::ParticleSet& ps, double* mean, double* sd) {
  double m = 0.0, m2 = 0.0;
  for (double T : ps.temperature) m += T;
  m /= static_cast<double>(std::max<std::size_t>(1, ps.size()));
  for (double T : ps.temperature) m2 += (T - m) * (T - m);
  *mean = m;
  *sd = std::sqrt(m2 / static_cast<double>(std::max<std::size_t>(1, ps.size())));
}

}  // namespace

Json run_scene(const Scene& scene, const Pipeline& pipeline, const RunOptions& opt) {
  WallTimer wall;
  std::ostream* log = opt.log;
  const double end = opt.end_time >= 0 ? opt.end_time : scene.real("time.end");
  const std::string dir = opt.output_dir.empty() ? scene.string("output.directory") : opt.output_dir;
  const bool files = opt.write_files;
  const bool vtk = files && scene.boolean("output.vtk");
  const double interval = scene.real("output.interval");
  const double vtk_interval = scene.has("output.vtk_interval") ? scene.real("output.vtk_interval") : interval;

  Simulation sim(scene, pipeline, log);
  const State& st = sim.state();
  const bool dem = st.particles.has_value(), moving = dem && st.particles->moving;
  const bool gas = st.gas.has_value(), energy = gas && st.gas->energy != nullptr;
  const bool tp = dem && pipeline.has("particle_energy"), voidage = gas && pipeline.has("porosity");
  const bool balance = energy || tp;
  if (dem && gas && !pipeline.mapped() && log)
    *log << "note: gas and particles do not interact in this run (no porosity, drag or heat-exchange effect is named)\n";

  if (files) {
    require_output_directory(dir, opt.output_dir.empty() ? "output.directory" : "--output");
    make_directories(dir);
    write_file_atomic(dir + "/scene.toml", "# scene as run (after --set overrides): " + scene.source_name() + "\n" +
                                               scene.to_toml() + "\n");
  }
  const double dt = sim.dt();
  const long steps = static_cast<long>(std::llround(end / dt));
  const long steps_per_output = std::max(1L, static_cast<long>(std::llround(interval / dt)));
  const long steps_per_vtk = std::max(1L, static_cast<long>(std::llround(vtk_interval / dt)));
  BedStatistics stats(scene, st, end);
  const bool classes = dem && !stats.class_names().empty() && tp;
  std::vector<double> snap_times = scene.reals("statistics.snapshot_times");
  std::sort(snap_times.begin(), snap_times.end());
  size_t next_snap = 0;
  Json snapshots = Json::array();
  auto write_snapshot = [&](const std::string& label) {
    if (!files) return;
    const std::string stem = "snapshot_" + label;
    if (dem) write_file_atomic(dir + "/" + stem + "_particles.csv", particle_snapshot_csv(st, sim.time()));
    if (gas) write_file_atomic(dir + "/" + stem + "_gas.csv", gas_snapshot_csv(st, sim.time()));
    Json j = Json::object();
    j["label"] = label;
    j["time_s"] = sim.time();
    if (dem) j["particles"] = stem + "_particles.csv";
    if (gas) j["gas"] = stem + "_gas.csv";
    snapshots.push_back(j);
  };

  ParticleOutput pout{dir, {}};
  GasOutput gout{dir, {}};
  std::ostringstream ts;
  ts << "# hotbed run: " << scene.string("scene.name") << " -- time series (SI units)\ntime_s";
  if (moving) ts << ",kinetic_J,rotational_J,potential_J,elastic_J,coordination,bed_height_m,max_overlap_m,max_speed_m_per_s";
  if (gas) ts << ",gas_inflow_m3_per_s,gas_outflow_m3_per_s,gas_mass_imbalance,gas_max_divergence_per_s,gas_max_velocity_m_per_s,pressure_drop_Pa";
  if (voidage) ts << ",bed_voidage,bed_height_99_m";
  if (energy) ts << ",T_g_mean_K,T_g_outlet_K";
  if (tp) ts << ",T_p_mean_K,T_p_std_K";
  if (classes)
    for (const auto& c : stats.class_names()) ts << ",T_p_mean_" << safe_file_stem(c) << "_K,T_p_std_" << safe_file_stem(c) << "_K";
  if (balance) ts << ",heat_content_J,heat_in_boundary_J,heat_produced_J,energy_residual_relative";
  ts << "\n";
  std::vector<double> t_s, ke_s, h_s, dp_s, tg_s, tpm_s, tps_s, eps_s, res_s;
  auto record = [&](int k, bool with_vtk) {
    const double time = sim.time();
    char buf[360];
    std::snprintf(buf, sizeof buf, "%.6g", time);
    ts << buf;
    t_s.push_back(time);
    if (moving) {
      const auto d = st.particles->dem->diagnostics();
      std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g,%.9g,%.6g,%.9g,%.6g,%.6g", d.kinetic_translational,
                    d.kinetic_rotational, d.potential_gravity, d.elastic_normal, d.coordination, d.bed_height,
                    d.max_overlap, d.max_speed);
      ts << buf;
      ke_s.push_back(d.kinetic_translational + d.kinetic_rotational);
      h_s.push_back(d.bed_height);
    }
    if (dem && vtk && with_vtk) pout.write(*st.particles->dem, k);
    if (gas) {
      const auto d = st.gas->flow->diagnostics();
      const double dp = pressure_drop(st);  // inlet face to the top cell
      std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.3g,%.3g,%.6g,%.9g", d.inflow, d.outflow, d.mass_imbalance,
                    d.max_divergence, d.max_velocity, dp);
      ts << buf;
      dp_s.push_back(dp);
      if (vtk && with_vtk) gout.write(*st.gas->flow, energy ? &st.gas->T : nullptr, st.gas->eps, k);
    }
    if (voidage) {
      double H = 0.0;
      const double e = bed_voidage(st, &H);  // lib/sim/diagnostics.h
      std::snprintf(buf, sizeof buf, ",%.6g,%.6g", e, H);
      ts << buf;
      eps_s.push_back(e);
    }
    if (energy) {
      const auto prof = z_profile(st.gas->grid, st.gas->T);
      double mean = 0.0;
      for (double v : st.gas->T.data()) mean += v;
      mean /= static_cast<double>(st.gas->T.size());
      std::snprintf(buf, sizeof buf, ",%.9g,%.9g", mean, prof.back());
      ts << buf;
      tg_s.push_back(mean);
    }
    if (tp) {
      double m = 0.0, sd = 0.0;
      temperature_stats(st.particles->dem->particles(), &m, &sd);
      std::snprintf(buf, sizeof buf, ",%.9g,%.6g", m, sd);
      ts << buf;
      tpm_s.push_back(m);
      tps_s.push_back(sd);
    }
    if (classes) {
      const auto& ps = st.particles->dem->particles();
      const size_t nc = stats.class_names().size();
      std::vector<double> sum(nc, 0.0), sum2(nc, 0.0);
      std::vector<long> cnt(nc, 0);
      for (size_t i = 0; i < ps.size(); ++i) {
        const size_t c = static_cast<size_t>(ps.class_index[i]);
        sum[c] += ps.temperature[i];
        ++cnt[c];
      }
      for (size_t i = 0; i < ps.size(); ++i) {
        const size_t c = static_cast<size_t>(ps.class_index[i]);
        const double d = ps.temperature[i] - sum[c] / static_cast<double>(cnt[c]);
        sum2[c] += d * d;
      }
      for (size_t c = 0; c < nc; ++c) {
        const double m = cnt[c] ? sum[c] / static_cast<double>(cnt[c]) : NAN;
        const double sd = cnt[c] ? std::sqrt(sum2[c] / static_cast<double>(cnt[c])) : NAN;
        std::snprintf(buf, sizeof buf, ",%.9g,%.6g", m, sd);
        ts << buf;
      }
    }
    if (balance) {
      const auto b = sim.energy_balance();
      std::snprintf(buf, sizeof buf, ",%.12g,%.9g,%.9g,%.3g", b.current, b.boundary_in, b.production, b.relative);
      ts << buf;
      res_s.push_back(b.relative);
    }
    ts << "\n";
  };

  Progress progress(scene.boolean("output.progress") ? log : nullptr, end);
  int snapshot = 0;
  if (vtk) remove_stale_snapshots(dir);
  record(snapshot++, true);
  stats.sample(st, sim.time());
  auto snap_label = [](double t) {
    char b[32];
    std::snprintf(b, sizeof b, "t%08.4f", t);
    return std::string(b);
  };
  while (next_snap < snap_times.size() && snap_times[next_snap] <= sim.time() + 0.5 * dt) write_snapshot(snap_label(snap_times[next_snap++]));
  for (long s = 1; s <= steps; ++s) {
    sim.step();
    stats.sample(st, sim.time());
    while (next_snap < snap_times.size() && snap_times[next_snap] <= sim.time() + 0.5 * dt) write_snapshot(snap_label(snap_times[next_snap++]));
    if (s % steps_per_output == 0 || s == steps) {
      record(snapshot++, s % steps_per_vtk == 0 || s == steps);
      std::string status;
      char buf[160];
      if (moving) {
        const auto d = st.particles->dem->diagnostics();
        std::snprintf(buf, sizeof buf, "particles: KE %.3e J, coordination %.2f", d.kinetic_translational, d.coordination);
        status += buf;
      }
      if (gas) {
        std::snprintf(buf, sizeof buf, "%sgas: dp %.4g Pa", status.empty() ? "" : "  ", dp_s.back());
        status += buf;
      }
      if (voidage) {
        std::snprintf(buf, sizeof buf, "  bed eps %.3f", eps_s.back());
        status += buf;
      }
      if (tp) {
        std::snprintf(buf, sizeof buf, "  T_p %.2f K", tpm_s.back());
        status += buf;
      }
      progress.update(sim.time(), status);
    }
  }
  progress.finish(sim.time());
  write_snapshot("end");
  if (files && dem) {
    // The particles as they end, in the format arrangement.type = "csv" reads back (a settled bed
    // to start another run from; docs/dem_arrangements.md).
    const auto& ps = st.particles->dem->particles();
    dem::Arrangement a;
    const auto names = scene.children("classes");
    for (std::size_t i = 0; i < ps.size(); ++i) {
      a.position.push_back({ps.position[i].x, ps.position[i].y, ps.position[i].z});
      a.diameter.push_back(ps.diameter[i]);
      a.velocity.push_back({ps.velocity[i].x, ps.velocity[i].y, ps.velocity[i].z});
      if (!names.empty()) a.class_index.push_back(ps.class_index[i]);
    }
    if (!names.empty()) a.class_names = names;
    dem::write_csv(a, dir + "/particles_final.csv");
  }

  Json summary = Json::object();
  summary["scene"] = scene.source_name();
  summary["name"] = scene.string("scene.name");
  summary["pipeline"] = pipeline.to_json();
  summary["end_time_s"] = sim.time();
  summary["steps"] = steps;
  summary["wall_s"] = wall.seconds();
  if (dem) {
    summary["particles"] = static_cast<long>(st.particles->dem->particles().size());
    if (moving) {
      summary["dem_substeps"] = st.clock.substeps;
      summary["final_particles"] = st.particles->dem->diagnostics().to_json();
      summary["particle_steps_per_s"] = static_cast<double>(steps * st.clock.substeps) *
                                        static_cast<double>(st.particles->dem->particles().size()) /
                                        std::max(wall.seconds(), 1e-9);
    }
  }
  if (gas) {
    const auto d = st.gas->flow->diagnostics();
    Json g = Json::object();
    g["cells"] = st.gas->grid.num_cells();
    g["inflow_m3_per_s"] = d.inflow;
    g["outflow_m3_per_s"] = d.outflow;
    g["mass_imbalance"] = d.mass_imbalance;
    g["max_divergence_per_s"] = d.max_divergence;
    g["max_velocity_m_per_s"] = d.max_velocity;
    g["pressure_drop_Pa"] = dp_s.back();
    if (voidage) g["bed_voidage"] = eps_s.back();
    if (energy) g["T_g_mean_K"] = tg_s.back();
    summary["final_gas"] = g;
  }
  if (tp) {
    summary["T_p_mean_K"] = tpm_s.back();
    summary["T_p_std_K"] = tps_s.back();
  }
  if (balance) summary["energy_balance"] = sim.energy_balance().to_json();
  summary["statistics"] = stats.to_json();
  if (files) summary["snapshots"] = snapshots;
  if (pipeline.has("drag")) {
    Json m = Json::object();
    m["drag_impulse_on_particles_N_s"] = std::vector<double>(st.total.drag_to_particles.begin(), st.total.drag_to_particles.end());
    m["drag_impulse_on_gas_N_s"] = std::vector<double>(st.total.drag_to_gas.begin(), st.total.drag_to_gas.end());
    summary["momentum_exchange"] = m;
  }
  summary["effects"] = sim.report();
  summary["effect_calls"] = sim.calls_json();
  summary["effect_seconds"] = sim.timing_json();
  if (files) {
    summary["output_directory"] = dir;
    if (scene.boolean("output.csv")) {
      write_file_atomic(dir + "/timeseries.csv", ts.str());
      if (stats.has_temperature()) write_file_atomic(dir + "/temperature_pdf.csv", stats.pdf_csv());
      if (stats.has_velocity()) write_file_atomic(dir + "/particle_velocity_profile.csv", stats.velocity_profile_csv());
      if (gas) {
        // Axial profiles (plane averages) and the vertical velocity across the width at mid-height.
        const grid::Grid& g = st.gas->grid;
        const auto p = st.gas->flow->pressure_profile(grid::Axis::z);
        const auto Tz = energy ? z_profile(g, st.gas->T) : std::vector<double>();
        const auto ez = z_profile(g, st.gas->eps);
        std::ostringstream os;
        os << "# axial profiles at t = " << sim.time() << " s (plane averages)\nz_m,pressure_Pa,eps_g" << (energy ? ",T_g_K" : "") << "\n";
        for (int k = 0; k < g.nz(); ++k) {
          os << g.origin()[2] + (k + 0.5) * g.dz() << "," << p[k] << "," << ez[k];
          if (energy) os << "," << Tz[k];
          os << "\n";
        }
        write_file_atomic(dir + "/gas_axial_profiles.csv", os.str());
        const grid::Field uz = st.gas->flow->cell_velocity(grid::Axis::z);
        std::ostringstream ws;
        ws << "# vertical gas velocity across the width at mid-height (k = " << g.nz() / 2 << "), averaged over y\nx_m,u_z_m_per_s\n";
        for (int i = 0; i < g.nx(); ++i) {
          double sum = 0.0;
          for (int j = 0; j < g.ny(); ++j) sum += uz(i, j, g.nz() / 2);
          ws << g.origin()[0] + (i + 0.5) * g.dx() << "," << sum / g.ny() << "\n";
        }
        write_file_atomic(dir + "/gas_width_profile.csv", ws.str());
      }
    }
    if (scene.boolean("output.figures") && t_s.size() > 1) {
      std::vector<Figure> panels;
      auto panel = [&](const std::string& title, const std::string& ylabel, const std::string& label,
                       const std::vector<double>& y, bool logy = false) {
        Figure f;
        f.title = title;
        f.xlabel = "time [s]";
        f.ylabel = ylabel;
        f.logy = logy;
        f.series.push_back({label, t_s, y, "lines"});
        panels.push_back(f);
      };
      if (moving) {
        panel("kinetic energy of the particles", "kinetic energy [J]", "translational + rotational", ke_s, true);
        panel("bed height", "bed height (top particle) [m]", "max(z + R)", h_s);
      }
      if (gas) panel("gas pressure drop over the column", "p(bottom) - p(top) [Pa]", "pressure drop", dp_s);
      if (voidage) panel("mean bed voidage", "eps_g [-]", "cells below the 99 % bed height", eps_s);
      if (energy) panel("mean gas temperature", "T_g [K]", "mean T_g", tg_s);
      if (tp) {
        panel("mean particle temperature", "T_p [K]", "mean T_p", tpm_s);
        panel("particle temperature spread", "sigma of T_p [K]", "standard deviation (paper Eq. 14)", tps_s);
      }
      const int cols = std::min<int>(3, static_cast<int>(panels.size()));
      const int rows = (static_cast<int>(panels.size()) + cols - 1) / cols;
      render_png_multiplot(panels, rows, cols, dir + "/timeseries.png", 450 * cols, 380 * rows);
    }
    write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  }
  return summary;
}

}  // namespace hotbed::sim
