#pragma once
// The virtual leader's scripted motion (docs/SPEC.md §8).

#include <array>
#include <optional>
#include <string>

#include "starling/common/math.hpp"

namespace starling {

/// One velocity component: a constant, or a muParser expression of t (s).
struct LeaderAxis {
  bool is_expression = false;
  double value = 0.0;       ///< m/s when constant
  std::string expression;   ///< e.g. "10*sin(t/16)"
};

struct LeaderConfig {
  Vec3 start = Vec3::Zero();                 ///< m, q_L(0)
  std::array<LeaderAxis, 3> velocity;        ///< p_L(t) components (x, y, h)
  std::optional<Vec3> stop_at;               ///< m; each coordinate stops once it reaches this one's
};

}  // namespace starling
