#include "verification/common/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "lib/io/atomic_file.h"

namespace hotbed::verification {
namespace {

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

/// Keys whose values a machine changes (times, throughput) or that are paths.
bool machine_dependent(const std::string& key) {
  auto ends_with = [&](const std::string& suffix) {
    return key.size() >= suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return key.find("wall") != std::string::npos || key.find("cpu") != std::string::npos ||
         ends_with("steps_per_s") || key == "files";
}

/// Counts and set-up values are not the result: skipped in the headline (kept in report.json).
bool is_count(const std::string& key) {
  static const char* counts[] = {"levels", "runs", "rows", "collisions", "rows_compared", "particle_count",
                                 "steps", "cells", "particles"};
  return std::any_of(std::begin(counts), std::end(counts), [&](const char* c) { return key == c; });
}

/// A Markdown table cell: '|' must be escaped.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

constexpr double kResidualCeiling = 1e-6, kResidualFactor = 10.0;

/// The last key of a path like "case.levels[1].max_divergence_per_s" names a residual of a
/// balance or a linear solve (asserted below a bound by its case's pass flag).
bool is_residual_key(const std::string& path) {
  const std::string key = path.substr(path.find_last_of('.') == std::string::npos ? 0 : path.find_last_of('.') + 1);
  for (const char* w : {"residual", "divergence", "imbalance", "mismatch", "drift"})
    if (key.find(w) != std::string::npos) return true;
  return false;
}

void compare(const Json& a, const Json& b, const std::string& path, double rel, double floor,
             std::vector<std::string>& out) {
  if (a.type() != b.type()) {
    out.push_back(path + ": committed " + a.dump(0) + ", now " + b.dump(0));
    return;
  }
  switch (a.type()) {
    case Json::Type::number: {
      const double x = a.number(), y = b.number();
      const double m = std::max(std::abs(x), std::abs(y));
      bool same = (std::isnan(x) && std::isnan(y)) || m < floor || std::abs(x - y) <= rel * m;
      if (!same && m < kResidualCeiling && is_residual_key(path)) {
        // A solver residual at the level of the linear solver's tolerance: its digits follow the
        // last iteration (any change to the solver moves them); a broken balance is orders of
        // magnitude larger. Equal within a factor of kResidualFactor.
        const double lo = std::min(std::abs(x), std::abs(y));
        same = lo * kResidualFactor >= m;
      }
      if (!same) out.push_back(path + ": committed " + fmt(x) + ", now " + fmt(y));
      break;
    }
    case Json::Type::boolean:
      if (a.boolean() != b.boolean())
        out.push_back(path + ": committed " + (a.boolean() ? "true" : "false") + ", now " + (b.boolean() ? "true" : "false"));
      break;
    case Json::Type::array: {
      if (a.items().size() != b.items().size()) {
        out.push_back(path + ": committed " + std::to_string(a.items().size()) + " entries, now " +
                      std::to_string(b.items().size()));
        return;
      }
      for (size_t i = 0; i < a.items().size(); ++i)
        compare(a.items()[i], b.items()[i], path + "[" + std::to_string(i) + "]", rel, floor, out);
      break;
    }
    case Json::Type::object: {
      for (const auto& [k, v] : a.members()) {
        if (machine_dependent(k)) continue;
        const Json* w = b.find(k);
        if (!w) out.push_back(path + "." + k + ": in the committed report, not produced now");
        else compare(v, *w, path + "." + k, rel, floor, out);
      }
      for (const auto& [k, v] : b.members())
        if (!machine_dependent(k) && !a.find(k)) out.push_back(path + "." + k + ": produced now, not in the committed report");
      break;
    }
    default:  // strings (descriptions, names of norms) and null: compared only where they name things
      if (a.type() == Json::Type::string && a.str() != b.str() && path.size() >= 5 &&
          path.compare(path.size() - 5, 5, ".name") == 0)
        out.push_back(path + ": committed \"" + a.str() + "\", now \"" + b.str() + "\"");
      break;
  }
}

bool passed(const Json& result) {
  const Json* p = result.find("pass");
  return p && p->type() == Json::Type::boolean && p->boolean();
}

}  // namespace

std::vector<std::string> report_headline(const Json& r) {
  std::vector<std::string> out;
  const Json* levels = r.find("levels");
  const Json* primary = r.find("primary_norm");
  if (levels && levels->type() == Json::Type::array && !levels->items().empty() && primary &&
      primary->type() == Json::Type::string) {
    const Json& finest = levels->items().back();
    if (const Json* errs = finest.find("errors"))
      if (const Json* e = errs->find(primary->str()); e && e->type() == Json::Type::number)
        out.push_back(primary->str() + " error (finest) = " + fmt(e->number()));
    if (const Json* h = finest.find("h"); h && h->type() == Json::Type::number)
      out.push_back("h (finest) = " + fmt(h->number()));
    return out;
  }
  for (const auto& [k, v] : r.members()) {
    if (v.type() != Json::Type::number || machine_dependent(k) || is_count(k) ||
        k.find("tolerance") != std::string::npos || k == "observed_order" || k == "expected_order")
      continue;
    out.push_back(k + " = " + fmt(v.number()));
  }
  return out;
}

void write_report(const std::string& dir, const std::string& command, const std::vector<ReportEntry>& entries,
                  const std::vector<std::string>& excluded) {
  namespace fs = std::filesystem;
  make_directories(dir);
  Json cases = Json::array();
  std::ostringstream md;
  size_t n_pass = 0;
  for (const auto& e : entries)
    if (passed(e.result)) ++n_pass;
  md << "# hotbed verification report\n\n"
     << "Every verification case, with the error it asserts, its observed order of accuracy where it is a\n"
     << "refinement study, its tolerance, its wall time and its figures. Made by\n\n"
     << "    " << command << "\n\n"
     << n_pass << " of " << entries.size() << " cases pass. Wall times are those of the run that made this\n"
     << "page (they change from machine to machine and with the load; report.json holds every number).\n"
     << "`hotbed verify list` says what each case compares with what; docs/ has the method behind each.\n\n"
     << "| case | category | pass | error (the asserted measure) | observed order (expected) | tolerance | wall [s] | figures |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : entries) {
    const Json& r = e.result;
    const bool ok = passed(r);
    std::string headline;
    for (const auto& h : report_headline(r)) {
      if (!headline.empty()) headline += "; ";
      headline += h;
    }
    std::string order = "-";
    if (const Json* o = r.find("observed_order"); o && o->type() == Json::Type::number) {
      order = fmt(o->number());
      if (const Json* x = r.find("expected_order"); x && x->type() == Json::Type::number)
        order += " (" + fmt(x->number()) + ")";
    }
    // The tolerance: "tolerance" itself, else every number whose key names one (tolerance_K, ...).
    std::string tol;
    if (const Json* t = r.find("tolerance"); t && t->type() == Json::Type::number) tol = fmt(t->number());
    else
      for (const auto& [k, v] : r.members())
        if (v.type() == Json::Type::number && k.find("tolerance") != std::string::npos) {
          if (!tol.empty()) tol += "; ";
          tol += k + " = " + fmt(v.number());
        }
    if (tol.empty()) tol = "-";
    std::string wall = "-";
    if (const Json* w = r.find("wall_s"); w && w->type() == Json::Type::number) wall = fmt(w->number());
    std::vector<std::string> figures;
    std::error_code ec;
    const fs::path sub = fs::path(dir) / e.name;
    if (fs::is_directory(sub, ec))
      for (const auto& f : fs::directory_iterator(sub, ec))
        if (f.path().extension() == ".png") figures.push_back(e.name + "/" + f.path().filename().string());
    std::sort(figures.begin(), figures.end());
    std::string figs;
    for (const auto& f : figures) {
      if (!figs.empty()) figs += ' ';
      figs.append("[").append(fs::path(f).stem().string()).append("](").append(f).append(")");
    }
    md << "| `" << e.name << "` | " << e.category << " | " << (ok ? "yes" : "**no**") << " | " << cell(headline)
       << " | " << order << " | " << tol << " | " << wall << " | " << (figs.empty() ? "-" : figs) << " |\n";
    Json c = Json::object();
    c["name"] = e.name;
    c["category"] = e.category;
    c["description"] = e.description;
    c["round_off_sensitive"] = e.round_off_sensitive;
    c["result"] = r;
    cases.push_back(c);
  }
  if (!excluded.empty()) {
    md << "\nNot run here (left out with --exclude):";
    for (const auto& x : excluded) md << " `" << x << "`";
    md << ".\n";
  }
  md << "\n## What each case compares\n\n";
  for (const auto& e : entries)
    md << "- `" << e.name << "` (" << e.category << "): " << e.description
       << (e.round_off_sensitive ? " *(Chaotic: its numbers change with the last bit of any input, e.g. on "
                                   "another CPU; it must still pass.)*" : "")
       << "\n";
  Json out = Json::object();
  out["command"] = command;
  out["passed"] = static_cast<long>(n_pass);
  out["cases"] = cases;
  out["excluded"] = Json(excluded);
  write_file_atomic((fs::path(dir) / "report.json").string(), out.dump(2) + "\n");
  write_file_atomic((fs::path(dir) / "report.md").string(), md.str());
}

std::vector<std::string> compare_reports(const Json& committed, const Json& fresh, double rel_tol, double floor) {
  std::vector<std::string> out;
  const Json* a = committed.find("cases");
  const Json* b = fresh.find("cases");
  if (!a || !b || a->type() != Json::Type::array || b->type() != Json::Type::array) {
    out.push_back("not a verification report (no \"cases\" array)");
    return out;
  }
  // Case by name, so that one added or removed case is one line, not a shifted list.
  for (const auto& ca : a->items()) {
    const Json* na = ca.find("name");
    const Json* match = nullptr;
    for (const auto& cb : b->items())
      if (const Json* nb = cb.find("name"); na && nb && nb->str() == na->str()) match = &cb;
    const std::string name = na ? na->str() : "?";
    bool excluded = false;
    if (const Json* x = fresh.find("excluded"); x && x->type() == Json::Type::array)
      for (const auto& e : x->items()) excluded = excluded || (e.type() == Json::Type::string && e.str() == name);
    if (excluded) continue;
    if (!match) { out.push_back(name + ": in the committed report, not run now"); continue; }
    const Json* ra = ca.find("result");
    const Json* rb = match->find("result");
    if (!ra || !rb) { out.push_back(name + ": no \"result\""); continue; }
    const Json* chaotic = ca.find("round_off_sensitive");
    if (chaotic && chaotic->type() == Json::Type::boolean && chaotic->boolean()) {
      if (passed(*ra) != passed(*rb))
        out.push_back(name + ".pass: differs (a round-off-sensitive case: only its pass flag is compared)");
      continue;
    }
    compare(*ra, *rb, name, rel_tol, floor, out);
  }
  for (const auto& cb : b->items()) {
    const Json* nb = cb.find("name");
    bool found = false;
    for (const auto& ca : a->items())
      if (const Json* na = ca.find("name"); na && nb && na->str() == nb->str()) found = true;
    if (!found) out.push_back((nb ? nb->str() : "?") + ": run now, not in the committed report");
  }
  return out;
}

}  // namespace hotbed::verification
