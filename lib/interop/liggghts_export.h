// hotbed — the DEM part of a scene as a LIGGGHTS 3.8 case (`hotbed export liggghts SCENE DIR`).
//
// What is written (docs/scale-out.md):
//   in.hotbed    the input deck: granular atoms in SI units, `processors * * *` (any rank count),
//                read_data, the materials as property/global fixes (particle classes are atom types
//                1..K, the walls are type K+1), `pair_style gran model hertz|hooke tangential
//                history`, one `fix wall/gran ... primitive` per box face and per axis-aligned
//                extra plane, gravity, nve/sphere (nve without rotation), the scene's time step
//                and run length (-var nsteps N overrides), thermo and a `dump custom` of id type
//                x y z vx vy vz radius at %.17g every output interval (-var dumpevery N).
//   data.hotbed  the particles (Atoms: id type diameter density x y z; Velocities: id vx vy vz
//                wx wy wz) at %.17g, ids 1..N in arrangement order.
//   README.md    how to run it serially and on N MPI ranks, what was carried over and everything
//                of the scene that LIGGGHTS does not get (gas, drag, heat, ...).
// A scene the deck cannot represent faithfully is refused with an InputError (exit code 2):
// no particle motion, no contacts, a plane wall that is not axis-aligned or that a particle lies
// behind. Scene text (name, description, file name) reaches the files only through
// liggghts_comment_text(), so it can never start a LIGGGHTS command.
#pragma once

#include <string>
#include <vector>

namespace hotbed {
class Scene;
}

namespace hotbed::interop {

struct ExportFile {
  std::string name;     ///< path inside the export directory ("a", "system/b"; no "..", not absolute)
  std::string content;
  bool executable = false;  ///< mode 0755 (a run script) instead of the default
};

struct LiggghtsExport {
  std::vector<ExportFile> files;          ///< in.hotbed, data.hotbed, README.md
  std::vector<std::string> not_carried;   ///< what the scene has that LIGGGHTS does not get, one line each
  std::vector<std::string> carried;       ///< what was carried over, one line each
  long particles = 0;
  long steps = 0;                         ///< DEM steps of the scene's run (time.end)
  long dump_every = 0;                    ///< steps between dumps (output.interval)
  double dt = 0.0;                        ///< s
};

/// The LIGGGHTS case of a scene (validated the way `hotbed run` validates it, time-step limit
/// included). Throws InputError for a scene it cannot represent faithfully.
LiggghtsExport export_liggghts(const Scene& scene);

/// Scene text made safe for a LIGGGHTS comment or a Markdown line: one line, printable ASCII,
/// and no character LIGGGHTS treats specially ('&' continues a line, '$' substitutes a
/// variable, quotes, '#'): every other byte becomes '_'. At most 200 characters.
std::string liggghts_comment_text(const std::string& text);

/// Write the files into `dir` whole or not at all: into a fresh temporary directory beside it
/// (subdirectories of the file names created inside it), then one rename. An existing `dir` is refused (InputError) unless `overwrite`, in which case
/// it is replaced (moved aside, the new one renamed in, the old one removed).
void write_export_directory(const std::vector<ExportFile>& files, const std::string& dir, bool overwrite);

}  // namespace hotbed::interop
