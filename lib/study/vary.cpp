#include "lib/study/vary.h"

#include "lib/core/error.h"

namespace hotbed::study {
namespace {

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  return s;
}

const char* kAllowed = "key=v1,v2,... with a scene key (see 'hotbed scene keys') and at least one value; "
                       "arrays in brackets, e.g. grid.cells=[4,1,10],[8,1,20]";

}  // namespace

Vary parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError::at("command line", 0, "--vary", text, "has no '=' between the key and its values", kAllowed);
  Vary v;
  v.key = trim(text.substr(0, eq));
  if (v.key.empty()) throw InputError::at("command line", 0, "--vary", text, "names no key", kAllowed);
  const std::string list = text.substr(eq + 1);
  int depth = 0;
  char quote = 0;
  std::string cur;
  auto push = [&] {
    const std::string value = trim(cur);
    if (value.empty())
      throw InputError::at("command line", 0, "--vary " + v.key, list, "has an empty value in its list", kAllowed);
    for (const auto& w : v.values)
      if (w == value)
        throw InputError::at("command line", 0, "--vary " + v.key, value, "is listed twice", "each value once");
    v.values.push_back(value);
    cur.clear();
  };
  for (char c : list) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      if (--depth < 0)
        throw InputError::at("command line", 0, "--vary " + v.key, list, "has an unmatched '" + std::string(1, c) + "'", kAllowed);
    } else if (c == ',' && depth == 0) {
      push();
      continue;
    }
    cur += c;
  }
  if (quote || depth != 0)
    throw InputError::at("command line", 0, "--vary " + v.key, list, "has an unclosed quote or bracket", kAllowed);
  push();
  return v;
}

std::vector<std::vector<std::pair<std::string, std::string>>> combinations(const std::vector<Vary>& vary) {
  for (size_t i = 0; i < vary.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (vary[i].key == vary[j].key)
        throw InputError::at("command line", 0, "--vary", vary[i].key, "is varied twice",
                             "each key in one --vary with all its values");
  std::vector<std::vector<std::pair<std::string, std::string>>> out{{}};
  for (const auto& v : vary) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& partial : out)
      for (const auto& value : v.values) {
        auto c = partial;
        c.emplace_back(v.key, value);
        next.push_back(std::move(c));
      }
    out = std::move(next);
  }
  return out;
}

}  // namespace hotbed::study
