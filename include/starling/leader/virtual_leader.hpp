#pragma once
// The virtual leader (gamma-agent): q_L(t) = q_L(0) + integral of p_L, with
// each coordinate optionally stopping at `stop_at` (docs/SPEC.md §8).

#include <array>
#include <memory>

#include "starling/control/controller.hpp"
#include "starling/leader/leader_config.hpp"

namespace starling {

/// Compiled velocity expressions. Throws InputError (message without location;
/// the scenario loader adds it) if an expression does not parse or uses a
/// variable other than t.
class LeaderVelocity {
 public:
  explicit LeaderVelocity(const std::array<LeaderAxis, 3>& axes);
  ~LeaderVelocity();
  LeaderVelocity(const LeaderVelocity&) = delete;
  LeaderVelocity& operator=(const LeaderVelocity&) = delete;
  Vec3 at(double t) const;
  /// Checks one expression; returns "" if fine, otherwise the reason.
  static std::string check_expression(const std::string& expression);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Leader state advanced step by step (an integrator of p_L, exact for
/// constant components and Simpson's rule per step for expressions).
/// What changes of the leader in a run (part of the simulation's State).
struct LeaderState {
  LeaderReference ref;
  std::array<bool, 3> stopped{false, false, false};  ///< per coordinate: reached stop_at
};

/// The leader's fixed description (part of the Model): advance() moves a LeaderState.
class VirtualLeader {
 public:
  explicit VirtualLeader(const LeaderConfig& config);
  /// The state at t = 0.
  LeaderState initial() const;
  /// Moves `state` from time t to t + dt. Evaluates the velocity expressions
  /// (muParser keeps its variable inside), so calls must not run concurrently.
  void advance(LeaderState& state, double t, double dt) const;

 private:
  LeaderConfig config_;
  LeaderVelocity velocity_;
};

}  // namespace starling
