// The layers of docs/ARCHITECTURE.md hold: every #include of a source or header
// names a header of its own layer or of a layer it depends on (directly or not),
// never a private header (under src/) of another layer, and the layer graph that
// the CMake files declare (build tree's layers.txt) has no cycle and covers
// every folder.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace starling {
namespace {

namespace fs = std::filesystem;

struct Layer {
  std::vector<std::string> folders;
  std::vector<std::string> depends;
};

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

/// layers.txt: one line per layer, "name folder,folder dep,dep" (deps may be absent).
std::map<std::string, Layer> read_layers() {
  std::ifstream in(STARLING_LAYERS_FILE);
  EXPECT_TRUE(in) << "cannot read " << STARLING_LAYERS_FILE;
  std::map<std::string, Layer> layers;
  for (std::string line; std::getline(in, line);) {
    std::stringstream fields(line);
    std::string name, folders, deps;
    if (!(fields >> name >> folders)) continue;
    fields >> deps;
    layers[name] = Layer{split_commas(folders), split_commas(deps)};
  }
  return layers;
}

/// Every layer each layer may include: itself and everything it depends on, transitively.
std::map<std::string, std::set<std::string>> reachable(const std::map<std::string, Layer>& layers) {
  std::map<std::string, std::set<std::string>> out;
  for (const auto& [name, layer] : layers) {
    std::vector<std::string> todo{name};
    auto& seen = out[name];
    while (!todo.empty()) {
      const std::string next = todo.back();
      todo.pop_back();
      if (!seen.insert(next).second) continue;
      const auto it = layers.find(next);
      if (it != layers.end())
        for (const auto& d : it->second.depends) todo.push_back(d);
    }
  }
  return out;
}

/// The folders whose files belong to `folder`'s layer, as (directory, public?) pairs.
std::vector<std::pair<fs::path, bool>> folder_dirs(const std::string& folder) {
  const fs::path root = test::source_path("");
  if (folder == "render") return {{root / "render/include/starling/render", true}, {root / "render/src", false}};
  return {{root / "include/starling" / folder, true}, {root / "src" / folder, false}};
}

struct Include {
  fs::path file;
  int line;
  std::string target;
};

/// The target of a line `#include "target"` (spaces allowed around `#`), or "".
std::string quoted_include(const std::string& line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return "";
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return "";
  i = line.find_first_not_of(" \t", i + 7);
  if (i == std::string::npos || line[i] != '"') return "";
  const std::size_t end = line.find('"', i + 1);
  return end == std::string::npos ? "" : line.substr(i + 1, end - i - 1);
}

std::vector<Include> quoted_includes(const fs::path& dir) {
  std::vector<Include> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto ext = e.path().extension();
    if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    std::ifstream in(e.path());
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      const std::string target = quoted_include(line);
      if (!target.empty()) out.push_back({e.path(), n, target});
    }
  }
  return out;
}

TEST(Layers, EveryIncludeNamesItsOwnLayerOrOneItDependsOn) {
  const auto layers = read_layers();
  ASSERT_GE(layers.size(), 10u);
  std::map<std::string, std::string> layer_of;  // folder -> layer
  for (const auto& [name, layer] : layers)
    for (const auto& f : layer.folders) layer_of[f] = name;
  const auto allowed = reachable(layers);

  std::vector<std::string> violations;
  int checked = 0;
  for (const auto& [folder, owner] : layer_of) {
    for (const auto& [dir, is_public] : folder_dirs(folder)) {
      for (const auto& inc : quoted_includes(dir)) {
        // "starling/F/x.hpp" is F's public header; "F/x.hpp" (F a folder) is F's private one
        // under src/; anything else is a file beside the includer.
        std::string target = inc.target;
        bool private_header = true;
        if (target.rfind("starling/", 0) == 0) {
          target = target.substr(9);
          private_header = false;
        }
        const std::string f = target.substr(0, target.find('/'));
        const auto it = layer_of.find(f);
        if (target.find('/') == std::string::npos || it == layer_of.end()) continue;
        ++checked;
        const std::string where = fs::relative(inc.file, test::source_path("")).string() + ":" +
                                  std::to_string(inc.line) + " includes \"" + inc.target + "\": ";
        if (private_header && it->second != owner)
          violations.push_back(where + "a private header of " + it->second);
        else if (!allowed.at(owner).count(it->second))
          violations.push_back(where + owner + " does not depend on " + it->second);
      }
    }
  }
  EXPECT_GT(checked, 300);
  for (const auto& v : violations) ADD_FAILURE() << v;
}

TEST(Layers, TheGraphHasNoCycleAndCoversEveryFolder) {
  const auto layers = read_layers();
  const auto allowed = reachable(layers);
  for (const auto& [name, layer] : layers)
    for (const auto& d : layer.depends) {
      EXPECT_TRUE(layers.count(d)) << name << " depends on " << d << ", which is not a layer";
      if (layers.count(d)) {
        EXPECT_FALSE(allowed.at(d).count(name)) << name << " and " << d << " depend on each other";
      }
    }
  std::set<std::string> covered;
  for (const auto& [name, layer] : layers) covered.insert(layer.folders.begin(), layer.folders.end());
  for (const char* root : {"include/starling", "src"})
    for (const auto& e : fs::directory_iterator(test::source_path(root))) {
      if (!e.is_directory()) continue;
      EXPECT_TRUE(covered.count(e.path().filename().string()))
          << root << "/" << e.path().filename().string() << " belongs to no layer (src/CMakeLists.txt)";
    }
}

}  // namespace
}  // namespace starling
