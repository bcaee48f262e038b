// hotbed — output files are written whole or not at all.
//
// Every writer goes through AtomicFile: it writes to "<path>.tmp-<pid>" in the same directory
// and renames onto <path> in commit(). A writer that throws or is destroyed without commit()
// removes its temporary file, so a failed run leaves no half-written output.
#pragma once

#include <fstream>
#include <string>

namespace hotbed {

class AtomicFile {
 public:
  /// Opens the temporary file; throws InputError if the directory is not writable.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& temp_path() const { return tmp_; }
  const std::string& path() const { return path_; }

  /// Flush, close and rename onto the final path (throws InputError on I/O failure).
  void commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Write a whole file atomically.
void write_file_atomic(const std::string& path, const std::string& content);

/// A safe single file-name component from user text (a scene name, ...): keeps [A-Za-z0-9._-],
/// replaces every other byte with '_' and a leading '.' with '_'; never empty, never "." or "..".
/// Use it wherever scene text becomes part of a file name, so no name escapes its directory.
std::string safe_file_stem(const std::string& text);

/// Throws InputError naming `option` (a scene key or a command-line option) if `dir` is empty:
/// an empty output directory would put files at the file-system root.
void require_output_directory(const std::string& dir, const std::string& option);

/// Create a directory and its parents (like mkdir -p); throws InputError on failure.
void make_directories(const std::string& dir);

}  // namespace hotbed
