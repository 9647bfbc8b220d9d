#pragma once
// The parts of the scenario loader, one job per file: text_guards.cpp checks
// the raw text before yaml-cpp parses it, overrides.cpp applies `--set`,
// section_readers.cpp reads every section into the structs (whose members
// hold the defaults), mesh_obstacle_reader.cpp the OBJ obstacles and the ground, validate_scenario.cpp checks what spans sections, and
// load_scenario.cpp puts them in order.

#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "starling/config/yaml_map.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling::scenario_parts {

/// Refuses text that is too large, binary, or nested deeper than kMaxScenarioDepth.
void check_text(const std::string& text, const std::string& source);
/// Nesting depth of a parsed tree, looking at most `limit` levels down.
int tree_depth(const YAML::Node& n, int limit);

/// Replaces (or adds) the value at `o.path` in the parsed file.
void apply_override(YAML::Node root, const Override& o, const std::string& source);

/// Reads and validates the whole scenario from its parsed top-level mapping.
Scenario read_root(YAML::Node doc, const std::string& source, OverriddenPaths overridden);

/// The keys of a `shape: mesh` obstacle after `shape` (file, position, yaw,
/// scale): loads the OBJ file, relative to the scenario file's folder
/// (mesh_obstacle_reader.cpp).
void read_mesh_obstacle(YamlMap& m, ObstacleSpec& o);
/// The top-level `ground: {height: H}`; none when absent.
std::optional<double> read_ground(YamlMap& root);

/// Checks that involve more than one key (v_min <= v_max, dt against the
/// autopilot, obstacles clear of the initial box, ...).
void validate_cross_fields(const Scenario& s, YamlMap& root);

}  // namespace starling::scenario_parts
