// hotbed — the summary.json of a run read back (Json::parse), and the numbers in it by path.
#pragma once

#include <string>
#include <vector>

#include "lib/core/json.h"

namespace hotbed::study {

/// Read and parse a JSON file; throws InputError if it cannot be read or parsed.
Json read_json_file(const std::string& path);

/// Every dotted path (Json::at_path) to a number in `root`, in document order; arrays are data,
/// not a quantity of interest, and are left out.
std::vector<std::string> numeric_paths(const Json& root);

}  // namespace hotbed::study
