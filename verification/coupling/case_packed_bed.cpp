// coupling_packed_bed: pressure drop of gas flowing through a frozen packed bed against the closure.
//
// A simple cubic lattice of d = 1 mm spheres at 1 mm spacing (eps = 1 - pi/6 = 0.4764), periodic
// across, 30 mm tall in a 40 mm column; air (1.2 kg/m^3, 1.8e-5 Pa s) enters at the bottom with a
// superficial velocity U, leaves at the top. Effects: gas_flow, porosity, drag (the particles are
// frozen: no particle_motion). In the bed the steady gas momentum balance of model A is
//     0 = -eps dp/dz - beta u,   u = U / eps   =>   -dp/dz = beta U / eps^2,
// measured from the plane-averaged pressure between two cell centres inside the bed (away from its
// ends) and compared with:
//  * Ergun (1952), written out here independently of the closure code:
//        -dp/dz = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho (1-eps) U^2 / (eps^3 d)
//  * Beetstra et al. (2007): -dp/dz = 18 mu (1 - eps) F(eps, Re) U / (eps d^2), Re = rho d U / mu,
//    with F from the registered closure (checked against an independent mpmath table elsewhere).
// Tolerance 2 % (issue); U = 0.05 and 0.5 m/s (viscous and inertial regimes).
#include <cmath>
#include <numbers>
#include <sstream>

#include "closures/drag.h"
#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "verification/common/case.h"
#include "verification/coupling/coupled_run.h"

namespace hotbed::verification::coupling_cases {
namespace {

std::string packed_scene(const std::string& drag, double U, const std::string& kernel) {
  std::ostringstream s;
  s << "[scene]\nname = \"coupling_packed_bed\"\n"
    << "[domain]\nsize = [0.008, 0.008, 0.04]\n[grid]\ncells = [4, 4, 20]\n"
    << "[physics]\neffects = [\"gas_flow\", \"porosity\", \"drag\"]\n"
    << "[gas]\ndensity = 1.2\nviscosity = 1.8e-5\n"
    << "[particles]\ndiameter = 1.0e-3\ndensity = 2500.0\n"
    << "[arrangement]\ntype = \"lattice\"\ncount = 0\nspacing = 1.0e-3\njitter = 0.0\n"
    << "region_max = [0.008, 0.008, 0.03]\n"
    << "[boundary.x_min]\ntype = \"periodic\"\n[boundary.x_max]\ntype = \"periodic\"\n"
    << "[boundary.y_min]\ntype = \"periodic\"\n[boundary.y_max]\ntype = \"periodic\"\n"
    << "[boundary.z_min]\ntype = \"velocity_inlet\"\nvelocity = " << U << "\n"
    << "[boundary.z_max]\ntype = \"pressure_outlet\"\n"
    << "[closures]\ndrag = \"" << drag << "\"\n[coupling]\nkernel = \"" << kernel << "\"\n"
    << "[time]\ndt_gas = 1.0e-4\n";
  return s.str();
}

class PackedBedCase : public VerificationCase {
 public:
  std::string name() const override { return "coupling_packed_bed"; }
  std::string category() const override { return "coupling"; }
  std::string description() const override {
    return "frozen packed bed: pressure gradient against Ergun's equation and Beetstra's closure within 2%";
  }
  Json run(const VerifyOptions& opt) const override {
    WallTimer total;
    const double tol = 0.02, mu = 1.8e-5, rho = 1.2, d = 1.0e-3;
    Json rows = Json::array();
    bool pass = true;
    double worst = 0.0;
    std::ostringstream log;
    log << "coupling_packed_bed: lattice of 1 mm spheres, eps_lattice = " << 1.0 - std::numbers::pi / 6.0
        << ", air; steady after 0.05 s\n"
        << "  drag            kernel     U [m/s]  eps_bed    -dp/dz sim [Pa/m]  predicted      rel. err   wall [s]\n";
    const std::vector<std::string> kernels =
        opt.quick ? std::vector<std::string>{"trilinear"} : std::vector<std::string>{"centroid", "trilinear", "satellite"};
    for (const std::string drag : {"ergun_1952", "beetstra_2007"})
      for (const auto& kernel : kernels)
        for (double U : {0.05, 0.5}) {
          WallTimer wt;
          CoupledRun run(packed_scene(drag, U, kernel), "coupling_packed_bed");
          run.advance_to(0.05);
          const auto& G = *run.sim->state().gas;
          // cells 3..11 (z = 7-23 mm): inside the 30 mm bed, 3 cells from its ends
          const auto p = G.flow->pressure_profile(grid::Axis::z);
          const int k0 = 3, k1 = 11;
          const double grad = (p[k0] - p[k1]) / (G.grid.zc(k1) - G.grid.zc(k0));
          double eps = 0.0;
          for (int k = k0; k <= k1; ++k)
            for (int j = 0; j < G.grid.ny(); ++j)
              for (int i = 0; i < G.grid.nx(); ++i) eps += G.eps(i, j, k);
          eps /= static_cast<double>((k1 - k0 + 1) * G.grid.nx() * G.grid.ny());
          double pred;
          if (drag == "ergun_1952") {
            pred = 150.0 * mu * (1 - eps) * (1 - eps) * U / (eps * eps * eps * d * d) +
                   1.75 * rho * (1 - eps) * U * U / (eps * eps * eps * d);
          } else {
            const auto c = Registry<closures::DragClosure>::instance().create(drag);
            pred = 18.0 * mu * (1 - eps) * c->F(eps, rho * d * U / mu) * U / (eps * d * d);
          }
          const double err = grad / pred - 1.0;
          worst = std::max(worst, std::fabs(err));
          const bool ok = std::fabs(err) <= tol;
          pass = pass && ok;
          char buf[220];
          std::snprintf(buf, sizeof buf, "  %-15s %-10s %5.2f    %.5f    %12.2f      %12.2f   %+.2e   %.2f%s\n", drag.c_str(),
                        kernel.c_str(), U, eps, grad, pred, err, wt.seconds(), ok ? "" : "  FAIL");
          log << buf;
          Json row = Json::object();
          row["drag"] = drag;
          row["kernel"] = kernel;
          row["superficial_velocity_m_per_s"] = U;
          row["eps_bed"] = eps;
          row["dp_dz_simulated_Pa_per_m"] = grad;
          row["dp_dz_predicted_Pa_per_m"] = pred;
          row["relative_error"] = err;
          row["wall_s"] = wt.seconds();
          rows.push_back(row);
        }
    if (opt.log) *opt.log << log.str();
    Json j = Json::object();
    j["name"] = name();
    j["pass"] = pass;
    j["max_relative_error"] = worst;
    j["tolerance"] = tol;
    j["runs"] = rows;
    j["wall_s"] = total.seconds();
    return j;
  }
};

}  // namespace
}  // namespace hotbed::verification::coupling_cases

HOTBED_REGISTER(hotbed::verification::VerificationCase, hotbed::verification::coupling_cases::PackedBedCase,
                "coupling_packed_bed")
