#include "lib/core/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lib/core/error.h"

namespace hotbed {

Json& Json::operator[](const std::string& key) {
  if (type_ == Type::null) type_ = Type::object;
  for (auto& kv : o_)
    if (kv.first == key) return kv.second;
  o_.emplace_back(key, Json());
  return o_.back().second;
}

Json& Json::push_back(Json v) {
  if (type_ == Type::null) type_ = Type::array;
  a_.push_back(std::move(v));
  return a_.back();
}

const Json* Json::find(const std::string& key) const {
  for (const auto& kv : o_)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

namespace {

class JsonReader {
 public:
  JsonReader(const std::string& t, const std::string& origin) : t_(t), origin_(origin) {}
  Json document() {
    Json v = value(0);
    skip();
    if (i_ != t_.size()) fail("text after the end of the JSON value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(origin_ + ": invalid JSON at byte " + std::to_string(i_) + ": " + what);
  }
  void skip() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\t' || t_[i_] == '\r')) ++i_;
  }
  bool eat(const char* word) {
    const size_t n = std::char_traits<char>::length(word);
    if (t_.compare(i_, n, word) != 0) return false;
    i_ += n;
    return true;
  }
  Json value(int depth) {
    if (depth > 200) fail("nesting deeper than 200 levels");
    skip();
    if (i_ >= t_.size()) fail("unexpected end of text");
    const char c = t_[i_];
    if (c == '{') {
      ++i_;
      Json o = Json::object();
      skip();
      if (i_ < t_.size() && t_[i_] == '}') {
        ++i_;
        return o;
      }
      for (;;) {
        skip();
        if (i_ >= t_.size() || t_[i_] != '"') fail("expected a member name in quotes");
        const std::string key = string();
        skip();
        if (i_ >= t_.size() || t_[i_] != ':') fail("expected ':' after a member name");
        ++i_;
        o[key] = value(depth + 1);
        skip();
        if (i_ < t_.size() && t_[i_] == ',') { ++i_; continue; }
        if (i_ < t_.size() && t_[i_] == '}') { ++i_; return o; }
        fail("expected ',' or '}' in an object");
      }
    }
    if (c == '[') {
      ++i_;
      Json a = Json::array();
      skip();
      if (i_ < t_.size() && t_[i_] == ']') {
        ++i_;
        return a;
      }
      for (;;) {
        a.push_back(value(depth + 1));
        skip();
        if (i_ < t_.size() && t_[i_] == ',') { ++i_; continue; }
        if (i_ < t_.size() && t_[i_] == ']') { ++i_; return a; }
        fail("expected ',' or ']' in an array");
      }
    }
    if (c == '"') return Json(string());
    if (eat("true")) return Json(true);
    if (eat("false")) return Json(false);
    if (eat("null")) return Json();
    if (c == '-' || (c >= '0' && c <= '9')) {
      const char* begin = t_.c_str() + i_;
      char* end = nullptr;
      const double x = std::strtod(begin, &end);
      if (end == begin) fail("malformed number");
      i_ += static_cast<size_t>(end - begin);
      return Json(x);
    }
    fail(std::string("unexpected character '") + c + "'");
  }
  std::string string() {
    ++i_;  // opening quote
    std::string out;
    while (i_ < t_.size()) {
      const char c = t_[i_++];
      if (c == '"') return out;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= t_.size()) break;
      const char e = t_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          if (i_ + 4 > t_.size()) fail("truncated \\u escape");
          const unsigned cp = static_cast<unsigned>(std::strtoul(t_.substr(i_, 4).c_str(), nullptr, 16));
          i_ += 4;
          if (cp < 0x80) out += static_cast<char>(cp);
          else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
          } else {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
          }
          break;
        }
        default: fail(std::string("unknown escape \\") + e);
      }
    }
    fail("unterminated string");
  }

  const std::string& t_;
  std::string origin_;
  size_t i_ = 0;
};

}  // namespace

Json Json::parse(const std::string& text, const std::string& origin) { return JsonReader(text, origin).document(); }

const Json* Json::at_path(const std::string& path) const {
  const Json* j = this;
  size_t start = 0;
  while (j) {
    const size_t dot = path.find('.', start);
    j = j->find(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return j;
    start = dot + 1;
  }
  return nullptr;
}

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

static void newline(std::string& out, int indent, int depth) {
  if (indent < 0) return;
  out += '\n';
  out.append(static_cast<size_t>(indent * depth), ' ');
}

void Json::dump_to(std::string& out, int indent, int depth) const {
  switch (type_) {
    case Type::null: out += "null"; break;
    case Type::boolean: out += b_ ? "true" : "false"; break;
    case Type::number: {
      if (!std::isfinite(x_)) { out += "null"; break; }
      char buf[32];
      if (integral_ && std::fabs(x_) < 9.0e15)
        std::snprintf(buf, sizeof buf, "%.0f", x_);
      else
        std::snprintf(buf, sizeof buf, "%.17g", x_);
      out += buf;
      break;
    }
    case Type::string: out += json_quote(s_); break;
    case Type::array: {
      if (a_.empty()) { out += "[]"; break; }
      out += '[';
      for (size_t i = 0; i < a_.size(); ++i) {
        if (i) out += ',';
        newline(out, indent, depth + 1);
        a_[i].dump_to(out, indent, depth + 1);
      }
      newline(out, indent, depth);
      out += ']';
      break;
    }
    case Type::object: {
      if (o_.empty()) { out += "{}"; break; }
      out += '{';
      for (size_t i = 0; i < o_.size(); ++i) {
        if (i) out += ',';
        newline(out, indent, depth + 1);
        out += json_quote(o_[i].first);
        out += indent < 0 ? ":" : ": ";
        o_[i].second.dump_to(out, indent, depth + 1);
      }
      newline(out, indent, depth);
      out += '}';
      break;
    }
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

}  // namespace hotbed
