// hotbed verify — the verification cases: error, observed order, wall time, pass.
//
//   hotbed verify list                       every case with what it compares
//   hotbed verify mms_energy_steady --format json
//   hotbed verify --all --report verify-report    run every case: CSV and figures per case, and
//                                            the report (report.md, report.json) of them all
//   hotbed verify --all --quick --report docs/verification   the committed report (tests/docs)
//   hotbed verify --category dem --quick
//
// Exit code 1 if any case run did not pass.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "app/command.h"
#include "lib/core/registry.h"
#include "lib/core/timer.h"
#include "lib/io/atomic_file.h"
#include "verification/common/case.h"
#include "verification/common/report.h"

namespace hotbed::app {
namespace {

using verification::VerificationCase;

class VerifyCommand : public Command {
 public:
  std::string description() const override {
    return "verification cases: list, run one (NAME) or all (--all); prints error, order, wall time, pass";
  }
  int order() const override { return 50; }
  void setup(CLI::App& sub) override {
    sub.add_option("name", names_, "case name(s), or 'list'");
    sub.add_flag("--all", all_, "run every registered case");
    sub.add_option("--category", category_, "with --all: only cases of this category (gas, dem, fixed_bed, ...)");
    sub.add_option("--output,--report", report_,
                   "directory for CSV and figures per case and the report of them all, report.md and "
                   "report.json (default: hotbed-verify)");
    sub.add_option("--levels", levels_, "refinement levels for convergence studies (0 = case default, >= 3)")
        ->check(CLI::Range(0, 12));
    sub.add_flag("--quick", quick_, "smallest meaningful version of each case");
    sub.add_option("--exclude", exclude_,
                   "with --all: leave this case out (repeatable); the report lists it as not run");
    sub.add_flag("--no-files", no_files_, "compute only, write no CSV or figures");
    add_format_option(sub, format_);
  }
  int run(CLI::App&) override {
    auto& reg = Registry<VerificationCase>::instance();
    if (names_.size() == 1 && names_[0] == "list") {
      Json cases = Json::array();
      std::ostringstream text;
      for (const auto& n : reg.names()) {
        auto c = reg.create(n);
        Json j = Json::object();
        j["name"] = n;
        j["category"] = c->category();
        j["description"] = c->description();
        cases.push_back(j);
        text << n << "  [" << c->category() << "]  " << c->description() << "\n";
      }
      Json out = Json::object();
      out["cases"] = cases;
      emit(format_, out, text.str());
      return 0;
    }
    std::vector<std::string> selected = names_;
    if (all_)
      for (const auto& n : reg.names())
        if (category_.empty() || reg.create(n)->category() == category_) selected.push_back(n);
    for (const auto& x : exclude_) {
      if (!all_)
        throw InputError::at("", 0, "--exclude", x, "leaves a case out of --all", "use it with --all");
      if (!reg.contains(x))
        throw InputError::at("", 0, "--exclude", x, "is not a verification case", reg.names_joined());
    }
    if (levels_ == 1 || levels_ == 2)
      throw InputError::at("", 0, "--levels", std::to_string(levels_),
                           "an observed order needs at least 3 refinement levels", "0 (the case's default) or 3 to 12");
    if (all_ && selected.empty() && !category_.empty()) {
      std::vector<std::string> cats;
      for (const auto& n : reg.names()) {
        const std::string c = reg.create(n)->category();
        if (std::find(cats.begin(), cats.end(), c) == cats.end()) cats.push_back(c);
      }
      std::string allowed;
      for (const auto& c : cats) allowed += (allowed.empty() ? "" : ", ") + c;
      throw InputError::at("", 0, "--category", category_, "no verification case has this category", allowed);
    }
    // Left out after the category is known to hold cases, so an --exclude never reads as an empty category.
    selected.erase(std::remove_if(selected.begin(), selected.end(),
                                  [&](const std::string& n) {
                                    return std::find(exclude_.begin(), exclude_.end(), n) != exclude_.end();
                                  }),
                   selected.end());
    if (selected.empty() && all_)
      throw InputError::at("", 0, "--exclude", exclude_.empty() ? "" : exclude_.back(),
                           "leaves no case to run", "fewer --exclude options");
    if (selected.empty()) throw InputError("verify: name a case (see 'hotbed verify list') or use --all");
    if (!no_files_) require_output_directory(report_, "--output");
    verification::VerifyOptions opt;
    opt.output_dir = report_;
    opt.levels = levels_;
    opt.quick = quick_;
    opt.write_files = !no_files_;
    opt.log = format_ == Format::json ? &std::cerr : &std::cout;
    Json results = Json::array();
    std::vector<verification::ReportEntry> entries;
    int failed = 0;
    WallTimer total;
    for (const auto& n : selected) {
      auto c = reg.create(n);  // throws InputError listing valid names
      WallTimer t;
      Json r = c->run(opt);
      if (!r.find("wall_s")) r["wall_s"] = t.seconds();
      const Json* p = r.find("pass");
      const bool ok = p && p->type() == Json::Type::boolean && p->boolean();
      if (!ok) ++failed;
      *opt.log << (ok ? "PASS " : "FAIL ") << n << "  (" << t.seconds() << " s)\n";
      results.push_back(r);
      entries.push_back({n, c->category(), c->description(), c->round_off_sensitive(), r});
    }
    if (!no_files_) {
      std::string command = "hotbed verify";
      if (all_) command += " --all";
      else for (const auto& n : names_) command += " " + n;
      if (!category_.empty()) command += " --category " + category_;
      if (quick_) command += " --quick";
      if (levels_) command += " --levels " + std::to_string(levels_);
      for (const auto& x : exclude_) command += " --exclude " + x;
      command += " --report " + report_;
      verification::write_report(report_, command, entries, exclude_);
      *opt.log << "report: " << report_ << "/report.md, " << report_ << "/report.json\n";
    }
    if (format_ == Format::json) {
      if (results.items().size() == 1) std::cout << results.items()[0].dump(2) << std::endl;
      else {
        Json out = Json::object();
        out["cases"] = results;
        out["failed"] = failed;
        out["wall_s"] = total.seconds();
        std::cout << out.dump(2) << std::endl;
      }
    } else {
      std::cout << selected.size() - failed << " passed, " << failed << " failed\n";
    }
    return failed ? 1 : 0;
  }

 private:
  std::vector<std::string> names_, exclude_;
  bool all_ = false, quick_ = false, no_files_ = false;
  std::string category_, report_ = "hotbed-verify";
  int levels_ = 0;
  Format format_ = Format::text;
};

}  // namespace
}  // namespace hotbed::app

HOTBED_REGISTER(hotbed::app::Command, hotbed::app::VerifyCommand, "verify")
