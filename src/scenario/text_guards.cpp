#include "scenario/loader_parts.hpp"

#include <algorithm>
#include <sstream>

#include "starling/common/errors.hpp"

namespace starling::scenario_parts {

void check_text(const std::string& text, const std::string& source) {
  if (text.size() > kMaxScenarioBytes)
    throw InputError(source + ": file is " + std::to_string(text.size()) + " bytes; scenarios are limited to " +
                     std::to_string(kMaxScenarioBytes) + " bytes");
  if (text.find('\0') != std::string::npos) throw InputError(source + ": not a text file (contains NUL bytes)");
  // yaml-cpp parses recursively; refuse deep nesting before it can exhaust the stack.
  int depth = 0, line = 1;
  for (char c : text) {
    if (c == '\n') ++line;
    if (c == '[' || c == '{') {
      if (++depth > kMaxScenarioDepth)
        throw InputError(source + ":" + std::to_string(line) + ": nesting deeper than " +
                         std::to_string(kMaxScenarioDepth) + " levels");
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
  // Block nesting: "- - - x" or deep indentation. Count leading indicators per line.
  std::istringstream in(text);
  std::string l;
  line = 0;
  while (std::getline(in, l)) {
    ++line;
    std::size_t i = 0;
    int indicators = 0;
    while (i < l.size() && (l[i] == ' ' || l[i] == '-')) {
      if (l[i] == '-' && (i + 1 == l.size() || l[i + 1] == ' ')) ++indicators;
      ++i;
    }
    if (indicators > kMaxScenarioDepth || i > 4 * static_cast<std::size_t>(kMaxScenarioDepth))
      throw InputError(source + ":" + std::to_string(line) + ": nesting deeper than " +
                       std::to_string(kMaxScenarioDepth) + " levels");
  }
}

int tree_depth(const YAML::Node& n, int limit) {
  if (limit < 0 || !n.IsDefined()) return 0;
  int d = 0;
  if (n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it) d = std::max(d, tree_depth(it->second, limit - 1));
  else if (n.IsSequence())
    for (auto it = n.begin(); it != n.end(); ++it) d = std::max(d, tree_depth(*it, limit - 1));
  else
    return 0;
  return d + 1;
}

}  // namespace starling::scenario_parts
