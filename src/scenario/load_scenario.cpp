#include "starling/scenario/load_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "starling/common/number_format.hpp"
#include "starling/config/yaml_map.hpp"
#include "starling/leader/virtual_leader.hpp"

namespace starling {

namespace {

// ---- raw text checks ---------------------------------------------------------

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

// ---- overrides ---------------------------------------------------------------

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

// ---- sections ----------------------------------------------------------------

Vec3 point(YamlMap& m, const std::string& key, bool planar, double planar_h = 0.0) {
  auto v = m.numbers(key, planar ? 2 : 3);
  return {v[0], v[1], planar ? planar_h : v[2]};
}

MotionSpec read_motion(YamlMap& m, bool planar) {
  MotionSpec spec;
  spec.type = static_cast<MotionType>(m.choice("type", kMotionNames, std::nullopt));
  switch (spec.type) {
    case MotionType::fixed:
      break;
    case MotionType::constant_velocity:
      spec.velocity = point(m, "velocity", planar);
      break;
    case MotionType::back_and_forth:
      spec.to = point(m, "to", planar);
      spec.speed = m.number("speed", std::nullopt, Bound::positive());
      break;
    case MotionType::waypoint_loop: {
      spec.speed = m.number("speed", std::nullopt, Bound::positive());
      YAML::Node wps = m.raw("waypoints");
      if (!wps.IsDefined() || !wps.IsSequence() || wps.size() == 0)
        m.fail("waypoints", "expected a non-empty list of points");
      for (std::size_t i = 0; i < wps.size(); ++i) {
        const std::string kp = m.key_path("waypoints") + "." + std::to_string(i);
        const std::size_t n = planar ? 2 : 3;
        if (!wps[i].IsSequence() || wps[i].size() != n)
          m.fail_at(wps[i], kp, "expected a list of " + std::to_string(n) + " numbers");
        YAML::Node wrapper;
        wrapper["p"] = wps[i];
        YamlMap pm = m.child(wrapper, kp);
        auto v = pm.numbers("p", n);
        spec.waypoints.emplace_back(v[0], v[1], planar ? 0.0 : v[2]);
      }
      break;
    }
  }
  m.finish();
  return spec;
}

ObstacleSpec read_obstacle(YamlMap& m) {
  ObstacleSpec o;
  o.shape = static_cast<ShapeType>(m.choice("shape", kShapeNames, std::nullopt));
  const bool planar = o.shape == ShapeType::cylinder;
  switch (o.shape) {
    case ShapeType::cylinder: {
      Interval z = m.interval("z", Interval{-1000.0, 1000.0});
      if (!(z.hi > z.lo)) m.fail("z", "expected [bottom, top] with bottom < top");
      o.z_min = z.lo;
      o.z_max = z.hi;
      o.center = point(m, "center", true, 0.5 * (z.lo + z.hi));
      o.radius = m.number("radius", std::nullopt, Bound::positive());
      break;
    }
    case ShapeType::sphere:
      o.center = point(m, "center", false);
      o.radius = m.number("radius", std::nullopt, Bound::positive());
      break;
    case ShapeType::box: {
      o.center = point(m, "center", false);
      auto s = m.numbers("size", 3);
      for (int k = 0; k < 3; ++k)
        if (!(s[k] > 0)) m.fail("size", "expected three edge lengths > 0");
      o.size = {s[0], s[1], s[2]};
      break;
    }
  }
  if (m.has("motion")) {
    YamlMap mm = m.map("motion");
    o.motion = read_motion(mm, planar);
    if (o.motion.type == MotionType::back_and_forth && (o.motion.to - o.center).head<2>().norm() == 0.0 &&
        (planar || o.motion.to.z() == o.center.z()))
      mm.fail("to", "the far end must differ from the centre");
    if (planar) {  // targets are [x, y]; keep the cylinder's vertical middle
      o.motion.to.z() = o.center.z();
      for (auto& w : o.motion.waypoints) w.z() = o.center.z();
    }
  } else {
    m.raw("motion");
  }
  m.finish();
  return o;
}

LeaderConfig read_leader(YamlMap& m) {
  LeaderConfig l;
  l.start = point(m, "start", false);
  YAML::Node v = m.raw("velocity");
  const std::string kp = m.key_path("velocity");
  if (!v.IsDefined()) m.fail_at(m.node(), kp, "missing required key (expected a list of 3 numbers or expressions of t)");
  if (!v.IsSequence() || v.size() != 3) m.fail_at(v, kp, "expected a list of 3 numbers or expressions of t");
  for (std::size_t k = 0; k < 3; ++k) {
    const YAML::Node& e = v[k];
    if (!e.IsScalar()) m.fail_at(e, kp + "." + std::to_string(k), "expected a number or an expression of t");
    LeaderAxis axis;
    std::istringstream in(e.Scalar());
    in.imbue(std::locale::classic());
    double x;
    if ((in >> x) && (in >> std::ws).eof() && std::isfinite(x)) {
      axis.value = x;
    } else {
      axis.is_expression = true;
      axis.expression = e.Scalar();
      std::string why = LeaderVelocity::check_expression(axis.expression);
      if (!why.empty())
        m.fail_at(e, kp + "." + std::to_string(k),
                  "expected a number or an expression of t, '" + axis.expression + "' does not evaluate: " + why);
    }
    l.velocity[k] = axis;
  }
  if (m.has("stop_at")) l.stop_at = point(m, "stop_at", false);
  else m.raw("stop_at");
  m.finish();
  return l;
}

ControllerConfig read_controller(YamlMap& m) {
  ControllerConfig c;
  const auto types = controller_types();
  const std::string type = m.text("type", std::string(types.front()));
  auto params = make_controller_params(type);
  if (!params) {
    std::vector<std::string> names(types.begin(), types.end());
    std::string msg = "expected one of";
    for (std::size_t i = 0; i < types.size(); ++i) msg += (i ? ", " : " ") + std::string(types[i]);
    msg += ", got '" + type + "'";
    const std::string near = closest_match(type, names);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    m.fail("type", msg);
  }
  const auto profiles = params->profiles();
  if (!profiles.empty()) {
    const int index = m.choice("profile", profiles, 0);
    c.profile = std::string(profiles[static_cast<std::size_t>(index)]);
    params->apply_profile(c.profile);
  }
  YamlParamReader reader(m);
  params->visit(reader);
  // Keys of the other controller types are accepted (a file can carry the
  // gains of both controllers of a comparison, and --controller switches
  // between them) but not used; keys no type knows are still rejected.
  for (auto other_type : types) {
    if (other_type == type) continue;
    for (const auto& k : parameter_keys(*make_controller_params(other_type)))
      if (m.has(k)) m.raw(k);
  }
  m.finish();
  c.params = std::move(params);
  return c;
}

/// The node of section.key, or of section.other_key, or of the section, or the root: where a
/// cross-field error is best reported.
YAML::Node key_node(const YAML::Node& root, const char* section, const char* key, const char* other_key) {
  const YAML::Node sec = root[section];
  if (!sec.IsMap()) return root;
  if (sec[key]) return sec[key];
  if (sec[other_key]) return sec[other_key];
  return sec;
}

void validate_cross_fields(const Scenario& s, YamlMap& root) {
  const VehicleParams& v = s.vehicle;
  if (v.v_min > v.v_max)
    root.fail_at(root.node()["vehicle"].IsMap() ? root.node()["vehicle"]["v_min"] : root.node(), "vehicle.v_min", "expected v_min <= v_max, got v_min = " +
                 format_double(v.v_min) + " > v_max = " + format_double(v.v_max));
  const SensorConfig& sensor = s.sensor;
  if (sensor.confirm_hits > sensor.confirm_window)
    root.fail_at(key_node(root.node(), "sensor", "confirm_hits", "confirm_window"), "sensor.confirm_hits",
                 "expected confirm_hits <= confirm_window (M of N), got " + std::to_string(sensor.confirm_hits) + " > " +
                     std::to_string(sensor.confirm_window));
  // Explicit Euler of the autopilot lags is stable for dt < 2 tau; we ask for a
  // margin of 4x so that the discrete response stays close to the continuous one.
  const double tau_min = std::min({v.tau_v, v.tau_psi, v.tau_hdot, std::sqrt(v.tau_h)});
  if (s.dt > 0.5 * tau_min)
    root.fail("dt", "expected dt <= " + format_double(0.5 * tau_min) +
                        " s (half the fastest autopilot time constant), got " + format_double(s.dt));
  const double steps = s.duration / s.dt;
  if (std::fabs(steps - std::round(steps)) > 1e-9 * std::max(1.0, steps))
    root.fail("duration", "expected a multiple of dt = " + format_double(s.dt) + ", got " + format_double(s.duration));
  if (std::round(steps) > static_cast<double>(kMaxSteps))
    root.fail("duration", "expected at most " + std::to_string(kMaxSteps) + " steps, got " + format_double(std::round(steps)));
  const SwarmInit& in = s.swarm.init;
  // No obstacle may overlap the box the swarm starts in (inflated by the body radius).
  const Vec3 lo(in.x.lo - v.body_radius, in.y.lo - v.body_radius, in.h.lo - v.body_radius);
  const Vec3 hi(in.x.hi + v.body_radius, in.y.hi + v.body_radius, in.h.hi + v.body_radius);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    const Vec3 c = o.center_at(0.0);
    const Vec3 nearest = c.cwiseMax(lo).cwiseMin(hi);
    bool overlap = false;
    switch (o.shape) {
      case ShapeType::cylinder:
        overlap = (nearest - c).head<2>().norm() < o.radius + s.safety_margin && o.z_max + s.safety_margin >= lo.z() &&
                  o.z_min - s.safety_margin <= hi.z();
        break;
      case ShapeType::sphere:
        overlap = (nearest - c).norm() < o.radius + s.safety_margin;
        break;
      case ShapeType::box: {
        const Vec3 e = o.half_extents() + Vec3::Constant(s.safety_margin);
        overlap = ((c - e).array() <= hi.array()).all() && ((c + e).array() >= lo.array()).all();
        break;
      }
    }
    if (overlap) {
      YAML::Node on = root.node()["obstacles"][i];
      root.fail_at(on, "obstacles." + std::to_string(i),
                   "obstacle overlaps the swarm's initial box x [" + format_double(in.x.lo) + ", " +
                       format_double(in.x.hi) + "], y [" + format_double(in.y.lo) + ", " + format_double(in.y.hi) +
                       "], h [" + format_double(in.h.lo) + ", " + format_double(in.h.hi) + "] at t = 0");
    }
  }
}

Scenario read_root(YAML::Node doc, const std::string& source, OverriddenPaths overridden) {
  if (!doc.IsDefined() || doc.IsNull())
    throw InputError(source + ": empty scenario (expected a mapping with at least duration and leader)");
  if (!doc.IsMap()) throw InputError(located_message(source, doc.Mark(), "", "expected a mapping of keys to values at the top level"));
  if (tree_depth(doc, kMaxScenarioDepth + 1) > kMaxScenarioDepth)
    throw InputError(source + ": nesting deeper than " + std::to_string(kMaxScenarioDepth) + " levels");
  YamlMap root(doc, source, "", std::move(overridden));
  Scenario s;
  s.source = source;
  s.name = root.text("name", std::filesystem::path(source).stem().string());
  if (s.name.empty() || s.name.find_first_of("/\\") != std::string::npos)
    root.fail("name", "expected a non-empty name without path separators");
  s.seed = root.unsigned_integer("seed", 1);
  s.duration = root.number("duration", std::nullopt, Bound::positive());
  s.dt = root.number("dt", 0.025, Bound::positive());
  s.record_every = root.integer("record_every", 4, Bound::between(1, 1e9));
  s.safety_margin = root.number("safety_margin", 0.0, Bound::non_negative());
  s.virtual_zone_clearance = root.number("virtual_zone_clearance", 5.0, Bound::non_negative());
  // The preset first: it sets the defaults the sections below read over.
  s.conditions = static_cast<ConditionsPreset>(root.choice("conditions", kConditionsNames, 0));
  apply_conditions_preset(s.conditions, s);
  std::optional<double> legacy_comm_range;
  {
    YamlMap m = root.map_or_empty("swarm");
    s.swarm.count = m.integer("count", 50, Bound::between(1, kMaxSwarmCount));
    // The radio range before the radio section existed: still read, so that
    // the scenario.yaml of older run directories loads (render, plot, compare).
    if (m.has("comm_range")) legacy_comm_range = m.number("comm_range", std::nullopt, Bound::positive());
    YamlMap im = m.map_or_empty("init");
    YamlParamReader r(im);
    s.swarm.init.visit(r);
    im.finish();
    m.finish();
  }
  {
    YamlMap m = root.map_or_empty("vehicle");
    YamlParamReader r(m);
    s.vehicle.visit(r);
    m.finish();
  }
  {
    YamlMap m = root.map_or_empty("controller");
    s.controller = read_controller(m);
  }
  {
    YamlMap m = root.map_or_empty("sensor");
    YamlParamReader r(m);
    s.sensor.visit(r);
    // The velocity filter of the perception before tracking: read and ignored,
    // so that older scenario files and run directories still load.
    if (m.has("velocity_smoothing_s")) m.number("velocity_smoothing_s", std::nullopt, Bound::non_negative());
    m.finish();
  }
  {
    YamlMap m = root.map_or_empty("gnss");
    YamlParamReader r(m);
    s.gnss.visit(r);
    m.finish();
  }
  {
    YamlMap m = root.map_or_empty("radio");
    if (legacy_comm_range && m.has("range"))
      m.fail("range", "expected either radio.range or the older swarm.comm_range, not both");
    YamlParamReader r(m);
    s.radio.visit(r);
    m.finish();
    if (legacy_comm_range) s.radio.range = *legacy_comm_range;
  }
  {
    YamlMap m = root.map_or_empty("wind");
    if (m.has("mean")) {
      auto v = m.numbers("mean", 3);
      s.wind.mean = {v[0], v[1], v[2]};
    }
    YamlParamReader r(m);
    s.wind.visit(r);
    m.finish();
  }
  for (auto& fm : root.list_of_maps("faults")) {
    FaultSpec f;
    f.uav = fm.integer("uav", std::nullopt, Bound::between(0, s.swarm.count - 1));
    f.at = fm.number("at", std::nullopt, Bound::between(0.0, s.duration));
    f.kind = static_cast<FaultKind>(fm.choice("kind", kFaultKindNames, std::nullopt));
    fm.finish();
    s.faults.push_back(f);
  }
  {
    YamlMap m = root.map("leader");
    s.leader = read_leader(m);
  }
  {
    auto list = root.list_of_maps("obstacles");
    if (list.size() > static_cast<std::size_t>(kMaxObstacles))
      root.fail("obstacles", "at most " + std::to_string(kMaxObstacles) + " obstacles are supported");
    for (auto& om : list) s.obstacles.push_back(read_obstacle(om));
  }
  root.finish();
  validate_cross_fields(s, root);
  return s;
}

}  // namespace

Override Override::parse(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected key.path=value, e.g. --set controller.alpha=2.5");
  return {assignment.substr(0, eq), assignment.substr(eq + 1)};
}

std::int64_t Scenario::step_count() const { return static_cast<std::int64_t>(std::llround(duration / dt)); }

Scenario parse_scenario(const std::string& text, const std::string& source, const std::vector<Override>& overrides) {
  check_text(text, source);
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
      apply_override(doc, o, source);
      if (o.origin.empty()) overridden->push_back({o.path, "--set " + o.path + "=" + o.value});
      else overridden->push_back({o.path, o.origin, false});
    }
  }
  try {
    return read_root(doc, source, std::move(overridden));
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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, overrides);
}

}  // namespace starling
