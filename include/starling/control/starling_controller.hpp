#pragma once
// The starling-inspired flocking controller (SPEC.md §3, eqs. 20-23): the
// collective, local-following and evasion patterns combined as
//   u_i = f_nei + f_obs + f_neg,
//   f_nei = c3 f_pos - c4 [beta f_vel + (1 - beta) f_lof],
// with the pattern conversions of the paper's §3.4 / Fig. 9. The recorded
// mode is evasion if gamma = 1, else following if beta = 0, else collective.
//
// Memory: the deciding UAV's RotationLatch (c_r per obstacle, A9), in its
// ControllerMemory slot; the controller itself holds only parameters.

#include "starling/control/evasion_pattern.hpp"
#include "starling/control/starling_params.hpp"

namespace starling {

/// Everything one decision computed, for tests and diagnostics.
struct StarlingTerms {
  Vec3 f_pos = Vec3::Zero();
  Vec3 f_vel = Vec3::Zero();
  Vec3 f_lof = Vec3::Zero();
  Vec3 f_nei = Vec3::Zero();
  Vec3 f_obs = Vec3::Zero();
  Vec3 f_neg = Vec3::Zero();
  int beta = 1;
  int gamma = 0;
  int leader_id = -1;  ///< local leader's UAV id, -1 if none in force
  EvasionOutcome evasion;
};

class StarlingController final : public Controller {
 public:
  StarlingController(const StarlingParams& p, const ControllerContext& context);
  using Controller::decide;
  Decision decide(const DecisionInput& in, ControllerMemory& memory) const override;
  /// decide() with every term returned (no side effects beyond decide()'s).
  Decision decide(const DecisionInput& in, ControllerMemory& memory, StarlingTerms& terms) const;
  /// One decision from a fresh memory, with every term.
  Decision decide(const DecisionInput& in, StarlingTerms& terms) const {
    ControllerMemory fresh;
    return decide(in, fresh, terms);
  }

 private:
  StarlingParams p_;
  PredictionSettings prediction_;
};

}  // namespace starling
