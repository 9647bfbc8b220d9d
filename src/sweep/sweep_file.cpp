#include "starling/sweep/sweep_file.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "starling/common/file_text.hpp"
#include "starling/config/yaml_map.hpp"
#include "starling/control/controller_params.hpp"
#include "starling/metrics/run_schema.hpp"

namespace starling::sweep {

namespace {

/// Largest sweep file accepted, bytes (the same limit as scenarios).
constexpr std::size_t kMaxSweepBytes = kMaxScenarioBytes;

Location at(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return {m.line, m.column};
}

YAML::Mark mark(const Location& l) {
  YAML::Mark m;
  m.line = l.line;
  m.column = l.column;
  return m;
}

[[noreturn]] void fail(const std::string& source, const YAML::Node& n, const std::string& key_path,
                       const std::string& message) {
  throw InputError(located_message(source, n.Mark(), key_path, message));
}

/// A key path as `--set` takes it: dot-separated, no empty parts.
void check_key_path(const std::string& source, const YAML::Node& n, const std::string& where, const std::string& key) {
  std::stringstream ss(key);
  std::vector<std::string> parts;
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  if (key.empty() || key.back() == '.' || std::any_of(parts.begin(), parts.end(), [](auto& p) { return p.empty(); }))
    fail(source, n, where, "'" + key + "' is not a key path like controller.alpha or obstacles.0.radius");
  if (key == "seed") fail(source, n, where + "." + key, "seeds are set by the top-level 'seeds' key");
  if (key == "controller.type")
    fail(source, n, where + "." + key, "controller types are set by the top-level 'controllers' key");
}

/// A value as YAML text that Override reads back to the same node (flow style, one line).
std::string yaml_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << n;
  return out.c_str();
}

/// A scalar or a non-empty list of them, as a list; anything else fails with `expected`.
std::vector<YAML::Node> one_or_more(const std::string& source, const YAML::Node& n, const std::string& key,
                                    const std::string& expected) {
  std::vector<YAML::Node> items;
  if (n.IsScalar()) {
    items.push_back(n);
  } else if (n.IsSequence() && n.size() > 0) {
    for (const auto& e : n) items.push_back(e);
  } else {
    fail(source, n, key, expected);
  }
  return items;
}

std::vector<BaseScenario> read_bases(const std::string& source, const std::string& dir, const YAML::Node& n) {
  const std::vector<YAML::Node> items =
      one_or_more(source, n, "base", "expected a scenario file path or a non-empty list of them");
  std::vector<BaseScenario> bases;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string kp = n.IsSequence() ? "base." + std::to_string(i) : "base";
    if (!items[i].IsScalar() || items[i].Scalar().empty()) fail(source, items[i], kp, "expected a scenario file path");
    BaseScenario b;
    b.written = items[i].Scalar();
    const std::filesystem::path p(b.written);
    b.path = p.is_absolute() || dir.empty() ? p.string() : (std::filesystem::path(dir) / p).lexically_normal().string();
    b.at = at(items[i]);
    if (!seen.insert(b.path).second) fail(source, items[i], kp, "'" + b.written + "' is listed twice");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(b.path, ec))
      fail(source, items[i], kp, "'" + b.path + "': no such scenario file (relative paths start at the sweep file's folder)");
    std::optional<std::string> text = read_file_text(b.path);
    if (!text) fail(source, items[i], kp, "'" + b.path + "': cannot be read");
    b.text = std::move(*text);
    bases.push_back(std::move(b));
  }
  return bases;
}

std::vector<std::string> read_controllers(const std::string& source, const YAML::Node& n) {
  const std::vector<YAML::Node> items =
      one_or_more(source, n, "controllers", "expected a controller type or a non-empty list of them");
  std::vector<std::string> known;
  for (auto t : controller_types()) known.emplace_back(t);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string kp = n.IsSequence() ? "controllers." + std::to_string(i) : "controllers";
    const std::string name = items[i].IsScalar() ? items[i].Scalar() : "";
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string msg = "unknown controller type '" + name + "'";
      const std::string near = closest_match(name, known);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(source, items[i], kp, msg + "; expected one of " + list);
    }
    if (std::find(out.begin(), out.end(), name) != out.end()) fail(source, items[i], kp, "'" + name + "' is listed twice");
    out.push_back(name);
  }
  return out;
}

std::vector<std::uint64_t> read_seeds(const std::string& source, const YAML::Node& n) {
  auto as_integer = [&](const YAML::Node& e, const std::string& kp, std::uint64_t min) {
    const std::string s = e.IsScalar() ? e.Scalar() : "";
    const bool digits = !s.empty() && s.size() <= 18 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!digits || std::stoull(s) < min)
      fail(source, e, kp, "expected an integer >= " + std::to_string(min) + ", got '" + s + "'");
    return static_cast<std::uint64_t>(std::stoull(s));
  };
  std::vector<std::uint64_t> seeds;
  if (n.IsScalar()) {
    // A count N means seeds 1 to N, the shipped scenarios' seed being 1.
    const std::uint64_t count = as_integer(n, "seeds", 1);
    if (count > kMaxSweepRuns) fail(source, n, "seeds", "at most " + std::to_string(kMaxSweepRuns) + " seeds");
    for (std::uint64_t s = 1; s <= count; ++s) seeds.push_back(s);
  } else if (n.IsSequence() && n.size() > 0) {
    std::set<std::uint64_t> seen;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string kp = "seeds." + std::to_string(i);
      const std::uint64_t s = as_integer(n[i], kp, 0);
      if (!seen.insert(s).second) fail(source, n[i], kp, "seed " + std::to_string(s) + " is listed twice");
      seeds.push_back(s);
    }
  } else {
    fail(source, n, "seeds", "expected a number of seeds (1 to N) or a non-empty list of seeds");
  }
  return seeds;
}

std::vector<std::string> read_plots(const std::string& source, const YAML::Node& n) {
  constexpr std::size_t kMaxPanels = 8;  // the figure's 3 x 3 layout, the success rate first
  if (!n.IsSequence() || n.size() == 0 || n.size() > kMaxPanels)
    fail(source, n, "plots", "expected a list of 1 to " + std::to_string(kMaxPanels) + " summary.json metric fields");
  std::vector<std::string> plots;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string kp = "plots." + std::to_string(i);
    const std::string name = n[i].IsScalar() ? n[i].Scalar() : "";
    if (schema::summary_field(name).name.empty())
      fail(source, n[i], kp,
           "expected a metric field of summary.json (docs/FORMATS.md), e.g. safety.min, min_uav_distance.min or "
           "contacts.obstacle_contact_steps; got '" + name + "'");
    if (std::find(plots.begin(), plots.end(), name) != plots.end())
      fail(source, n[i], kp, "'" + name + "' is listed twice");
    plots.push_back(name);
  }
  return plots;
}

std::vector<GridAxis> read_grid(const std::string& source, const YAML::Node& n) {
  std::vector<GridAxis> grid;
  if (n.IsNull()) return grid;
  if (!n.IsMap()) fail(source, n, "grid", "expected a mapping of scenario key paths to lists of values");
  for (auto it = n.begin(); it != n.end(); ++it) {
    GridAxis axis;
    axis.key = it->first.Scalar();
    axis.at = at(it->first);
    check_key_path(source, it->first, "grid", axis.key);
    const std::string kp = "grid." + axis.key;
    for (const auto& g : grid)
      if (g.key == axis.key) fail(source, it->first, kp, "key listed twice");
    const YAML::Node values = it->second;  // a copy: it->second is a temporary
    if (!values.IsSequence() || values.size() == 0) fail(source, values, kp, "expected a non-empty list of values");
    for (std::size_t i = 0; i < values.size(); ++i) {
      const YAML::Node& v = values[i];
      const std::string vkp = kp + "." + std::to_string(i);
      // Grid values become CSV cells and plot labels, so they are single scalars.
      if (!v.IsScalar() || v.Scalar().empty())
        fail(source, v, vkp, "expected a single value (number, true/false or a name); lists go in 'set'");
      const std::string& text = v.Scalar();
      if (text.find_first_of(",\"\n\r") != std::string::npos)
        fail(source, v, vkp, "a grid value may not contain commas, quotes or line breaks");
      if (std::find(axis.values.begin(), axis.values.end(), text) != axis.values.end())
        fail(source, v, vkp, "value '" + text + "' is listed twice");
      axis.values.push_back(text);
      axis.value_at.push_back(at(v));
    }
    grid.push_back(std::move(axis));
  }
  return grid;
}

std::vector<FixedOverride> read_set(const std::string& source, const YAML::Node& n, const std::vector<GridAxis>& grid) {
  std::vector<FixedOverride> set;
  if (n.IsNull()) return set;
  if (!n.IsMap()) fail(source, n, "set", "expected a mapping of scenario key paths to values");
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.Scalar();
    check_key_path(source, it->first, "set", key);
    for (const auto& g : grid)
      if (g.key == key) fail(source, it->first, "set." + key, "also a grid key; a key is either fixed or swept");
    for (const auto& s : set)
      if (s.value.path == key) fail(source, it->first, "set." + key, "key listed twice");
    set.push_back({{key, yaml_text(it->second)}, at(it->first)});
  }
  return set;
}

}  // namespace

std::string sweep_message(const SweepSpec& spec, const Location& where, const std::string& key_path,
                          const std::string& message) {
  return located_message(spec.file, mark(where), key_path, message);
}

SweepSpec parse_sweep_file(const std::string& text, const std::string& source, const std::string& dir) {
  if (text.size() > kMaxSweepBytes)
    throw InputError(source + ": file is " + std::to_string(text.size()) + " bytes; sweep files are limited to " +
                     std::to_string(kMaxSweepBytes) + " bytes");
  if (text.find('\0') != std::string::npos) throw InputError(source + ": not a text file (contains NUL bytes)");
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(located_message(source, e.mark, "", "not valid YAML: " + e.msg));
  }
  if (!doc.IsDefined() || doc.IsNull()) throw InputError(source + ": empty sweep file; it needs at least 'base'");
  YamlMap root(doc, source, "");
  SweepSpec spec;
  spec.file = source;
  spec.text = text;
  // Every key is asked for first, so finish() can suggest any of them for a typo.
  const YAML::Node base = root.raw("base"), controllers = root.raw("controllers"), seeds = root.raw("seeds"),
                   grid = root.raw("grid"), set = root.raw("set"), plots = root.raw("plots");
  root.finish();
  if (!base.IsDefined()) root.fail("base", "missing: the scenario file(s) to sweep");
  spec.bases = read_bases(source, dir, base);
  if (controllers.IsDefined()) {
    spec.controllers_at = at(controllers);
    spec.controllers = read_controllers(source, controllers);
  }
  spec.seeds = seeds.IsDefined() ? read_seeds(source, seeds) : std::vector<std::uint64_t>{1};
  spec.grid = grid.IsDefined() ? read_grid(source, grid) : std::vector<GridAxis>{};
  spec.set = set.IsDefined() ? read_set(source, set, spec.grid) : std::vector<FixedOverride>{};
  if (plots.IsDefined()) spec.plots = read_plots(source, plots);

  // Upper bound (before controller-specific keys collapse) against typos like seeds: 1000000000.
  double runs = double(spec.bases.size()) * double(std::max<std::size_t>(1, spec.controllers.size())) *
                double(spec.seeds.size());
  for (const auto& g : spec.grid) runs *= double(g.values.size());
  if (runs > double(kMaxSweepRuns))
    throw InputError(source + ": the sweep describes " + std::to_string(static_cast<long long>(runs)) +
                     " runs; at most " + std::to_string(kMaxSweepRuns) + " are accepted");
  return spec;
}

SweepSpec load_sweep_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such sweep file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxSweepBytes)
    throw InputError(path + ": file is " + std::to_string(size) + " bytes; sweep files are limited to " +
                     std::to_string(kMaxSweepBytes) + " bytes");
  const std::optional<std::string> text = read_file_text(path);
  if (!text) throw InputError(path + ": cannot be opened for reading");
  return parse_sweep_file(*text, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace starling::sweep
