#include "scenario/loader_parts.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "starling/leader/virtual_leader.hpp"

namespace starling::scenario_parts {

namespace {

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
      Interval z = m.interval("z", Interval{ObstacleSpec::kDefaultCylinderBottom, ObstacleSpec::kDefaultCylinderTop});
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
    case ShapeType::mesh:
      read_mesh_obstacle(m, o);
      break;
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

/// Reads a section that is one ParamVisitor struct.
template <class Params>
void read_params(YamlMap& root, const char* section, Params& params) {
  YamlMap m = root.map_or_empty(section);
  YamlParamReader r(m);
  params.visit(r);
  m.finish();
}

/// The keys of the top level that are not sections, and the conditions preset.
void read_top_level(YamlMap& root, Scenario& s) {
  s.name = std::filesystem::path(s.source).stem().string();
  YamlParamReader r(root);
  s.visit_top_level(r);
  if (s.name.empty() || s.name.find_first_of("/\\") != std::string::npos)
    root.fail("name", "expected a non-empty name without path separators");
  // The preset first: it sets the defaults the sections below read over.
  const int preset = root.choice("conditions", kConditionsNames, static_cast<int>(s.conditions));
  s.conditions = static_cast<ConditionsPreset>(preset);
  apply_conditions_preset(s.conditions, s);
}

/// The swarm section; returns the older swarm.comm_range if given.
std::optional<double> read_swarm(YamlMap& root, SwarmConfig& swarm) {
  YamlMap m = root.map_or_empty("swarm");
  YamlParamReader r(m);
  swarm.visit(r);
  // The radio range before the radio section existed: still read, so that
  // the scenario.yaml of older run directories loads (render, plot, compare).
  std::optional<double> legacy_comm_range;
  if (m.has("comm_range")) legacy_comm_range = m.number("comm_range", std::nullopt, Bound::positive());
  YamlMap im = m.map_or_empty("init");
  YamlParamReader ir(im);
  swarm.init.visit(ir);
  im.finish();
  m.finish();
  return legacy_comm_range;
}

void read_sensor(YamlMap& root, SensorConfig& sensor) {
  YamlMap m = root.map_or_empty("sensor");
  YamlParamReader r(m);
  sensor.visit(r);
  // The velocity filter of the perception before tracking: read and ignored,
  // so that older scenario files and run directories still load.
  if (m.has("velocity_smoothing_s")) m.number("velocity_smoothing_s", std::nullopt, Bound::non_negative());
  m.finish();
}

void read_radio(YamlMap& root, RadioConfig& radio, std::optional<double> legacy_comm_range) {
  YamlMap m = root.map_or_empty("radio");
  if (legacy_comm_range && m.has("range"))
    m.fail("range", "expected either radio.range or the older swarm.comm_range, not both");
  YamlParamReader r(m);
  radio.visit(r);
  m.finish();
  if (legacy_comm_range) radio.range = *legacy_comm_range;
}

void read_wind(YamlMap& root, WindConfig& wind) {
  YamlMap m = root.map_or_empty("wind");
  if (m.has("mean")) {
    auto v = m.numbers("mean", 3);
    wind.mean = {v[0], v[1], v[2]};
  }
  YamlParamReader r(m);
  wind.visit(r);
  m.finish();
}

void read_faults(YamlMap& root, Scenario& s) {
  for (auto& fm : root.list_of_maps("faults")) {
    FaultSpec f;
    f.uav = fm.integer("uav", std::nullopt, Bound::between(0, s.swarm.count - 1));
    f.at = fm.number("at", std::nullopt, Bound::between(0.0, s.duration));
    f.kind = static_cast<FaultKind>(fm.choice("kind", kFaultKindNames, std::nullopt));
    fm.finish();
    s.faults.push_back(f);
  }
}

void read_obstacles(YamlMap& root, std::vector<ObstacleSpec>& obstacles) {
  auto list = root.list_of_maps("obstacles");
  if (list.size() > static_cast<std::size_t>(kMaxObstacles))
    root.fail("obstacles", "at most " + std::to_string(kMaxObstacles) + " obstacles are supported");
  for (auto& om : list) obstacles.push_back(read_obstacle(om));
}

}  // namespace

Scenario read_root(YAML::Node doc, const std::string& source, OverriddenPaths overridden) {
  if (!doc.IsDefined() || doc.IsNull())
    throw InputError(source + ": empty scenario (expected a mapping with at least duration and leader)");
  if (!doc.IsMap()) throw InputError(located_message(source, doc.Mark(), "", "expected a mapping of keys to values at the top level"));
  if (tree_depth(doc, kMaxScenarioDepth + 1) > kMaxScenarioDepth)
    throw InputError(source + ": nesting deeper than " + std::to_string(kMaxScenarioDepth) + " levels");
  YamlMap root(doc, source, "", std::move(overridden));
  Scenario s;
  s.source = source;
  read_top_level(root, s);
  const std::optional<double> legacy_comm_range = read_swarm(root, s.swarm);
  read_params(root, "vehicle", s.vehicle);
  {
    YamlMap m = root.map_or_empty("controller");
    s.controller = read_controller(m);
  }
  read_sensor(root, s.sensor);
  read_params(root, "gnss", s.gnss);
  read_radio(root, s.radio, legacy_comm_range);
  read_wind(root, s.wind);
  read_faults(root, s);
  {
    YamlMap m = root.map("leader");
    s.leader = read_leader(m);
  }
  read_obstacles(root, s.obstacles);
  s.ground_height = read_ground(root);
  root.finish();
  validate_cross_fields(s, root);
  return s;
}

}  // namespace starling::scenario_parts
