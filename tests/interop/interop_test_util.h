// Helpers shared by the interop tests (test_interop.cpp: LIGGGHTS, test_openfoam.cpp: DPMFoam).
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lib/core/error.h"

namespace hotbed::interop_test {

namespace fs = std::filesystem;

inline const std::string kData = std::string(HOTBED_SOURCE_DIR) + "/tests/interop/data/";

/// An empty directory of the temporary folder, unique to this process.
inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hotbed_interop_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline void write(const fs::path& p, const std::string& s) {
  std::ofstream o(p);
  o << s;
}

inline std::string read(const fs::path& p) {
  std::ifstream i(p);
  std::stringstream s;
  s << i.rdbuf();
  return s.str();
}

/// The message of the InputError that f throws ("" if none).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Whether a program is on the PATH.
inline bool have(const std::string& program) {
  return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0;
}

}  // namespace hotbed::interop_test
