// hotbed — the values a study sweeps: `--vary key=v1,v2,...`, and the grid of runs they make.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hotbed::study {

struct Vary {
  std::string key;                  ///< a scene key (dotted path)
  std::vector<std::string> values;  ///< TOML literals as given, coarse to fine
};

/// Parse "key=v1,v2,...": commas inside [...], {...} or quotes do not split, so array values
/// ("grid.cells=[4,1,10],[8,1,20]") and quoted strings work. Throws InputError naming the text
/// and what is allowed if there is no '=', no key, an empty value or a repeated value.
Vary parse_vary(const std::string& text);

/// Every combination, the first --vary outermost (the last one changes fastest). Each entry is
/// the list of (key, value) pairs of one run. Throws InputError if a key is varied twice.
std::vector<std::vector<std::pair<std::string, std::string>>> combinations(const std::vector<Vary>& vary);

}  // namespace hotbed::study
