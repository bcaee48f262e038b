// hotbed — what accuracy costs: the table and figure of a study (one row per run or level).
//
// Shared by `hotbed study SCENE --vary ...` (one child run per row) and `hotbed study --verify NAME`
// (one refinement level of a verification case per row), so both write the same CSV, JSON and
// figure (docs/study.md).
//
// Error of a row against the reference value Q_ref:  abs_error = |Q - Q_ref|,
// rel_error = |Q - Q_ref| / |Q_ref| (empty if Q_ref = 0).
// Pareto front: the rows that no other row beats on both cost (wall time, or CPU time with
// cost_is_cpu) and abs_error (a row is dominated if another has cost <= and error <= with one of
// them strictly smaller).
// Observed order, where exactly one key is refined (its values numeric, one refinement ratio
// r_k = max(v_k/v_{k+1}, v_{k+1}/v_k) per step; the other varied keys form groups):
//   successive, against the reference:  p_k = log(e_k / e_{k+1}) / log(r_k)
//   Richardson, from the three finest runs of a group (no reference needed, constant ratio r):
//                                       p = log(|Q_1 - Q_2| / |Q_2 - Q_3|) / log(r)
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "lib/core/json.h"

namespace hotbed::study {

struct StudyRow {
  std::string run;                  ///< "run_000" (scene study) or "<case>/level_0" (verification)
  std::vector<std::string> values;  ///< one per StudyTable::keys, as given (TOML literal text)
  double metric = NAN;              ///< the quantity of interest
  double abs_error = NAN, rel_error = NAN;
  double wall_s = NAN;              ///< wall time of the run [s]
  double cpu_s = NAN;               ///< user + system CPU time of the run [s] (NaN if not measured)
  int exit_code = 0;                ///< of the child run (0 for verification levels)
  std::string message;              ///< failed run: its last stderr line
  bool pareto = false;
  bool ok() const;                  ///< exit 0 and a finite error
};

/// The observed order along the refined key, for one group of the other keys' values.
struct OrderGroup {
  std::string group;                ///< "kernel=trilinear", or "" if only one key varies
  std::vector<std::string> runs;    ///< rows used, coarse to fine
  std::vector<double> ratios;       ///< refinement ratio between consecutive rows
  std::vector<double> successive;   ///< p_k against the reference (NaN where an error is 0)
  double observed = NAN;            ///< the finest finite successive order
  double richardson = NAN;          ///< from the three finest rows (NaN unless ratios agree to 10 %)
};

struct OrderReport {
  std::string key;                  ///< the refined key ("" if none)
  std::string why_not;              ///< why no order was computed (empty if it was)
  std::vector<OrderGroup> groups;
};

struct StudyTable {
  std::string name;                 ///< title of the figure and of the text table
  std::vector<std::string> keys;    ///< the varied keys (column names)
  std::string metric;               ///< what `metric` holds (a summary path, or an error norm)
  double reference = NAN;
  std::string reference_kind;       ///< "exact", "finest run", "exact solution of the case"
  std::string reference_run;        ///< the reference row, for "finest run"
  std::string reference_why;        ///< one sentence: why this reference
  std::vector<StudyRow> rows;
  OrderReport order;
  bool cost_is_cpu = false;         ///< Pareto front and figure against cpu_s instead of wall_s
  double cost(const StudyRow& r) const { return cost_is_cpu ? r.cpu_s : r.wall_s; }
};

/// Pareto flags for (cost, error): non-finite entries are never on the front.
std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& error);

/// p = log(e_coarse / e_fine) / log(ratio); NaN unless both errors and ratio - 1 are positive.
double order_from_errors(double e_coarse, double e_fine, double ratio);

/// Richardson: p = log(|q1 - q2| / |q2 - q3|) / log(ratio), q1 coarsest; NaN if undefined.
double richardson_order(double q1, double q2, double q3, double ratio);

/// The refinement ratio between two values of a key (TOML literals: a number or an array of
/// numbers): max(a/b, b/a) over the elements that change, NaN if not numeric, if nothing changes,
/// or if the changing elements disagree by more than 10 %.
double refinement_ratio(const std::string& a, const std::string& b);

/// Fill abs_error, rel_error (against table.reference), the Pareto flags and the order report.
void evaluate(StudyTable& table);

/// Text table for people (what `hotbed study` prints).
std::string text(const StudyTable& table);
/// One JSON object: keys, metric, reference, rows, order.
Json to_json(const StudyTable& table);
/// CSV, one row per run (written atomically).
void write_csv(const StudyTable& table, const std::string& path);
/// Error against wall (or CPU) time, log-log, the Pareto front marked (atomic; false if no gnuplot).
bool write_figure(const StudyTable& table, const std::string& png_path);

}  // namespace hotbed::study
