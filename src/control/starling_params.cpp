#include "starling/control/starling_params.hpp"

#include <cassert>

#include "starling/control/starling_controller.hpp"
#include "starling/control/topological_set.hpp"

namespace starling {

void StarlingParams::apply_profile(std::string_view profile) {
  // Keys shared by both presets (SPEC.md §11: A1, A2, A3 averaging, A4-A7, A8,
  // A10, Decision 3) are set too, so a preset always means the same thing.
  position_form = PositionForm::scaled;
  position_direction = PositionDirection::unit;
  alignment_normalise = true;
  index_form = IndexForm::norm;
  threshold_form = ThresholdForm::exp_neg;
  local_order_includes_self = true;
  lof_scope = LofScope::near;
  evasion_direction = EvasionDirection::toward;
  c_r_policy = RotationPolicy::nearest;
  window_margin_deg = 0.0;
  c_r_latch_max_turn_deg = 180.0;
  zone_reference = ZoneReference::surface;
  interaction = Interaction::metric;
  topological_neighbours = 7;
  safety_filter = SafetyFilterParams{};
  if (profile == "literal") {
    geometry = PredictionGeometry::scope;
    prediction = PredictionVelocity::heading;
    inside_policy = InsidePolicy::none;
    evasion_form = EvasionForm::unit;
    evasion_frame = EvasionFrame::ground;
    c5 = 1.0;
    evader_excludes_alignment = false;
    c_r_latch = false;
    evasion_priority = false;
    vertical_extent = false;
  } else {
    assert(profile == "calibrated" || profile == "safe");
    geometry = PredictionGeometry::virtual_zone;
    prediction = PredictionVelocity::relative_velocity;
    inside_policy = InsidePolicy::escape;
    evasion_form = EvasionForm::velocity;
    evasion_frame = EvasionFrame::obstacle;
    c5 = 2.0;
    evader_excludes_alignment = true;
    c_r_latch = true;
    evasion_priority = false;
    vertical_extent = false;
    if (profile == "safe") {
      // docs/MODEL.md, "The safe profile": evasion outweighs the flock, the
      // turn to the tangent is commanded at the vehicle's turn limit, and
      // the flock's pull is that of the 7 nearest, not of everyone in range,
      // what lies well above or below is not evaded, and the safety filter
      // keeps every command one that can be undone, allowing for a threat
      // that turns back; a latched rotation gives way before it would turn
      // the UAV round.
      evasion_priority = true;
      c5 = 6.0;
      interaction = Interaction::topological;
      vertical_extent = true;
      c_r_latch_max_turn_deg = 45.0;
      safety_filter.enabled = true;
      safety_filter.motion = FilterMotion::reversing;
    }
  }
}

void StarlingParams::visit(ParamVisitor& v) {
  v.number("R", R, Bound::positive(), "m, neighbour radius of eq. (1), 3-D distance");
  v.number("d", d, Bound::positive(), "m, desired inter-UAV spacing (zero of the position term)");
  v.number("R_d", R_d, Bound::positive(),
           "m, desired UAV-obstacle centre distance; used only with zone_reference: centre");
  v.number("obstacle_clearance", obstacle_clearance, Bound::non_negative(),
           "m, virtual zone radius = estimated obstacle radius + this (R_d - r_m; Decision 3)");
  v.number("alpha", alpha, Bound::non_negative(), "sensitivity of the local-following threshold C* (11)");
  v.number("c1", c1, Bound::non_negative(), "m, distance weight of the evaluation index C_ij (9)");
  v.number("c2", c2, Bound::non_negative(), "heading-difference weight of C_ij (9)");
  v.number("c3", c3, Bound::non_negative(), "m/s^2, position-coordination gain (21)");
  v.number("c4", c4, Bound::non_negative(), "1/s, alignment / local-following gain (21)");
  v.number("c5", c5, Bound::non_negative(), "evasion gain (22): m/s^2 (evasion_form unit) or 1/s (velocity)");
  v.number("c6", c6, Bound::non_negative(), "1/s^2, navigation position gain (23)");
  v.number("c7", c7, Bound::non_negative(), "1/s, navigation velocity gain (23)");
  v.number("window_margin_deg", window_margin_deg, Bound::between(0, 90),
           "deg, margin added to the collision-cone half-angle (A10)");
  v.choice("position_form", position_form, kPositionFormNames,
           "A2: g(r) = d/r - (d/r)^3 (scaled), 1/r - 1/r^3 (raw, as printed), 1/r - d^2/r^3 (per_metre)");
  v.choice("position_direction", position_direction, kPositionDirectionNames,
           "A1: g(r) times the unit vector n_ij (unit) or times q_j - q_i (offset)");
  v.flag("alignment_normalise", alignment_normalise, "A3: average the alignment term over the neighbours");
  v.choice("index_form", index_form, kIndexFormNames,
           "A4: velocity part of C_ij: c2|e_i - e_j| (norm), c2(1 - e_i.e_j), -c2 e_i.e_j (minus_dot)");
  v.choice("threshold_form", threshold_form, kThresholdFormNames,
           "A5: C* = exp(-alpha phi) (exp_neg), exp(alpha phi), exp(alpha (1 - phi))");
  v.flag("local_order_includes_self", local_order_includes_self, "A6: the local order phi_i counts UAV i itself");
  v.choice("lof_scope", lof_scope, kLofScopeNames,
           "A7: local-following only near an obstacle (near), everywhere, or only behind evading neighbours");
  v.choice("evasion_direction", evasion_direction, kEvasionDirectionNames,
           "A8: the evasion vector points toward the desired (tangent) point, or away from it as printed");
  v.choice("c_r_policy", c_r_policy, kRotationPolicyNames,
           "A9: rotation direction: nearest tangent, or always clockwise / counter-clockwise");
  v.flag("c_r_latch", c_r_latch, "A9: keep c_r per (UAV, obstacle) while that obstacle stays predicted");
  v.number("c_r_latch_max_turn_deg", c_r_latch_max_turn_deg, Bound::between(0, 180),
           "deg, a latched c_r is kept only while its tangent turns the tested velocity by at most this; beyond, the "
           "nearest tangent is taken and latched (180: always kept)");
  v.choice("geometry", geometry, kPredictionGeometryNames,
           "A14: G1 scope (predict within the virtual zone, cone tangent to the obstacle) or G2 "
           "virtual_zone (predict while sensed, cone tangent to the virtual zone)");
  v.choice("prediction", prediction, kPredictionVelocityNames,
           "Decision 5: test the heading, or the velocity relative to the obstacle's estimated velocity");
  v.choice("inside_policy", inside_policy, kInsidePolicyNames,
           "A14: inside the tangent circle, escape (half-angle pi/2) or none (no prediction)");
  v.choice("evasion_form", evasion_form, kEvasionFormNames,
           "A11: f_obs = c5 e(theta) (unit) or c5 (V e(theta) - p_h) (velocity)");
  v.choice("evasion_frame", evasion_frame, kEvasionFrameNames,
           "turn the own velocity (ground) or the velocity relative to the obstacle (obstacle) to the tangent");
  v.flag("evader_excludes_alignment", evader_excludes_alignment,
         "A12: while evading, the neighbour term is the position term only");
  v.flag("evasion_priority", evasion_priority,
         "safe profile: while evading, the position term keeps only the repulsion of neighbours closer than d, "
         "so the attraction of the flock cannot outweigh f_obs");
  v.flag("vertical_extent", vertical_extent,
         "read each obstacle estimate as a prism between its estimated bottom and top: one whose span, grown by "
         "obstacle_clearance, does not reach the UAV's altitude is not evaded (false: every estimate is a tall "
         "cylinder, A13)");
  v.choice("zone_reference", zone_reference, kZoneReferenceNames,
           "Decision 3: virtual zone = estimated radius + obstacle_clearance (surface) or R_d (centre)");
  v.choice("interaction", interaction, kInteractionNames,
           "alignment, cohesion and local following from every neighbour within R (metric, the paper) or from "
           "the topological_neighbours nearest within R (topological); separation from every one closer than d");
  v.integer("topological_neighbours", topological_neighbours, Bound::between(1, kMaxTopologicalNeighbours),
            "k of the topological interaction (starlings: 6-7, Ballerini et al. 2008)");
  safety_filter.visit(v);
}

std::unique_ptr<Controller> StarlingParams::make(const ControllerContext& context) const {
  return with_safety_filter(std::make_unique<StarlingController>(*this, context), safety_filter, context);
}

}  // namespace starling
