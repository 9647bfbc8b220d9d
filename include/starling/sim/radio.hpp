#pragma once
// The imperfect radio (docs/MODEL.md, Flight conditions): broadcasts at
// rate_hz, each lost independently per receiver with probability `loss`,
// delivered `delay` later. A receiver keeps the latest state it received from
// each neighbour, uses it extrapolated by its velocity to now, and forgets it
// after `timeout`. The ideal radio (every step, no loss, no delay) does not
// use this memory: the step reads the shared broadcast table directly.
// Radio holds only parameters (part of the Model); the rounds and the
// receivers' memories are part of the State.

#include <cstdint>
#include <span>
#include <vector>

#include "starling/control/controller.hpp"
#include "starling/scenario/conditions.hpp"

namespace starling {

/// Message counts over the run (summary.json, "radio").
struct RadioTotals {
  std::int64_t broadcasts = 0;  ///< broadcasts sent (one per sending UAV per broadcast round)
  std::int64_t in_range = 0;    ///< (sender, receiver) pairs within range when sent
  std::int64_t received = 0;    ///< of those, delivered
  std::int64_t lost = 0;        ///< of those, lost to `loss`
};

/// One broadcast round: one broadcast per UAV, and per receiver the ids it
/// heard (ascending). Receivers index the shared table instead of holding
/// copies: in a dense 10,000-UAV flock the copies took ~800 MB. With a delay
/// the rounds of the last delay_steps steps are kept (a ring).
struct RadioRound {
  std::int64_t step = -1;
  bool sent = false;
  std::vector<NeighbourBroadcast> broadcasts;
  std::vector<std::vector<int>> heard;
};

/// A state a receiver holds (the imperfect radio only).
struct RadioHeld {
  NeighbourBroadcast state;
  std::int64_t sent = 0;  ///< step it was sent at
};
/// One receiver's memory: ascending sender id.
using RadioMemory = std::vector<RadioHeld>;

class Radio {
 public:
  Radio(const RadioConfig& config, double dt, std::uint64_t seed);

  /// True when receivers use exactly this step's broadcasts (Simulation's no-copy path).
  bool ideal() const { return ideal_; }
  int delay_steps() const { return delay_steps_; }
  /// Whether UAVs broadcast at this step: whenever floor(t * rate) advances; the first step always.
  bool sends_at(std::int64_t step) const;

  /// Receiver `uav` (memory `held`) takes the broadcasts sent at `sent_step`
  /// by the senders it was in range of (ascending ids), each lost with probability `loss`.
  void receive(RadioMemory& held, int uav, std::int64_t sent_step, std::span<const int> heard,
               std::span<const NeighbourBroadcast> sent, RadioTotals& totals) const;
  /// Forgets the states a receiver holds that are too old at `step`.
  void forget(RadioMemory& held, std::int64_t step) const;
  /// The held states of a receiver, extrapolated to `step`, ascending ids.
  void inbox(const RadioMemory& held, std::int64_t step, std::vector<NeighbourBroadcast>& out) const;

 private:
  double dt_;
  double loss_;
  double rate_;
  double timeout_;             ///< s; 0: auto
  int delay_steps_ = 0;
  std::int64_t auto_keep_ = 1;  ///< steps a state is kept with the automatic timeout
  bool ideal_ = true;
  std::uint64_t seed_;
};

}  // namespace starling
