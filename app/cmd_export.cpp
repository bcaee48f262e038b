// hotbed export — a scene as another code's case (docs/scale-out.md).
//
//   hotbed export liggghts SCENE DIR [--set key=value] [--overwrite] [--format json]
//       the DEM part of SCENE as a LIGGGHTS 3.8 case in DIR (in.hotbed, data.hotbed, README.md):
//       run it with `liggghts -in in.hotbed` or `mpirun -np N liggghts -in in.hotbed` in DIR.
//       What LIGGGHTS does not get (gas, drag, heat, ...) is listed in DIR/README.md and on stderr.
//       A scene it cannot represent faithfully is refused (exit code 2); DIR is written whole or
//       not at all.
//
//   hotbed export openfoam SCENE DIR [--ranks N] [--set key=value] [--overwrite] [--format json]
//       the cold-flow CFD-DEM part of SCENE as an OpenFOAM v1912 DPMFoam case in DIR (system/,
//       constant/, 0/, Allrun, README.md): run it with `./Allrun` or blockMesh + DPMFoam (README.md
//       says how the Debian package's environment is set). What DPMFoam does not get (heat, ...)
//       is listed in DIR/README.md and on stderr; a scene without gas is refused (exit code 2).
#include <iostream>

#include "app/command.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/interop/liggghts_export.h"
#include "lib/interop/openfoam_export.h"

namespace hotbed::app {
namespace {

/// The JSON every export prints: scene, directory, files, what was carried over and what not.
Json export_json(const std::string& scene, const std::string& dir, const std::vector<interop::ExportFile>& files,
                 const std::vector<std::string>& carried, const std::vector<std::string>& not_carried) {
  Json j = Json::object();
  j["scene"] = scene;
  j["directory"] = dir;
  Json f = Json::array(), c = Json::array(), m = Json::array();
  for (const auto& x : files) f.push_back(x.name);
  for (const auto& x : carried) c.push_back(x);
  for (const auto& x : not_carried) m.push_back(x);
  j["files"] = f;
  j["carried"] = c;
  j["not_carried"] = m;
  return j;
}

class ExportCommand : public Command {
 public:
  std::string description() const override {
    return "a scene as another code's case: liggghts (the DEM part as a LIGGGHTS 3.8 deck, data file and README), "
           "openfoam (the cold-flow CFD-DEM part as an OpenFOAM v1912 DPMFoam case)";
  }
  int order() const override { return 45; }
  void setup(CLI::App& sub) override {
    sub.require_subcommand(1);
    liggghts_ = sub.add_subcommand("liggghts",
                                   "write the DEM part of SCENE as a LIGGGHTS 3.8 case in DIR: in.hotbed (deck, processors * * *), "
                                   "data.hotbed (read_data), README.md (how to run serially and on N MPI ranks; what is not carried over)");
    add_common_options(*liggghts_);
    openfoam_ = sub.add_subcommand("openfoam",
                                   "write the cold-flow CFD-DEM part of SCENE (gas, particle cloud, drag, collisions) as an OpenFOAM v1912 "
                                   "DPMFoam case in DIR: system/, constant/, 0/, Allrun, README.md (how to run it serially and on N MPI ranks; "
                                   "what is not carried over: DPMFoam has no heat)");
    add_common_options(*openfoam_);
    openfoam_->add_option("--ranks", ranks_, "MPI subdomains in system/decomposeParDict (default 2)")->check(CLI::Range(1, 100000));
  }
  int run(CLI::App&) override {
    const Scene scene = Scene::from_file(scene_, sets_);
    std::string text;
    Json j;
    if (openfoam_->parsed()) {
      const interop::OpenFoamExport ex = interop::export_openfoam(scene, ranks_);
      interop::write_export_directory(ex.files, dir_, overwrite_);
      for (const auto& n : ex.not_carried) std::cerr << "warning: not carried over to DPMFoam: " << n << "\n";
      j = export_json(scene_, dir_, ex.files, ex.carried, ex.not_carried);
      j["particles"] = ex.particles;
      Json cells = Json::array();
      for (int c : ex.cells) cells.push_back(c);
      j["cells"] = cells;
      j["steps"] = ex.steps;
      j["dt"] = ex.dt;
      j["drag_model"] = ex.drag_model;
      j["fixed_bed"] = ex.frozen;
      j["ranks"] = ex.ranks;
      text = "wrote " + dir_ + " (DPMFoam case, " + std::to_string(ex.files.size()) + " files): " + std::to_string(ex.particles) +
             " particles, " + std::to_string(ex.cells[0]) + " x " + std::to_string(ex.cells[1]) + " x " + std::to_string(ex.cells[2]) +
             " cells, " + std::to_string(ex.steps) + " steps\n";
      text += "run: cd " + dir_ + " && ./Allrun   (" + std::to_string(ex.ranks) + " ranks: ./Allrun -np " + std::to_string(ex.ranks) +
              "; environment: export WM_PROJECT_DIR=/usr/share/openfoam)\n";
      text += "not carried over (" + std::to_string(ex.not_carried.size()) + " items): see " + dir_ + "/README.md\n";
    } else {
      const interop::LiggghtsExport ex = interop::export_liggghts(scene);
      interop::write_export_directory(ex.files, dir_, overwrite_);
      for (const auto& n : ex.not_carried) std::cerr << "warning: not carried over to LIGGGHTS: " << n << "\n";
      j = export_json(scene_, dir_, ex.files, ex.carried, ex.not_carried);
      j["particles"] = ex.particles;
      j["steps"] = ex.steps;
      j["dt"] = ex.dt;
      j["dump_every"] = ex.dump_every;
      text = "wrote " + dir_ + "/{in.hotbed, data.hotbed, README.md}: " + std::to_string(ex.particles) + " particles, " +
             std::to_string(ex.steps) + " steps\n";
      text += "run: cd " + dir_ + " && liggghts -in in.hotbed   (N ranks: mpirun -np N liggghts -in in.hotbed)\n";
      text += "not carried over (" + std::to_string(ex.not_carried.size()) + " items): see " + dir_ + "/README.md\n";
    }
    emit(format_, j, text);
    return 0;
  }

 private:
  void add_common_options(CLI::App& app) {
    app.add_option("scene", scene_, "scene file (TOML)")->required();
    app.add_option("dir", dir_, "output directory (must not exist unless --overwrite)")->required();
    app.add_option("--set", sets_, "override a scene value: key.path=value (repeatable, validated)");
    app.add_flag("--overwrite", overwrite_, "replace DIR if it exists");
    add_format_option(app, format_);
  }

  CLI::App* liggghts_ = nullptr;
  CLI::App* openfoam_ = nullptr;
  std::string scene_, dir_;
  std::vector<std::string> sets_;
  bool overwrite_ = false;
  int ranks_ = 2;
  Format format_ = Format::text;
};

}  // namespace
}  // namespace hotbed::app

HOTBED_REGISTER(hotbed::app::Command, hotbed::app::ExportCommand, "export")
