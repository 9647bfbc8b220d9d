#pragma once
// String concatenation without `"literal" + std::string`, which GCC 12 at -O2
// flags with a false -Wrestrict (and -Werror makes that fatal).

#include <string>
#include <string_view>

namespace starling::sweep {

template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(std::string_view(parts)), ...);
  return s;
}

}  // namespace starling::sweep
