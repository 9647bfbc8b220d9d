#pragma once
// Scenario-side description of a controller: its type name, optional named
// presets (profiles) and its parameters, listed once through ParamVisitor so
// that reading, validation and the resolved scenario.yaml share one source.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "starling/common/math.hpp"
#include "starling/config/param_visitor.hpp"
#include "starling/control/controller.hpp"
#include "starling/vehicle/vehicle_params.hpp"

namespace starling {

/// Fixed facts a controller may be built with.
struct ControllerContext {
  int uav_count = 0;
  double dt = 0.025;               ///< s
  VehicleParams vehicle;
  double sensor_range = 15.0;      ///< m, ray length: the range at which obstacles can be perceived
  /// rad, the steepest any ray looks above (and below) level: half the fan's
  /// elevation spread, 0 with a single ring, pi/2 for the oracle, which sees
  /// all round.
  double sensor_elevation = kPi / 2.0;
  /// m, the ground plane's height, which every UAV knows (a map and an
  /// altimeter; docs/MODEL.md, Sensing); none when there is no ground.
  std::optional<double> ground_height;
};

class ControllerParams {
 public:
  virtual ~ControllerParams() = default;
  virtual std::string_view type() const = 0;
  virtual std::unique_ptr<ControllerParams> clone() const = 0;
  /// Named presets; the first is the default. Empty if the controller has none.
  virtual std::vector<std::string_view> profiles() const { return {}; }
  /// Sets every parameter a preset fixes. Called before the scenario's own keys are read.
  virtual void apply_profile(std::string_view /*profile*/) {}
  virtual void visit(ParamVisitor& v) = 0;
  virtual std::unique_ptr<Controller> make(const ControllerContext& context) const = 0;
};

/// Every key a controller's parameters read (ParamVisitor order), plus
/// "profile" where the type has presets.
std::vector<std::string> parameter_keys(ControllerParams& params);

/// Known controller type names, in documentation order.
std::vector<std::string_view> controller_types();
/// Default-valued parameters of a type, or nullptr if the name is unknown.
std::unique_ptr<ControllerParams> make_controller_params(std::string_view type);

struct ControllerConfig {
  std::string profile;                       ///< "" when the type has no presets
  std::shared_ptr<const ControllerParams> params;
  std::string_view type() const { return params->type(); }
};

}  // namespace starling
