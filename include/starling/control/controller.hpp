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
#include "starling/control/rotation_latch.hpp"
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

/// What a controller remembers of one UAV from one decision to the next. One
/// slot per UAV lives in the simulation's State (snapshot, restore, hash), so
/// a controller is a function of its parameters, its input and this slot.
/// A controller needing new memory adds a field here (and to the State hash).
struct ControllerMemory {
  RotationLatch rotation;  ///< the starling controller's latched c_r per obstacle
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Decides for UAV `in.self.id`, reading and updating only that UAV's
  /// `memory`, so UAVs can be decided in any order or in parallel with
  /// identical results.
  virtual Decision decide(const DecisionInput& in, ControllerMemory& memory) const = 0;
  /// One decision from a fresh memory (tests and tools).
  Decision decide(const DecisionInput& in) const {
    ControllerMemory fresh;
    return decide(in, fresh);
  }
};

}  // namespace starling
