#pragma once
// A safety filter on any controller's acceleration command (docs/MODEL.md,
// "The safety filter"): a gatekeeper with backup manoeuvres. The controller's
// command is kept as long as, after flying it for one step, the UAV could
// still keep clear of every perceived obstacle with one of a few backup
// manoeuvres flown at the vehicle's limits; otherwise a backup is flown
// instead. The backups are simulated with the vehicle's own instruction
// solver and kinematics, so the filter never counts on what the airframe
// cannot do. It sees only the DecisionInput: own state and obstacle estimates.

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string_view>

#include "starling/config/param_visitor.hpp"
#include "starling/control/controller.hpp"
#include "starling/control/controller_params.hpp"
#include "starling/vehicle/fixed_wing.hpp"

namespace starling {

/// Where the filter expects an estimate over the horizon: moved on by its
/// estimated velocity, or (`swept`) anywhere between standing still and
/// there. A track's velocity comes from a few fitted centres, and a fit of a
/// corner or a short arc can jump by metres between readings (a static wall
/// box once read 50 m/s, away from a UAV that then flew into it).
/// `reversing`: anywhere along its line of motion within its estimated
/// speed of standing still, forward or back: a track cannot foresee a
/// reversal (obstacles that go back and forth).
enum class FilterMotion : std::uint8_t { estimated, swept, reversing };
inline constexpr std::array<std::string_view, 3> kFilterMotionNames = {"estimated", "swept", "reversing"};

struct SafetyFilterParams {
  bool enabled = false;   ///< off in the paper presets, on in the starling `safe` profile
  double margin = 1.0;    ///< m, kept between the body and an estimated obstacle surface
  double horizon = 2.0;   ///< s, how far ahead a backup manoeuvre is simulated
  double accel = 50.0;    ///< m/s^2, speed change of a backup toward v_min (slow) or v_max (fast); n_max g of the paper's vehicle
  FilterMotion motion = FilterMotion::swept;
  /// Near an estimate bounded vertically, climb and descend no more steeply
  /// than the sensor's top and bottom rings look, so the UAV flies only where
  /// its rays can see the rest of it.
  bool within_fan = true;
  /// Keep clear of the other UAVs too: each a sphere of the body radius at
  /// its broadcast position, moved on by its broadcast velocity.
  bool neighbours = false;
  double neighbour_margin = 1.0;  ///< m, kept between two bodies when `neighbours`

  /// Keys `safety_filter`, `safety_filter_margin`, `safety_filter_horizon`, `safety_filter_accel`,
  /// `safety_filter_motion`, `safety_filter_within_fan`, `safety_filter_neighbours`,
  /// `safety_filter_neighbour_margin`.
  void visit(ParamVisitor& v);
};

/// What a backup does with the climb rate: hold it (and, when flown, pass the
/// controller's vertical command through: the choice when every estimate in
/// reach is unbounded vertically, so altitude cannot matter), or level off,
/// climb or descend at the vehicle's climb-rate limits, at `accel`.
enum class VerticalBackup : std::uint8_t { keep, level, climb, descend };

/// A backup manoeuvre, flown from where it starts: turn at the load-factor
/// limit to `turn` (rad, CCW) off the heading it started on and hold that
/// heading, or (`circle`) keep turning toward sign(turn); slowing toward v_min
/// or (`fast`) speeding up toward v_max, at `accel`; and `vertical`. Fast
/// straight legs outrun a moving obstacle; a slow circle is the tightest a
/// fixed wing can fly; climbing or descending leaves an obstacle's underside
/// or top.
struct Backup {
  double turn = 0.0;
  bool circle = false;
  bool fast = false;
  VerticalBackup vertical = VerticalBackup::keep;
};

struct BackupChoice {
  Backup backup;
  double clearance = 0.0;  ///< m, its smallest clearance over the horizon
  bool safe = false;       ///< clearance >= the floor asked for
};

/// A simulated flight: the state reached, at time t (s) from the decision,
/// and the smallest clearance on the way (m).
struct Rollout {
  UavState state;
  double t = 0.0;
  double worst = 0.0;
};

/// What the filter decided at one step (tests and diagnostics).
struct FilterVerdict {
  bool in_reach = false;  ///< some estimate (or, with `neighbours`, some UAV) could be reached within the horizon
  bool vertical = false;  ///< one of those is bounded vertically: the backups climb, level off or descend
  bool kept = true;       ///< the controller's command was flown
  Backup backup;          ///< the manoeuvre flown instead, when not kept
};

/// s, about the step of a backup rollout (a whole number of model steps).
inline constexpr double kRolloutStep = 0.05;

/// What lies within the filter's reach, of one kind (estimates, UAVs): the
/// items in input order, or, once more than kCapacity are in reach, all of
/// the input (`overflow`), which checks the same and merely costs more.
template <class T>
struct InReach {
  static constexpr std::size_t kCapacity = 32;
  std::array<const T*, kCapacity> near{};
  std::size_t count = 0;
  std::span<const T> all;  ///< the whole input, visited instead on overflow
  bool overflow = false;

  void add(const T& item) {
    if (count < kCapacity)
      near[count++] = &item;
    else
      overflow = true;
  }
  bool empty() const { return count == 0; }
  void clear() { count = 0, overflow = false; }
  template <class Visit>
  void for_each(Visit&& visit) const {
    if (overflow) {
      for (const T& item : all) visit(item);
    } else {
      for (std::size_t k = 0; k < count; ++k) visit(*near[k]);
    }
  }
};

/// What the backups are checked against: the UAV's own state and the
/// estimates (and, with `neighbours`, the other UAVs) within the filter's
/// reach. The others stay farther than the margin over the whole horizon, so
/// they can decide nothing (docs/MODEL.md, "The safety filter"); leaving them
/// out of the rollouts changes no output.
struct Surroundings {
  UavState self;
  InReach<ObstacleEstimate> obstacles;
  InReach<NeighbourBroadcast> uavs;
  double uav_inflate = 0.0;  ///< m, two body radii + the neighbour margin
  FilterMotion motion = FilterMotion::estimated;
  double ground = -std::numeric_limits<double>::infinity();  ///< m, the ground's height when it is in reach
};

class SafetyFilter {
 public:
  /// `ground`: the ground plane's height, kept clear of like an obstacle's top;
  /// `sensor_elevation` (rad): ControllerContext's, the steepest a ray looks.
  SafetyFilter(const SafetyFilterParams& params, const VehicleParams& vehicle, double dt,
               std::optional<double> ground = std::nullopt, double sensor_elevation = kPi / 2.0);
  /// The command to fly instead of `commanded`.
  Vec3 filter(const DecisionInput& in, const Vec3& commanded, FilterVerdict* verdict = nullptr) const;

 private:
  /// The first backup, in the order of preference for a command `u`, whose
  /// clearance after `first` (if any, flown for one step) is at least
  /// `floor`; if there is none, the one with the largest clearance.
  /// Each horizontal backup is tried levelling off, then climbing or
  /// descending, `away` first; with `away` = keep, only holding the climb rate.
  BackupChoice choose_backup(const Surroundings& around, const Vec3& u, const Vec3* first, double floor,
                             VerticalBackup away) const;
  /// The gatekeeper's rule on `u` (docs/MODEL.md): whether to fly a backup
  /// instead, which one, and whether some backup is safe at all.
  struct GateChoice {
    bool replace = false;
    Backup backup;
    bool safe = false;
  };
  GateChoice gate(const Surroundings& around, const Vec3& u, VerticalBackup away) const;
  /// The flight so far when `first` (if any) has been flown for one step.
  Rollout start(const Surroundings& around, const Vec3* first) const;
  /// One step of `u` for dt.
  void fly(const Surroundings& around, Rollout& r, const Vec3& u, double dt) const;
  /// Smallest clearance (m, surface distance less body and margin) over the
  /// horizon when `backup` is flown on from `r`, or the first one at or
  /// below `give_up`.
  double backup_clearance(const Surroundings& around, Rollout r, const Backup& backup, double give_up) const;
  /// The command that flies `backup` toward `heading` for one step of `dt`
  /// (its vertical part 0 for VerticalBackup::keep).
  Vec3 backup_command(const UavState& s, double heading, const Backup& backup, double dt) const;
  /// `u` with its vertical part limited so that, after one step, the flight
  /// path is no steeper than the sensor's rings look (`within_fan`).
  Vec3 within_fan(const DecisionInput& in, Vec3 u) const;
  /// Whether UAV and estimate could come within the margin of each other
  /// before the last rollout step (the filter's reach).
  bool reachable(const DecisionInput& in, const ObstacleEstimate& o) const;
  /// The same for another UAV, moving at its broadcast velocity.
  bool reachable(const DecisionInput& in, const NeighbourBroadcast& b) const;

  SafetyFilterParams p_;
  VehicleParams vehicle_;
  double dt_;          ///< s, the model step: the first step of a rollout
  double rollout_dt_;  ///< s, the backup's steps: whole model steps, about kRolloutStep
  double inflate_;     ///< m, body radius + margin: what a clearance leaves out
  double climb_reach_; ///< m/s, the fastest the UAV can change altitude either way
  double fan_slope_;   ///< tan of the steepest ray; infinite when nothing bounds the path (no ring off level, or the oracle)
  std::optional<double> ground_;  ///< m
};

/// `inner` itself when the filter is disabled, else `inner` with its commands filtered.
std::unique_ptr<Controller> with_safety_filter(std::unique_ptr<Controller> inner, const SafetyFilterParams& params,
                                               const ControllerContext& context);

}  // namespace starling
