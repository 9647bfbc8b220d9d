#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <fstream>
#include <sstream>

#include "starling/scenario/load_scenario.hpp"
#include "starling/sim/simulation.hpp"

namespace starling::test {

std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(STARLING_SOURCE_DIR) / relative;
}

std::filesystem::path scratch_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "starling";
  for (char& c : name)
    if (c == '/') c = '_';
  // One folder per build tree, so suites of two checkouts running at once do not collide.
  char build[17];
  std::snprintf(build, sizeof build, "%016zx", std::hash<std::string>{}(starling_exe()));
  auto dir = std::filesystem::temp_directory_path() / "starling-tests" / build / (name + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

ObstacleSpec tall_cylinder(double x, double y, double r) {
  ObstacleSpec o;
  o.shape = ShapeType::cylinder;
  o.radius = r;
  o.z_min = -50;
  o.z_max = 400;
  o.center = {x, y, 175};
  return o;
}

ObstacleSpec box(const Vec3& center, const Vec3& size) {
  ObstacleSpec o;
  o.shape = ShapeType::box;
  o.center = center;
  o.size = size;
  return o;
}

Scenario shipped_scenario(const std::string& name, const std::vector<std::string>& overrides) {
  std::vector<Override> o;
  for (const auto& s : overrides) o.push_back(Override::parse(s));
  return load_scenario(source_path("scenarios/" + name + ".yaml").string(), o);
}

std::vector<std::string> shipped_scenario_names() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(source_path("scenarios")))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

const char* starling_exe() {
  static const char* exe = [] {
    const char* override_exe = std::getenv("STARLING_TEST_EXE");
    return override_exe && *override_exe ? override_exe : STARLING_EXE;
  }();
  return exe;
}

namespace {
const std::string& exe_version() {
  static const std::string version = run_cli({"--version"}).output;
  return version;
}
}  // namespace

bool exe_renders() { return exe_version().find("renderer: yes") != std::string::npos; }
bool exe_sanitized() { return exe_version().find("sanitizer: none") == std::string::npos; }

void RendererTest::SetUp() {
  if (!exe_renders()) GTEST_SKIP() << starling_exe() << " is built without the renderer";
}

CommandResult run_cli(const std::vector<std::string>& args) {
  std::string cmd = std::string("'") + starling_exe() + "'";
  for (const auto& a : args) {
    std::string q = "'";
    for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    cmd += " " + q + "'";
  }
  cmd += " 2>&1";
  CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

int Csv::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

Csv read_csv(const std::filesystem::path& file) {
  Csv csv;
  std::ifstream in(file);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
    if (!l.empty() && l.back() == ',') out.emplace_back();
    return out;
  };
  if (std::getline(in, line)) csv.header = split(line);
  while (std::getline(in, line)) csv.rows.push_back(split(line));
  return csv;
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint64_t state_hash(const Scenario& s, int threads) {
  Simulation sim(s, threads);
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  while (sim.step_index() < s.step_count()) {
    sim.step();
    for (const UavState& u : sim.uavs()) {
      mix(u.position.data(), 3 * sizeof(double));
      mix(&u.psi, sizeof u.psi);
      mix(&u.V, sizeof u.V);
      mix(&u.hdot, sizeof u.hdot);
    }
    for (Mode m : sim.modes()) mix(&m, sizeof m);
  }
  return h;
}

}  // namespace starling::test
