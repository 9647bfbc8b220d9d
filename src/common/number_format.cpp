#include "starling/common/number_format.hpp"

#include <charconv>
#include <cmath>

namespace starling {

void append_double(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // print -0 as 0
  char buf[64];
  // Whole numbers print in plain digits ("100000", not "1e+05"); everything
  // else in the shortest form that reads back to the same double.
  const bool whole = v == std::trunc(v) && std::fabs(v) < 1e15;
  auto [end, ec] = whole ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                         : std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

}  // namespace starling
