// hotbed — the verification report: every case run by `hotbed verify --all --report DIR` with its
// error, observed order, tolerance, wall time and figures, as DIR/report.md (for a person) and
// DIR/report.json (for a program), and the comparison that tells whether a committed report is
// still what the code gives (tests/docs: docs/verification/ must not go stale).
#pragma once

#include <string>
#include <vector>

#include "lib/core/json.h"

namespace hotbed::verification {

/// One case as the report shows it.
struct ReportEntry {
  std::string name, category, description;
  bool round_off_sensitive = false;  ///< VerificationCase::round_off_sensitive
  Json result;  ///< what VerificationCase::run returned ("pass", "wall_s", errors, orders, ...)
};

/// The headline of one result: the error it asserts (the finest level's primary norm of a
/// convergence study, else every top-level number but times, counts and tolerances). Each item is
/// "key = value" with 4 digits. (The report's other columns give the observed order against the
/// expected one and the tolerances.)
std::vector<std::string> report_headline(const Json& result);

/// Write DIR/report.md and DIR/report.json (atomically). `command` is the command line that made
/// them (printed at the top, so a reader can regenerate it). Figures are the .png files in
/// DIR/<case>/, linked relative to DIR. `excluded`: cases left out on purpose (--exclude), listed
/// as not run.
void write_report(const std::string& dir, const std::string& command, const std::vector<ReportEntry>& entries,
                  const std::vector<std::string>& excluded = {});

/// Compare two report.json texts: the same cases (a case the fresh report lists as "excluded" is not
/// compared), the same pass flags, and (except in cases marked "round_off_sensitive") every
/// number equal to `rel_tol` relative (numbers both below `floor` in magnitude count as equal:
/// round-off). What a machine changes is not compared: keys holding "wall" or "cpu" (times) or
/// ending in "steps_per_s" (throughput), and "files" (paths). Residuals of a balance or a linear
/// solve below 1e-6 (keys holding "residual", "divergence", "imbalance", "mismatch" or "drift")
/// count as equal within a factor of 10: their digits follow the solver's last iteration.
/// Returns one line per difference (empty: the same).
std::vector<std::string> compare_reports(const Json& committed, const Json& fresh, double rel_tol = 1e-3,
                                         double floor = 1e-9);

}  // namespace hotbed::verification
