#pragma once
// Strict reading of a YAML mapping: every key read is remembered, and
// `finish()` rejects the ones nobody asked for, suggesting the closest valid
// key. Every error carries `file:line:col: key.path: what was expected`, or
// `--set key.path=value: what was expected` when the value came from an override.
// The root map refuses duplicate keys at any depth (yaml-cpp keeps both silently).

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "starling/common/errors.hpp"
#include "starling/config/param_visitor.hpp"

namespace starling {

/// A key path whose value was replaced by an override, and how messages name it
/// (e.g. `--set swarm.count=2000000`); errors at or below `path` cite `label`,
/// then the key path unless the label already shows it (as `--set path=...` does).
struct OverriddenPath {
  std::string path;
  std::string label;
  bool label_shows_path = true;
};
using OverriddenPaths = std::shared_ptr<const std::vector<OverriddenPath>>;

class YamlMap {
 public:
  /// `node` must be a mapping (checked); `path` is its key path ("" at the root,
  /// where the whole tree is checked for duplicate keys).
  YamlMap(YAML::Node node, std::string file, std::string path, OverriddenPaths overridden = nullptr);
  /// A map below this one (same file and overrides), e.g. a wrapper around a list entry.
  YamlMap child(YAML::Node node, std::string path) const { return YamlMap(std::move(node), file_, std::move(path), overridden_); }

  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  YAML::Node node() const { return node_; }

  double number(const std::string& key, std::optional<double> fallback, Bound bound = Bound::any());
  int integer(const std::string& key, std::optional<int> fallback, Bound bound = Bound::any());
  std::uint64_t unsigned_integer(const std::string& key, std::optional<std::uint64_t> fallback);
  bool flag(const std::string& key, std::optional<bool> fallback);
  std::string text(const std::string& key, std::optional<std::string> fallback);
  int choice(const std::string& key, std::span<const std::string_view> names, std::optional<int> fallback);
  /// Fixed-length list of numbers, e.g. a centre [x, y] or [x, y, h].
  std::vector<double> numbers(const std::string& key, std::size_t count);
  Interval interval(const std::string& key, std::optional<Interval> fallback, Bound bound = Bound::any());
  YamlMap map(const std::string& key);
  /// Optional sub-mapping: an empty mapping when the key is absent.
  YamlMap map_or_empty(const std::string& key);
  /// A sequence whose elements are mappings.
  std::vector<YamlMap> list_of_maps(const std::string& key);
  /// The raw node of a key (for values of several possible forms); marks it used.
  YAML::Node raw(const std::string& key);

  /// Rejects keys that were never read.
  void finish() const;

  /// An InputError located at `node` (falls back to this map's position).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_at(const YAML::Node& at, const std::string& key_path, const std::string& message) const;

  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  /// `file:line:col: key.path: message`, or `LABEL: [rest.of.path: ]message` for an overridden path.
  std::string message_at(const YAML::Mark& mark, const std::string& key_path, const std::string& message) const;

  /// Refuses a mapping that gives a key twice, anywhere below this one: the message
  /// names the second occurrence and the first (`file:line:col`).
  void reject_duplicate_keys() const;

 private:
  const OverriddenPath* overridden_at(const std::string& key_path) const;
  YAML::Node get(const std::string& key);
  double scalar_number(const YAML::Node& n, const std::string& key_path, const char* what) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  OverriddenPaths overridden_;
  mutable std::set<std::string> used_;
};

/// Formats `file:line:col: key.path: message` (line and column 1-based).
std::string located_message(const std::string& file, const YAML::Mark& mark, const std::string& key_path,
                            const std::string& message);

/// Reads a ParamVisitor struct from a YamlMap (validating every bound).
class YamlParamReader final : public ParamVisitor {
 public:
  explicit YamlParamReader(YamlMap& map) : map_(map) {}
  void number(std::string_view key, double& value, Bound bound, std::string_view doc) override;
  void integer(std::string_view key, int& value, Bound bound, std::string_view doc) override;
  void flag(std::string_view key, bool& value, std::string_view doc) override;
  void choice(std::string_view key, int& index, std::span<const std::string_view> names,
              std::string_view doc) override;
  void interval(std::string_view key, Interval& value, Bound bound, std::string_view doc) override;
  void text(std::string_view key, std::string& value, std::string_view doc) override;
  void unsigned_integer(std::string_view key, std::uint64_t& value, std::string_view doc) override;
  void required_number(std::string_view key, double& value, Bound bound, std::string_view doc) override;
  using ParamVisitor::choice;

 private:
  YamlMap& map_;
};

/// Writes a ParamVisitor struct into an open YAML map of an emitter.
class YamlParamWriter final : public ParamVisitor {
 public:
  explicit YamlParamWriter(YAML::Emitter& out) : out_(out) {}
  void number(std::string_view key, double& value, Bound bound, std::string_view doc) override;
  void integer(std::string_view key, int& value, Bound bound, std::string_view doc) override;
  void flag(std::string_view key, bool& value, std::string_view doc) override;
  void choice(std::string_view key, int& index, std::span<const std::string_view> names,
              std::string_view doc) override;
  void interval(std::string_view key, Interval& value, Bound bound, std::string_view doc) override;
  void text(std::string_view key, std::string& value, std::string_view doc) override;
  void unsigned_integer(std::string_view key, std::uint64_t& value, std::string_view doc) override;
  using ParamVisitor::choice;

 private:
  YAML::Emitter& out_;
};

/// Closest candidate by edit distance, or "" if none is reasonably close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace starling
