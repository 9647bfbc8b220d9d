#include "starling/control/external.hpp"

#include <algorithm>
#include <cassert>

namespace starling {

std::unique_ptr<Controller> ExternalParams::make(const ControllerContext& context) const {
  return std::make_unique<ExternalController>(context.uav_count);
}

void ExternalController::set_commands(std::span<const Vec3> u) {
  assert(u.size() == commands_.size());
  std::copy(u.begin(), u.end(), commands_.begin());
}

Decision ExternalController::decide(const DecisionInput& in, ControllerMemory&) const {
  Decision d;
  d.u = commands_[static_cast<std::size_t>(in.self.id)];
  d.mode = Mode::collective;
  return d;
}

}  // namespace starling
