#pragma once
// One description of a flat parameter struct serves reading, validation,
// writing and documentation (the Drake "Serialize" idea): a struct lists its
// fields once in `visit(ParamVisitor&)`, and each visitor does its own job.

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "starling/common/math.hpp"

namespace starling {

/// Allowed interval of a numeric parameter. Bounds are inclusive unless *_open.
struct Bound {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Bound any() { return {}; }
  static Bound positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bound non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Bound between(double lo, double hi) { return {lo, hi, false, false}; }

  bool contains(double v) const {
    if (min_open ? !(v > min) : !(v >= min)) return false;
    if (max_open ? !(v < max) : !(v <= max)) return false;
    return true;
  }
  std::string describe() const;  // e.g. "a number > 0", "an integer in [1, 1000]"
};

/// Closed interval [lo, hi], written [lo, hi] in YAML.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double width() const { return hi - lo; }
};

class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual void number(std::string_view key, double& value, Bound bound, std::string_view doc) = 0;
  virtual void integer(std::string_view key, int& value, Bound bound, std::string_view doc) = 0;
  virtual void flag(std::string_view key, bool& value, std::string_view doc) = 0;
  /// An enumerated choice stored as an index into `names`.
  virtual void choice(std::string_view key, int& index, std::span<const std::string_view> names,
                      std::string_view doc) = 0;
  virtual void interval(std::string_view key, Interval& value, Bound bound, std::string_view doc) = 0;
  virtual void text(std::string_view key, std::string& value, std::string_view doc) = 0;
  virtual void unsigned_integer(std::string_view key, std::uint64_t& value, std::string_view doc) = 0;
  /// A number the file must give (a reader refuses its absence); `value` is
  /// only written. Every other visitor treats it as `number`.
  virtual void required_number(std::string_view key, double& value, Bound bound, std::string_view doc) {
    number(key, value, bound, doc);
  }

  /// Enum convenience: `names[i]` is the spelling of enumerator value i.
  template <class Enum, std::size_t N>
  void choice(std::string_view key, Enum& value, const std::array<std::string_view, N>& names,
              std::string_view doc) {
    int index = static_cast<int>(value);
    choice(key, index, std::span<const std::string_view>(names), doc);
    value = static_cast<Enum>(index);
  }
};

}  // namespace starling
