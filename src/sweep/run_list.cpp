#include "starling/sweep/run_list.hpp"

#include <algorithm>
#include <cstdio>

#include "starling/config/yaml_map.hpp"
#include "starling/control/controller_params.hpp"
#include "starling/sim/initial_state.hpp"

namespace starling::sweep {

namespace {

bool is_controller_key(const std::string& key) { return key.rfind("controller.", 0) == 0; }

std::vector<std::string> controller_keys(const std::string& type) {
  auto params = make_controller_params(type);
  return params ? parameter_keys(*params) : std::vector<std::string>{};
}

/// The sweep-file entry an InputError from the loader is about: the override
/// whose key path occurs in the message (the longest, so obstacles.0.radius
/// wins over obstacles.0), or none.
struct Culprit {
  std::string key_path;  ///< in sweep-file terms, e.g. grid.controller.alpha.1
  Location at;
};

std::optional<Culprit> find_culprit(const SweepSpec& spec, const std::vector<std::size_t>& choice,
                                    const std::vector<bool>& applies, const std::string& message) {
  std::optional<Culprit> best;
  std::size_t best_len = 0;
  auto consider = [&](const std::string& key, const std::string& kp, const Location& at) {
    if (key.size() > best_len && message.find(key) != std::string::npos) {
      best = Culprit{kp, at};
      best_len = key.size();
    }
  };
  for (std::size_t a = 0; a < spec.grid.size(); ++a)
    if (applies[a])
      consider(spec.grid[a].key, "grid." + spec.grid[a].key + "." + std::to_string(choice[a]),
               spec.grid[a].value_at[choice[a]]);
  for (const auto& s : spec.set) consider(s.value.path, "set." + s.value.path, s.at);
  return best;
}

/// Every controller.* key of the sweep must belong to at least one of its controllers.
void check_controller_keys(const SweepSpec& spec, const std::vector<std::string>& controllers) {
  auto check = [&](const std::string& key, const std::string& kp, const Location& at) {
    if (!is_controller_key(key)) return;
    for (const auto& c : controllers)
      if (controller_has_key(c, key)) return;
    std::vector<std::string> known;
    for (const auto& c : controllers)
      for (const auto& k : controller_keys(c)) known.push_back("controller." + k);
    std::string msg = "no controller of this sweep has the key '" + key + "'";
    const std::string near = closest_match(key, known);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    throw InputError(sweep_message(spec, at, kp, msg));
  };
  for (const auto& g : spec.grid) check(g.key, "grid." + g.key, g.at);
  for (const auto& s : spec.set) check(s.value.path, "set." + s.value.path, s.at);
}

}  // namespace

std::string hash_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

bool controller_has_key(const std::string& type, const std::string& key) {
  if (!is_controller_key(key)) return false;
  const std::string rest = key.substr(std::string("controller.").size());
  const std::string first = rest.substr(0, rest.find('.'));
  const auto keys = controller_keys(type);
  return std::find(keys.begin(), keys.end(), first) != keys.end();
}

Scenario load_run_scenario(const SweepSpec& spec, const RunSpec& run) {
  const BaseScenario& b = spec.bases[run.base];
  return parse_scenario(b.text, b.path, run.overrides);
}

namespace {

struct BaseInfo {
  std::string name, controller;  ///< the scenario's name and its own controller type
};

/// The base alone must load (with the fixed overrides) to learn its name and default controller.
BaseInfo load_base(const SweepSpec& spec, const BaseScenario& base, const std::vector<Override>& fixed) {
  try {
    const Scenario s = parse_scenario(base.text, base.path, fixed);
    return {s.name, std::string(s.controller.type())};
  } catch (const InputError& e) {
    const auto c = find_culprit(spec, {}, std::vector<bool>(spec.grid.size(), false), e.what());
    throw InputError(c ? sweep_message(spec, c->at, c->key_path, "rejected by " + base.path + ": " + e.what())
                       : sweep_message(spec, base.at, "base", e.what()));
  }
}

/// Validates one grid point with its first seed (load, then draw the initial state) and
/// returns the hash of its resolved scenario, which holds that first seed (a run's
/// fingerprint adds its own).
std::string validate_point(const SweepSpec& spec, const BaseScenario& base, const std::string& controller,
                           const std::vector<Override>& overrides, const std::vector<std::size_t>& choice,
                           const std::vector<bool>& applies) {
  try {
    std::vector<Override> o = overrides;
    o.push_back({"seed", std::to_string(spec.seeds.front())});
    const Scenario s = parse_scenario(base.text, base.path, o);
    const std::string resolved = scenario_to_yaml(s);
    draw_initial_states(s);  // the swarm must fit its initial box
    return hash_hex(resolved);
  } catch (const InputError& e) {
    const auto c = find_culprit(spec, choice, applies, e.what());
    const std::string what = "rejected by " + base.path + " with controller " + controller + ": " + e.what();
    throw InputError(c ? sweep_message(spec, c->at, c->key_path, what) : sweep_message(spec, base.at, "base", what));
  }
}

}  // namespace

RunList build_run_list(const SweepSpec& spec) {
  RunList list;
  for (std::size_t bi = 0; bi < spec.bases.size(); ++bi) {
    const BaseScenario& base = spec.bases[bi];
    // The base alone must load (with the fixed overrides) to learn its name and default controller.
    // controller.* keys apply only to controllers that have them (checked below).
    std::vector<Override> fixed;
    for (const auto& s : spec.set)
      if (!is_controller_key(s.value.path)) fixed.push_back(s.value);
    const BaseInfo info = load_base(spec, base, fixed);
    const std::vector<std::string> controllers =
        spec.controllers.empty() ? std::vector<std::string>{info.controller} : spec.controllers;

    check_controller_keys(spec, controllers);

    for (const auto& controller : controllers) {
      std::vector<Override> controller_fixed = fixed;
      for (const auto& s : spec.set)
        if (is_controller_key(s.value.path) && controller_has_key(controller, s.value.path))
          controller_fixed.push_back(s.value);
      // Which grid axes this controller is swept over.
      std::vector<bool> applies(spec.grid.size(), true);
      for (std::size_t a = 0; a < spec.grid.size(); ++a)
        if (is_controller_key(spec.grid[a].key)) applies[a] = controller_has_key(controller, spec.grid[a].key);
      std::vector<std::size_t> choice(spec.grid.size(), 0);
      while (true) {
        std::vector<Override> overrides = controller_fixed;
        for (std::size_t a = 0; a < spec.grid.size(); ++a)
          if (applies[a]) overrides.push_back({spec.grid[a].key, spec.grid[a].values[choice[a]]});
        overrides.push_back({"controller.type", controller});
        std::string key = "base=" + base.written + "\ncontroller=" + controller + "\n";
        for (std::size_t a = 0; a < spec.grid.size(); ++a)
          if (applies[a]) key += spec.grid[a].key + "=" + spec.grid[a].values[choice[a]] + "\n";

        const std::string point_hash = validate_point(spec, base, controller, overrides, choice, applies);

        for (std::uint64_t seed : spec.seeds) {
          RunSpec r;
          r.index = list.runs.size();
          r.base = bi;
          r.scenario = info.name;
          r.controller = controller;
          for (std::size_t a = 0; a < spec.grid.size(); ++a)
            r.grid.push_back(applies[a] ? std::optional<std::string>(spec.grid[a].values[choice[a]]) : std::nullopt);
          r.seed = seed;
          r.point = list.points;
          r.overrides = overrides;
          r.overrides.push_back({"seed", std::to_string(seed)});
          r.id = hash_hex(key + "seed=" + std::to_string(seed) + "\n");
          r.fingerprint = hash_hex(point_hash + "/" + std::to_string(seed));
          list.runs.push_back(std::move(r));
        }
        ++list.points;

        // Odometer over the applicable axes, last axis fastest; done when all wrap.
        bool advanced = false;
        for (std::size_t a = spec.grid.size(); a-- > 0;) {
          if (!applies[a]) continue;
          if (++choice[a] < spec.grid[a].values.size()) {
            advanced = true;
            break;
          }
          choice[a] = 0;
        }
        if (!advanced) break;
      }
    }
  }
  return list;
}

}  // namespace starling::sweep
