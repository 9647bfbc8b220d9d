// The starling controller, docs/SPEC.md §3-§4; A-labels are the ambiguities of SPEC.md §10.
#include "starling/control/starling_controller.hpp"

#include <algorithm>

#include "starling/control/collective_pattern.hpp"
#include "starling/control/local_following.hpp"
#include "starling/control/navigation.hpp"
#include "starling/control/topological_set.hpp"

namespace starling {

StarlingController::StarlingController(const StarlingParams& p, const ControllerContext& context)
    : p_(p), prediction_(PredictionSettings::from(p, context.sensor_range)) {}

Decision StarlingController::decide(const DecisionInput& in, ControllerMemory& memory) const {
  StarlingTerms terms;
  return decide(in, memory, terms);
}

Decision StarlingController::decide(const DecisionInput& in, ControllerMemory& memory, StarlingTerms& t) const {
  const SelfState& self = in.self;
  // Evasion pattern (16)-(17), (5)-(8), (22).
  RotationLatch* latch = p_.c_r_latch ? &memory.rotation : nullptr;
  t.evasion = evasion_pattern(p_, prediction_, self, in.obstacles, latch);
  t.gamma = t.evasion.gamma ? 1 : 0;
  t.f_obs = t.evasion.force;

  // Collective pattern (3), (4). Topological: alignment, cohesion and local
  // following from the k nearest, separation from every neighbour closer than d.
  thread_local TopologicalBuffer buffer;  // per thread: no 3.5 kB to initialise per decision
  const bool topological = p_.interaction == Interaction::topological;
  const std::span<const NeighbourBroadcast> flock =
      topological ? nearest_neighbours(self.q, in.neighbours, p_.R, p_.topological_neighbours, buffer) : in.neighbours;
  if (topological)
    t.f_pos = position_force(self.q, in.neighbours, p_.R, p_.d, p_.position_form, p_.position_direction,
                             PositionPart::repulsion) +
              position_force(self.q, flock, p_.R, p_.d, p_.position_form, p_.position_direction,
                             PositionPart::attraction);
  else
    t.f_pos = position_force(self.q, in.neighbours, p_.R, p_.d, p_.position_form, p_.position_direction);
  t.f_vel = alignment_error(self.q, self.p, flock, p_.R, p_.alignment_normalise);

  // Local-following pattern (9)-(13), within the scope of A7.
  bool allowed = false;
  switch (p_.lof_scope) {
    case LofScope::near: allowed = t.evasion.near; break;
    case LofScope::everywhere:
    case LofScope::evading_leader_only: allowed = true; break;
  }
  t.beta = 1;
  if (allowed && !flock.empty()) {
    const LeaderChoice leader = choose_local_leader(self, flock, p_, p_.lof_scope == LofScope::evading_leader_only);
    if (leader.found()) {
      const NeighbourBroadcast& l = flock[static_cast<std::size_t>(leader.neighbour)];
      t.beta = 0;
      t.leader_id = l.id;
      t.f_lof = self.p - l.p;  // (13)
    }
  }

  // (21); evaders drop the velocity term when A12 is on.
  t.f_nei = p_.c3 * t.f_pos;
  if (!(t.gamma && p_.evader_excludes_alignment))
    t.f_nei -= p_.c4 * (t.beta ? t.f_vel : t.f_lof);

  // Evasion first: near a zone the attraction summed over tens of
  // neighbours can outweigh f_obs and pull the UAV in; an evader then keeps
  // only the repulsion from neighbours closer than d.
  if (t.gamma && p_.evasion_priority) {
    t.f_nei = p_.c3 * position_force(self.q, in.neighbours, p_.R, p_.d, p_.position_form, p_.position_direction,
                                     PositionPart::repulsion);
    if (!p_.evader_excludes_alignment) t.f_nei -= p_.c4 * (t.beta ? t.f_vel : t.f_lof);
  }

  t.f_neg = navigation_force(self.q, self.p, in.leader, p_.c6, p_.c7, t.gamma == 1);  // (23)

  Decision d;
  d.u = t.f_nei + t.f_obs + t.f_neg;  // (20)
  d.mode = t.gamma ? Mode::evasion : t.beta == 0 ? Mode::following : Mode::collective;
  return d;
}

}  // namespace starling
