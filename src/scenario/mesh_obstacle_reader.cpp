#include <filesystem>

#include "scenario/loader_parts.hpp"
#include "starling/common/errors.hpp"
#include "starling/world/obj_file.hpp"

namespace starling::scenario_parts {

void read_mesh_obstacle(YamlMap& m, ObstacleSpec& o) {
  const std::string name = m.text("file", std::nullopt);
  if (name.empty()) m.fail("file", "expected the path of an OBJ file");
  // Relative to the folder of the scenario file, so a scenario and its meshes move together.
  std::filesystem::path file(name);
  if (file.is_relative()) file = std::filesystem::path(m.file()).parent_path() / file;
  file = file.lexically_normal();  // as the user would write it (relative if the scenario's path is)
  auto v = m.numbers("position", 3);
  o.center = {v[0], v[1], v[2]};
  const double yaw = m.number("yaw", 0.0, Bound::between(-4 * kPi, 4 * kPi));
  const double scale = m.number("scale", 1.0, Bound::positive());
  try {
    o.mesh = make_mesh_geometry(read_obj_file(file), file.string(), yaw, scale);
  } catch (const InputError& e) {
    m.fail("file", e.what());  // the OBJ's own message, after the key's file:line:col
  }
}

std::optional<double> read_ground(YamlMap& root) {
  if (!root.has("ground")) {
    root.raw("ground");
    return std::nullopt;
  }
  YamlMap g = root.map("ground");
  const double height = g.number("height", std::nullopt);
  g.finish();
  return height;
}

}  // namespace starling::scenario_parts
