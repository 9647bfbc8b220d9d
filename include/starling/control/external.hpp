#pragma once
// A controller whose commands come from outside the simulation (the Python
// package, docs/PYTHON.md): each step it hands the instruction solver the
// acceleration last set for each UAV, so the vehicle limits apply as for any
// controller. What decides the commands is the caller's business; it reads
// the same DecisionInput (Simulation::decision_input) a built-in controller gets.
// Until commands are set, u = 0: the UAV holds its speed, heading and climb rate.

#include <span>
#include <vector>

#include "starling/control/controller_params.hpp"

namespace starling {

struct ExternalParams final : ControllerParams {
  std::string_view type() const override { return "external"; }
  std::unique_ptr<ControllerParams> clone() const override { return std::make_unique<ExternalParams>(*this); }
  void visit(ParamVisitor&) override {}
  std::unique_ptr<Controller> make(const ControllerContext& context) const override;
};

class ExternalController final : public Controller {
 public:
  explicit ExternalController(int uav_count) : commands_(static_cast<std::size_t>(uav_count), Vec3::Zero()) {}
  /// m/s^2, one command per UAV in id order; held until set again.
  void set_commands(std::span<const Vec3> u);
  std::span<const Vec3> commands() const { return commands_; }
  using Controller::decide;
  Decision decide(const DecisionInput& in, ControllerMemory& memory) const override;

 private:
  std::vector<Vec3> commands_;
};

}  // namespace starling
