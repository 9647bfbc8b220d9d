#include "starling/leader/virtual_leader.hpp"

#include <muParser.h>

#include "starling/common/errors.hpp"

namespace starling {

struct LeaderVelocity::Impl {
  std::array<LeaderAxis, 3> axes;
  // muParser evaluates through a pointer to its variable; one parser per axis.
  mutable double t = 0.0;
  mutable std::array<mu::Parser, 3> parsers;
};

std::string LeaderVelocity::check_expression(const std::string& expression) {
  try {
    mu::Parser p;
    double t = 0.0;
    p.DefineVar("t", &t);
    p.SetExpr(expression);
    const double v = p.Eval();  // parses; unknown names raise here
    if (!std::isfinite(v)) return "evaluates to a non-finite value at t = 0";
    return "";
  } catch (const mu::Parser::exception_type& e) {
    return e.GetMsg();
  }
}

LeaderVelocity::LeaderVelocity(const std::array<LeaderAxis, 3>& axes) : impl_(std::make_unique<Impl>()) {
  impl_->axes = axes;
  for (int k = 0; k < 3; ++k) {
    if (!axes[k].is_expression) continue;
    std::string why = check_expression(axes[k].expression);
    if (!why.empty()) throw InputError("expression '" + axes[k].expression + "': " + why);
    impl_->parsers[k].DefineVar("t", &impl_->t);
    impl_->parsers[k].SetExpr(axes[k].expression);
  }
}

LeaderVelocity::~LeaderVelocity() = default;

Vec3 LeaderVelocity::at(double t) const {
  Vec3 v;
  impl_->t = t;
  for (int k = 0; k < 3; ++k)
    v[k] = impl_->axes[k].is_expression ? impl_->parsers[k].Eval() : impl_->axes[k].value;
  return v;
}

VirtualLeader::VirtualLeader(const LeaderConfig& config) : config_(config), velocity_(config.velocity) {}

LeaderState VirtualLeader::initial() const {
  LeaderState s;
  s.ref.q = config_.start;
  s.ref.p = velocity_.at(0.0);
  if (config_.stop_at) {
    for (int k = 0; k < 3; ++k)
      if (s.ref.q[k] == (*config_.stop_at)[k]) {
        s.stopped[k] = true;
        s.ref.p[k] = 0.0;
      }
  }
  return s;
}

void VirtualLeader::advance(LeaderState& state, double t, double dt) const {
  LeaderReference& ref = state.ref;
  std::array<bool, 3>& stopped = state.stopped;
  const Vec3 v0 = velocity_.at(t), vm = velocity_.at(t + 0.5 * dt), v1 = velocity_.at(t + dt);
  for (int k = 0; k < 3; ++k) {
    if (stopped[k]) continue;
    const bool constant = !config_.velocity[k].is_expression;
    const double before = ref.q[k];
    // Constant components are evaluated in closed form so no rounding accumulates.
    double after = constant ? config_.start[k] + v0[k] * (t + dt)
                            : before + dt / 6.0 * (v0[k] + 4.0 * vm[k] + v1[k]);
    if (config_.stop_at) {
      const double s = (*config_.stop_at)[k];
      if ((before - s) * (after - s) <= 0.0 && after != before) {  // reached or crossed this step
        after = s;
        stopped[k] = true;
      }
    }
    ref.q[k] = after;
    ref.p[k] = stopped[k] ? 0.0 : v1[k];
  }
}

}  // namespace starling
