#pragma once
// The renderer's colours (linear 0..1 RGB), documented in docs/RENDERING.md.
// Tests compare pixels against these.

#include <algorithm>
#include <array>
#include <cstdint>

#include "starling/common/math.hpp"
#include "starling/control/controller.hpp"

namespace starling::render {

struct Colour {
  float r = 0, g = 0, b = 0;
  /// The 8-bit value of each channel, as written to the PNG.
  std::array<std::uint8_t, 3> bytes() const {
    auto q = [](float v) { return static_cast<std::uint8_t>(v <= 0 ? 0 : v >= 1 ? 255 : v * 255.0f + 0.5f); };
    return {q(r), q(g), q(b)};
  }
};

inline constexpr Colour kSky{0.76f, 0.85f, 0.95f};           ///< background above the horizon
inline constexpr Colour kGround{0.80f, 0.82f, 0.76f};        ///< ground plane (unlit)
inline constexpr Colour kGridMinor{0.66f, 0.69f, 0.62f};     ///< grid lines every `grid` metres
inline constexpr Colour kGridMajor{0.50f, 0.53f, 0.47f};     ///< every 10 x `grid` metres
inline constexpr Colour kObstacle{0.74f, 0.68f, 0.61f};      ///< static obstacles (lit)
inline constexpr Colour kThreat{0.70f, 0.32f, 0.70f};        ///< moving obstacles (lit)
inline constexpr Colour kLeader{0.98f, 0.80f, 0.10f};        ///< virtual leader marker
inline constexpr Colour kRayMiss{1.00f, 1.00f, 1.00f};       ///< unobstructed rays (drawn translucent)
inline constexpr Colour kRayHit{0.90f, 0.05f, 0.05f};        ///< rays that hit, and their hit points

/// UAV body and trail colour by behaviour pattern.
inline constexpr Colour mode_colour(Mode m) {
  switch (m) {
    case Mode::collective: return {0.15f, 0.40f, 0.85f};  // blue
    case Mode::evasion: return {0.95f, 0.50f, 0.05f};     // orange
    case Mode::following: return {0.10f, 0.65f, 0.30f};   // green
  }
  return {0, 0, 0};
}

/// The one directional light (unit vector towards it, world frame) and the
/// ambient and diffuse intensities: a lit surface of colour c and unit normal n
/// shows c * (kAmbient + kDiffuse * max(0, n . kLightDirection)).
inline const Vec3 kLightDirection = Vec3(-0.40, -0.30, 0.85).normalized();
inline constexpr float kAmbient = 0.40f;
inline constexpr float kDiffuse = 0.60f;

/// The colour a lit surface shows (before fog and 8-bit rounding).
inline Colour lit(Colour c, const Vec3& normal) {
  const float s = kAmbient + kDiffuse * static_cast<float>(std::max(0.0, normal.normalized().dot(kLightDirection)));
  return {std::min(1.0f, c.r * s), std::min(1.0f, c.g * s), std::min(1.0f, c.b * s)};
}

}  // namespace starling::render
