// hotbed — verification cases, listed and run by `hotbed verify`.
//
// Each case lives in its own file and registers itself:
//     HOTBED_REGISTER(hotbed::verification::VerificationCase, MyCase, "mms_energy_steady")
// run() does the work and returns one JSON object that holds at least
//     "name", "pass" (bool), "wall_s" (total wall time), and the error measure(s) it asserts,
// and, for refinement studies, the ConvergenceStudy JSON ("levels", "observed_order").
// It prints nothing on stdout (the command does): progress and tables go to `log`.
#pragma once

#include <ostream>
#include <string>

#include "lib/core/json.h"

namespace hotbed::verification {

struct VerifyOptions {
  std::string output_dir = "hotbed-verify";  ///< CSV and figures go here (per case subfolder is fine)
  bool write_files = true;                   ///< false: compute only
  int levels = 0;                            ///< refinement levels, 0 = the case's default (>= 3)
  bool quick = false;                        ///< smallest meaningful version (for CI tests)
  std::ostream* log = nullptr;               ///< human-readable progress/tables; may be null
};

class VerificationCase {
 public:
  static const char* family() { return "verification case"; }
  virtual ~VerificationCase() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;  ///< one line: what is compared with what
  virtual std::string category() const = 0;     ///< "gas", "dem", "fixed_bed", "equilibrium", ...
  virtual Json run(const VerifyOptions& options) const = 0;
  /// True where the numbers follow the trajectories of many particles (a bubbling bed, a poured
  /// packing): chaotic, so a change in the last bit anywhere (another compiler, another CPU's vector
  /// instructions) changes them beyond round-off while the case still passes. The staleness check
  /// of the committed report compares only their pass flag (verification/common/report.h).
  virtual bool round_off_sensitive() const { return false; }
};

}  // namespace hotbed::verification
