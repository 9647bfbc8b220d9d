#include "starling/config/yaml_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "starling/common/number_format.hpp"

namespace starling {

namespace {

std::string join(std::span<const std::string_view> names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) s += i + 1 == names.size() ? " or " : ", ";
    s += std::string(names[i]);
  }
  return s;
}

bool parse_double(const std::string& text, double& out) {
  // yaml-cpp's own conversion accepts ".inf"/".nan"; we check finiteness separately.
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  in >> out;
  return !in.fail() && (in >> std::ws).eof();
}

}  // namespace

std::string Bound::describe() const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (!lo && !hi) return "a finite number";
  if (lo && !hi) return std::string("a number ") + (min_open ? "> " : ">= ") + format_double(min);
  if (!lo && hi) return std::string("a number ") + (max_open ? "< " : "<= ") + format_double(max);
  return std::string("a number in ") + (min_open ? "(" : "[") + format_double(min) + ", " +
         format_double(max) + (max_open ? ")" : "]");
}

std::string located_message(const std::string& file, const YAML::Mark& mark, const std::string& key_path,
                            const std::string& message) {
  std::string s = file;
  if (mark.line >= 0) s += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  s += ": ";
  if (!key_path.empty()) s += key_path + ": ";
  return s + message;
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    // Optimal-string-alignment distance: Levenshtein plus adjacent transpositions
    // (so "v_mni" is one edit from "v_min").
    const std::size_t n = word.size(), m = c.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
      for (std::size_t j = 1; j <= m; ++j) {
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (word[i - 1] == c[j - 1] ? 0 : 1)});
        if (i > 1 && j > 1 && word[i - 1] == c[j - 2] && word[i - 2] == c[j - 1])
          d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    const std::vector<std::size_t>& prev = d[n];
    if (prev[c.size()] < best_d) {
      best_d = prev[c.size()];
      best = c;
    }
  }
  return best;
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path, OverriddenPaths overridden)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), overridden_(std::move(overridden)) {
  if (!node_.IsDefined() || node_.IsNull()) {
    node_ = YAML::Node(YAML::NodeType::Map);
  } else if (!node_.IsMap()) {
    throw InputError(message_at(node_.Mark(), path_, "expected a mapping of keys to values"));
  }
  if (path_.empty()) reject_duplicate_keys();
}

const OverriddenPath* YamlMap::overridden_at(const std::string& kp) const {
  if (!overridden_) return nullptr;
  // The last override wins, as it does when they are applied.
  for (auto it = overridden_->rbegin(); it != overridden_->rend(); ++it)
    if (kp == it->path || kp.rfind(it->path + ".", 0) == 0) return &*it;
  return nullptr;
}

std::string YamlMap::message_at(const YAML::Mark& mark, const std::string& kp, const std::string& message) const {
  if (const OverriddenPath* o = overridden_at(kp))
    return o->label + ": " + (kp == o->path && o->label_shows_path ? "" : kp + ": ") + message;
  return located_message(file_, mark, kp, message);
}

void YamlMap::reject_duplicate_keys() const {
  // Iterative, and bounded: aliases can make a small file a huge tree.
  constexpr std::size_t kMaxVisits = std::size_t{1} << 21;
  std::size_t visits = 0;
  std::vector<std::pair<YAML::Node, std::string>> todo{{node_, path_}};
  while (!todo.empty()) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const YAML::Node n = todo.back().first;
    const std::string path = std::move(todo.back().second);
    todo.pop_back();
    if (++visits > kMaxVisits)
      throw InputError(file_ + ": more than " + std::to_string(kMaxVisits) + " values (aliases expanding?)");
    const auto child_path = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
    if (n.IsSequence()) {
      std::size_t i = 0;
      for (auto it = n.begin(); it != n.end(); ++it) todo.emplace_back(*it, child_path(std::to_string(i++)));
      continue;
    }
    if (!n.IsMap()) continue;
    std::map<std::string, YAML::Mark> first_seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) continue;  // finish() refuses non-scalar keys
      const std::string kp = child_path(key.Scalar());
      const auto [first, fresh] = first_seen.emplace(key.Scalar(), key.Mark());
      if (!fresh) {
        // An override's marks are columns of its value, not of the file: name the file position only.
        std::string msg = "duplicate key";
        if (!overridden_at(kp))
          msg += "; first given at " + file_ + ":" + std::to_string(first->second.line + 1) + ":" +
                 std::to_string(first->second.column + 1);
        throw InputError(message_at(key.Mark(), kp, msg));
      }
      todo.emplace_back(it->second, kp);
    }
  }
}

bool YamlMap::has(const std::string& key) const { return node_[key].IsDefined(); }

YAML::Node YamlMap::get(const std::string& key) {
  used_.insert(key);
  YAML::Node n = node_[key];
  return n;
}

YAML::Node YamlMap::raw(const std::string& key) { return get(key); }

void YamlMap::fail(const std::string& key, const std::string& message) const {
  YAML::Node n = node_[key];
  fail_at(n.IsDefined() ? n : node_, key_path(key), message);
}

void YamlMap::fail_at(const YAML::Node& at, const std::string& key_path, const std::string& message) const {
  throw InputError(message_at(at.IsDefined() ? at.Mark() : node_.Mark(), key_path, message));
}

double YamlMap::scalar_number(const YAML::Node& n, const std::string& kp, const char* what) const {
  if (!n.IsScalar()) fail_at(n, kp, std::string("expected ") + what);
  double v = 0.0;
  const std::string& s = n.Scalar();
  if (!parse_double(s, v)) {
    // Accept YAML's spellings of non-finite values only to reject them clearly.
    std::string lower = s;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    if (lower == ".nan" || lower == "nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf" ||
        lower == "inf" || lower == "-inf")
      fail_at(n, kp, "expected a finite number, got '" + s + "'");
    fail_at(n, kp, std::string("expected ") + what + ", got '" + s + "'");
  }
  if (!std::isfinite(v)) fail_at(n, kp, "expected a finite number, got '" + s + "'");
  return v;
}

double YamlMap::number(const std::string& key, std::optional<double> fallback, Bound bound) {
  YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (!fallback) fail_at(node_, key_path(key), "missing required key (expected " + bound.describe() + ")");
    return *fallback;
  }
  double v = scalar_number(n, key_path(key), "a number");
  if (!bound.contains(v)) fail_at(n, key_path(key), "expected " + bound.describe() + ", got " + n.Scalar());
  return v;
}

int YamlMap::integer(const std::string& key, std::optional<int> fallback, Bound bound) {
  YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (!fallback) fail_at(node_, key_path(key), "missing required key (expected an integer)");
    return *fallback;
  }
  double v = scalar_number(n, key_path(key), "an integer");
  if (v != std::floor(v) || std::fabs(v) > 2e9) fail_at(n, key_path(key), "expected an integer, got " + n.Scalar());
  if (!bound.contains(v)) {
    std::string d = bound.describe();
    d.replace(0, std::string("a number").size(), "an integer");
    fail_at(n, key_path(key), "expected " + d + ", got " + n.Scalar());
  }
  return static_cast<int>(v);
}

std::uint64_t YamlMap::unsigned_integer(const std::string& key, std::optional<std::uint64_t> fallback) {
  YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (!fallback) fail_at(node_, key_path(key), "missing required key (expected a non-negative integer)");
    return *fallback;
  }
  if (!n.IsScalar()) fail_at(n, key_path(key), "expected a non-negative integer");
  const std::string& s = n.Scalar();
  std::uint64_t v = 0;
  if (s.empty() || s.size() > 19 || !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }))
    fail_at(n, key_path(key), "expected a non-negative integer below 10^19, got '" + s + "'");
  for (char c : s) v = v * 10 + static_cast<std::uint64_t>(c - '0');
  return v;
}

bool YamlMap::flag(const std::string& key, std::optional<bool> fallback) {
  YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (!fallback) fail_at(node_, key_path(key), "missing required key (expected true or false)");
    return *fallback;
  }
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail_at(n, key_path(key), "expected true or false" + (n.IsScalar() ? ", got '" + n.Scalar() + "'" : ""));
}

std::string YamlMap::text(const std::string& key, std::optional<std::string> fallback) {
  YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (!fallback) fail_at(node_, key_path(key), "missing required key (expected a string)");
    return *fallback;
  }
  if (!n.IsScalar()) fail_at(n, key_path(key), "expected a string");
  return n.Scalar();
}

int YamlMap::choice(const std::string& key, std::span<const std::string_view> names, std::optional<int> fallback) {
  YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (!fallback) fail_at(node_, key_path(key), "missing required key (expected one of " + join(names) + ")");
    return *fallback;
  }
  if (n.IsScalar()) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (n.Scalar() == names[i]) return static_cast<int>(i);
  }
  std::string msg = "expected one of " + join(names);
  if (n.IsScalar()) {
    msg += ", got '" + n.Scalar() + "'";
    std::vector<std::string> cands(names.begin(), names.end());
    std::string near = closest_match(n.Scalar(), cands);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  }
  fail_at(n, key_path(key), msg);
}

std::vector<double> YamlMap::numbers(const std::string& key, std::size_t count) {
  YAML::Node n = get(key);
  const std::string kp = key_path(key);
  if (!n.IsDefined()) fail_at(node_, kp, "missing required key (expected a list of " + std::to_string(count) + " numbers)");
  if (!n.IsSequence() || n.size() != count)
    fail_at(n, kp, "expected a list of " + std::to_string(count) + " numbers" +
                       (n.IsSequence() ? ", got " + std::to_string(n.size()) : ""));
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(scalar_number(n[i], kp + "." + std::to_string(i), "a number"));
  return out;
}

Interval YamlMap::interval(const std::string& key, std::optional<Interval> fallback, Bound bound) {
  if (!has(key) && fallback) {
    used_.insert(key);
    return *fallback;
  }
  auto v = numbers(key, 2);
  YAML::Node n = node_[key];
  if (v[0] > v[1]) fail_at(n, key_path(key), "expected [lo, hi] with lo <= hi, got [" + format_double(v[0]) + ", " + format_double(v[1]) + "]");
  if (!bound.contains(v[0]) || !bound.contains(v[1]))
    fail_at(n, key_path(key), "expected both ends to be " + bound.describe());
  return {v[0], v[1]};
}

YamlMap YamlMap::map(const std::string& key) {
  YAML::Node n = get(key);
  if (!n.IsDefined()) fail_at(node_, key_path(key), "missing required section (expected a mapping)");
  return child(n, key_path(key));
}

YamlMap YamlMap::map_or_empty(const std::string& key) {
  YAML::Node n = get(key);
  return child(n.IsDefined() ? n : YAML::Node(YAML::NodeType::Map), key_path(key));
}

std::vector<YamlMap> YamlMap::list_of_maps(const std::string& key) {
  YAML::Node n = get(key);
  std::vector<YamlMap> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) fail_at(n, key_path(key), "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(child(n[i], key_path(key) + "." + std::to_string(i)));
  return out;
}

void YamlMap::finish() const {
  std::vector<std::string> known(used_.begin(), used_.end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) fail_at(it->first, path_, "expected a plain key");
    const std::string k = it->first.Scalar();
    if (used_.count(k)) continue;
    std::string msg = "unknown key '" + k + "'";
    std::string near = closest_match(k, known);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    fail_at(it->first, key_path(k), msg);
  }
}

// ---- visitor adapters -------------------------------------------------------

void YamlParamReader::number(std::string_view key, double& value, Bound bound, std::string_view) {
  value = map_.number(std::string(key), value, bound);
}
void YamlParamReader::integer(std::string_view key, int& value, Bound bound, std::string_view) {
  value = map_.integer(std::string(key), value, bound);
}
void YamlParamReader::flag(std::string_view key, bool& value, std::string_view) {
  value = map_.flag(std::string(key), value);
}
void YamlParamReader::choice(std::string_view key, int& index, std::span<const std::string_view> names,
                             std::string_view) {
  index = map_.choice(std::string(key), names, index);
}
void YamlParamReader::interval(std::string_view key, Interval& value, Bound bound, std::string_view) {
  value = map_.interval(std::string(key), value, bound);
}

void YamlParamReader::text(std::string_view key, std::string& value, std::string_view) {
  value = map_.text(std::string(key), value);
}
void YamlParamReader::unsigned_integer(std::string_view key, std::uint64_t& value, std::string_view) {
  value = map_.unsigned_integer(std::string(key), value);
}
void YamlParamReader::required_number(std::string_view key, double& value, Bound bound, std::string_view) {
  value = map_.number(std::string(key), std::nullopt, bound);
}

void YamlParamWriter::number(std::string_view key, double& value, Bound, std::string_view) {
  out_ << YAML::Key << std::string(key) << YAML::Value << format_double(value);
}
void YamlParamWriter::integer(std::string_view key, int& value, Bound, std::string_view) {
  out_ << YAML::Key << std::string(key) << YAML::Value << value;
}
void YamlParamWriter::flag(std::string_view key, bool& value, std::string_view) {
  out_ << YAML::Key << std::string(key) << YAML::Value << (value ? "true" : "false");
}
void YamlParamWriter::choice(std::string_view key, int& index, std::span<const std::string_view> names,
                             std::string_view) {
  out_ << YAML::Key << std::string(key) << YAML::Value << std::string(names[static_cast<std::size_t>(index)]);
}
void YamlParamWriter::interval(std::string_view key, Interval& value, Bound, std::string_view) {
  out_ << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq << format_double(value.lo)
       << format_double(value.hi) << YAML::EndSeq;
}

void YamlParamWriter::text(std::string_view key, std::string& value, std::string_view) {
  out_ << YAML::Key << std::string(key) << YAML::Value << YAML::DoubleQuoted << value;
}
void YamlParamWriter::unsigned_integer(std::string_view key, std::uint64_t& value, std::string_view) {
  out_ << YAML::Key << std::string(key) << YAML::Value << value;
}

}  // namespace starling
