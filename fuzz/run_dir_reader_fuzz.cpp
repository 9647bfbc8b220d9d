// libFuzzer target for the run-directory reader behind plot, compare and
// render (summary.json, scenario.yaml and the CSV files through CsvReader):
// any directory must either load or be refused with InputError; never crash,
// hang, leak or trip a sanitizer.
//
// An input is a run directory packed as text: each file starts with a line
// `--- NAME` (NAME one of the run's files), its content follows up to the next
// such line. fuzz/run_dir_seed/ holds a small real run packed this way.

#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "starling/common/errors.hpp"
#include "starling/report/run_data.hpp"

namespace {

const char* const kFiles[] = {"summary.json", "scenario.yaml", "trajectory.csv",
                              "leader.csv",   "obstacles.csv", "metrics.csv"};

/// One directory per process, emptied before each input.
const std::filesystem::path& run_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("starling_run_dir_fuzz." + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] { std::filesystem::remove_all(run_dir()); });
    return d;
  }();
  return dir;
}

void unpack(const std::string& text, const std::filesystem::path& dir) {
  for (const char* f : kFiles) std::filesystem::remove(dir / f);
  std::ofstream out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    end = end == std::string::npos ? text.size() : end + 1;
    const std::string line = text.substr(pos, end - pos);
    pos = end;
    if (line.rfind("--- ", 0) == 0) {
      std::string name = line.substr(4);
      if (!name.empty() && name.back() == '\n') name.pop_back();
      out.close();
      for (const char* f : kFiles)
        if (name == f) out.open(dir / f, std::ios::binary);
      continue;
    }
    if (out.is_open()) out << line;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  unpack(text, run_dir());
  try {
    const starling::report::RunData r = starling::report::load_run(run_dir());
    // What loads is a consistent run: one track per UAV of the scenario.
    if (r.uavs.size() != static_cast<std::size_t>(r.scenario.swarm.count)) __builtin_trap();
  } catch (const starling::InputError&) {
    // Refused cleanly: the expected outcome for most inputs.
  }
  return 0;
}
