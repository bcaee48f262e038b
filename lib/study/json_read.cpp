#include "lib/study/json_read.h"

#include <fstream>
#include <sstream>

#include "lib/core/error.h"

namespace hotbed::study {
namespace {

void collect(const Json& j, const std::string& prefix, std::vector<std::string>& out) {
  if (j.type() == Json::Type::number && !prefix.empty()) out.push_back(prefix);
  if (j.type() == Json::Type::object)
    for (const auto& [k, v] : j.members()) collect(v, prefix.empty() ? k : prefix + "." + k, out);
}

}  // namespace

Json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (does it exist and is it readable?)");
  std::ostringstream os;
  os << in.rdbuf();
  return Json::parse(os.str(), path);
}

std::vector<std::string> numeric_paths(const Json& root) {
  std::vector<std::string> out;
  collect(root, "", out);
  return out;
}

}  // namespace hotbed::study
