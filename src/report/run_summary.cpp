#include "starling/report/run_summary.hpp"


#include "starling/common/errors.hpp"
#include "starling/common/file_text.hpp"

namespace starling::report {

nlohmann::json read_run_summary(const std::filesystem::path& file) {
  const std::optional<std::string> text = read_file_text(file);
  if (!text) throw InputError(file.string() + ": cannot read (is this a run directory written by `starling run`?)");
  if (text->empty()) throw InputError(file.string() + ":1: empty file, expected a JSON object");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error and also out_of_range (a number too large for a double).
    throw InputError(file.string() + ": not valid JSON: " + e.what());
  }
  const auto require = [&](const char* key, auto check, const std::string& what) {
    if (!j.is_object() || !j.contains(key) || !check(j[key]))
      throw InputError(file.string() + ": field \"" + key + "\": expected " + what +
                       (j.is_object() && j.contains(key) ? ", found " + j[key].dump() : ""));
  };
  // The version first: a directory of another format is named as such, not as a missing field.
  require(
      "format_version", [](const nlohmann::json& v) { return v == kRunFormatVersion; },
      std::to_string(kRunFormatVersion) + " (the run-directory format this build reads)");
  require(
      "scenario", [](const nlohmann::json& v) { return v.is_string(); }, "a string");
  require(
      "controller", [](const nlohmann::json& v) { return v.is_string(); }, "a string");
  require(
      "profile", [](const nlohmann::json& v) { return v.is_string(); }, "a string");
  require(
      "seed", [](const nlohmann::json& v) { return v.is_number_unsigned(); }, "a non-negative integer");
  require(
      "uav_count", [](const nlohmann::json& v) { return v.is_number_unsigned() && v.get<std::uint64_t>() >= 1; },
      "a positive integer");
  require(
      "complete", [](const nlohmann::json& v) { return v.is_boolean(); }, "true or false");
  return j;
}

}  // namespace starling::report
