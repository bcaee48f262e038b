// hotbed fixed-bed — the semi-analytical heated fixed bed (paper Section 3, Eqs. 12-13).
//
//   hotbed fixed-bed --xi 10 --eta 12 --format json          theta_g, theta_p (dimensionless)
//   hotbed fixed-bed --xi 5 --eta 3 --sigma 0.1 --gamma 1.28  with heat production and gas holdup
//   hotbed fixed-bed scenes/fixed_bed_paper.toml --output out  axial profiles (CSV + PNG)
//   hotbed fixed-bed scenes/fixed_bed_paper.toml --velocity 0.02 --q 1e7 --mol-cells 400
//   hotbed fixed-bed --tolerance-study --output out            quadrature tolerance vs error, time
//
// Dimensionless: xi = h a_s z / (rho_g C_pg U), eta = h a_s (t - z/u) / ((1 - eps) rho_p C_pp),
// sigma = q d / (6 h (T_in - T0)), gamma = eps rho_g C_pg / ((1 - eps) rho_p C_pp) (0: the
// docs/theory.md §5.3 form), theta = (T - T0) / (T_in - T0). See docs/fixed_bed.md.
// Dimensional: from a scene (keys: domain.size[2] = L, gas.*, particles.*, boundary.z_min.velocity
// = U superficial, boundary.z_min.temperature = T_in, particles.initial_temperature = T0,
// particles.heat_production = q, fixed_bed.*, closures.nusselt) and/or options, which win.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/command.h"
#include "closures/evaluate.h"
#include "closures/nusselt.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "verification/fixed_bed/fixed_bed_problem.h"
#include "verification/fixed_bed/mol_solver.h"
#include "verification/fixed_bed/reference_data.h"
#include "verification/fixed_bed/studies.h"

namespace hotbed::app {
namespace {

using fixed_bed::FixedBedProblem;

std::string fmt(double v, const char* f = "%.6g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

class FixedBedCommand : public Command {
 public:
  std::string description() const override {
    return "semi-analytical heated fixed bed (paper Sec. 3): theta_g, theta_p at (xi, eta), or axial profiles "
           "from a scene/options (CSV + PNG), or --tolerance-study";
  }
  int order() const override { return 30; }

  void setup(CLI::App& sub) override {
    sub.add_option("scene", scene_file_, "scene file (TOML); absent: scene-key defaults, then the options");
    sub.add_option("--set", sets_, "override a scene value: key.path=value (repeatable)");
    xi_opt_ = sub.add_option("--xi", xi_, "dimensionless height h a_s z / (rho_g C_pg U) [-], >= 0");
    eta_opt_ = sub.add_option("--eta", eta_,
                              "dimensionless time after the gas front h a_s (t - z/u) / ((1-eps) rho_p C_pp) [-]; "
                              "< 0: ahead of the front (initial state, or uniform heating with --gamma)");
    sub.add_option("--sigma", sigma_, "dimensionless heat production q d / (6 h (T_in - T0)) [-] (default 0)");
    sub.add_option("--gamma", gamma_,
                   "gas holdup eps rho_g C_pg / ((1-eps) rho_p C_pp) [-] (default 0: heat production as in "
                   "docs/theory.md §5.3; matters only with sigma != 0)")
        ->check(non_negative_number());
    tol_opt_ = sub.add_option("--tolerance", tol_, "relative tolerance of each quadrature [-] (default 1e-13)")
                   ->check(CLI::Range(1e-15, 0.1));
    sub.add_flag("--tolerance-study", study_,
                 "quadrature tolerance 1e-1..1e-14 against the error achieved (mpmath reference table) and the "
                 "wall time per J evaluation; table, CSV and PNG");
    auto dim = [&](const char* name, double& v, const char* help) { opts_.push_back({sub.add_option(name, v, help), &v}); };
    dim("--length", length_, "bed length L [m] (scene: domain.size[2])");
    dim("--porosity", porosity_, "voidage eps [-] (scene: fixed_bed.porosity)");
    dim("--diameter", diameter_, "particle diameter d [m] (scene: particles.diameter)");
    dim("--gas-density", rho_g_, "gas density rho_g [kg/m^3] (scene: gas.density)");
    dim("--gas-heat-capacity", cp_g_, "gas heat capacity C_pg [J/(kg K)] (scene: gas.heat_capacity)");
    dim("--gas-viscosity", mu_g_, "gas viscosity mu [Pa s] (scene: gas.viscosity; for the Nusselt closure)");
    dim("--gas-conductivity", k_g_, "gas conductivity k_g [W/(m K)] (scene: gas.conductivity; for the Nusselt closure)");
    dim("--particle-density", rho_p_, "particle density rho_p [kg/m^3] (scene: particles.density)");
    dim("--particle-heat-capacity", cp_p_, "particle heat capacity C_pp [J/(kg K)] (scene: particles.heat_capacity)");
    dim("--velocity", U_, "superficial gas velocity U [m/s] (scene: boundary.z_min.velocity)");
    dim("--h", h_, "heat transfer coefficient [W/(m^2 K)] (scene: fixed_bed.h; absent: from the Nusselt closure)");
    dim("--T-in", T_in_, "inlet gas temperature T_in [K] (scene: boundary.z_min.temperature)");
    dim("--T0", T0_, "initial temperature of gas and particles T0 [K] (scene: particles.initial_temperature)");
    dim("--q", q_, "heat production per particle volume q [W/m^3] (scene: particles.heat_production)");
    sub.add_option("--nusselt", nusselt_, "Nusselt closure when h is not given (scene: closures.nusselt)");
    times_opt_ = sub.add_option("--times", times_, "profile times [s] (scene: fixed_bed.times)");
    points_opt_ = sub.add_option("--points", points_, "axial points per profile (scene: fixed_bed.points)")
                      ->check(CLI::Range(2, 100000));
    mol_opt_ = sub.add_option("--mol-cells", mol_cells_,
                              "cells of the method-of-lines solution drawn as symbols (scene: fixed_bed.mol_cells; 0: none)")
                   ->check(CLI::Range(0, 100000));
    sub.add_option("--output", output_, "directory for CSV and PNG files (default: hotbed-fixed-bed)");
    add_format_option(sub, format_);
  }

  int run(CLI::App& sub) override {
    WallTimer timer;
    if (xi_opt_->count() || eta_opt_->count()) return run_point(sub, timer);
    if (study_) return run_study(timer);
    return run_profiles(sub, timer);
  }

 private:
  fixed_bed::QuadratureOptions quadrature() const {
    fixed_bed::QuadratureOptions q;
    q.epsrel = tol_;
    return q;
  }

  int run_point(CLI::App& sub, const WallTimer& timer) {
    if (!xi_opt_->count() || !eta_opt_->count())
      throw InputError("fixed-bed: dimensionless use needs both --xi and --eta");
    if (!std::isfinite(xi_) || xi_ < 0.0) throw InputError::at("", 0, "--xi", fmt(xi_), "out of range", ">= 0");
    if (!std::isfinite(eta_)) throw InputError::at("", 0, "--eta", fmt(eta_), "must be finite");
    if (!std::isfinite(sigma_)) throw InputError::at("", 0, "--sigma", fmt(sigma_), "must be finite");
    const fixed_bed::Theta t = fixed_bed::fixed_bed_theta(xi_, eta_, sigma_, gamma_, quadrature());
    const double wall = timer.seconds();
    Json j = Json::object();
    j["xi"] = xi_;
    j["eta"] = eta_;
    j["sigma"] = sigma_;
    j["gamma"] = gamma_;
    j["theta_g"] = t.gas;
    j["theta_p"] = t.particle;
    j["quadrature_tolerance"] = tol_;
    j["wall_s"] = wall;
    j["options"] = options_used(sub);
    char text[256];
    std::snprintf(text, sizeof text, "xi = %.10g, eta = %.10g, sigma = %.10g, gamma = %.10g\ntheta_g = %.15g\ntheta_p = %.15g\nwall time %.3g s\n",
                  xi_, eta_, sigma_, gamma_, t.gas, t.particle, wall);
    emit(format_, j, text);
    return 0;
  }

  int run_study(const WallTimer& timer) {
    std::vector<double> tols;
    for (int e = 1; e <= 14; ++e) tols.push_back(std::pow(10.0, -e));
    require_output_directory(output_, "--output");  // before the study: refuse bad input up front
    const auto rows = fixed_bed::tolerance_study(tols);
    make_directories(output_);
    const std::string csv = output_ + "/fixed_bed_tolerance_study.csv", png = output_ + "/fixed_bed_tolerance_study.png";
    std::ostringstream text;
    text << "quadrature tolerance study: J(x, y) and 1 - J over " << fixed_bed::j_reference_points().size()
         << " mpmath reference points (x, y in 1e-6 .. 1e4)\n  tolerance   max |error|   wall per J [us]\n";
    {
      AtomicFile f(csv);
      f.stream() << "# hotbed fixed-bed --tolerance-study: requested relative quadrature tolerance, achieved max "
                    "|error| of J and 1-J against the mpmath table, wall time\ntolerance,max_error,wall_s_all_points,us_per_J\n";
      for (const auto& r : rows) {
        f.stream() << r.tolerance << "," << r.max_error << "," << r.wall_s << "," << r.us_per_eval << "\n";
        char b[128];
        std::snprintf(b, sizeof b, "  %9.1e   %11.3e   %10.2f\n", r.tolerance, r.max_error, r.us_per_eval);
        text << b;
      }
      f.commit();
    }
    Figure err, cost;
    err.title = "achieved error against requested tolerance";
    err.xlabel = "requested relative tolerance [-]";
    err.ylabel = "max |J - J_mpmath| [-]";
    err.logx = err.logy = true;
    err.key_position = "top left";
    cost = err;
    cost.title = "what accuracy costs";
    cost.ylabel = "wall time per J evaluation [us]";
    cost.logy = false;
    Series e{"achieved error", {}, {}, "linespoints"}, d{"error = tolerance", {}, {}, "lines", 2, 8},
        c{"wall time", {}, {}, "linespoints"};
    for (const auto& r : rows) {
      e.x.push_back(r.tolerance);
      e.y.push_back(std::max(r.max_error, 1e-17));
      d.x.push_back(r.tolerance);
      d.y.push_back(r.tolerance);
      c.x.push_back(r.tolerance);
      c.y.push_back(r.us_per_eval);
    }
    err.series = {e, d};
    cost.series = {c};
    Json files = Json::array();
    files.push_back(csv);
    if (render_png_multiplot({err, cost}, 1, 2, png, 1300, 520)) files.push_back(png);
    text << "files: " << csv << (files.items().size() > 1 ? ", " + png : std::string()) << "\nwall time "
         << fmt(timer.seconds(), "%.3g") << " s\n";
    Json j = Json::object();
    Json jr = Json::array();
    for (const auto& r : rows) {
      Json o = Json::object();
      o["tolerance"] = r.tolerance;
      o["max_error"] = r.max_error;
      o["us_per_eval"] = r.us_per_eval;
      jr.push_back(o);
    }
    j["reference_points"] = fixed_bed::j_reference_points().size();
    j["rows"] = jr;
    j["files"] = files;
    j["wall_s"] = timer.seconds();
    emit(format_, j, text.str());
    return 0;
  }

  int run_profiles(CLI::App& sub, const WallTimer& timer) {
    Scene scene = scene_file_.empty() ? Scene::from_string("", "(defaults)", sets_) : Scene::from_file(scene_file_, sets_);
    FixedBedProblem p = fixed_bed::problem_from_scene(scene);  // everything but h
    double mu = scene.real("gas.viscosity"), k_g = scene.real("gas.conductivity");
    auto given = [&](double& v) {
      for (const auto& o : opts_)
        if (o.value == &v) return o.opt->count() > 0;
      return false;
    };
    if (given(length_)) p.length = length_;
    if (given(porosity_)) p.porosity = porosity_;
    if (given(diameter_)) p.diameter = diameter_;
    if (given(rho_g_)) p.gas_density = rho_g_;
    if (given(cp_g_)) p.gas_heat_capacity = cp_g_;
    if (given(rho_p_)) p.particle_density = rho_p_;
    if (given(cp_p_)) p.particle_heat_capacity = cp_p_;
    if (given(U_)) p.superficial_velocity = U_;
    if (given(T_in_)) p.inlet_temperature = T_in_;
    if (given(T0_)) p.initial_temperature = T0_;
    if (given(q_)) p.heat_production = q_;
    if (given(mu_g_)) mu = mu_g_;
    if (given(k_g_)) k_g = k_g_;

    // h: given (option, then scene), or from the Nusselt closure at Re = rho_g d U / mu
    // (= rho_g d eps |u| / mu, paper Eq. 10 with u interstitial), Pr = mu C_pg / k_g.
    Json hj = Json::object();
    std::string h_text;
    if (given(h_)) {
      p.h = h_;
      hj["source"] = "--h";
    } else if (scene.has("fixed_bed.h")) {
      p.h = scene.real("fixed_bed.h");
      hj["source"] = "fixed_bed.h";
    } else {
      const std::string name = !nusselt_.empty() ? nusselt_ : scene.string("closures.nusselt");
      auto closure = Registry<closures::NusseltClosure>::instance().create(name);
      closures::ValidityMonitor monitor(closures::parse_validity_policy(scene.string("closures.validity_policy")),
                                        &std::cerr);
      const double Re = p.gas_density * p.diameter * p.superficial_velocity / mu;
      const double Pr = mu * p.gas_heat_capacity / k_g;
      const double Nu = monitor.Nu(*closure, p.porosity, Re, Pr);
      p.h = closures::heat_transfer_coefficient(Nu, k_g, p.diameter);
      hj["source"] = "closure";
      hj["closure"] = name;
      hj["citation"] = closure->citation();
      hj["Re"] = Re;
      hj["Pr"] = Pr;
      hj["Nu"] = Nu;
      h_text = " from " + name + " (Re = " + fmt(Re, "%.4g") + ", Pr = " + fmt(Pr, "%.4g") + ", Nu = " + fmt(Nu, "%.4g") + ")";
    }
    hj["h"] = p.h;
    p.validate();
    if (p.inlet_temperature == p.initial_temperature)
      throw InputError::at(scene.source_name(), 0, "boundary.z_min.temperature", fmt(p.inlet_temperature) + " K",
                           "equals the initial temperature: the dimensionless profiles divide by T_in - T0",
                           "T_in != particles.initial_temperature");

    const std::vector<double> times = times_opt_->count() ? times_ : scene.reals("fixed_bed.times");
    for (double t : times)
      if (!(t >= 0.0) || !std::isfinite(t)) throw InputError::at("", 0, "--times", fmt(t) + " s", "out of range", ">= 0");
    const int points = points_opt_->count() ? points_ : static_cast<int>(scene.integer("fixed_bed.points"));
    const int mol_cells = mol_opt_->count() ? mol_cells_ : static_cast<int>(scene.integer("fixed_bed.mol_cells"));
    if (!tol_opt_->count()) tol_ = scene.real("fixed_bed.quadrature_tolerance");
    const std::string name = scene.string("scene.name");
    const double dT = p.inlet_temperature - p.initial_temperature;

    // Profiles: semi-analytical at `points` heights; optionally the MOL at its nodes.
    require_output_directory(output_, "--output");
    make_directories(output_);
    const std::string stem = safe_file_stem(name);  // scene text: one safe file-name component
    const std::string csv = output_ + "/" + stem + "_profiles.csv", png = output_ + "/" + stem + "_profiles.png";
    Figure fig;
    fig.title = name + ": U = " + fmt(p.superficial_velocity, "%.4g") + " m/s, h = " + fmt(p.h, "%.4g") +
                " W/(m2 K), q = " + fmt(p.heat_production, "%.3g") + " W/m3; solid: gas, dashed: particles";
    fig.xlabel = "height z [m]";
    fig.ylabel = "dimensionless temperature (T - T0) / (T_in - T0) [-]";
    fig.key_position = "top right";
    fig.xrange = {0.0, p.length};
    fig.width_px = 1000;
    fig.height_px = 700;
    std::ostringstream text;
    Json profiles = Json::array();
    double mol_max_diff = 0.0;
    {
      AtomicFile f(csv);
      auto& os = f.stream();
      os << "# hotbed fixed-bed: axial profiles; theta = (T - T0)/(T_in - T0); source: analytic (semi-analytical) "
            "or mol (method of lines, " << mol_cells << " cells)\n";
      os << "source,t_s,z_m,xi,eta,T_g_K,T_p_K,theta_g,theta_p\n";
      os.precision(12);
      for (size_t k = 0; k < times.size(); ++k) {
        const double t = times[k];
        static const int kColors[] = {1, 2, 3, 4, 6, 7, 8};  // gnuplot line colours, yellow (5) skipped
        const int color = kColors[k % 7];
        Series g{"t = " + fmt(t, "%g") + " s", {}, {}, "lines", 0, color};
        Series s{"", {}, {}, "lines", 2, color};
        for (int i = 0; i < points; ++i) {
          const double z = p.length * i / (points - 1);
          const auto T = p.temperatures(z, t, quadrature());
          os << "analytic," << t << "," << z << "," << p.xi(z) << "," << p.eta(z, t) << "," << T.gas << ","
             << T.particle << "," << (T.gas - p.initial_temperature) / dT << ","
             << (T.particle - p.initial_temperature) / dT << "\n";
          g.x.push_back(z);
          g.y.push_back((T.gas - p.initial_temperature) / dT);
          s.x.push_back(z);
          s.y.push_back((T.particle - p.initial_temperature) / dT);
        }
        const auto Tmid = p.temperatures(0.5 * p.length, t, quadrature()), Tout = p.temperatures(p.length, t, quadrature());
        Json pj = Json::object();
        pj["t_s"] = t;
        pj["T_g_mid_K"] = Tmid.gas;
        pj["T_p_mid_K"] = Tmid.particle;
        pj["T_g_outlet_K"] = Tout.gas;
        pj["T_p_outlet_K"] = Tout.particle;
        text << "  t = " << fmt(t, "%8.3f") << " s: mid-bed T_g " << fmt(Tmid.gas, "%.3f") << " K, T_p "
             << fmt(Tmid.particle, "%.3f") << " K; outlet T_g " << fmt(Tout.gas, "%.3f") << " K, T_p "
             << fmt(Tout.particle, "%.3f") << " K\n";
        fig.series.push_back(g);
        fig.series.push_back(s);
        if (mol_cells > 0) {
          fixed_bed::MolSettings ms;
          ms.xi_max = p.xi(p.length);
          ms.cells = mol_cells;
          ms.sigma = p.particle_excess() / dT;
          ms.gamma = p.gamma();
          const auto m = fixed_bed::mol_solve_at_time(ms, p.t_eta(t));
          Series mg{k == 0 ? "method of lines" : "", {}, {}, "points", 0, color};
          Series mp{"", {}, {}, "points", 0, color};
          const int stride = std::max(1, mol_cells / 25);
          double diff = 0.0;
          for (size_t i = 0; i < m.xi.size(); ++i) {
            const double z = m.xi[i] / ms.xi_max * p.length;
            os << "mol," << t << "," << z << "," << m.xi[i] << "," << m.eta[i] << ","
               << p.initial_temperature + dT * m.gas[i] << "," << p.initial_temperature + dT * m.particle[i] << ","
               << m.gas[i] << "," << m.particle[i] << "\n";
            const auto T = p.temperatures(z, t, quadrature());
            diff = std::max({diff, std::fabs(m.gas[i] - (T.gas - p.initial_temperature) / dT),
                             std::fabs(m.particle[i] - (T.particle - p.initial_temperature) / dT)});
            if (i % stride == 0) {
              mg.x.push_back(z);
              mg.y.push_back(m.gas[i]);
              mp.x.push_back(z);
              mp.y.push_back(m.particle[i]);
            }
          }
          pj["mol_max_abs_theta_difference"] = diff;
          mol_max_diff = std::max(mol_max_diff, diff);
          fig.series.push_back(mg);
          fig.series.push_back(mp);
        }
        profiles.push_back(pj);
      }
      f.commit();
    }
    // head room above the profiles for the key
    double ymin = 0.0, ymax = 1.0;
    for (const auto& se : fig.series)
      for (double y : se.y) {
        ymin = std::min(ymin, y);
        ymax = std::max(ymax, y);
      }
    fig.yrange = {ymin, ymin + 1.3 * (ymax - ymin)};
    Json files = Json::array();
    files.push_back(csv);
    const bool have_png = render_png(fig, png);
    if (have_png) files.push_back(png);
    const double wall = timer.seconds();

    std::ostringstream head;
    head << "fixed bed '" << name << "' (" << scene.source_name() << ")\n"
         << "  L = " << fmt(p.length) << " m, eps = " << fmt(p.porosity) << ", d = " << fmt(p.diameter)
         << " m, a_s = " << fmt(p.specific_area(), "%.5g") << " 1/m\n"
         << "  U = " << fmt(p.superficial_velocity) << " m/s (interstitial u = " << fmt(p.interstitial_velocity(), "%.5g")
         << " m/s), h = " << fmt(p.h, "%.5g") << " W/(m^2 K)" << h_text << "\n"
         << "  T_in = " << fmt(p.inlet_temperature) << " K, T0 = " << fmt(p.initial_temperature) << " K, q = "
         << fmt(p.heat_production) << " W/m^3\n"
         << "  xi(L) = " << fmt(p.xi(p.length), "%.5g") << ", eta/t = " << fmt(p.t_eta(1.0), "%.5g")
         << " 1/s, gamma = " << fmt(p.gamma(), "%.5g") << ", sigma = " << fmt(p.particle_excess() / dT, "%.5g") << "\n"
         << "  thermal front speed " << fmt(p.thermal_front_speed(), "%.5g") << " m/s; gas front reaches L at "
         << fmt(p.length / p.interstitial_velocity(), "%.4g") << " s; steady T_g(L) - T_in = "
         << fmt(p.adiabatic_rise(p.length), "%.4g") << " K, T_p - T_g = " << fmt(p.particle_excess(), "%.4g") << " K\n";
    if (mol_cells > 0) head << "  method of lines (" << mol_cells << " cells) vs semi-analytical: max |theta diff| " << fmt(mol_max_diff, "%.3e") << "\n";
    head << text.str() << "files: " << csv << (have_png ? ", " + png : std::string()) << "\nwall time "
         << fmt(wall, "%.3g") << " s\n";

    Json j = Json::object();
    j["scene"] = scene.source_name();
    j["name"] = name;
    Json par = Json::object();
    par["length_m"] = p.length;
    par["porosity"] = p.porosity;
    par["diameter_m"] = p.diameter;
    par["gas_density_kg_m3"] = p.gas_density;
    par["gas_heat_capacity_J_kgK"] = p.gas_heat_capacity;
    par["particle_density_kg_m3"] = p.particle_density;
    par["particle_heat_capacity_J_kgK"] = p.particle_heat_capacity;
    par["superficial_velocity_m_s"] = p.superficial_velocity;
    par["inlet_temperature_K"] = p.inlet_temperature;
    par["initial_temperature_K"] = p.initial_temperature;
    par["heat_production_W_m3"] = p.heat_production;
    j["parameters"] = par;
    j["h_W_m2K"] = hj;
    j["specific_area_1_m"] = p.specific_area();
    j["xi_L"] = p.xi(p.length);
    j["eta_per_s"] = p.t_eta(1.0);
    j["gamma"] = p.gamma();
    j["sigma"] = p.particle_excess() / dT;
    j["thermal_front_speed_m_s"] = p.thermal_front_speed();
    j["adiabatic_rise_L_K"] = p.adiabatic_rise(p.length);
    j["particle_excess_K"] = p.particle_excess();
    j["profiles"] = profiles;
    if (mol_cells > 0) j["mol_max_abs_theta_difference"] = mol_max_diff;
    j["files"] = files;
    j["options"] = options_used(sub);
    j["wall_s"] = wall;
    emit(format_, j, head.str());
    return 0;
  }

  struct DimOption {
    CLI::Option* opt;
    double* value;
  };
  std::string scene_file_, nusselt_, output_ = "hotbed-fixed-bed";
  std::vector<std::string> sets_;
  CLI::Option *xi_opt_ = nullptr, *eta_opt_ = nullptr, *tol_opt_ = nullptr, *times_opt_ = nullptr,
              *points_opt_ = nullptr, *mol_opt_ = nullptr;
  double xi_ = 0.0, eta_ = 0.0, sigma_ = 0.0, gamma_ = 0.0, tol_ = 1e-13;
  bool study_ = false;
  double length_ = 0, porosity_ = 0, diameter_ = 0, rho_g_ = 0, cp_g_ = 0, mu_g_ = 0, k_g_ = 0, rho_p_ = 0,
         cp_p_ = 0, U_ = 0, h_ = 0, T_in_ = 0, T0_ = 0, q_ = 0;
  std::vector<DimOption> opts_;
  std::vector<double> times_;
  int points_ = 201, mol_cells_ = 0;
  Format format_ = Format::text;
};

}  // namespace
}  // namespace hotbed::app

HOTBED_REGISTER(hotbed::app::Command, hotbed::app::FixedBedCommand, "fixed-bed")
