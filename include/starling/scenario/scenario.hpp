#pragma once
// A scenario as plain structs with defaults and units (docs/SCENARIOS.md).
// Produced by load_scenario(), which validates everything; after that the
// scenario is immutable input to the simulation.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "starling/config/param_visitor.hpp"
#include "starling/control/controller_params.hpp"
#include "starling/leader/leader_config.hpp"
#include "starling/scenario/conditions.hpp"
#include "starling/sensing/sensor_config.hpp"
#include "starling/vehicle/vehicle_params.hpp"
#include "starling/world/obstacle_spec.hpp"

namespace starling {

/// Uniform initial-state ranges (docs/SPEC.md §2.7). Speeds below v_min are clamped to v_min.
struct SwarmInit {
  Interval x{0, 10}, y{0, 10}, h{0, 10};   ///< m
  Interval speed{0, 10};                   ///< m/s
  Interval climb_rate{0, 1};               ///< m/s
  Interval heading{-kPi / 2, kPi / 2};     ///< rad
  double min_separation = 1.5;             ///< m, rejection sampling keeps initial centres this far apart

  void visit(ParamVisitor& v) {
    v.interval("x", x, Bound::any(), "m");
    v.interval("y", y, Bound::any(), "m");
    v.interval("h", h, Bound::any(), "m");
    v.interval("speed", speed, Bound::non_negative(), "m/s");
    v.interval("climb_rate", climb_rate, Bound::any(), "m/s");
    v.interval("heading", heading, Bound::between(-4 * kPi, 4 * kPi), "rad");
    v.number("min_separation", min_separation, Bound::non_negative(), "m");
  }
};

struct SwarmConfig {
  int count = 50;
  SwarmInit init;  ///< its own section, `swarm.init`

  void visit(ParamVisitor& v);
};

struct Scenario {
  std::string source;        ///< file the scenario came from (for messages)
  std::string name;
  std::uint64_t seed = 1;
  double duration = 40.0;    ///< s
  double dt = 0.025;         ///< s
  int record_every = 4;      ///< steps between recorded samples
  double safety_margin = 0;  ///< m, obstacle shapes are inflated by this for the safety zone
  double virtual_zone_clearance = 5.0;  ///< m, metric only: "inside the virtual zone" = closer than this to a surface
  SwarmConfig swarm;
  VehicleParams vehicle;
  ControllerConfig controller;
  SensorConfig sensor;
  ConditionsPreset conditions = ConditionsPreset::ideal;  ///< the preset the sections were read over
  GnssConfig gnss;
  RadioConfig radio;
  WindConfig wind;
  std::vector<FaultSpec> faults;  ///< in file order
  LeaderConfig leader;
  std::vector<ObstacleSpec> obstacles;
  std::optional<double> ground_height;  ///< m, `ground.height`: a plane rays hit and UAVs crash into; none when absent

  /// Number of integration steps: duration / dt, exact by validation.
  std::int64_t step_count() const;
  /// The keys of the top level that are not sections. The default of `name` is
  /// the stem of `source`, which a reader sets before visiting.
  void visit_top_level(ParamVisitor& v);
};

/// Sets the defaults of the sensor, gnss, radio and wind sections to a preset
/// (docs/SCENARIOS.md, conditions); ideal leaves them as they are.
void apply_conditions_preset(ConditionsPreset preset, Scenario& scenario);

/// Documented limits (docs/SCENARIOS.md, "Limits").
inline constexpr int kMaxSwarmCount = 100000;
inline constexpr int kMaxObstacles = 100000;
inline constexpr std::int64_t kMaxSteps = 100'000'000;

}  // namespace starling
