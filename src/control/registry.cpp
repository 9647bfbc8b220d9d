// The list of controller types a scenario can name in `controller.type`.
// The first entry is the default.

#include "starling/control/controller_params.hpp"
#include "starling/control/leader_tracking.hpp"

namespace starling {

std::vector<std::string_view> controller_types() { return {"leader_tracking"}; }

std::unique_ptr<ControllerParams> make_controller_params(std::string_view type) {
  if (type == "leader_tracking") return std::make_unique<LeaderTrackingParams>();
  return nullptr;
}

}  // namespace starling
