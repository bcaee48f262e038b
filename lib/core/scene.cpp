#include "lib/core/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <toml++/toml.h>

namespace hotbed {

// ---------------------------------------------------------------------------------------------
// Range, KeySpec

const char* key_type_name(KeyType t) {
  switch (t) {
    case KeyType::real: return "number";
    case KeyType::integer: return "integer";
    case KeyType::boolean: return "boolean";
    case KeyType::string: return "string";
    case KeyType::real_array: return "array of numbers";
    case KeyType::integer_array: return "array of integers";
    case KeyType::string_array: return "array of strings";
  }
  return "?";
}

static std::string with_article(const std::string& noun) {
  return (noun[0] == 'a' || noun[0] == 'i' ? "an " : "a ") + noun;
}

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

static std::string fmt_num(double x) {
  if (x >= 1e308) return "inf";
  if (x <= -1e308) return "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string Range::str() const {
  return std::string(lo_open || lo <= -1e308 ? "(" : "[") + fmt_num(lo) + ", " + fmt_num(hi) +
         (hi_open || hi >= 1e308 ? ")" : "]");
}

std::vector<std::string> KeySpec::allowed_names() const {
  if (allowed_fn) return allowed_fn();
  return allowed;
}

static std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : path) {
    if (c == '.') { out.push_back(cur); cur.clear(); }
    else cur += c;
  }
  out.push_back(cur);
  return out;
}

static bool path_matches(const std::string& pattern, const std::string& path, bool prefix_only) {
  const auto p = split_path(pattern), q = split_path(path);
  if (prefix_only ? q.size() >= p.size() : q.size() != p.size()) return false;
  for (size_t i = 0; i < q.size(); ++i)
    if (p[i] != "*" && p[i] != q[i]) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
// SceneSchema

SceneSchema& SceneSchema::instance() {
  static SceneSchema s;
  return s;
}

bool SceneSchema::add(KeySpec spec) {
  for (const auto& s : specs_)
    HOTBED_VERIFY(s.path != spec.path, "scene key '" << spec.path << "' declared twice");
  if (spec.section.empty()) spec.section = split_path(spec.path).front();
  specs_.push_back(std::move(spec));
  return true;
}

const KeySpec* SceneSchema::find(const std::string& path) const {
  for (const auto& s : specs_)
    if (path_matches(s.path, path, false)) return &s;
  return nullptr;
}

bool SceneSchema::is_table(const std::string& path) const {
  const size_t depth = split_path(path).size();
  for (const auto& s : specs_) {
    const auto parts = split_path(s.path);
    if (parts.size() <= depth) continue;
    std::string prefix;
    for (size_t i = 0; i < depth; ++i) prefix += (i ? "." : "") + parts[i];
    if (path_matches(prefix, path, false)) return true;
  }
  return false;
}

std::vector<std::string> SceneSchema::children_of(const std::string& table_path) const {
  std::vector<std::string> out;
  const size_t depth = table_path.empty() ? 0 : split_path(table_path).size();
  for (const auto& s : specs_) {
    const auto parts = split_path(s.path);
    if (parts.size() <= depth) continue;
    std::string prefix;
    for (size_t i = 0; i < depth; ++i) prefix += (i ? "." : "") + parts[i];
    if (depth && !path_matches(prefix, table_path, false)) continue;
    if (std::find(out.begin(), out.end(), parts[depth]) == out.end()) out.push_back(parts[depth]);
  }
  return out;
}

static size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::vector<std::string> SceneSchema::suggestions(const std::string& path) const {
  std::vector<std::pair<size_t, std::string>> scored;
  const std::string last = split_path(path).back();
  for (const auto& s : specs_) {
    const size_t d = std::min(edit_distance(path, s.path), edit_distance(last, split_path(s.path).back()) + 1);
    if (d <= std::max<size_t>(2, last.size() / 3)) scored.emplace_back(d, s.path);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (size_t i = 0; i < scored.size() && i < 3; ++i) out.push_back(scored[i].second);
  return out;
}

std::string SceneSchema::markdown() const {
  std::ostringstream os;
  std::vector<const KeySpec*> sorted;
  for (const auto& s : specs_) sorted.push_back(&s);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const KeySpec* a, const KeySpec* b) { return a->section < b->section; });
  std::string section;
  for (const KeySpec* s : sorted) {
    if (s->section != section) {
      section = s->section;
      os << "\n### `[" << section << "]`\n\n"
         << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    }
    std::string allowed;
    if (s->type == KeyType::string || s->type == KeyType::string_array) {
      const auto names = s->allowed_names();
      for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + ("`" + n + "`");
      if (allowed.empty()) allowed = "any text";
    } else if (s->type == KeyType::boolean) {
      allowed = "true, false";
    } else {
      allowed = s->range.str();
      if (s->array_length) allowed += ", " + std::to_string(s->array_length) + " values";
    }
    std::string help = s->help;
    std::replace(help.begin(), help.end(), '|', '/');
    os << "| `" << s->path << "` | " << key_type_name(s->type) << " | "
       << (s->unit.empty() ? "" : s->unit) << " | "
       << (s->required ? "**required**" : (s->default_toml.empty() ? "(none)" : "`" + s->default_toml + "`"))
       << " | " << allowed << " | " << help << " |\n";
  }
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// Scene

Scene::Scene() : root_(std::make_unique<toml::table>()) {}
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;

static std::string node_text(const toml::node& n);

static std::string describe_parse_error(const toml::parse_error& e, const std::string& name) {
  std::ostringstream os;
  os << name << ':' << e.source().begin.line << ':' << e.source().begin.column
     << ": TOML syntax error: " << e.description();
  return os.str();
}

Scene Scene::from_string(const std::string& text, const std::string& name,
                         const std::vector<std::string>& overrides) {
  Scene s;
  s.name_ = name;
  try {
    *s.root_ = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(describe_parse_error(e, name));
  }
  if (const toml::node* b = s.node("scene.base"))
    throw InputError::at(name, static_cast<long>(b->source().begin.line), "scene.base", node_text(*b),
                         "a scene held in memory cannot name a base file", "load it with Scene::from_file");
  for (const auto& o : overrides) s.apply_override(o);
  s.validate();
  return s;
}

namespace {

constexpr std::uintmax_t kMaxSceneBytes = 1u << 20;  // 1 MiB: a scene is a page of keys, not data
constexpr int kMaxBaseDepth = 8;

/// The text of a scene file: a regular file (not a directory or device) of at most 1 MiB.
std::string read_scene_text(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    throw InputError(path + ": cannot open scene file (does it exist and is it readable?)");
  if (!fs::is_regular_file(st))
    throw InputError(path + ": a scene must be a regular file (this is " +
                     (fs::is_directory(st) ? std::string("a directory") : std::string("a device, pipe or socket")) + ")");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxSceneBytes)
    throw InputError(path + ": scene file is " + std::to_string(size) + " bytes; the limit is " +
                     std::to_string(kMaxSceneBytes) + " bytes (1 MiB). Particle data belongs in a CSV file "
                     "(arrangement.type = \"csv\")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open scene file (does it exist and is it readable?)");
  std::string text(static_cast<size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.gcount() != static_cast<std::streamsize>(text.size()))
    throw InputError(path + ": could not read the whole scene file");
  return text;
}

/// Move every value of `over` into `into`; tables merge key by key, anything else replaces.
/// Moving keeps each node's source (file and line) for messages.
void merge_into(toml::table& into, toml::table&& over) {
  for (auto&& [key, node] : over) {
    toml::node* mine = into.get(key);
    if (mine && mine->is_table() && node.is_table())
      merge_into(*mine->as_table(), std::move(*node.as_table()));
    else if (node.is_table())
      into.insert_or_assign(key, std::move(*node.as_table()));
    else if (node.is_array())
      into.insert_or_assign(key, std::move(*node.as_array()));
    else
      node.visit([&into, &k = key](auto&& v) {  // a named capture: clang 14 cannot capture a structured binding
        using T = std::decay_t<decltype(v)>;
        if constexpr (!std::is_same_v<T, toml::table> && !std::is_same_v<T, toml::array>)
          into.insert_or_assign(k, std::move(v));
      });
  }
}

/// Parse `path` and, if it names `scene.base`, the chain of base files under it (paths relative
/// to the file that names them). Keys of a file override those of its base.
toml::table parse_with_bases(const std::string& path, std::vector<std::string>& chain) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string canon = fs::weakly_canonical(path, ec).string();
  for (const auto& c : chain)
    if (c == canon) throw InputError(path + ": scene.base makes a cycle (this file is its own base, directly or through others)");
  if (static_cast<int>(chain.size()) >= kMaxBaseDepth)
    throw InputError(path + ": scene.base chains are limited to " + std::to_string(kMaxBaseDepth) + " files");
  chain.push_back(canon);
  const std::string text = read_scene_text(path);
  toml::table t;
  try {
    t = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(describe_parse_error(e, path));
  }
  toml::table* sc = t["scene"].as_table();
  toml::node* b = sc ? sc->get("base") : nullptr;
  if (!b) return t;
  if (!b->is_string())
    throw InputError::at(path, static_cast<long>(b->source().begin.line), "scene.base", "(not a string)",
                         "scene.base must be a file name", "a string, e.g. base = \"base.toml\" (relative to this file)");
  const std::string rel = *b->value<std::string>();
  if (rel.empty())
    throw InputError::at(path, static_cast<long>(b->source().begin.line), "scene.base", "\"\"",
                         "scene.base is empty", "the base scene's file name, relative to this file");
  const fs::path base_path = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(path).parent_path() / rel;
  if (!fs::exists(base_path, ec))
    throw InputError::at(path, static_cast<long>(b->source().begin.line), "scene.base", "\"" + rel + "\"",
                         "the base scene '" + base_path.string() + "' does not exist", "a scene file, relative to this file");
  toml::table base = parse_with_bases(base_path.string(), chain);
  sc->erase("base");
  merge_into(base, std::move(t));
  return base;
}

}  // namespace

Scene Scene::from_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::vector<std::string> chain;
  toml::table merged = parse_with_bases(path, chain);
  Scene s;
  s.name_ = path;
  *s.root_ = std::move(merged);
  for (const auto& o : overrides) s.apply_override(o);
  s.validate();
  return s;
}

void Scene::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "': expected key.path=value (e.g. --set gas.density=1.2)");
  std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  auto trim = [](std::string& x) {
    x.erase(0, x.find_first_not_of(" \t"));
    x.erase(x.find_last_not_of(" \t") + 1);
  };
  trim(key);
  trim(value);
  if (key == "scene.base")
    throw InputError::at("command line", 0, key, value, "scene.base can only be given in a scene file",
                         "name the base in the file; --set changes single keys");
  const KeySpec* spec = SceneSchema::instance().find(key);
  if (!spec) {
    std::string hint;
    for (const auto& s : SceneSchema::instance().suggestions(key)) hint += (hint.empty() ? "" : ", ") + s;
    throw InputError::at("command line", 0, key, value, "--set names an unknown scene key",
                         hint.empty() ? "see 'hotbed scene keys'" : "did you mean " + hint);
  }
  toml::table parsed;
  bool ok = true;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    ok = false;
  }
  if (!ok || (spec->type == KeyType::string && !parsed["v"].is_string())) {
    // Bare words are strings: --set closures.drag=ergun_1952
    parsed = toml::table{};
    parsed.insert("v", value);
  }
  // Walk/create the tables down to the key.
  const auto parts = split_path(key);
  toml::table* t = root_.get();
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* n = t->get(parts[i]);
    if (!n) n = &t->insert(parts[i], toml::table{}).first->second;
    if (!n->is_table())
      throw InputError::at("command line", 0, key, value, "'" + parts[i] + "' is a value, not a table");
    t = n->as_table();
  }
  t->insert_or_assign(parts.back(), std::move(*parsed.get("v")));
  overridden_.insert(key);
}

std::string Scene::where(const std::string& path, long* line) const {
  if (overridden_.count(path)) {
    *line = 0;
    return "command line (--set " + path + ")";
  }
  const toml::node* n = node(path);
  *line = n ? static_cast<long>(n->source().begin.line) : 0;
  if (n && n->source().path && !n->source().path->empty()) return *n->source().path;  // a base file's key
  return name_;
}

static std::string node_text(const toml::node& n) {
  std::ostringstream os;
  if (n.is_string()) os << '"' << *n.value<std::string>() << '"';
  else if (n.is_table()) os << "(table)";
  else if (n.is_floating_point()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", *n.value<double>());
    os << buf;
  }
  else n.visit([&](const auto& v) { os << v; });
  std::string s = os.str();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

InputError Scene::error(const std::string& path, const std::string& problem, const std::string& allowed) const {
  long line = 0;
  const std::string file = where(path, &line);
  const toml::node* n = node(path);
  return InputError::at(file, line, path, n ? node_text(*n) : "(not set)", problem, allowed);
}

const toml::node* Scene::node(const std::string& path) const {
  const toml::node* n = root_.get();
  for (const auto& part : split_path(path)) {
    if (!n || !n->is_table()) return nullptr;
    n = n->as_table()->get(part);
  }
  return n;
}

static bool numeric(const toml::node& n) { return n.is_floating_point() || n.is_integer(); }
static double as_double(const toml::node& n) {
  return n.is_integer() ? static_cast<double>(*n.value<int64_t>()) : *n.value<double>();
}

static std::string unknown_hint(const std::string& path, const std::string& prefix) {
  const SceneSchema& schema = SceneSchema::instance();
  std::string hint;
  for (const auto& x : schema.suggestions(path)) hint += (hint.empty() ? "" : ", ") + x;
  if (!hint.empty()) return "did you mean " + hint;
  std::string known;
  for (const auto& c : schema.children_of(prefix)) known += (known.empty() ? "" : ", ") + c;
  return known.empty() ? "see 'hotbed scene keys'"
                       : (prefix.empty() ? "top-level tables: " : "keys of [" + prefix + "]: ") + known;
}

void Scene::validate_table(const toml::table& t, const std::string& prefix) const {
  const SceneSchema& schema = SceneSchema::instance();
  for (const auto& [k, n] : t) {
    const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (n.is_table()) {
      if (!schema.is_table(path)) {
        const KeySpec* s = schema.find(path);
        if (s) throw error(path, "expected " + with_article(key_type_name(s->type)) + ", got a table");
        throw error(path, "unknown table", unknown_hint(path, prefix));
      }
      validate_table(*n.as_table(), path);
      continue;
    }
    const KeySpec* s = schema.find(path);
    if (!s) {
      throw error(path, "unknown key", unknown_hint(path, prefix));
    }
    const std::string want = "expected " + with_article(key_type_name(s->type)) +
                             (s->unit.empty() || s->unit == "-" ? "" : " in " + s->unit);
    std::string elem;  // "element 2 (7.5): " inside arrays
    auto check_number = [&](const toml::node& v, bool integer) {
      if (integer ? !v.is_integer() : !numeric(v))
        throw error(path, elem.empty() ? want : elem + (integer ? "expected an integer" : "expected a number"));
      const double x = as_double(v);
      if (!s->range.contains(x))
        throw error(path, elem + "value out of range" + (s->unit.empty() || s->unit == "-" ? "" : " (unit " + s->unit + ")"),
                    s->range.str());
    };
    auto check_string = [&](const toml::node& v) {
      if (!v.is_string()) throw error(path, elem.empty() ? want : elem + "expected a string");
      const auto names = s->allowed_names();
      const std::string value = *v.value<std::string>();
      if (!names.empty() && std::find(names.begin(), names.end(), value) == names.end() &&
          !(s->accepts_fn && s->accepts_fn(value))) {
        std::string all;
        for (const auto& x : names) all += (all.empty() ? "" : ", ") + x;
        throw error(path, elem + "'" + value + "' is not a known name", all);
      }
    };
    switch (s->type) {
      case KeyType::real: check_number(n, false); break;
      case KeyType::integer: check_number(n, true); break;
      case KeyType::boolean: if (!n.is_boolean()) throw error(path, want, "true, false"); break;
      case KeyType::string: check_string(n); break;
      case KeyType::real_array:
      case KeyType::integer_array:
      case KeyType::string_array: {
        const toml::array* a = n.as_array();
        if (!a) throw error(path, want);
        if (s->array_length ? a->size() != s->array_length : (a->empty() && !s->allow_empty))
          throw error(path, want + (s->array_length ? " with exactly " + std::to_string(s->array_length) + " values"
                                                    : " with at least one value"));
        size_t index = 0;
        for (const auto& e : *a) {
          elem = "element " + std::to_string(++index) + " (" + node_text(e) + "): ";
          if (s->type == KeyType::string_array) check_string(e);
          else check_number(e, s->type == KeyType::integer_array);
        }
        break;
      }
    }
  }
}

void Scene::validate() const {
  validate_table(*root_, "");
  // Required keys: concrete ones must be present; wildcard ones in every instance present.
  for (const auto& s : SceneSchema::instance().specs()) {
    if (!s.required) continue;
    const auto parts = split_path(s.path);
    const auto star = std::find(parts.begin(), parts.end(), "*");
    if (star == parts.end()) {
      if (!node(s.path))
        throw InputError::at(name_, 0, s.path, "", "missing required value",
                             std::string(key_type_name(s.type)) + (s.unit.empty() || s.unit == "-" ? "" : " in " + s.unit));
      continue;
    }
    std::string table;
    for (auto it = parts.begin(); it != star; ++it) table += (table.empty() ? "" : ".") + *it;
    for (const auto& child : children(table)) {
      std::string concrete = table + "." + child;
      for (auto it = star + 1; it != parts.end(); ++it) concrete += "." + *it;
      if (!node(concrete)) {
        long line = 0;
        const std::string file = where(table + "." + child, &line);
        throw InputError::at(file, line, concrete, "", "missing required value",
                             std::string(key_type_name(s.type)) + (s.unit.empty() || s.unit == "-" ? "" : " in " + s.unit));
      }
    }
  }
}

bool Scene::has(const std::string& path) const { return node(path) != nullptr; }

std::vector<std::string> Scene::children(const std::string& table_path) const {
  std::vector<std::string> out;
  const toml::node* n = table_path.empty() ? root_.get() : node(table_path);
  if (n && n->is_table())
    for (const auto& [k, v] : *n->as_table())
      if (v.is_table()) out.emplace_back(k.str());
  return out;
}

std::string Scene::to_toml() const {
  std::ostringstream os;
  os << *root_;
  return os.str();
}

// Typed getters -------------------------------------------------------------------------------

namespace {
}  // namespace

template <class F>
static auto with_value(const Scene& scene, const std::string& path, const toml::node* n, F f) {
  const KeySpec* spec = SceneSchema::instance().find(path);
  HOTBED_VERIFY(spec, "scene key '" << path << "' is not declared in the schema");
  if (n) return f(*n, *spec);
  HOTBED_VERIFY(!spec->default_toml.empty(),
                "scene key '" << path << "' is absent and has no default (" << scene.source_name() << ")");
  toml::table t = toml::parse("v = " + spec->default_toml);
  return f(*t.get("v"), *spec);
}

double Scene::real(const std::string& path) const {
  return with_value(*this, path, node(path), [&](const toml::node& n, const KeySpec&) {
    HOTBED_VERIFY(numeric(n), path << " is not a number");
    return as_double(n);
  });
}

long Scene::integer(const std::string& path) const {
  return with_value(*this, path, node(path), [&](const toml::node& n, const KeySpec&) {
    HOTBED_VERIFY(n.is_integer(), path << " is not an integer");
    return static_cast<long>(*n.value<int64_t>());
  });
}

bool Scene::boolean(const std::string& path) const {
  return with_value(*this, path, node(path), [&](const toml::node& n, const KeySpec&) {
    HOTBED_VERIFY(n.is_boolean(), path << " is not a boolean");
    return *n.value<bool>();
  });
}

std::string Scene::string(const std::string& path) const {
  return with_value(*this, path, node(path), [&](const toml::node& n, const KeySpec&) {
    HOTBED_VERIFY(n.is_string(), path << " is not a string");
    return *n.value<std::string>();
  });
}

std::vector<double> Scene::reals(const std::string& path) const {
  return with_value(*this, path, node(path), [&](const toml::node& n, const KeySpec&) {
    std::vector<double> out;
    HOTBED_VERIFY(n.is_array(), path << " is not an array");
    for (const auto& e : *n.as_array()) out.push_back(as_double(e));
    return out;
  });
}

std::vector<long> Scene::integers(const std::string& path) const {
  return with_value(*this, path, node(path), [&](const toml::node& n, const KeySpec&) {
    std::vector<long> out;
    HOTBED_VERIFY(n.is_array(), path << " is not an array");
    for (const auto& e : *n.as_array()) out.push_back(static_cast<long>(*e.value<int64_t>()));
    return out;
  });
}

std::vector<std::string> Scene::strings(const std::string& path) const {
  return with_value(*this, path, node(path), [&](const toml::node& n, const KeySpec&) {
    std::vector<std::string> out;
    HOTBED_VERIFY(n.is_array(), path << " is not an array");
    for (const auto& e : *n.as_array()) out.push_back(*e.value<std::string>());
    return out;
  });
}

}  // namespace hotbed
