// hotbed tutorial t01 — closures: how much do drag and heat-transfer laws disagree?
//
// What it shows
//   A CFD-DEM code resolves neither the boundary layer around a particle nor the flow between
//   neighbours: the drag force and the gas-particle heat transfer come from closures, correlations
//   fitted to experiments or to particle-resolved simulations. hotbed registers each by name
//   (closures/; docs/closures_catalogue.md lists them), with its citation, its declared validity
//   and one canonical dimensionless output:
//     drag          F = F_d / (3 pi mu d eps |u - v|)  (drag only),  beta = 18 mu eps phi F / d^2
//     Nusselt       Nu_p = h d / k_g
//     conductivity  k_eff / k_g  (the gas energy equation carries eps k_eff)
//   with Re = rho_g d eps |u - v| / mu and phi = 1 - eps. The API a scene uses and this program
//   shows: Registry<DragClosure>::instance().names() / .create(name), then closure->F(eps, Re),
//   ->Nu(eps, Re, Pr), ->k_eff_over_k_g(eps, k_s/k_g), ->validity(), ->single_particle_limit().
//   The program tabulates every drag closure across eps at the scene's Re, every Nusselt closure
//   across Re at one eps, every conductivity closure across eps; it marks each value outside the
//   closure's DECLARED validity with '*', draws the curves, and ends with what the scene's own
//   three closures give for its bed in SI units.
//   Builds on: t00 (scene files: closures.drag, closures.nusselt, closures.conductivity are scene
//   keys). Next: t02 (h from Gunn's correlation sets the fixed bed's front).
//
// Sample runs
//   t01_closures                                        the scene beside this file (the paper's bed)
//   t01_closures --check                                what CTest runs: exit 1 if a limit fails
//   t01_closures --set boundary.z_min.velocity=0.05     Re = 7.4 instead of 74
//   t01_closures --set closures.drag=di_felice_1994     another closure marked and evaluated
//   t01_closures --eps 0.4                              the Nusselt table at a packed bed's voidage
//
// The check (--check)
//   In the dense Stokes limit (Re -> 0) the permeability of a random packing is well described by
//   Carman-Kozeny, Delta p / L = 180 mu phi^2 U / (eps^3 d^2), in hotbed's normalisation
//       F_CK = 10 phi / eps^2.
//   Every drag closure that DECLARES itself valid at Re = 0 and eps in [0.40, 0.50] must agree
//   with F_CK there within 20% (Ergun's 150 instead of 180 is the widest expected gap, -16.7%);
//   closures that claim the single-particle limit must give F(1, 0) = 1 (Stokes) to 1e-12.
//   Exit 1 if either fails. Closures without the claim are still tabulated with their ratio to
//   Carman-Kozeny, so their dense-limit behaviour is visible.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "closures/evaluate.h"
#include "lib/core/error.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "tutorials/common/scene_cli.h"

using namespace hotbed;
using namespace hotbed::closures;

namespace {

// ---- Set up --------------------------------------------------------------------------------------
// What the tables need from the scene: the operating point and the scene's three choices.
struct OperatingPoint {
  double Re = 0.0;          // rho_g d U / mu: the drag table's Reynolds number [-]
  double eps_nu = 0.58;     // voidage of the Nusselt table [-] (--eps)
  double Pr = 0.0;          // mu C_pg / k_g [-]
  double ks_over_kg = 0.0;  // k_s / k_g [-]
  double mu = 0.0, k_g = 0.0, d = 0.0, U = 0.0;  // for the SI values at the end
  std::string drag, nusselt, conductivity;        // the scene's closures
};

OperatingPoint set_up(const Scene& scene, double eps_nu) {
  OperatingPoint op;
  op.mu = scene.real("gas.viscosity");
  op.k_g = scene.real("gas.conductivity");
  op.d = scene.real("particles.diameter");
  op.U = scene.real("boundary.z_min.velocity");
  if (!(op.U >= 0.0)) throw scene.error("boundary.z_min.velocity", "the gas must flow in (the slip is U / eps)", ">= 0 m/s");
  op.Re = scene.real("gas.density") * op.d * op.U / op.mu;
  op.eps_nu = eps_nu;
  op.Pr = op.mu * scene.real("gas.heat_capacity") / op.k_g;
  op.ks_over_kg = scene.real("particles.conductivity") / op.k_g;
  op.drag = scene.string("closures.drag");
  op.nusselt = scene.string("closures.nusselt");
  op.conductivity = scene.string("closures.conductivity");
  return op;
}

// Legends and tables name each closure as its authors are cited, not by its registry id.
std::string human_name(const std::string& id) {
  static const std::map<std::string, std::string> names = {
      {"beetstra_2007", "Beetstra et al. 2007"}, {"di_felice_1994", "Di Felice 1994"},
      {"ergun_1952", "Ergun 1952"}, {"gidaspow_1994", "Gidaspow 1994 (Ergun | Wen-Yu switch)"},
      {"gidaspow_blend_1994", "Gidaspow 1994, blended switch"}, {"koch_hill_2001", "Koch & Hill 2001"},
      {"tang_2015", "Tang et al. 2015"}, {"tenneti_2011", "Tenneti et al. 2011"}, {"wen_yu_1966", "Wen & Yu 1966"},
      {"gunn_1978", "Gunn 1978"}, {"ranz_marshall_1952", "Ranz & Marshall 1952"}, {"sun_2015", "Sun et al. 2015"},
      {"tavassoli_2015", "Tavassoli et al. 2015"}, {"wakao_kaguei_1982", "Wakao & Kaguei 1982"},
      {"porosity_weighted", "porosity-weighted k_g"}, {"syamlal_gidaspow_1985", "Syamlal & Gidaspow 1985"},
      {"zehner_schluender_1970", "Zehner & Schluender 1970"}};
  const auto it = names.find(id);
  return it == names.end() ? id : it->second;
}

// The drag closures fitted to particle-resolved simulations; the others are empirical fits to
// experiments. Each group gets its own panel, so that no two curves of a panel share a colour.
const std::set<std::string> kResolved = {"beetstra_2007", "koch_hill_2001", "tang_2015", "tenneti_2011"};

// A closure "declares" a point valid when every listed range contains it.
bool declares_valid(const Closure& c, const ClosureInputs& in) {
  for (const auto& r : c.validity()) {
    const double v = in.get(r.input);
    if (v < r.min || v > r.max) return false;
  }
  return true;
}

std::string cell(double v, bool valid) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%10.4g%s", v, valid ? " " : "*");  // 11 characters
  return buf;
}

// Curve k of a panel: its own colour (gnuplot's 5, a pale yellow, is skipped) and its own dash type.
Series curve(const std::string& title, size_t k) {
  static const int colors[] = {1, 2, 3, 4, 6, 7, 8};
  Series s;
  s.title = title;
  s.style = "linespoints";
  s.color = colors[k % 7];
  s.dash = static_cast<int>(k % 5) + 1;
  return s;
}

std::string legend(const std::string& id, const std::string& chosen) {
  return human_name(id) + (id == chosen ? " (the scene's)" : "");
}

// Carman-Kozeny in hotbed's drag normalisation (the dense Stokes limit).
double F_carman_kozeny(double eps) { return 10.0 * (1.0 - eps) / (eps * eps); }

// ---- Compute: drag -------------------------------------------------------------------------------
// Every registered closure evaluated as published (closure objects never clip) across eps at the
// scene's Re; the last row is Carman-Kozeny. Two figures: resolved-simulation fits and empirical fits.
void drag_table(const std::vector<std::unique_ptr<DragClosure>>& drags, const OperatingPoint& op, const std::string& dir) {
  const std::vector<double> eps_grid = {0.36, 0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 0.99};
  std::printf("2. Drag F(eps, Re = %.4g)   (* = outside the declared validity)\n   %-40s", op.Re, "");
  for (double eps : eps_grid) std::printf("  eps=%-5.2f", eps);
  std::cout << "\n";
  std::ostringstream csv;
  csv << "# F(eps, Re) at Re = " << op.Re << "; columns: eps, then each closure, then Carman-Kozeny 10 phi/eps^2\neps";
  for (const auto& d : drags) csv << "," << d->name();
  csv << ",carman_kozeny\n";
  Figure panel[2];
  char title[96];
  for (int g = 0; g < 2; ++g) {
    std::snprintf(title, sizeof title, "%s drag closures at Re = %.3g", g == 0 ? "Resolved-simulation" : "Empirical", op.Re);
    panel[g].title = title;
    panel[g].xlabel = "gas volume fraction eps [-]";
    panel[g].ylabel = "F = F_d / (3 pi mu d eps |u - v|) [-]";
    panel[g].logy = true;
  }
  std::vector<std::vector<double>> F(drags.size());
  for (size_t k = 0; k < drags.size(); ++k) {
    const bool mine = drags[k]->name() == op.drag;
    std::printf("   %-40s", (human_name(drags[k]->name()) + (mine ? " <-" : "")).c_str());
    Figure& fig = panel[kResolved.count(drags[k]->name()) ? 0 : 1];
    fig.series.push_back(curve(legend(drags[k]->name(), op.drag), fig.series.size()));
    for (double eps : eps_grid) {
      F[k].push_back(drags[k]->F(eps, op.Re));
      std::cout << cell(F[k].back(), declares_valid(*drags[k], {eps, op.Re, 1.0, 1.0}));
      fig.series.back().x.push_back(eps);
      fig.series.back().y.push_back(F[k].back());
    }
    std::cout << "\n";
  }
  std::printf("   %-40s", "Carman-Kozeny (Re -> 0)");
  Series ck{"Carman-Kozeny 10 phi / eps^2 (Re -> 0)", {}, {}, "lines", 1, 8};
  for (double eps : eps_grid) {
    std::cout << cell(F_carman_kozeny(eps), true);
    ck.x.push_back(eps);
    ck.y.push_back(F_carman_kozeny(eps));
  }
  std::cout << "\n   (<- the scene's closures.drag)\n";
  for (auto& p : panel) p.series.push_back(ck);
  for (size_t i = 0; i < eps_grid.size(); ++i) {
    csv << eps_grid[i];
    for (size_t k = 0; k < drags.size(); ++k) csv << "," << F[k][i];
    csv << "," << F_carman_kozeny(eps_grid[i]) << "\n";
  }
  write_file_atomic(dir + "/drag_vs_eps.csv", csv.str());
  render_png_multiplot({panel[0], panel[1]}, 1, 2, dir + "/drag_vs_eps.png", 1400, 650);
}

// ---- Check: the two limits -----------------------------------------------------------------------
// F(eps, 0) / F_CK at eps = 0.40, 0.45, 0.50 for closures declaring validity there (within 20%);
// F(1, 0) = 1 where a closure claims the single-particle limit. Returns the number of failures.
int check_limits(const std::vector<std::unique_ptr<DragClosure>>& drags) {
  int failures = 0;
  std::cout << "\n3. Dense Stokes limit: F(eps, Re = 0) / (10 phi / eps^2)\n";
  double worst = 0.0;
  std::string worst_name;
  for (const auto& d : drags) {
    std::printf("   %-38s", human_name(d->name()).c_str());
    bool claims = true;
    for (double eps : {0.40, 0.45, 0.50}) {
      const double ratio = d->F(eps, 0.0) / F_carman_kozeny(eps);
      const bool valid = declares_valid(*d, {eps, 0.0, 1.0, 1.0});
      claims = claims && valid;
      std::printf("  eps=%.2f: %6.3f%s", eps, ratio, valid ? " " : "*");
      if (valid && std::fabs(ratio - 1.0) > worst) worst = std::fabs(ratio - 1.0), worst_name = human_name(d->name());
      if (valid && std::fabs(ratio - 1.0) > 0.20) ++failures;
    }
    std::cout << (claims ? "   (declares validity: checked)" : "   (outside its declared validity: shown only)") << "\n";
  }
  std::printf("   largest deviation among the checked closures: %.2f%% (%s); tolerance 20%%\n", 100.0 * worst,
              worst_name.c_str());

  std::cout << "\n4. Single particle in Stokes flow: F(eps = 1, Re = 0)\n";
  for (const auto& d : drags) {
    const double F1 = d->F(1.0, 0.0);
    const auto lim = d->single_particle_limit();
    std::printf("   %-38s F = %.15g  %s\n", human_name(d->name()).c_str(), F1, lim ? "(claims 1: checked)" : "(no claim)");
    if (lim && std::fabs(F1 - *lim) > 1e-12) ++failures;
  }
  return failures;
}

// ---- Compute: Nusselt and conductivity -----------------------------------------------------------
// Nusselt across Re at fixed eps and Pr: at Re -> 0 the packed-bed correlations (Gunn, Tavassoli,
// Sun) keep a conduction floor that depends on eps; Ranz-Marshall (a single sphere) and
// Wakao-Kaguei (a packed-bed fit of the same form, 2 + c Re^0.6 Pr^(1/3)) tend to 2.
void nusselt_table(const std::vector<std::unique_ptr<NusseltClosure>>& nus, const OperatingPoint& op, const std::string& dir) {
  const std::vector<double> Re_grid = {0.0, 0.1, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0};
  std::printf("\n5. Nusselt Nu(eps = %.3g, Re, Pr = %.3g)   (* = outside the declared validity)\n   %-30s", op.eps_nu, op.Pr, "");
  for (double r : Re_grid) std::printf("  Re=%-6g", r);
  std::cout << "\n";
  std::ostringstream csv;
  csv << "# Nu(eps, Re, Pr) at eps = " << op.eps_nu << ", Pr = " << op.Pr << "\nRe";
  for (const auto& c : nus) csv << "," << c->name();
  csv << "\n";
  char title[96];
  std::snprintf(title, sizeof title, "Nusselt closures at eps = %.3g, Pr = %.3g", op.eps_nu, op.Pr);
  Figure fig;
  fig.title = title;
  fig.xlabel = "Re = rho_g d eps |u - v| / mu [-]";
  fig.ylabel = "Nu_p = h d / k_g [-]";
  fig.logx = fig.logy = true;
  fig.key_position = "top left";
  std::vector<std::vector<double>> Nu(nus.size());
  for (size_t k = 0; k < nus.size(); ++k) {
    std::printf("   %-30s", (human_name(nus[k]->name()) + (nus[k]->name() == op.nusselt ? " <-" : "")).c_str());
    fig.series.push_back(curve(legend(nus[k]->name(), op.nusselt), k));
    for (double r : Re_grid) {
      Nu[k].push_back(nus[k]->Nu(op.eps_nu, r, op.Pr));
      std::cout << cell(Nu[k].back(), declares_valid(*nus[k], {op.eps_nu, r, op.Pr, 1.0}));
      if (r > 0.0) fig.series[k].x.push_back(r), fig.series[k].y.push_back(Nu[k].back());
    }
    std::cout << "\n";
  }
  for (size_t i = 0; i < Re_grid.size(); ++i) {
    csv << Re_grid[i];
    for (size_t k = 0; k < nus.size(); ++k) csv << "," << Nu[k][i];
    csv << "\n";
  }
  write_file_atomic(dir + "/nusselt_vs_Re.csv", csv.str());
  render_png(fig, dir + "/nusselt_vs_Re.png");
}

// eps k_eff / k_g across eps: what the gas energy equation carries (paper Eq. 6). Syamlal-Gidaspow
// is the gas path of the Zehner-Schluender bed conductivity, which adds the path through the solid.
void conductivity_table(const std::vector<std::unique_ptr<ConductivityClosure>>& ks, const OperatingPoint& op,
                        const std::string& dir) {
  std::printf("\n6. eps k_eff / k_g at k_s/k_g = %.4g\n   eps  ", op.ks_over_kg);
  for (const auto& c : ks) std::printf("%28.28s", (human_name(c->name()) + (c->name() == op.conductivity ? " <-" : "")).c_str());
  std::cout << "\n";
  char title[96];
  std::snprintf(title, sizeof title, "Effective gas conductivity at k_s/k_g = %.3g", op.ks_over_kg);
  Figure fig;
  fig.title = title;
  fig.xlabel = "gas volume fraction eps [-]";
  fig.ylabel = "eps k_eff / k_g [-]";
  fig.logy = true;
  fig.key_position = "top right";
  for (size_t k = 0; k < ks.size(); ++k) fig.series.push_back(curve(legend(ks[k]->name(), op.conductivity), k));
  std::string csv = "# eps k_eff / k_g at k_s/k_g = " + std::to_string(op.ks_over_kg) + "\neps";
  for (const auto& c : ks) csv += "," + c->name();
  csv += "\n";
  for (double eps : {0.36, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0}) {
    std::printf("   %4.2f ", eps);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", eps);
    csv += buf;
    for (size_t k = 0; k < ks.size(); ++k) {
      const double v = eps * ks[k]->k_eff_over_k_g(eps, op.ks_over_kg);
      std::printf("%27.5g%s", v, declares_valid(*ks[k], {eps, 0.0, 1.0, op.ks_over_kg}) ? " " : "*");
      fig.series[k].x.push_back(eps), fig.series[k].y.push_back(v);
      std::snprintf(buf, sizeof buf, ",%.6g", v);
      csv += buf;
    }
    std::cout << "\n";
    csv += "\n";
  }
  write_file_atomic(dir + "/conductivity_vs_eps.csv", csv);
  render_png(fig, dir + "/conductivity_vs_eps.png");
}

// ---- Output: the scene's closures in SI units ----------------------------------------------------
// What a simulation of this scene would use at the bed's voidage eps_nu with the particles at rest
// (slip U / eps): the momentum coefficient beta, the heat transfer coefficient h, and eps k_eff.
void scene_closures(const OperatingPoint& op) {
  const auto drag = Registry<DragClosure>::instance().create(op.drag);
  const auto nu = Registry<NusseltClosure>::instance().create(op.nusselt);
  const auto k = Registry<ConductivityClosure>::instance().create(op.conductivity);
  const double eps = op.eps_nu, F = drag->F(eps, op.Re), Nu = nu->Nu(eps, op.Re, op.Pr);
  std::printf("\n7. The scene's closures for its bed at eps = %.3g, Re = %.4g, Pr = %.3g:\n"
              "   %-26s F = %.4g:   beta = 18 mu eps (1 - eps) F / d^2 = %.4g kg/(m^3 s)\n"
              "   %-26s Nu = %.4g:  h = Nu k_g / d = %.2f W/(m^2 K)\n"
              "   %-26s k_eff/k_g = %.4g:  eps k_eff = %.4g W/(m K)\n",
              eps, op.Re, op.Pr, human_name(op.drag).c_str(), F, drag_beta(F, eps, op.mu, op.d), human_name(op.nusselt).c_str(),
              Nu, heat_transfer_coefficient(Nu, op.k_g, op.d), human_name(op.conductivity).c_str(),
              k->k_eff_over_k_g(eps, op.ks_over_kg), eps * effective_conductivity(k->k_eff_over_k_g(eps, op.ks_over_kg), op.k_g));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // ---- Options ------------------------------------------------------------------------------
    // The command line t09-t13 share (tutorials/common/scene_cli.h): the scene file, --set, --output,
    // --check; and one of this tutorial's own, the voidage of the Nusselt table.
    CLI::App app{"t01: drag, Nusselt and conductivity closures side by side"};
    tutorials::SceneCli cli;
    double eps_nu = 0.58;
    tutorials::add_scene_options(app, cli, T01_SCENE_FILE,
                                 "exit 1 unless the dense (Carman-Kozeny) and single-particle limits hold");
    app.add_option("--eps", eps_nu, "gas volume fraction of the Nusselt table and of the SI values [-] (default 0.58, "
                                    "the paper's bed-mean voidage)")
        ->check(CLI::Range(0.01, 1.0));
    if (const int code = tutorials::parse(app, argc, argv); code >= 0) return code;
    tutorials::use_check_settings(cli, "t01", {});

    // ---- Set up ---------------------------------------------------------------------------------
    const Scene scene = Scene::from_file(cli.scene_file, cli.sets);
    const std::string out = cli.output.empty() ? scene.string("output.directory") : cli.output;
    const OperatingPoint op = set_up(scene, eps_nu);
    std::printf("1. The operating point: Re = rho_g d U / mu = %.4g, Pr = mu C_pg / k_g = %.4g, k_s/k_g = %.4g\n\n", op.Re,
                op.Pr, op.ks_over_kg);
    make_directories(out);

    // Every registered closure of each family, created by name from its registry.
    std::vector<std::unique_ptr<DragClosure>> drags;
    for (const auto& n : Registry<DragClosure>::instance().names()) drags.push_back(Registry<DragClosure>::instance().create(n));
    std::vector<std::unique_ptr<NusseltClosure>> nus;
    for (const auto& n : Registry<NusseltClosure>::instance().names()) nus.push_back(Registry<NusseltClosure>::instance().create(n));
    std::vector<std::unique_ptr<ConductivityClosure>> ks;
    for (const auto& n : Registry<ConductivityClosure>::instance().names())
      ks.push_back(Registry<ConductivityClosure>::instance().create(n));

    // ---- Compute, check, output -----------------------------------------------------------------
    drag_table(drags, op, out);
    const int failures = check_limits(drags);
    nusselt_table(nus, op, out);
    conductivity_table(ks, op, out);
    scene_closures(op);
    std::printf("\nfiles in %s/: drag_vs_eps, nusselt_vs_Re, conductivity_vs_eps (.csv and .png)\n", out.c_str());
    std::cout << (failures ? "check: FAIL, " + std::to_string(failures) + " limit(s) violated\n" : "check: PASS\n");
    return cli.check && failures ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "t01_closures: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "t01_closures: internal error: " << e.what() << "\n";
    return 3;
  }
}
