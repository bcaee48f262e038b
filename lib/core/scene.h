// hotbed — scene files (TOML via toml++): a declared schema, validation, typed access.
//
// Every key a scene may hold is declared once as a KeySpec (path, type, unit, default, allowed
// range or names, help). Components declare their own keys in their own .cpp files with
// HOTBED_SCENE_KEYS, so the schema is the union of what the linked code understands. The same
// table drives validation, `--set` overrides, `hotbed scene keys` and docs/scene_reference.md.
//
// Validation refuses, with one InputError naming file, line, key, value and what is allowed:
// an unknown key (with a "did you mean"), a wrong type, a missing required value, a value out of
// its declared range, or a name not in its allowed set (e.g. a closure that does not exist).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "lib/core/error.h"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace hotbed {

enum class KeyType { real, integer, boolean, string, real_array, integer_array, string_array };
const char* key_type_name(KeyType t);

/// A numeric interval; open or closed at each end. Applies element-wise to arrays.
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  bool contains(double x) const;
  std::string str() const;  ///< e.g. "(0, 1]"
  static Range positive() { return {0.0, 1e308, true, false}; }       ///< (0, inf)
  static Range non_negative() { return {0.0, 1e308, false, false}; }  ///< [0, inf)
  static Range unit_open_closed() { return {0.0, 1.0, true, false}; } ///< (0, 1]
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range any() { return {}; }
};

struct KeySpec {
  std::string path{};     ///< dotted; one segment may be "*" (e.g. "classes.*.fraction")
  KeyType type = KeyType::real;
  std::string unit{};     ///< SI unit, "-" for dimensionless, "" for names/flags
  std::string help{};     ///< one sentence
  std::string default_toml{};  ///< default as a TOML literal ("0.3", "\"upwind\"", "[0, 0, -9.81]"); empty: none
  bool required = false;
  Range range{};          ///< numeric keys
  size_t array_length = 0;   ///< arrays: required length, 0 = any non-empty (or empty, with allow_empty)
  std::vector<std::string> allowed{};  ///< strings: allowed values (empty: any)
  std::function<std::vector<std::string>()> allowed_fn{};  ///< strings: allowed values from a registry
  /// strings: also accept a value not listed (a registry's alias, e.g. a paper's spelling)
  std::function<bool(const std::string&)> accepts_fn{};
  std::string section{};  ///< heading for docs (default: first path segment)
  bool allow_empty = false;  ///< arrays of any length: the empty array [] is a meaningful value

  std::vector<std::string> allowed_names() const;
};

class SceneSchema {
 public:
  static SceneSchema& instance();
  bool add(KeySpec spec);
  /// The spec matching a concrete path (wildcards resolved), or nullptr.
  const KeySpec* find(const std::string& path) const;
  /// True if some key lives below this table path.
  bool is_table(const std::string& path) const;
  const std::vector<KeySpec>& specs() const { return specs_; }
  /// Every declared key as a Markdown reference (docs/scene_reference.md is generated from this).
  std::string markdown() const;
  /// The names allowed directly below a table path ("*" for a user-chosen name).
  std::vector<std::string> children_of(const std::string& table_path) const;
  /// Known concrete-ish paths closest to `path` (for "did you mean").
  std::vector<std::string> suggestions(const std::string& path) const;

 private:
  SceneSchema() = default;
  std::vector<KeySpec> specs_;
};

/// A validated scene: the TOML tree (after --set overrides) plus its origin for messages.
class Scene {
 public:
  /// Parse a file, apply overrides ("key.path=value"), validate. Throws InputError.
  static Scene from_file(const std::string& path, const std::vector<std::string>& overrides = {});
  /// Same for text held in memory (embedded scenes); `name` is used in messages.
  static Scene from_string(const std::string& text, const std::string& name,
                           const std::vector<std::string>& overrides = {});

  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  ~Scene();

  /// Typed access; an absent key yields its declared default. Asking for an undeclared key, or
  /// for an absent key without a default, is a programming error.
  double real(const std::string& path) const;
  long integer(const std::string& path) const;
  bool boolean(const std::string& path) const;
  std::string string(const std::string& path) const;
  std::vector<double> reals(const std::string& path) const;
  std::vector<long> integers(const std::string& path) const;
  std::vector<std::string> strings(const std::string& path) const;

  /// True if the key was given in the file or by --set (not merely defaulted).
  bool has(const std::string& path) const;
  /// Names of the sub-tables of a table (e.g. the particle classes under "classes").
  std::vector<std::string> children(const std::string& table_path) const;

  /// An InputError about a key of this scene, with its file, line and value filled in. Use it for
  /// checks that involve several keys (fractions summing to one, a grid that fits the domain...).
  InputError error(const std::string& path, const std::string& problem,
                   const std::string& allowed = "") const;

  const std::string& source_name() const { return name_; }
  /// The scene as TOML text (after overrides), for echoing into output directories.
  std::string to_toml() const;

 private:
  Scene();
  void apply_override(const std::string& assignment);
  void validate() const;
  void validate_table(const toml::table& t, const std::string& prefix) const;
  const toml::node* node(const std::string& path) const;
  std::string where(const std::string& path, long* line) const;

  std::string name_;
  std::unique_ptr<toml::table> root_;
  std::set<std::string> overridden_;
};

}  // namespace hotbed

#define HOTBED_SCENE_KEYS_CONCAT_(a, b) a##b
#define HOTBED_SCENE_KEYS_NAME_(l) HOTBED_SCENE_KEYS_CONCAT_(hotbed_scene_keys_, l)
/// Declare scene keys from a component's own file:
///   HOTBED_SCENE_KEYS({ {"gas.density", KeyType::real, "kg/m^3", "...", "1.49"}, ... })
#define HOTBED_SCENE_KEYS(...)                                              \
  namespace {                                                               \
  const bool HOTBED_SCENE_KEYS_NAME_(__LINE__) = [] {                       \
    for (auto& s : std::vector<::hotbed::KeySpec> __VA_ARGS__)              \
      ::hotbed::SceneSchema::instance().add(s);                             \
    return true;                                                            \
  }();                                                                      \
  }
