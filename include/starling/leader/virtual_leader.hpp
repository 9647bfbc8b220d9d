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
class VirtualLeader {
 public:
  explicit VirtualLeader(const LeaderConfig& config);
  const LeaderReference& reference() const { return ref_; }
  /// Moves from t to t + dt.
  void advance(double t, double dt);

 private:
  LeaderConfig config_;
  LeaderVelocity velocity_;
  LeaderReference ref_;
  std::array<bool, 3> stopped_{false, false, false};
};

}  // namespace starling
