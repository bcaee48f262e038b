// hotbed — a small JSON value for `--format json` output, and a reader for the JSON hotbed itself
// writes (summary.json of a run, read back by `hotbed paper`); scenes are TOML.
//
// Objects keep insertion order so output is stable and readable. Non-finite numbers are written
// as null (JSON has no NaN/Inf) — callers that can produce them should report that separately.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hotbed {

class Json {
 public:
  enum class Type { null, boolean, number, string, array, object };

  Json() = default;  // null
  Json(std::nullptr_t) {}
  Json(bool b) : type_(Type::boolean), b_(b) {}
  Json(double x) : type_(Type::number), x_(x) {}
  Json(int x) : type_(Type::number), x_(x), integral_(true) {}
  Json(long x) : type_(Type::number), x_(static_cast<double>(x)), integral_(true) {}
  Json(long long x) : type_(Type::number), x_(static_cast<double>(x)), integral_(true) {}
  Json(unsigned long x) : type_(Type::number), x_(static_cast<double>(x)), integral_(true) {}
  Json(unsigned x) : type_(Type::number), x_(x), integral_(true) {}
  Json(const char* s) : type_(Type::string), s_(s) {}
  Json(std::string s) : type_(Type::string), s_(std::move(s)) {}
  template <class T>
  Json(const std::vector<T>& v) : type_(Type::array) {
    for (const auto& e : v) a_.emplace_back(e);
  }

  static Json array() { Json j; j.type_ = Type::array; return j; }
  static Json object() { Json j; j.type_ = Type::object; return j; }

  Type type() const { return type_; }

  /// Object access: inserts (in order) if missing. Turns a null into an object.
  Json& operator[](const std::string& key);
  /// Array append. Turns a null into an array.
  Json& push_back(Json v);

  const Json* find(const std::string& key) const;
  double number() const { return x_; }
  const std::string& str() const { return s_; }
  bool boolean() const { return b_; }
  const std::vector<Json>& items() const { return a_; }
  const std::vector<std::pair<std::string, Json>>& members() const { return o_; }

  /// Parse JSON text (RFC 8259; numbers as double, null for "null"). Throws InputError naming
  /// `origin` and the byte offset of the first problem.
  static Json parse(const std::string& text, const std::string& origin = "JSON text");
  /// Member by dotted path ("statistics.bed_voidage.mean"); nullptr if any part is missing.
  const Json* at_path(const std::string& path) const;

  /// Serialise; indent < 0 gives one line.
  std::string dump(int indent = 2) const;

 private:
  void dump_to(std::string& out, int indent, int depth) const;

  Type type_ = Type::null;
  bool b_ = false;
  double x_ = 0.0;
  bool integral_ = false;
  std::string s_;
  std::vector<Json> a_;
  std::vector<std::pair<std::string, Json>> o_;
};

/// Quote and escape a string for JSON.
std::string json_quote(const std::string& s);

}  // namespace hotbed
