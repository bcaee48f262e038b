// hotbed effects — the catalogue of effects a scene can name in physics.effects.
//
//   hotbed effects                        one block per effect: what it does, needs, stages, reads, writes
//   hotbed effects --format json          the same as one JSON object
//   hotbed effects --format markdown      the reference part of docs/effects.md (a test keeps it true)
//
// The catalogue comes from the effect registry (lib/sim/effects.h), so it lists exactly the
// effects this build can run, in the order they act.
#include <iostream>
#include <sstream>

#include "app/command.h"
#include "lib/core/registry.h"
#include "lib/sim/effects.h"

namespace hotbed::app {
namespace {

std::string join(const std::vector<std::string>& v, const std::string& sep = ", ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::vector<std::string> stage_list(const sim::Effect& e) {
  std::vector<std::string> out;
  for (sim::Stage s : e.stages()) out.push_back(sim::stage_name(s));
  return out;
}

class EffectsCommand : public Command {
 public:
  std::string description() const override {
    return "the effects a scene can name in physics.effects: what each does, needs, reads, writes, and when it acts";
  }
  int order() const override { return 15; }
  void setup(CLI::App& sub) override {
    sub.add_option("--format", format_, "text | json | markdown (markdown is docs/effects.md's reference part)")
        ->check(CLI::IsMember({"text", "json", "markdown"}));
  }
  int run(CLI::App&) override {
    std::vector<std::unique_ptr<sim::Effect>> all;
    for (const auto& n : sim::effect_names()) all.push_back(Registry<sim::Effect>::instance().create(n));
    if (format_ == "json") {
      Json j = Json::array();
      for (const auto& e : all) {
        Json o = Json::object();
        o["name"] = e->name();
        o["description"] = e->description();
        o["needs"] = e->needs();
        o["stages"] = stage_list(*e);
        if (e->stages().empty()) o["configures"] = e->configures();
        o["reads"] = e->reads();
        o["writes"] = e->writes();
        j.push_back(o);
      }
      std::cout << j.dump(2) << std::endl;
      return 0;
    }
    std::ostringstream os;
    if (format_ == "markdown") {
      os << "| effect | needs | acts at | what it does | reads | writes |\n|---|---|---|---|---|---|\n";
      for (const auto& e : all) {
        const auto st = stage_list(*e);
        os << "| `" << e->name() << "` | " << join(e->needs()) << " | "
           << (st.empty() ? "every DEM sub-step (configures the DEM)" : join(st)) << " | " << e->description()
           << (st.empty() ? "; " + e->configures() : "") << " | " << e->reads() << " | " << e->writes() << " |\n";
      }
      os << "\nStages, in the order they run in a step: ";
      std::vector<std::string> names;
      for (int k = 0; k < sim::kStageCount; ++k) names.push_back(sim::stage_name(static_cast<sim::Stage>(k)));
      os << join(names, " -> ") << ".\n";
    } else {
      for (const auto& e : all) {
        const auto st = stage_list(*e);
        os << e->name() << ": " << e->description() << "\n"
           << "  needs:  " << (e->needs().empty() ? "(nothing)" : join(e->needs())) << "\n"
           << "  acts:   " << (st.empty() ? "inside every DEM sub-step: " + e->configures() : join(st)) << "\n"
           << "  reads:  " << e->reads() << "\n  writes: " << e->writes() << "\n";
      }
    }
    std::cout << os.str();
    return 0;
  }

 private:
  std::string format_ = "text";
};

}  // namespace
}  // namespace hotbed::app

HOTBED_REGISTER(hotbed::app::Command, hotbed::app::EffectsCommand, "effects")
