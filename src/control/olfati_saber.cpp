// The Olfati-Saber + APF baseline, docs/SPEC.md §5; A-labels are the ambiguities of SPEC.md §10.
#include "starling/control/olfati_saber.hpp"

#include "starling/control/beta_agent.hpp"

namespace starling {

void OlfatiSaberParams::visit(ParamVisitor& v) {
  v.number("lattice_d", lattice_d, Bound::positive(), "m, alpha-lattice spacing d");
  v.number("lattice_r", lattice_r, Bound::positive(), "m, alpha interaction range r (1.2 d; A15)");
  v.number("obstacle_d", obstacle_d, Bound::positive(), "m, beta-agent spacing d' from the obstacle surface (A16)");
  v.number("obstacle_r", obstacle_r, Bound::positive(), "m, beta interaction range r' (1.2 d')");
  v.number("epsilon", epsilon, Bound::positive(), "1/m, sigma-norm parameter");
  v.number("h_alpha", h_alpha, {0.0, 1.0, true, true}, "bump-function plateau of the lattice, in (0, 1)");
  v.number("h_beta", h_beta, {0.0, 1.0, true, true}, "bump-function plateau of the obstacle term, in (0, 1)");
  v.number("a", a, Bound::positive(), "action function phi, 0 < a <= b");
  v.number("b", b, Bound::positive(), "action function phi, 0 < a <= b");
  v.number("c1_alpha", c1_alpha, Bound::non_negative(), "lattice gradient gain");
  v.number("c2_alpha", c2_alpha, Bound::non_negative(), "1/s, lattice velocity-consensus gain");
  v.number("c1_beta", c1_beta, Bound::non_negative(), "obstacle gradient gain");
  v.number("c2_beta", c2_beta, Bound::non_negative(), "1/s, obstacle velocity gain");
  v.number("c1_gamma", c1_gamma, Bound::non_negative(), "navigation position gain (1/s^2 linear, m/s^2 sigma1)");
  v.number("c2_gamma", c2_gamma, Bound::non_negative(), "1/s, navigation velocity gain");
  v.choice("gamma_form", gamma_form, kGammaFormNames,
           "A16: u_gamma = -c1 (q - q_L) - c2 (p - p_L) (linear) or -c1 sigma_1(q - q_L) - c2 (p - p_L) (sigma1)");
  safety_filter.visit(v);
}

std::unique_ptr<Controller> OlfatiSaberParams::make(const ControllerContext& context) const {
  return with_safety_filter(std::make_unique<OlfatiSaberController>(*this), safety_filter, context);
}

Decision OlfatiSaberController::decide(const DecisionInput& in, ControllerMemory&) const {  // stateless
  OlfatiSaberTerms terms;
  return decide(in, terms);
}

Decision OlfatiSaberController::decide(const DecisionInput& in, OlfatiSaberTerms& t) const {
  const Vec3& q = in.self.q;
  const Vec3& p = in.self.p;
  const double eps = action_.eps;

  // alpha-lattice over N_alpha = {j : |q_j - q_i| < r}.
  for (const NeighbourBroadcast& n : in.neighbours) {
    const Vec3 off = n.q - q;
    if (off.norm() >= p_.lattice_r) continue;
    const double z = os::sigma_norm(off, eps);
    t.u_alpha += p_.c1_alpha * os::phi_alpha(z, action_) * os::sigma_gradient(off, eps);
    t.u_alpha += p_.c2_alpha * os::bump(z / action_.r_alpha, action_.h_alpha) * (n.p - p);
  }

  // beta-agents on every perceived obstacle, N_beta = {k : |q_hat - q_i| < r'}.
  for (const ObstacleEstimate& o : in.obstacles) {
    const auto beta = os::project_on_cylinder(q, p, o.center, o.radius, o.velocity);
    if (!beta) continue;
    const Vec3 off = beta->q - q;
    if (off.norm() >= p_.obstacle_r) continue;
    ++t.beta_neighbours;
    const double z = os::sigma_norm(off, eps);
    t.u_beta += p_.c1_beta * os::phi_beta(z, action_) * os::sigma_gradient(off, eps);
    t.u_beta += p_.c2_beta * os::bump(z / action_.d_beta, action_.h_beta) * (beta->p - p);
  }

  // gamma-agent: the virtual leader.
  const Vec3 e = q - in.leader.q;
  t.u_gamma = -(p_.gamma_form == GammaForm::linear ? Vec3(p_.c1_gamma * e) : Vec3(p_.c1_gamma * os::sigma_1(e))) -
              p_.c2_gamma * (p - in.leader.p);

  Decision d;
  d.u = t.u_alpha + t.u_beta + t.u_gamma;
  d.mode = t.beta_neighbours > 0 ? Mode::evasion : Mode::collective;
  return d;
}

}  // namespace starling
