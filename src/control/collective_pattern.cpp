#include "starling/control/collective_pattern.hpp"

namespace starling {

double position_gain(double r, double d, PositionForm form) {
  switch (form) {
    case PositionForm::scaled: {
      const double s = d / r;
      return s - s * s * s;
    }
    case PositionForm::raw:
      return 1.0 / r - 1.0 / (r * r * r);
    case PositionForm::per_metre:
      return 1.0 / r - d * d / (r * r * r);
  }
  return 0.0;
}

Vec3 position_force(const Vec3& qi, std::span<const NeighbourBroadcast> neighbours, double R, double d,
                    PositionForm form, PositionDirection direction, PositionPart part) {
  Vec3 f = Vec3::Zero();
  for (const NeighbourBroadcast& n : neighbours) {
    const Vec3 offset = n.q - qi;
    const double r = offset.norm();
    if (r > R || r < 1e-9) continue;  // outside (1), or coincident: no direction
    const double g = position_gain(r, d, form);
    if (part == PositionPart::repulsion && g > 0.0) continue;
    if (part == PositionPart::attraction && g <= 0.0) continue;
    f += direction == PositionDirection::unit ? Vec3(g / r * offset) : Vec3(g * offset);
  }
  return f;
}

Vec3 alignment_error(const Vec3& qi, const Vec3& pi, std::span<const NeighbourBroadcast> neighbours, double R,
                     bool normalise) {
  Vec3 sum = Vec3::Zero();
  int count = 0;
  for (const NeighbourBroadcast& n : neighbours) {
    if (!in_neighbour_set(qi, n.q, R)) continue;
    sum += pi - n.p;
    ++count;
  }
  if (count == 0) return Vec3::Zero();
  return normalise ? Vec3(sum / static_cast<double>(count)) : sum;
}

}  // namespace starling
