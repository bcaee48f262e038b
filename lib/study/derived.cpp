#include "lib/study/derived.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "closures/drag.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"

namespace hotbed::study {
namespace {

const char* const kUmf = "derived.u_mf_m_per_s";
const char* const kUmfVsDrag = "derived.u_mf_vs_drag";

/// The columns `names` of a hotbed time series (comment lines start with '#', then a header).
std::vector<std::vector<double>> read_columns(const std::string& path, const std::vector<std::string>& names) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read " + path + " (the run writes it with output.csv = true)");
  std::string line;
  std::vector<int> index;
  std::vector<std::vector<double>> cols(names.size());
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (index.empty()) {
      for (const auto& n : names) {
        const auto it = std::find(cells.begin(), cells.end(), n);
        if (it == cells.end()) throw Error(path + " has no column " + n);
        index.push_back(static_cast<int>(it - cells.begin()));
      }
      continue;
    }
    for (size_t k = 0; k < names.size(); ++k) {
      const auto i = static_cast<size_t>(index[k]);
      cols[k].push_back(i < cells.size() ? std::strtod(cells[i].c_str(), nullptr) : NAN);
    }
  }
  if (index.empty() || cols[0].empty()) throw Error(path + " has no rows");
  return cols;
}

}  // namespace

const std::vector<std::string>& derived_metrics() {
  static const std::vector<std::string> m{kUmf, kUmfVsDrag};
  return m;
}

bool is_derived_metric(const std::string& metric) { return metric.rfind("derived.", 0) == 0; }

void check_derived_metric(const std::string& metric, const Scene& scene, double end_time) {
  const auto& all = derived_metrics();
  if (std::find(all.begin(), all.end(), metric) == all.end())
    throw InputError::at("command line", 0, "--metric", metric, "is not a derived metric",
                         "derived.u_mf_m_per_s, derived.u_mf_vs_drag, or a path into summary.json");
  if (scene.string("boundary.z_min.type") != "velocity_inlet" || !(scene.real("boundary.z_min.ramp_time") > 0.0))
    throw scene.error("boundary.z_min.ramp_time", "is needed by --metric " + metric +
                      " (u_mf is read off the pressure drop of a ramped inlet velocity)",
                      "boundary.z_min.type = \"velocity_inlet\" with ramp_time > 0");
  const auto effects = scene.strings("physics.effects");
  for (const char* e : {"gas_flow", "drag", "porosity", "particle_motion"})
    if (std::find(effects.begin(), effects.end(), e) == effects.end())
      throw scene.error("physics.effects", std::string("lacks ") + e + ", which --metric " + metric + " needs",
                        "gas_flow, porosity, drag and particle_motion among the effects");
  if (!scene.boolean("output.csv"))
    throw scene.error("output.csv", "is false: --metric " + metric + " reads the run's timeseries.csv", "true");
  const double end = end_time >= 0.0 ? end_time : scene.real("time.end");
  if (end < scene.real("boundary.z_min.ramp_time") * (1.0 - 1e-9))
    throw InputError::at("command line", 0, "--end-time", std::to_string(end),
                         "ends before the ramp does (boundary.z_min.ramp_time = " +
                             std::to_string(scene.real("boundary.z_min.ramp_time")) + " s), so there is no plateau for " + metric,
                         "an end time >= the ramp time");
}

double drag_law_u_mf(const std::string& drag, double eps, double d, double rho_p, double rho_g, double mu, double g) {
  const auto law = Registry<closures::DragClosure>::instance().create(drag);
  auto excess = [&](double U) {
    return 18.0 * mu * (1.0 - eps) * law->F(eps, rho_g * d * U / mu) * U / (eps * d * d) -
           (1.0 - eps) * (rho_p - rho_g) * g;
  };
  double lo = 0.0, hi = 1e-3;
  for (int k = 0; k < 60 && excess(hi) < 0.0; ++k) hi *= 2.0;
  for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) (excess(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

double read_off_u_mf(const std::vector<double>& U, const std::vector<double>& dp, double W) {
  if (!(W > 0.0)) throw Error("u_mf: the bed weight per area is not positive");
  if (std::none_of(dp.begin(), dp.end(), [&](double p) { return p >= W; }))
    throw Error("u_mf: the pressure drop never reaches the bed weight (" + std::to_string(W) +
                " Pa): the ramp ends before the bed fluidizes");
  // the fixed-bed branch: before dp first reaches 0.6 W, the points with dp >= 0.1 W
  double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
  long m = 0;
  for (size_t k = 0; k < U.size() && dp[k] < 0.6 * W; ++k) {
    if (!(U[k] > 0.0) || dp[k] < 0.1 * W) continue;
    const double u = U[k];
    s11 += u * u, s12 += u * u * u, s22 += u * u * u * u, r1 += u * dp[k], r2 += u * u * dp[k];
    ++m;
  }
  if (m < 3) throw Error("u_mf: fewer than 3 points on the fixed-bed branch (0.1-0.6 of the bed weight " + std::to_string(W) + " Pa)");
  const double det = s11 * s22 - s12 * s12;
  const double a = (r1 * s22 - r2 * s12) / det, b = (s11 * r2 - s12 * r1) / det;
  if (std::fabs(b) * W < 1e-12 * a * a) return W / a;
  return (-a + std::sqrt(a * a + 4.0 * b * W)) / (2.0 * b);
}

double derived_metric(const std::string& metric, const Scene& scene, const std::string& run_dir) {
  const auto cols = read_columns(run_dir + "/timeseries.csv", {"time_s", "pressure_drop_Pa", "bed_voidage"});
  const double Umax = scene.real("boundary.z_min.velocity"), T = scene.real("boundary.z_min.ramp_time");
  std::vector<double> U, dp;
  const double dp0 = cols[1].front();  // t = 0: U = 0, the bed at rest: the gas column alone
  for (size_t k = 0; k < cols[0].size(); ++k) {
    U.push_back(Umax * std::min(cols[0][k] / T, 1.0));
    dp.push_back(cols[1][k] - dp0);
  }
  const auto g = scene.reals("physics.gravity");
  const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  // the bed's buoyant weight per area, from the particles of the run (a file may give diameters)
  const auto parts = read_columns(run_dir + "/particles_final.csv", {"d"});
  double volume = 0.0;
  for (double d : parts[0]) volume += std::acos(-1.0) / 6.0 * d * d * d;
  const auto L = scene.reals("domain.size");
  const double W = volume * (scene.real("particles.density") - scene.real("gas.density")) * gn / (L[0] * L[1]);
  const double umf = read_off_u_mf(U, dp, W);
  if (metric == kUmf) return umf;
  const double eps = cols[2].front();
  const double pred = drag_law_u_mf(scene.string("closures.drag"), eps, scene.real("particles.diameter"),
                                    scene.real("particles.density"), scene.real("gas.density"),
                                    scene.real("gas.viscosity"), gn);
  return umf / pred - 1.0;
}

}  // namespace hotbed::study
