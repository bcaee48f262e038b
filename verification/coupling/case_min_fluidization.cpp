// coupling_min_fluidization: a slowly ramped gas flow through a poured, settled bed of the paper's
// particles: the pressure drop levels off at the bed weight, and u_mf read off the curve lies
// near the paper's 0.262 m/s (Ergun at eps_mf = 0.40, docs/paper_notes.md item 12).
//
// 1. Pour: the particles of the paper's H0/W = 0.5 bed (0.995 mm, 667 kg/m^3; quick: the bed
//    0.02 m wide, 9,306 particles; full: 0.08 m, 37,225) are placed by random sequential addition
//    and settle under gravity (DEM only) to a solids fraction near 0.60; the packing is written as
//    a CSV particle file and read back by the coupled scene (arrangement.type = "csv").
// 2. Ramp: the inlet superficial velocity rises linearly from 0 to 0.35 m/s over 0.7 s
//    (boundary.z_min.ramp_time), every effect of the paper's cold flow on (gas_flow, gravity,
//    porosity, drag = Beetstra, pressure_gradient_force, particle_motion, contacts, rotation).
//    The walls are frictionless in both steps (walls.friction = 0): walls with friction carry part
//    of the weight of a pseudo-2D bed, which is physics, but not the coupling's.
// 3. Read off: the pressure drop dp (inlet face to the top cell) minus the weight of the gas column
//    against U. The plateau is its mean for U in [0.30, 0.35] m/s; pass if within 5 % of N m_p g / A
//    (bed weight per area). u_mf is where the fixed-bed branch, a least-squares fit dp = a U + b U^2
//    to the points with U in [0.04, 0.16] m/s (Ergun's form), reaches the plateau; pass if within
//    10 % of 0.262 m/s. (Beetstra at eps = 0.40 predicts u_mf = 0.25 m/s; the paper's value is
//    Ergun's.) The curve is written as CSV (and a figure) with the verification report.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "hotbed_paper_scene.h"
#include "closures/drag.h"
#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "lib/sim/diagnostics.h"
#include "lib/dem/arrangement.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "verification/common/case.h"
#include "verification/coupling/coupled_run.h"

namespace hotbed::verification::coupling_cases {
namespace {

class MinFluidizationCase : public VerificationCase {
 public:
  std::string name() const override { return "coupling_min_fluidization"; }
  std::string category() const override { return "coupling"; }
  std::string description() const override {
    return "ramped gas flow through a poured, settled paper bed: dp plateau at the bed weight (5%), u_mf within 10% "
           "of 0.262 m/s";
  }
  Json run(const VerifyOptions& opt) const override {
    WallTimer total;
    const double W = opt.quick ? 0.02 : 0.08;
    const long N = opt.quick ? 9306 : 37225;
    const int nx = opt.quick ? 8 : 32;
    const std::string size = "domain.size=[" + std::to_string(W) + ", 0.01, 0.2]";
    const std::string cells = "grid.cells=[" + std::to_string(nx) + ", 4, 80]";
    // frictionless walls: the walls then carry none of the bed's weight, so the plateau measures
    // the coupling alone (with the paper scenes' assumed wall friction 0.3 the front and back walls,
    // 10 d apart, hold about 7.5 % of it: measured 168.8 Pa against 157.0 Pa at both widths)
    const std::string walls = "walls.friction=0.0";
    // ---- 1. pour and settle (DEM only) ----
    WallTimer t_pour;
    CoupledRun pour(kPaperBubblingScene, "poured bed", {size, cells, walls, "arrangement.type=\"random\"",
                                                         "arrangement.count=" + std::to_string(N),
                                                         "arrangement.region_max=[" + std::to_string(W) + ", 0.01, 0.075]",
                                                         "physics.effects=[\"particle_motion\", \"gravity\", \"contacts\", \"rotation\"]"});
    const auto& ps0 = pour.sim->state().particles->dem->particles();
    double ke = 1.0, mgd = 0.0;
    for (double m : ps0.mass) mgd += m * 9.81 * 0.995e-3;
    while (pour.sim->time() < 0.5) {
      for (int k = 0; k < 500; ++k) pour.sim->step();
      ke = pour.sim->state().particles->dem->diagnostics().kinetic_translational;
      if (pour.sim->time() > 0.08 && ke < 1e-6 * mgd) break;
    }
    dem::Arrangement packed;
    double top = 0.0, vol = 0.0;
    for (std::size_t i = 0; i < ps0.size(); ++i) {
      packed.position.push_back({ps0.position[i].x, ps0.position[i].y, ps0.position[i].z});
      packed.diameter.push_back(ps0.diameter[i]);
      vol += ps0.volume(i);
    }
    const std::string dir = (opt.write_files ? opt.output_dir : std::filesystem::temp_directory_path().string()) +
                            "/coupling_min_fluidization";
    make_directories(dir);
    const std::string csv = dir + "/poured_bed.csv";
    dem::write_csv(packed, csv);
    top = sim::bed_height_99(pour.sim->state());  // solids fraction of the bed below it
    const double solids = vol / (W * 0.01 * top);
    const double pour_s = t_pour.seconds();
    // ---- 2. ramp ----
    const double Umax = 0.35, Tramp = 0.7;
    CoupledRun run(kPaperBubblingScene, "ramp", {size, cells, walls, "arrangement.type=\"csv\"", "arrangement.file=\"" + csv + "\"",
                                                 "arrangement.count=" + std::to_string(N),
                                                 "arrangement.max_overlap=1e-4",
                                                 "physics.effects=[\"gas_flow\", \"gravity\", \"porosity\", \"drag\", "
                                                 "\"pressure_gradient_force\", \"particle_motion\", \"contacts\", \"rotation\"]",
                                                 "boundary.z_min.velocity=" + std::to_string(Umax),
                                                 "boundary.z_min.ramp_time=" + std::to_string(Tramp)});
    const auto& st = run.sim->state();
    const auto& ps = st.particles->dem->particles();
    double mass = 0.0;
    for (double m : ps.mass) mass += m;
    const double A = W * 0.01, weight = mass * 9.81 / A;
    std::vector<double> Us, dps;
    std::ostringstream curve;
    curve << "# coupling_min_fluidization: pressure drop (inlet face to top cell, gas column removed) vs U\n"
             "U_m_per_s,dp_Pa\n";
    while (run.sim->time() < Tramp - 1e-9) {
      run.sim->step();
      if (run.sim->steps() % 50 != 0) continue;
      const double dp = sim::pressure_drop(st) - sim::gas_column_weight(st);
      const double U = Umax * run.sim->time() / Tramp;
      Us.push_back(U);
      dps.push_back(dp);
      curve << U << "," << dp << "\n";
    }
    // ---- 3. read off ----
    double plateau = 0.0, n = 0, s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
    for (std::size_t k = 0; k < Us.size(); ++k) {
      if (Us[k] >= 0.30) { plateau += dps[k]; ++n; }
      if (Us[k] >= 0.04 && Us[k] <= 0.16) {
        const double u = Us[k];
        s11 += u * u; s12 += u * u * u; s22 += u * u * u * u; r1 += u * dps[k]; r2 += u * u * dps[k];
      }
    }
    plateau /= std::max(1.0, n);
    const double det = s11 * s22 - s12 * s12, a = (r1 * s22 - r2 * s12) / det, b = (s11 * r2 - s12 * r1) / det;
    const double umf = b != 0.0 ? (-a + std::sqrt(a * a + 4.0 * b * plateau)) / (2.0 * b) : plateau / a;
    const double e_plateau = plateau / weight - 1.0, e_umf = umf / 0.262 - 1.0;
    // the drag law's own u_mf at the poured bed's porosity: Beetstra's pressure gradient
    // 18 mu (1 - eps) F U / (eps d^2) equal to the buoyant weight (1 - eps)(rho_p - rho_g) g
    const double eps_bed = 1.0 - solids, mu = 1.0e-5, rho_g = 1.49, dpart = 9.95e-4;
    const auto beet = Registry<closures::DragClosure>::instance().create("beetstra_2007");
    auto excess = [&](double u) {
      return 18.0 * mu * (1 - eps_bed) * beet->F(eps_bed, rho_g * dpart * u / mu) * u / (eps_bed * dpart * dpart) -
             (1 - eps_bed) * (667.0 - rho_g) * 9.81;
    };
    double lo = 0.0, hi = 2.0;
    for (int k = 0; k < 100; ++k) (excess(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
    const double umf_beetstra = 0.5 * (lo + hi);
    const bool pass = std::fabs(e_plateau) <= 0.05 && std::fabs(e_umf) <= 0.10;
    if (opt.write_files) {
      write_file_atomic(dir + "/dp_vs_U.csv", curve.str());
      Figure f;
      f.title = "minimum fluidization: poured bed, " + std::to_string(N) + " particles";
      f.xlabel = "superficial velocity U [m/s]";
      f.ylabel = "pressure drop - gas column [Pa]";
      f.series.push_back({"hotbed (Beetstra drag)", Us, dps, "lines"});
      f.series.push_back({"bed weight N m g / A", {0.0, Umax}, {weight, weight}, "lines"});
      f.series.push_back({"u_mf = 0.262 m/s (paper)", {0.262, 0.262}, {0.0, 1.2 * weight}, "lines"});
      render_png(f, dir + "/dp_vs_U.png");
    }
    if (opt.log)
      *opt.log << "coupling_min_fluidization: " << N << " particles poured and settled in " << pour.sim->time()
               << " s (solids fraction " << solids << ", bed height " << top << " m; " << pour_s << " s wall)\n"
               << "  plateau " << plateau << " Pa vs bed weight " << weight << " Pa: " << e_plateau
               << (std::fabs(e_plateau) <= 0.05 ? "" : "  FAIL") << "\n  u_mf " << umf << " m/s vs 0.262 m/s: " << e_umf
               << (std::fabs(e_umf) <= 0.10 ? "" : "  FAIL") << " (Beetstra's own u_mf at the bed's eps = " << eps_bed
               << ": " << umf_beetstra << " m/s)\n";
    Json j = Json::object();
    j["name"] = name();
    j["pass"] = pass;
    j["particles"] = N;
    j["poured_solids_fraction"] = solids;
    j["plateau_Pa"] = plateau;
    j["bed_weight_Pa"] = weight;
    j["plateau_error"] = e_plateau;
    j["u_mf_m_per_s"] = umf;
    j["u_mf_error"] = e_umf;
    j["u_mf_beetstra_at_bed_eps_m_per_s"] = umf_beetstra;
    j["fixed_bed_fit_a_Pa_s_per_m"] = a;
    j["fixed_bed_fit_b_Pa_s2_per_m2"] = b;
    j["wall_s"] = total.seconds();
    return j;
  }
};

}  // namespace
}  // namespace hotbed::verification::coupling_cases

HOTBED_REGISTER(hotbed::verification::VerificationCase, hotbed::verification::coupling_cases::MinFluidizationCase,
                "coupling_min_fluidization")
