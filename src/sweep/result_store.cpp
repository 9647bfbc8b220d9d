#include "starling/sweep/result_store.hpp"

#include <fstream>
#include <sstream>

#include "starling/common/errors.hpp"
#include "starling/record/atomic_file.hpp"

namespace starling::sweep {

ResultStore::ResultStore(std::filesystem::path dir) : runs_(std::move(dir) / "runs") {}

void ResultStore::create() const {
  std::error_code ec;
  std::filesystem::create_directories(runs_, ec);
  if (ec) throw InputError(runs_.string() + ": cannot create directory: " + ec.message());
}

std::filesystem::path ResultStore::row_file(const RunSpec& run) const { return runs_ / (run.id + ".json"); }
std::filesystem::path ResultStore::run_dir(const RunSpec& run) const { return runs_ / run.id; }

std::optional<RunRow> ResultStore::load(const RunSpec& run) const {
  std::ifstream in(row_file(run), std::ios::binary);
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::ordered_json::parse(in);
    if (j.at("id").get<std::string>() != run.id || j.at("fingerprint").get<std::string>() != run.fingerprint)
      return std::nullopt;  // from another version of the sweep or scenario: run again
    RunRow row = row_from_json(j.at("row"));
    if (!is_result(row.status)) return std::nullopt;
    return row;
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable (cannot be half-written, but may be edited): run again
  }
}

void ResultStore::save(const RunSpec& run, const RunRow& row) const {
  if (!is_result(row.status)) return;
  nlohmann::ordered_json j = {{"format_version", 1},
                              {"id", run.id},
                              {"fingerprint", run.fingerprint},
                              {"scenario", run.scenario},
                              {"controller", run.controller},
                              {"seed", run.seed},
                              {"row", row_to_json(row)}};
  write_file_atomically(row_file(run), j.dump(1) + "\n");
}

}  // namespace starling::sweep
