#include "starling/scenario/load_scenario.hpp"

#include <cmath>
#include <filesystem>

#include "starling/common/file_text.hpp"

#include "scenario/loader_parts.hpp"

namespace starling {

std::int64_t Scenario::step_count() const { return static_cast<std::int64_t>(std::llround(duration / dt)); }

void Scenario::visit_top_level(ParamVisitor& v) {
  v.text("name", name, "name of the run, default the file's stem");
  v.unsigned_integer("seed", seed, "seed of every random stream");
  v.required_number("duration", duration, Bound::positive(), "s, required");
  v.number("dt", dt, Bound::positive(), "s");
  v.integer("record_every", record_every, Bound::between(1, 1e9), "steps");
  v.number("safety_margin", safety_margin, Bound::non_negative(), "m");
  v.number("virtual_zone_clearance", virtual_zone_clearance, Bound::non_negative(), "m");
}

void SwarmConfig::visit(ParamVisitor& v) { v.integer("count", count, Bound::between(1, kMaxSwarmCount), ""); }

Scenario parse_scenario(const std::string& text, const std::string& source, const std::vector<Override>& overrides) {
  scenario_parts::check_text(text, source);
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(located_message(source, e.mark, "", "not valid YAML: " + e.msg));
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not valid YAML: " + e.msg);
  }
  auto overridden = std::make_shared<std::vector<OverriddenPath>>();
  if (!overrides.empty()) {
    if (!doc.IsMap()) throw InputError(source + ": --set needs a scenario whose top level is a mapping");
    // The file's own keys are checked before overrides replace some of them.
    const YamlMap file_keys(doc, source, "");  // its constructor refuses duplicate keys
    for (const auto& o : overrides) {
      scenario_parts::apply_override(doc, o, source);
      if (o.origin.empty()) overridden->push_back({o.path, "--set " + o.path + "=" + o.value});
      else overridden->push_back({o.path, o.origin, false});
    }
  }
  try {
    return scenario_parts::read_root(doc, source, std::move(overridden));
  } catch (const YAML::Exception& e) {  // defensive: a conversion we did not anticipate
    throw InputError(located_message(source, e.mark, "", e.msg));
  }
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a scenario file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxScenarioBytes)
    throw InputError(path + ": file is " + std::to_string(size) + " bytes; scenarios are limited to " +
                     std::to_string(kMaxScenarioBytes) + " bytes");
  const std::optional<std::string> text = read_file_text(path);
  if (!text) throw InputError(path + ": cannot be opened for reading");
  return parse_scenario(*text, path, overrides);
}

}  // namespace starling
