#pragma once
// The controller interface. A controller sees exactly what a UAV can know
// (docs/SPEC.md Decision 4): its own state, the broadcast states of the
// neighbours within radio range, the virtual leader's reference, and obstacle
// *estimates* from its own perception. No header reachable from here exposes
// the world or obstacle ground truth, so a controller cannot read it.

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "starling/common/math.hpp"
#include "starling/sensing/obstacle_estimate.hpp"

namespace starling {

/// Behaviour pattern in force (paper §3.4, Fig. 9); recorded as the `mode` column.
enum class Mode : std::uint8_t { collective, evasion, following };
inline constexpr std::array<std::string_view, 3> kModeNames = {"collective", "evasion", "following"};

/// Own state from the UAV's navigation system. q = [x, y, h], p = [V cos psi, V sin psi, hdot].
struct SelfState {
  int id = 0;
  Vec3 q = Vec3::Zero();
  Vec3 p = Vec3::Zero();
  double V = 0.0;      ///< m/s, horizontal airspeed
  double psi = 0.0;    ///< rad, heading (unwrapped)
  double hdot = 0.0;   ///< m/s
};

/// A neighbour's state as received over the radio at this step (synchronous snapshot).
struct NeighbourBroadcast {
  int id = 0;
  Vec3 q = Vec3::Zero();
  Vec3 p = Vec3::Zero();
  Mode mode = Mode::collective;  ///< the pattern it was in at the previous step
};

/// Virtual leader reference (q_L, p_L), known to every UAV (paper §3.3).
struct LeaderReference {
  Vec3 q = Vec3::Zero();
  Vec3 p = Vec3::Zero();
};

struct DecisionInput {
  double t = 0.0;                                   ///< s
  SelfState self;
  std::span<const NeighbourBroadcast> neighbours;   ///< sorted by id, within radio range, self excluded
  std::span<const ObstacleEstimate> obstacles;      ///< sorted by track id
  LeaderReference leader;
};

struct Decision {
  Vec3 u = Vec3::Zero();         ///< m/s^2, acceleration command for the double integrator (eq. 18)
  Mode mode = Mode::collective;
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Decides for UAV `in.self.id`. May update only that UAV's own memory
  /// (e.g. a latched turn direction), so UAVs can be decided in any order or
  /// in parallel with identical results.
  virtual Decision decide(const DecisionInput& in) = 0;
};

}  // namespace starling
