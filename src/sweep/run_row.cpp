#include "starling/sweep/run_row.hpp"

#include <chrono>

#include "starling/common/errors.hpp"
#include "starling/common/number_format.hpp"
#include "starling/metrics/run_schema.hpp"
#include "starling/record/run_scenario.hpp"

namespace starling::sweep {

namespace {

constexpr std::string_view kStatusNames[] = {"complete", "fault", "error", "interrupted", "lost"};

/// summary.json fields that are not figures: identity (own columns) or status.
bool is_identity(const std::string& key) {
  for (const char* k : {"format_version", "scenario", "controller", "profile", "sensor", "seed", "complete", "status",
                        "message"})
    if (key == k) return true;
  return false;
}

void flatten(const nlohmann::ordered_json& j, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [key, v] : j.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (prefix.empty() && is_identity(key)) continue;
    if (v.is_object()) {
      flatten(v, name, out);
    } else if (v.is_number_integer()) {
      out.emplace_back(name, std::to_string(v.get<long long>()));
    } else if (v.is_number_unsigned()) {
      out.emplace_back(name, std::to_string(v.get<unsigned long long>()));
    } else if (v.is_number_float()) {
      out.emplace_back(name, format_double(v.get<double>()));
    } else if (v.is_boolean()) {
      out.emplace_back(name, v.get<bool>() ? "1" : "0");
    } else if (v.is_null()) {
      out.emplace_back(name, "");
    }
    // Strings (none beyond the identity fields today) are not figures.
  }
}

/// Messages become the last CSV cell: no commas, quotes or line breaks.
std::string cell_text(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = c == ',' ? ';' : ' ';
  return s;
}

}  // namespace

std::string_view row_status_name(RowStatus s) { return kStatusNames[static_cast<int>(s)]; }

bool is_result(RowStatus s) { return s == RowStatus::complete || s == RowStatus::fault || s == RowStatus::error; }

const std::string* RunRow::figure(const std::string& name) const {
  for (const auto& [k, v] : figures)
    if (k == name) return &v;
  return nullptr;
}

bool RunRow::success() const {
  const std::string* safety = figure(schema::SummaryKey("safety.min").str());
  const std::string* contacts = figure(schema::SummaryKey("contacts.uav_contact_steps").str());
  return status == RowStatus::complete && safety && *safety == "1" && contacts && *contacts == "0";
}

RunRow row_from_summary(const nlohmann::ordered_json& summary, RowStatus status, const std::string& message,
                        double wall_seconds) {
  RunRow row;
  row.status = status;
  row.message = cell_text(message);
  row.wall_seconds = wall_seconds;
  if (summary.is_object()) flatten(summary, "", row.figures);
  return row;
}

nlohmann::ordered_json row_to_json(const RunRow& row) {
  nlohmann::ordered_json figures = nlohmann::ordered_json::object();
  // Cells are stored as text so a resumed row is byte-identical to a fresh one.
  for (const auto& [k, v] : row.figures) figures[k] = v;
  return {{"status", row_status_name(row.status)}, {"message", row.message}, {"figures", figures},
          {"wall_seconds", row.wall_seconds}, {"worker", row.worker}};
}

RunRow row_from_json(const nlohmann::ordered_json& j) {
  RunRow row;
  const std::string status = j.at("status").get<std::string>();
  bool known = false;
  for (int k = 0; k < 5; ++k)
    if (status == kStatusNames[k]) {
      row.status = static_cast<RowStatus>(k);
      known = true;
    }
  if (!known) throw std::runtime_error("unknown run status '" + status + "'");
  row.message = j.at("message").get<std::string>();
  for (const auto& [k, v] : j.at("figures").items()) row.figures.emplace_back(k, v.get<std::string>());
  row.wall_seconds = j.at("wall_seconds").get<double>();
  row.worker = j.value("worker", std::string());
  return row;
}

RunRow run_one(const SweepSpec& spec, const RunSpec& run, const RunOneOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  try {
    const Scenario scenario = load_run_scenario(spec, run);
    RunOptions ro;
    ro.out_dir = options.keep_dir;
    ro.record_series = true;
    ro.force = true;  // a kept run's directory may hold an interrupted attempt
    ro.quiet = true;
    ro.threads = 1;   // runs are parallel, each one single-threaded
    ro.stop = options.stop;
    const RunResult r = run_scenario(scenario, ro);
    const RowStatus status = r.status == RunStatus::complete      ? RowStatus::complete
                             : r.status == RunStatus::interrupted ? RowStatus::interrupted
                                                                  : RowStatus::fault;
    return row_from_summary(r.summary, status, r.status == RunStatus::complete ? "" : r.message, r.wall_seconds);
  } catch (const InputError& e) {
    // E.g. a seed whose initial placement cannot fit the swarm: deterministic, a result.
    return row_from_summary({}, RowStatus::error, e.what(), elapsed());
  } catch (const std::exception& e) {
    return row_from_summary({}, RowStatus::lost, e.what(), elapsed());
  }
}

}  // namespace starling::sweep
