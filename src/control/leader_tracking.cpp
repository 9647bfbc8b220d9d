#include "starling/control/leader_tracking.hpp"

namespace starling {

std::unique_ptr<Controller> LeaderTrackingParams::make(const ControllerContext&) const {
  return std::make_unique<LeaderTrackingController>(*this);
}

Decision LeaderTrackingController::decide(const DecisionInput& in, ControllerMemory&) const {  // stateless
  Decision d;
  d.u = -p_.c6 * (in.self.q - in.leader.q) - p_.c7 * (in.self.p - in.leader.p);
  d.mode = Mode::collective;
  return d;
}

}  // namespace starling
