#pragma once
// The baseline: Olfati-Saber (2006) Algorithm 3 flocking (SPEC.md §5): an
// alpha-lattice among the neighbours, beta-agents on the perceived obstacle
// surfaces (a potential-field repulsion, the paper's "APF"), and gamma-agent
// navigation toward the same virtual leader as the starling controller:
//   u_i = sum_j [c1a phi_alpha(|q_j - q_i|_s) n_ij + c2a a_ij (p_j - p_i)]
//       + sum_k [c1b phi_beta(|q_k - q_i|_s) n_ik + c2b b_ik (p_k - p_i)] + u_gamma.
// Parameters: SPEC.md §5.4 (A15, A16). Stateless; the recorded mode is evasion
// while any beta-neighbour exists, else collective.

#include <array>
#include <cmath>
#include <string_view>

#include "starling/control/controller_params.hpp"
#include "starling/control/safety_filter.hpp"
#include "starling/control/sigma_norm.hpp"

namespace starling {

/// A16: form of the gamma (navigation) term.
enum class GammaForm { linear, sigma1 };
inline constexpr std::array<std::string_view, 2> kGammaFormNames = {"linear", "sigma1"};

struct OlfatiSaberParams final : ControllerParams {
  double lattice_d = 5.0;    ///< m, alpha-lattice spacing d
  double lattice_r = 6.0;    ///< m, alpha interaction range r = 1.2 d (A15)
  double obstacle_d = 5.0;   ///< m, beta spacing d' from the obstacle surface (A16)
  double obstacle_r = 6.0;   ///< m, beta interaction range r' = 1.2 d'
  double epsilon = 0.1;      ///< 1/m, sigma-norm parameter
  double h_alpha = 0.2;      ///< -, bump of the lattice
  double h_beta = 0.9;       ///< -, bump of the obstacle repulsion
  double a = 5.0;            ///< -, action function, 0 < a <= b
  double b = 5.0;
  double c1_alpha = 1.0;     ///< m/s^2 per action unit, lattice gradient gain
  double c2_alpha = 2.0;     ///< 1/s, lattice consensus gain
  double c1_beta = 4.5;      ///< obstacle gradient gain
  double c2_beta = 2.0 * std::sqrt(4.5);  ///< 1/s, obstacle damping gain
  double c1_gamma = 1.0;     ///< 1/s^2 (linear) or m/s^2 (sigma1), navigation position gain
  double c2_gamma = 2.0;     ///< 1/s, navigation velocity gain
  GammaForm gamma_form = GammaForm::linear;
  SafetyFilterParams safety_filter;  ///< off by default: the baseline as published

  std::string_view type() const override { return "olfati_saber"; }
  std::unique_ptr<ControllerParams> clone() const override { return std::make_unique<OlfatiSaberParams>(*this); }
  void visit(ParamVisitor& v) override;
  std::unique_ptr<Controller> make(const ControllerContext& context) const override;
  os::ActionParams action_params() const {
    return os::ActionParams::make(epsilon, a, b, h_alpha, h_beta, lattice_d, lattice_r, obstacle_d);
  }
};

/// The three parts of u_i, for tests and diagnostics.
struct OlfatiSaberTerms {
  Vec3 u_alpha = Vec3::Zero();
  Vec3 u_beta = Vec3::Zero();
  Vec3 u_gamma = Vec3::Zero();
  int beta_neighbours = 0;
};

class OlfatiSaberController final : public Controller {
 public:
  explicit OlfatiSaberController(const OlfatiSaberParams& p) : p_(p), action_(p.action_params()) {}
  using Controller::decide;
  Decision decide(const DecisionInput& in, ControllerMemory& memory) const override;
  Decision decide(const DecisionInput& in, OlfatiSaberTerms& terms) const;

 private:
  OlfatiSaberParams p_;
  os::ActionParams action_;
};

}  // namespace starling
