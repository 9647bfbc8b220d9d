// Writes the fully resolved scenario. Numbers use the shortest round-trip
// form, so reading the file back gives the identical Scenario (and run).

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "starling/common/number_format.hpp"
#include "starling/config/yaml_map.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling {

namespace {

void emit_point(YAML::Emitter& out, const std::string& key, const Vec3& p, bool planar) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << format_double(p.x()) << format_double(p.y());
  if (!planar) out << format_double(p.z());
  out << YAML::EndSeq;
}

template <class T>
void emit_params(YAML::Emitter& out, const std::string& key, T& params) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  YamlParamWriter w(out);
  params.visit(w);
  out << YAML::EndMap;
}

void emit_obstacle(YAML::Emitter& out, const ObstacleSpec& o) {
  const bool planar = o.shape == ShapeType::cylinder;
  out << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "shape" << YAML::Value << std::string(kShapeNames[static_cast<int>(o.shape)]);
  if (o.shape == ShapeType::mesh) {
    // The resolved (absolute) path: the copy in a run directory reads the same file.
    out << YAML::Key << "file" << YAML::Value << YAML::DoubleQuoted
        << std::filesystem::absolute(o.mesh->file).lexically_normal().string();
    emit_point(out, "position", o.center, false);
    out << YAML::Key << "yaw" << YAML::Value << format_double(o.mesh->yaw);
    out << YAML::Key << "scale" << YAML::Value << format_double(o.mesh->scale);
  } else {
    emit_point(out, "center", o.center, planar);
  }
  switch (o.shape) {
    case ShapeType::cylinder:
      out << YAML::Key << "radius" << YAML::Value << format_double(o.radius);
      out << YAML::Key << "z" << YAML::Value << YAML::Flow << YAML::BeginSeq << format_double(o.z_min)
          << format_double(o.z_max) << YAML::EndSeq;
      break;
    case ShapeType::sphere:
      out << YAML::Key << "radius" << YAML::Value << format_double(o.radius);
      break;
    case ShapeType::box:
      emit_point(out, "size", o.size, false);
      break;
    case ShapeType::mesh:
      break;
  }
  if (o.motion.type != MotionType::fixed) {
    const MotionSpec& m = o.motion;
    out << YAML::Key << "motion" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << std::string(kMotionNames[static_cast<int>(m.type)]);
    switch (m.type) {
      case MotionType::fixed:
        break;
      case MotionType::constant_velocity:
        emit_point(out, "velocity", m.velocity, planar);
        break;
      case MotionType::back_and_forth:
        emit_point(out, "to", m.to, planar);
        out << YAML::Key << "speed" << YAML::Value << format_double(m.speed);
        break;
      case MotionType::waypoint_loop:
        out << YAML::Key << "speed" << YAML::Value << format_double(m.speed);
        out << YAML::Key << "waypoints" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const auto& w : m.waypoints) {
          out << YAML::Flow << YAML::BeginSeq << format_double(w.x()) << format_double(w.y());
          if (!planar) out << format_double(w.z());
          out << YAML::EndSeq;
        }
        out << YAML::EndSeq;
        break;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

}  // namespace

std::string scenario_to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  Scenario copy = s;  // the visitors take non-const references
  {
    YamlParamWriter w(out);
    copy.visit_top_level(w);
  }

  out << YAML::Key << "swarm" << YAML::Value << YAML::BeginMap;
  {
    YamlParamWriter w(out);
    copy.swarm.visit(w);
  }
  SwarmInit init = s.swarm.init;
  emit_params(out, "init", init);
  out << YAML::EndMap;

  VehicleParams vehicle = s.vehicle;
  emit_params(out, "vehicle", vehicle);

  out << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << std::string(s.controller.type());
  if (!s.controller.profile.empty()) out << YAML::Key << "profile" << YAML::Value << s.controller.profile;
  {
    auto params = s.controller.params->clone();
    YamlParamWriter w(out);
    params->visit(w);
  }
  out << YAML::EndMap;

  SensorConfig sensor = s.sensor;
  emit_params(out, "sensor", sensor);

  // The resolved values: the preset is written for the reader, and every key
  // it set is written out, so reading the file back gives the same run.
  out << YAML::Key << "conditions" << YAML::Value << std::string(kConditionsNames[static_cast<std::size_t>(s.conditions)]);
  GnssConfig gnss = s.gnss;
  emit_params(out, "gnss", gnss);
  RadioConfig radio = s.radio;
  emit_params(out, "radio", radio);
  out << YAML::Key << "wind" << YAML::Value << YAML::BeginMap;
  emit_point(out, "mean", s.wind.mean, false);
  {
    WindConfig wind = s.wind;
    YamlParamWriter w(out);
    wind.visit(w);
  }
  out << YAML::EndMap;
  out << YAML::Key << "faults" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : s.faults) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "uav" << YAML::Value << f.uav << YAML::Key << "at" << YAML::Value
        << format_double(f.at) << YAML::Key << "kind" << YAML::Value
        << std::string(kFaultKindNames[static_cast<std::size_t>(f.kind)]) << YAML::EndMap;
  }
  out << YAML::EndSeq;

  out << YAML::Key << "leader" << YAML::Value << YAML::BeginMap;
  emit_point(out, "start", s.leader.start, false);
  out << YAML::Key << "velocity" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& a : s.leader.velocity) {
    if (a.is_expression) out << YAML::DoubleQuoted << a.expression;
    else out << format_double(a.value);
  }
  out << YAML::EndSeq;
  if (s.leader.stop_at) emit_point(out, "stop_at", *s.leader.stop_at, false);
  out << YAML::EndMap;

  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const auto& o : s.obstacles) emit_obstacle(out, o);
  out << YAML::EndSeq;
  if (s.ground_height) {
    out << YAML::Key << "ground" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "height"
        << YAML::Value << format_double(*s.ground_height) << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace starling
