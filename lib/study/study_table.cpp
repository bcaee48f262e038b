#include "lib/study/study_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>

#include "lib/io/atomic_file.h"
#include "lib/io/gnuplot.h"

namespace hotbed::study {
namespace {

/// The numbers of a TOML literal: a number, or a flat array of numbers; nullopt otherwise.
std::optional<std::vector<double>> numbers(const std::string& text) {
  std::string t = text;
  t.erase(0, t.find_first_not_of(" \t"));
  t.erase(t.find_last_not_of(" \t") + 1);
  bool array = false;
  if (!t.empty() && t.front() == '[') {
    if (t.back() != ']') return std::nullopt;
    t = t.substr(1, t.size() - 2);
    array = true;
  }
  std::vector<double> out;
  std::stringstream ss(t);
  std::string part;
  while (std::getline(ss, part, ',')) {
    part.erase(0, part.find_first_not_of(" \t"));
    part.erase(part.find_last_not_of(" \t") + 1);
    std::string clean;
    for (char c : part)
      if (c != '_') clean += c;  // TOML digit separators
    char* end = nullptr;
    const double x = std::strtod(clean.c_str(), &end);
    if (clean.empty() || *end != '\0' || !std::isfinite(x)) return std::nullopt;
    out.push_back(x);
  }
  if (out.empty() || (!array && out.size() != 1)) return std::nullopt;
  return out;
}

std::string fmt(double x, const char* f = "%.6g") {
  if (!std::isfinite(x)) return "";
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += "\"\"";
    else if (c == '\n' || c == '\r') q += ' ';
    else q += c;
  }
  return q + "\"";
}

Json num(double x) { return std::isfinite(x) ? Json(x) : Json(); }

void compute_order(StudyTable& t) {
  OrderReport& rep = t.order;
  rep = OrderReport{};
  std::vector<size_t> varying, numeric;
  for (size_t k = 0; k < t.keys.size(); ++k) {
    std::vector<std::string> distinct;
    bool all_numeric = true;
    for (const auto& r : t.rows) {
      if (std::find(distinct.begin(), distinct.end(), r.values[k]) == distinct.end()) distinct.push_back(r.values[k]);
      if (!numbers(r.values[k])) all_numeric = false;
    }
    if (distinct.size() < 2) continue;
    varying.push_back(k);
    if (all_numeric) numeric.push_back(k);
  }
  if (numeric.empty()) {
    rep.why_not = "no numeric key takes more than one value";
    return;
  }
  if (numeric.size() > 1) {
    rep.why_not = "more than one key is refined (";
    for (size_t i = 0; i < numeric.size(); ++i) rep.why_not += (i ? ", " : "") + t.keys[numeric[i]];
    rep.why_not += "): an order needs exactly one refined key, the others fixed or named";
    return;
  }
  const size_t kr = numeric[0];
  rep.key = t.keys[kr];
  // Groups: the values of every other varying key, in order of first appearance.
  std::vector<std::string> group_names;
  std::map<std::string, std::vector<size_t>> members;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    std::string g;
    for (size_t k : varying)
      if (k != kr) g += (g.empty() ? "" : ", ") + t.keys[k] + "=" + t.rows[i].values[k];
    // a group is named once, also when its first run failed (it then has no member yet)
    if (std::find(group_names.begin(), group_names.end(), g) == group_names.end()) group_names.push_back(g);
    if (t.rows[i].ok()) members[g].push_back(i);
  }
  for (const auto& g : group_names) {
    const auto& idx = members[g];
    if (idx.size() < 2) continue;
    OrderGroup og;
    og.group = g;
    for (size_t i : idx) og.runs.push_back(t.rows[i].run);
    for (size_t m = 0; m + 1 < idx.size(); ++m) {
      const double r = refinement_ratio(t.rows[idx[m]].values[kr], t.rows[idx[m + 1]].values[kr]);
      og.ratios.push_back(r);
      og.successive.push_back(order_from_errors(t.rows[idx[m]].abs_error, t.rows[idx[m + 1]].abs_error, r));
    }
    for (double p : og.successive)
      if (std::isfinite(p)) og.observed = p;
    if (idx.size() >= 3) {
      const size_t n = idx.size();
      const double r1 = og.ratios[n - 3], r2 = og.ratios[n - 2];
      if (std::isfinite(r1) && std::isfinite(r2) && std::fabs(r1 / r2 - 1.0) <= 0.1)
        og.richardson = richardson_order(t.rows[idx[n - 3]].metric, t.rows[idx[n - 2]].metric,
                                         t.rows[idx[n - 1]].metric, std::sqrt(r1 * r2));
    }
    rep.groups.push_back(og);
  }
  if (rep.groups.empty()) rep.why_not = "fewer than two successful runs along " + rep.key;
}

}  // namespace

bool StudyRow::ok() const { return exit_code == 0 && std::isfinite(abs_error); }

std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& error) {
  const size_t n = std::min(cost.size(), error.size());
  std::vector<bool> front(cost.size(), false);
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(cost[i]) || !std::isfinite(error[i])) continue;
    bool dominated = false;
    for (size_t j = 0; j < n && !dominated; ++j) {
      if (j == i || !std::isfinite(cost[j]) || !std::isfinite(error[j])) continue;
      dominated = cost[j] <= cost[i] && error[j] <= error[i] && (cost[j] < cost[i] || error[j] < error[i]);
    }
    front[i] = !dominated;
  }
  return front;
}

double order_from_errors(double e_coarse, double e_fine, double ratio) {
  if (!(e_coarse > 0.0) || !(e_fine > 0.0) || !(ratio > 1.0) || !std::isfinite(e_coarse) ||
      !std::isfinite(e_fine) || !std::isfinite(ratio))
    return NAN;
  return std::log(e_coarse / e_fine) / std::log(ratio);
}

double richardson_order(double q1, double q2, double q3, double ratio) {
  return order_from_errors(std::fabs(q1 - q2), std::fabs(q2 - q3), ratio);
}

double refinement_ratio(const std::string& a, const std::string& b) {
  const auto x = numbers(a), y = numbers(b);
  if (!x || !y || x->size() != y->size()) return NAN;
  double lo = INFINITY, hi = 0.0;
  for (size_t i = 0; i < x->size(); ++i) {
    const double p = (*x)[i], q = (*y)[i];
    if (p == q) continue;
    if (!(p > 0.0) || !(q > 0.0)) return NAN;  // a ratio of spacings needs positive values
    const double r = std::max(p / q, q / p);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  if (hi == 0.0 || hi > 1.1 * lo) return NAN;
  return std::sqrt(lo * hi);
}

void evaluate(StudyTable& t) {
  for (auto& r : t.rows) {
    r.abs_error = (r.exit_code == 0 && std::isfinite(r.metric) && std::isfinite(t.reference))
                      ? std::fabs(r.metric - t.reference) : NAN;
    r.rel_error = (std::isfinite(r.abs_error) && t.reference != 0.0) ? r.abs_error / std::fabs(t.reference) : NAN;
  }
  std::vector<double> cost, err;
  for (const auto& r : t.rows) {
    cost.push_back(r.ok() ? t.cost(r) : NAN);
    err.push_back(r.ok() ? r.abs_error : NAN);
  }
  const auto front = pareto_front(cost, err);
  for (size_t i = 0; i < t.rows.size(); ++i) t.rows[i].pareto = front[i];
  compute_order(t);
}

std::string text(const StudyTable& t) {
  std::ostringstream os;
  os << t.name << "\n  metric: " << t.metric << "\n  reference: " << fmt(t.reference, "%.12g") << " ("
     << t.reference_kind << (t.reference_run.empty() ? "" : ", " + t.reference_run) << ")";
  if (!t.reference_why.empty()) os << "\n    " << t.reference_why;
  os << "\n\n  " << "run";
  for (const auto& k : t.keys) os << "  " << k;
  os << "  metric  abs_error  rel_error  wall[s]  exit  pareto\n";
  for (const auto& r : t.rows) {
    os << "  " << r.run;
    for (const auto& v : r.values) os << "  " << v;
    os << "  " << (std::isfinite(r.metric) ? fmt(r.metric, "%.10g") : "-") << "  "
       << (std::isfinite(r.abs_error) ? fmt(r.abs_error, "%.3e") : "-") << "  "
       << (std::isfinite(r.rel_error) ? fmt(r.rel_error, "%.3e") : "-") << "  " << fmt(r.wall_s, "%.3f") << "  "
       << r.exit_code << "  " << (r.pareto ? "*" : "");
    if (!r.message.empty()) os << "  (" << r.message << ")";
    os << "\n";
  }
  os << "  (* on the Pareto front: no other run is both " << (t.cost_is_cpu ? "cheaper in CPU time" : "faster")
     << " and more accurate)\n";
  if (!t.order.why_not.empty()) os << "  observed order: not computed: " << t.order.why_not << "\n";
  for (const auto& g : t.order.groups) {
    os << "  observed order along " << t.order.key << (g.group.empty() ? "" : " (" + g.group + ")") << ":";
    for (size_t m = 0; m < g.successive.size(); ++m)
      os << "  " << g.runs[m] << "->" << g.runs[m + 1] << " r " << fmt(g.ratios[m], "%.3g") << " p "
         << (std::isfinite(g.successive[m]) ? fmt(g.successive[m], "%.3f") : "-");
    os << "\n    finest successive order " << (std::isfinite(g.observed) ? fmt(g.observed, "%.3f") : "-")
       << ", Richardson (three finest) " << (std::isfinite(g.richardson) ? fmt(g.richardson, "%.3f") : "-") << "\n";
  }
  return os.str();
}

Json to_json(const StudyTable& t) {
  Json j = Json::object();
  j["name"] = t.name;
  j["keys"] = t.keys;
  j["metric"] = t.metric;
  j["cost"] = t.cost_is_cpu ? "cpu_s" : "wall_s";
  Json ref = Json::object();
  ref["value"] = num(t.reference);
  ref["kind"] = t.reference_kind;
  ref["run"] = t.reference_run;
  ref["why"] = t.reference_why;
  j["reference"] = ref;
  Json rows = Json::array();
  for (const auto& r : t.rows) {
    Json o = Json::object();
    o["run"] = r.run;
    Json v = Json::object();
    for (size_t k = 0; k < t.keys.size(); ++k) v[t.keys[k]] = r.values[k];
    o["values"] = v;
    o["metric"] = num(r.metric);
    o["reference"] = num(t.reference);
    o["abs_error"] = num(r.abs_error);
    o["rel_error"] = num(r.rel_error);
    o["wall_s"] = num(r.wall_s);
    o["cpu_s"] = num(r.cpu_s);
    o["exit_code"] = r.exit_code;
    o["pareto"] = r.pareto;
    if (!r.message.empty()) o["message"] = r.message;
    rows.push_back(o);
  }
  j["runs"] = rows;
  Json ord = Json::object();
  ord["key"] = t.order.key;
  if (!t.order.why_not.empty()) ord["why_not"] = t.order.why_not;
  Json groups = Json::array();
  for (const auto& g : t.order.groups) {
    Json o = Json::object();
    o["group"] = g.group;
    o["runs"] = g.runs;
    Json ratios = Json::array(), succ = Json::array();
    for (double r : g.ratios) ratios.push_back(num(r));
    for (double p : g.successive) succ.push_back(num(p));
    o["ratios"] = ratios;
    o["successive"] = succ;
    o["observed"] = num(g.observed);
    o["richardson"] = num(g.richardson);
    groups.push_back(o);
  }
  ord["groups"] = groups;
  j["order"] = ord;
  return j;
}

void write_csv(const StudyTable& t, const std::string& path) {
  AtomicFile f(path);
  auto& os = f.stream();
  os << "# " << csv_field(t.name) << ": metric " << csv_field(t.metric) << "; reference " << fmt(t.reference, "%.12g")
     << " (" << csv_field(t.reference_kind) << (t.reference_run.empty() ? "" : " " + t.reference_run) << ")\n";
  os << "run";
  for (const auto& k : t.keys) os << "," << csv_field(k);
  os << ",metric,reference,abs_error,rel_error,wall_s,cpu_s,exit_code,pareto,message\n";
  for (const auto& r : t.rows) {
    os << csv_field(r.run);
    for (const auto& v : r.values) os << "," << csv_field(v);
    os << "," << fmt(r.metric, "%.12g") << "," << fmt(t.reference, "%.12g") << "," << fmt(r.abs_error, "%.6e") << ","
       << fmt(r.rel_error, "%.6e") << "," << fmt(r.wall_s, "%.4f") << "," << fmt(r.cpu_s, "%.4f") << ","
       << r.exit_code << "," << (r.pareto ? 1 : 0) << "," << csv_field(r.message) << "\n";
  }
  f.commit();
}

bool write_figure(const StudyTable& t, const std::string& png_path) {
  double floor = INFINITY;
  for (const auto& r : t.rows)
    if (r.ok() && r.abs_error > 0.0) floor = std::min(floor, r.abs_error);
  floor = std::isfinite(floor) ? floor / 10.0 : 1e-16;
  auto y_of = [&](const StudyRow& r) { return r.abs_error > 0.0 ? r.abs_error : floor; };
  auto x_of = [&](const StudyRow& r) { return std::max(t.cost(r), 1e-7); };

  Figure fig;
  fig.title = t.name + (t.cost_is_cpu ? ": error against CPU time" : ": error against wall time");
  fig.xlabel = t.cost_is_cpu ? "CPU time of the run (user + system) [s]" : "wall time of the run [s]";
  fig.ylabel = "|" + t.metric + " - reference|";
  fig.logx = fig.logy = true;
  fig.key_position = "top right";
  // One series per value of the first key when several keys vary, else one.
  std::vector<std::string> labels;
  std::map<std::string, Series> by;
  Series zeros{"zero error (the reference), drawn at " + fmt(floor, "%.1e"), {}, {}, "points", 0, 8};
  size_t failed = 0;
  for (const auto& r : t.rows) {
    if (!r.ok()) {
      ++failed;
      continue;
    }
    if (!(r.abs_error > 0.0)) {
      zeros.x.push_back(x_of(r));
      zeros.y.push_back(floor);
      continue;
    }
    const std::string label = t.keys.size() >= 2 ? t.keys[0] + " = " + r.values[0] : "runs";
    if (!by.count(label)) {
      labels.push_back(label);
      by[label] = Series{label, {}, {}, "points"};
    }
    by[label].x.push_back(x_of(r));
    by[label].y.push_back(y_of(r));
  }
  std::vector<const StudyRow*> front;
  for (const auto& r : t.rows)
    if (r.pareto) front.push_back(&r);
  std::sort(front.begin(), front.end(), [&](const StudyRow* a, const StudyRow* b) { return x_of(*a) < x_of(*b); });
  Series pf{"Pareto front", {}, {}, "linespoints", 0, 7};
  for (const auto* r : front) {
    pf.x.push_back(x_of(*r));
    pf.y.push_back(y_of(*r));
  }
  if (!pf.x.empty()) fig.series.push_back(pf);  // first, so the runs' points stay visible on it
  for (const auto& l : labels) fig.series.push_back(by[l]);
  if (!zeros.x.empty()) fig.series.push_back(zeros);
  if (failed) fig.title += " (" + std::to_string(failed) + " failed runs not shown)";
  if (fig.series.empty()) return false;
  return render_png(fig, png_path);
}

}  // namespace hotbed::study
