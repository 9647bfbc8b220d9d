#pragma once
// The simplest controller: every UAV tracks the virtual leader with the linear
// PD navigation term of eq. (23), ignoring neighbours and obstacles. A
// reference for the flocking controllers and a smoke test of the pipeline.

#include "starling/control/controller_params.hpp"

namespace starling {

struct LeaderTrackingParams final : ControllerParams {
  double c6 = 1.0;  ///< 1/s^2, position gain
  double c7 = 2.0;  ///< 1/s, velocity gain

  std::string_view type() const override { return "leader_tracking"; }
  std::unique_ptr<ControllerParams> clone() const override { return std::make_unique<LeaderTrackingParams>(*this); }
  void visit(ParamVisitor& v) override {
    v.number("c6", c6, Bound::non_negative(), "1/s^2, navigation position gain");
    v.number("c7", c7, Bound::non_negative(), "1/s, navigation velocity gain");
  }
  std::unique_ptr<Controller> make(const ControllerContext& context) const override;
};

class LeaderTrackingController final : public Controller {
 public:
  explicit LeaderTrackingController(const LeaderTrackingParams& p) : p_(p) {}
  using Controller::decide;
  Decision decide(const DecisionInput& in, ControllerMemory& memory) const override;

 private:
  LeaderTrackingParams p_;
};

}  // namespace starling
