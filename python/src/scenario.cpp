// starling.Scenario and load_scenario(): the C++ loader and its `--set`
// override path, so a scenario validates exactly as on the command line.

#include <yaml-cpp/yaml.h>

#include <pybind11/stl.h>

#include <limits>
#include <regex>
#include <tuple>

#include "bindings.hpp"

namespace starling::python {

namespace {

/// A plain YAML scalar as YAML 1.2's core schema reads it (the resolved scenario writes only these).
py::object plain_scalar(const std::string& s) {
  static const std::regex integer(R"([-+]?[0-9]+)");
  static const std::regex real(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return py::none();
  if (std::regex_match(s, integer)) return py::module_::import("builtins").attr("int")(s);
  if (std::regex_match(s, real)) return py::float_(py::module_::import("builtins").attr("float")(s));
  if (s == ".inf" || s == "+.inf" || s == ".Inf") return py::float_(std::numeric_limits<double>::infinity());
  if (s == "-.inf" || s == "-.Inf") return py::float_(-std::numeric_limits<double>::infinity());
  if (s == ".nan" || s == ".NaN") return py::float_(std::numeric_limits<double>::quiet_NaN());
  return py::str(s);
}

py::object yaml_to_python(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (auto it = n.begin(); it != n.end(); ++it) d[py::str(it->first.Scalar())] = yaml_to_python(it->second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (auto it = n.begin(); it != n.end(); ++it) l.append(yaml_to_python(*it));
      return l;
    }
    case YAML::NodeType::Scalar:
      return n.Tag() == "!" ? py::object(py::str(n.Scalar())) : plain_scalar(n.Scalar());
    default:
      return py::none();
  }
}

}  // namespace

ScenarioHandle load_handle(const std::string& path, std::vector<Override> overrides) {
  try {
    auto s = std::make_shared<const Scenario>(load_scenario(path, overrides));
    return {path, std::move(overrides), std::move(s)};
  } catch (const ScenarioError&) {
    throw;
  } catch (const InputError& e) {
    throw ScenarioError(e.what());
  }
}

void bind_scenario(py::module_& m) {
  py::class_<ScenarioHandle>(m, "Scenario", "A validated scenario (docs/SCENARIOS.md); made by load_scenario()")
      .def_property_readonly("path", [](const ScenarioHandle& h) { return h.path; }, "the scenario file")
      .def_property_readonly(
          "overrides",
          [](const ScenarioHandle& h) {
            py::list l;
            for (const Override& o : h.overrides) l.append(o.path + "=" + o.value);
            return l;
          },
          "the overrides applied, as key.path=value (in order)")
      .def_property_readonly(
          "_override_entries",
          [](const ScenarioHandle& h) {
            py::list l;
            for (const Override& o : h.overrides) l.append(py::make_tuple(o.path, o.value, o.origin));
            return l;
          })
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.scenario->name; })
      .def_property_readonly("seed", [](const ScenarioHandle& h) { return h.scenario->seed; })
      .def_property_readonly("duration", [](const ScenarioHandle& h) { return h.scenario->duration; }, "s")
      .def_property_readonly("dt", [](const ScenarioHandle& h) { return h.scenario->dt; }, "s")
      .def_property_readonly("record_every", [](const ScenarioHandle& h) { return h.scenario->record_every; })
      .def_property_readonly("step_count", [](const ScenarioHandle& h) { return h.scenario->step_count(); })
      .def_property_readonly("uav_count", [](const ScenarioHandle& h) { return h.scenario->swarm.count; })
      .def_property_readonly("obstacle_count", [](const ScenarioHandle& h) { return h.scenario->obstacles.size(); })
      .def_property_readonly("controller", [](const ScenarioHandle& h) { return std::string(h.scenario->controller.type()); })
      .def_property_readonly("sensor", [](const ScenarioHandle& h) {
        return std::string(kSensorTypeNames[static_cast<std::size_t>(h.scenario->sensor.type)]);
      })
      .def("to_yaml", [](const ScenarioHandle& h) { return scenario_to_yaml(*h.scenario); },
           "the fully resolved scenario, as the run's scenario.yaml")
      .def("to_dict", [](const ScenarioHandle& h) { return yaml_to_python(YAML::Load(scenario_to_yaml(*h.scenario))); },
           "the fully resolved scenario as nested dicts and lists")
      .def("__repr__", [](const ScenarioHandle& h) {
        return "<starling.Scenario " + h.scenario->name + " from " + h.path + ">";
      });

  m.def(
      "_load_scenario",
      [](const std::string& path, const std::vector<std::tuple<std::string, std::string, std::string>>& overrides) {
        std::vector<Override> o;
        for (const auto& [key, value, origin] : overrides) o.push_back({key, value, origin});
        return load_handle(path, std::move(o));
      },
      py::arg("path"), py::arg("overrides"), "load_scenario() with overrides as (key.path, YAML value, origin)");
  m.def(
      "_parse_override", [](const std::string& assignment) {
        try {
          const Override o = Override::parse(assignment);
          return std::make_pair(o.path, o.value);
        } catch (const InputError& e) {
          throw ScenarioError(e.what());
        }
      },
      "splits key.path=value as --set does");
  m.def("_yaml_to_python", [](const std::string& text) { return yaml_to_python(YAML::Load(text)); });
}

}  // namespace starling::python
