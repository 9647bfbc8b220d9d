#pragma once
// Parameters of the starling-inspired controller (docs/SPEC.md §3-§4 and
// Table 1). Every ambiguity of SPEC.md §10 that concerns this controller is
// a named key, and the two presets of Decision 1 set them as a whole:
//
//   literal    (profile F of SPEC.md §11): the paper as printed where the print is
//              unambiguous, plus what is needed to run at all;
//   calibrated (profile C, the default): G2 geometry, velocity-form evasion with
//              c5 = 2, evaders drop alignment, c_r latched per obstacle, and the
//              relative-velocity collision cone (Decision 5);
//   safe       calibrated, plus evasion_priority, c5 = 6 and the topological
//              interaction (docs/MODEL.md, "The safe profile").
//
// Individual keys override the preset (the loader applies the profile first).
// Default-constructed parameters equal the calibrated profile.

#include <array>
#include <string_view>
#include <vector>

#include "starling/control/controller_params.hpp"
#include "starling/control/safety_filter.hpp"

namespace starling {

/// A2: the radial gain g(r) of the position term (3).
enum class PositionForm { scaled, raw, per_metre };
inline constexpr std::array<std::string_view, 3> kPositionFormNames = {"scaled", "raw", "per_metre"};

/// A1: direction factor of the position term (3): unit n_ij or the raw offset q_j - q_i.
enum class PositionDirection { unit, offset };
inline constexpr std::array<std::string_view, 2> kPositionDirectionNames = {"unit", "offset"};

/// A4: the velocity part of the evaluation index C_ij (9).
enum class IndexForm { norm, one_minus_cos, minus_dot };
inline constexpr std::array<std::string_view, 3> kIndexFormNames = {"norm", "one_minus_cos", "minus_dot"};

/// A5: the threshold C* of (11).
enum class ThresholdForm { exp_neg, exp_pos, exp_one_minus };
inline constexpr std::array<std::string_view, 3> kThresholdFormNames = {"exp_neg", "exp_pos", "exp_one_minus"};

/// A7: where local-following may switch beta to 0.
enum class LofScope { near, everywhere, evading_leader_only };
inline constexpr std::array<std::string_view, 3> kLofScopeNames = {"near", "everywhere", "evading_leader_only"};

/// A8: the evasion vector (8) points toward the desired point or away from it.
enum class EvasionDirection { toward, away };
inline constexpr std::array<std::string_view, 2> kEvasionDirectionNames = {"toward", "away"};

/// A9: how the rotation direction c_r (5) is chosen.
enum class RotationPolicy { nearest, fixed_cw, fixed_ccw };
inline constexpr std::array<std::string_view, 3> kRotationPolicyNames = {"nearest", "fixed_cw", "fixed_ccw"};

/// A14: when collision prediction runs and which circle the cone is tangent to.
enum class PredictionGeometry { scope, virtual_zone };
inline constexpr std::array<std::string_view, 2> kPredictionGeometryNames = {"scope", "virtual_zone"};

/// Decision 5: the velocity tested against the collision cone.
enum class PredictionVelocity { heading, relative_velocity };
inline constexpr std::array<std::string_view, 2> kPredictionVelocityNames = {"heading", "relative_velocity"};

/// A14 (G2): what happens when the UAV is already inside the tangent circle.
enum class InsidePolicy { escape, none };
inline constexpr std::array<std::string_view, 2> kInsidePolicyNames = {"escape", "none"};

/// A11: the form of the obstacle term (22).
enum class EvasionForm { unit, velocity };
inline constexpr std::array<std::string_view, 2> kEvasionFormNames = {"unit", "velocity"};

/// Frame in which the turn to the tangent is made (with a moving obstacle):
/// the UAV's own velocity (ground) or its velocity relative to the obstacle.
enum class EvasionFrame { ground, obstacle };
inline constexpr std::array<std::string_view, 2> kEvasionFrameNames = {"ground", "obstacle"};

/// Decision 3: the virtual zone as a clearance from the estimated surface, or
/// the paper's fixed radius R_d about the centre.
enum class ZoneReference { surface, centre };
inline constexpr std::array<std::string_view, 2> kZoneReferenceNames = {"surface", "centre"};

/// Which neighbours align and attract: every one within R (metric, the
/// paper) or the k nearest within R (topological, as real starlings do).
/// Separation always comes from every neighbour closer than d.
enum class Interaction { metric, topological };
inline constexpr std::array<std::string_view, 2> kInteractionNames = {"metric", "topological"};

struct StarlingParams final : ControllerParams {
  // Table 1 gains and distances.
  double R = 15.0;                  ///< m, neighbour radius of (1), 3-D distance
  double d = 5.0;                   ///< m, desired inter-UAV spacing
  double R_d = 15.0;                ///< m, desired UAV-obstacle centre distance (zone_reference: centre)
  double obstacle_clearance = 5.0;  ///< m, virtual zone = estimated radius + this (zone_reference: surface)
  double alpha = 2.5;               ///< -, sensitivity of the threshold C*
  double c1 = 0.5;                  ///< m, distance weight of C_ij
  double c2 = 2.0;                  ///< -, heading-difference weight of C_ij
  double c3 = 1.0;                  ///< m/s^2, position gain
  double c4 = 4.0;                  ///< 1/s, alignment / following gain
  double c5 = 2.0;                  ///< m/s^2 (unit form) or 1/s (velocity form), evasion gain
  double c6 = 1.0;                  ///< 1/s^2, navigation position gain
  double c7 = 2.0;                  ///< 1/s, navigation velocity gain
  double window_margin_deg = 0.0;   ///< deg, added to the cone half-angle (A10)

  // Ambiguity switches (SPEC.md §10).
  PositionForm position_form = PositionForm::scaled;
  PositionDirection position_direction = PositionDirection::unit;
  bool alignment_normalise = true;            ///< A3
  IndexForm index_form = IndexForm::norm;
  ThresholdForm threshold_form = ThresholdForm::exp_neg;
  bool local_order_includes_self = true;      ///< A6
  LofScope lof_scope = LofScope::near;
  EvasionDirection evasion_direction = EvasionDirection::toward;
  RotationPolicy c_r_policy = RotationPolicy::nearest;
  bool c_r_latch = true;                      ///< A9: keep c_r per obstacle while it stays predicted
  double c_r_latch_max_turn_deg = 180.0;      ///< deg, a latched c_r whose tangent turns the tested velocity further gives way
  PredictionGeometry geometry = PredictionGeometry::virtual_zone;
  PredictionVelocity prediction = PredictionVelocity::relative_velocity;
  InsidePolicy inside_policy = InsidePolicy::escape;
  EvasionForm evasion_form = EvasionForm::velocity;
  EvasionFrame evasion_frame = EvasionFrame::obstacle;
  bool evader_excludes_alignment = true;      ///< A12
  bool evasion_priority = false;              ///< safe profile: an evader keeps only the repulsion of the position term
  bool vertical_extent = false;               ///< safe profile: one estimate clear of the UAV's altitude is not evaded
  ZoneReference zone_reference = ZoneReference::surface;
  Interaction interaction = Interaction::metric;  ///< topological in the safe profile
  int topological_neighbours = 7;                 ///< k of the topological interaction
  SafetyFilterParams safety_filter;               ///< on in the safe profile

  std::string_view type() const override { return "starling"; }
  std::unique_ptr<ControllerParams> clone() const override { return std::make_unique<StarlingParams>(*this); }
  std::vector<std::string_view> profiles() const override { return {"calibrated", "literal", "safe"}; }
  void apply_profile(std::string_view profile) override;
  void visit(ParamVisitor& v) override;
  std::unique_ptr<Controller> make(const ControllerContext& context) const override;
};

}  // namespace starling
