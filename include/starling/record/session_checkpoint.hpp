#pragma once
// What a RunSession's results depend on, as one value: the simulation's State
// and the run statistics of summary.json so far (RunSession::checkpoint and
// restore). Stepping on from a restored checkpoint gives the same states and
// the same summary as stepping on from the moment it was taken.

#include <string>

#include "starling/metrics/summary.hpp"
#include "starling/sim/state.hpp"

namespace starling {

struct SessionCheckpoint {
  State state;
  MetricsSummary stats;
  std::string fault;  ///< the SimulationFault message at that moment, "" if none
};

}  // namespace starling
