// hotbed — numbers as the exporters write them (lib/interop): %.17g, which a reader's atof turns
// back into the same double, and %.6g for messages and README lines.
#pragma once

#include <cstdio>
#include <string>

namespace hotbed::interop {

inline std::string g17(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

inline std::string g6(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace hotbed::interop
