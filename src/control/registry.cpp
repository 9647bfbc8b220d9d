// The list of controller types a scenario can name in `controller.type`.
// The first entry is the default.

#include "starling/control/controller_params.hpp"
#include "starling/control/leader_tracking.hpp"
#include "starling/control/olfati_saber.hpp"
#include "starling/control/starling_params.hpp"

namespace starling {

std::vector<std::string_view> controller_types() { return {"starling", "olfati_saber", "leader_tracking"}; }

std::unique_ptr<ControllerParams> make_controller_params(std::string_view type) {
  if (type == "starling") return std::make_unique<StarlingParams>();
  if (type == "olfati_saber") return std::make_unique<OlfatiSaberParams>();
  if (type == "leader_tracking") return std::make_unique<LeaderTrackingParams>();
  return nullptr;
}

}  // namespace starling
