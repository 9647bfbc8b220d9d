#pragma once
// What a run is made of and never changes (docs/ARCHITECTURE.md, "The data of
// a step"): compiled once from the Scenario, then read by every step. The
// State holds what changes; the Workspace the scratch of one step.

#include <cstdint>
#include <memory>
#include <vector>

#include "starling/control/controller.hpp"
#include "starling/leader/virtual_leader.hpp"
#include "starling/scenario/scenario.hpp"
#include "starling/sensing/range_sensor.hpp"
#include "starling/sim/radio.hpp"
#include "starling/vehicle/gnss.hpp"
#include "starling/vehicle/wind.hpp"

namespace starling {

struct Model {
  explicit Model(const Scenario& scenario);

  Scenario scenario;  ///< vehicle, controller and sensor parameters, obstacles and their motions
  VirtualLeader leader;
  RangeSensor sensor;
  Radio radio;
  GnssModel gnss;
  WindModel wind;
  /// Holds parameters only (its per-UAV memory is in State); the external
  /// controller also holds the commands its caller set.
  std::unique_ptr<Controller> controller;
  std::vector<FaultSpec> faults;  ///< by time, then file order

  // Derived constants.
  std::size_t uav_count = 0;
  bool oracle = false;   ///< the oracle sensor instead of ray casts
  bool delayed = false;  ///< readings wait for the sensor latency
  /// Room per UAV for the obstacles perceived at once, so steps do not allocate
  /// (bounded: a flock of 10,000 among hundreds of obstacles sees few each).
  std::size_t perceived = 0;
  /// Room per thread for received broadcasts.
  std::size_t inbox_room = 0;
  double parking_spacing = 0.0;  ///< m, between the parked bodies of stopped UAVs

  double time(std::int64_t step) const { return static_cast<double>(step) * scenario.dt; }
  /// Whether a reading is due at step k: whenever floor(t * rate) advances; the first step always.
  bool sensor_due(std::int64_t k) const;
};

}  // namespace starling
