#include "starling/common/number_format.hpp"

#include <charconv>

namespace starling {

void append_double(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // print -0 as 0
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

}  // namespace starling
