// hotbed verify dem_packing — solid fraction of a poured, settled bed against the range of random
// packings of frictional spheres (0.58-0.64: between random loose and random close packing).
//
//   hotbed verify dem_packing --quick     3,000 particles in a 12 d x 12 d column (CI)
//   hotbed verify dem_packing             20,000 particles in a 24 d x 24 d column (label long)
//
// Writes <report>/dem_packing/profile.csv and profile.png (solid fraction over height).
#include <sstream>

#include "lib/core/registry.h"
#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"
#include "verification/common/case.h"
#include "verification/dem_packing/packing.h"

namespace hotbed::verification::dem_packing {
namespace {

class DemPackingCase : public VerificationCase {
 public:
  std::string name() const override { return "dem_packing"; }
  std::string description() const override {
    return "poured, settled bed (Hertz-Mindlin, paper materials, friction 0.3): bulk solid fraction away from "
           "walls and surface within random packing 0.58-0.64";
  }
  std::string category() const override { return "dem"; }
  bool round_off_sensitive() const override { return true; }  // many particles: chaotic

  Json run(const VerifyOptions& opt) const override {
    PackingSpec spec;
    if (!opt.quick) {
      spec.count = 20000;
      spec.width_x = spec.width_y = 24.0;
    }
    const PackingResult r = pour_and_settle(spec, opt.log);
    const double phi = r.bulk.phi;
    const bool in_range = phi >= kPhiLow && phi <= kPhiHigh;
    const double outside = phi < kPhiLow ? kPhiLow - phi : (phi > kPhiHigh ? phi - kPhiHigh : 0.0);

    Json j = Json::object();
    j["name"] = name();
    j["pass"] = in_range && r.settled;
    j["wall_s"] = r.wall_s;
    j["phi_bulk"] = phi;
    j["phi_expected_low"] = kPhiLow;
    j["phi_expected_high"] = kPhiHigh;
    j["distance_outside_range"] = outside;
    j["settled"] = r.settled;
    j["quick"] = opt.quick;
    j["details"] = r.to_json();
    if (opt.log) {
      *opt.log << "dem_packing: phi = " << phi << " (expected " << kPhiLow << " - " << kPhiHigh << "), "
               << (r.settled ? "settled" : "NOT settled") << ", wall " << r.wall_s << " s\n";
    }
    if (opt.write_files) {
      const std::string dir = opt.output_dir + "/dem_packing";
      make_directories(dir);
      std::ostringstream csv;
      csv << "# solid fraction over height of a poured bed (" << r.particles << " particles); z in m\n"
          << "z,phi_interior,phi_full_width\n";
      csv.precision(10);
      for (std::size_t k = 0; k < r.profile.z.size(); ++k)
        csv << r.profile.z[k] << "," << r.profile.phi_interior[k] << "," << r.profile.phi_full[k] << "\n";
      write_file_atomic(dir + "/profile.csv", csv.str());
      Figure f;
      f.title = "Poured bed: solid fraction over height (" + std::to_string(r.particles) + " particles)";
      f.xlabel = "solid fraction [-]";
      f.ylabel = "height z [m]";
      f.key_position = "bottom left";
      f.series.push_back({"interior (3 d from the walls)", r.profile.phi_interior, r.profile.z, "linespoints"});
      f.series.push_back({"full width", r.profile.phi_full, r.profile.z, "lines", 2});
      f.series.push_back({"measured bulk", {phi, phi}, {r.measure.lo[2], r.measure.hi[2]}, "lines", 0, 7});
      f.xrange = {0.0, 0.8};
      if (render_png(f, dir + "/profile.png")) j["figure"] = dir + "/profile.png";
      j["profile_csv"] = dir + "/profile.csv";
    }
    return j;
  }
};

}  // namespace
}  // namespace hotbed::verification::dem_packing

HOTBED_REGISTER(hotbed::verification::VerificationCase, hotbed::verification::dem_packing::DemPackingCase, "dem_packing")
