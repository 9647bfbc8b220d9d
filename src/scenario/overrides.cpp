#include "scenario/loader_parts.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "starling/common/errors.hpp"

namespace starling::scenario_parts {

void apply_override(YAML::Node root, const Override& o, const std::string& source) {
  std::vector<std::string> parts;
  std::stringstream ss(o.path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  const std::string where = source + ": --set " + o.path + "=" + o.value + ": ";
  if (parts.empty() || std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw InputError(where + "expected a key path like controller.alpha or obstacles.0.radius");
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError(where + "value is not valid YAML: " + e.msg);
  }
  YAML::Node node = root;
  std::string walked;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    const bool last = k + 1 == parts.size();
    if (node.IsSequence()) {
      const bool digits = std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); });
      if (!digits || part.size() > 9 || std::stoul(part) >= node.size())
        throw InputError(where + "'" + walked + "' is a list of " + std::to_string(node.size()) +
                         " entries; '" + part + "' is not a valid index");
      YAML::Node child = node[std::stoul(part)];
      if (last) {
        node[std::stoul(part)] = value;
        return;
      }
      node.reset(child);
    } else {
      if (!node.IsMap() && !(node.IsNull() && k > 0))
        throw InputError(where + "'" + walked + "' is a value, not a section with keys");
      if (last) {
        node[part] = value;
        return;
      }
      if (!node[part].IsDefined()) {
        if (k == 0 && node.IsMap()) {
          // Top-level sections may be absent from the file; create them (validation rejects unknown ones).
          node[part] = YAML::Node(YAML::NodeType::Map);
        } else {
          throw InputError(where + "'" + (walked.empty() ? part : walked + "." + part) + "' does not exist");
        }
      }
      YAML::Node child = node[part];
      node.reset(child);
    }
    walked += (walked.empty() ? "" : ".") + part;
  }
}

}  // namespace starling::scenario_parts

namespace starling {

Override Override::parse(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected key.path=value, e.g. --set controller.alpha=2.5");
  return {assignment.substr(0, eq), assignment.substr(eq + 1)};
}

}  // namespace starling
