// The gatekeeper safety filter, docs/MODEL.md "The safety filter".
#include "starling/control/safety_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "starling/vehicle/fixed_wing.hpp"

namespace starling {

void SafetyFilterParams::visit(ParamVisitor& v) {
  v.flag("safety_filter", enabled,
         "keep the command only while a backup manoeuvre at the vehicle's limits could still avoid every perceived "
         "obstacle (docs/MODEL.md, The safety filter)");
  v.number("safety_filter_margin", margin, Bound::non_negative(), "m, kept between the body and an estimated surface");
  v.number("safety_filter_horizon", horizon, Bound::positive(), "s, how far ahead a backup manoeuvre is simulated");
  v.number("safety_filter_accel", accel, Bound::non_negative(),
           "m/s^2, speed change of a backup manoeuvre, toward v_min (slow) or v_max (fast)");
}

namespace {

/// Clearance of a horizontal position to every estimate moved on by its
/// velocity for `t` seconds: surface distance less `inflate` (body + margin).
double clearance(const DecisionInput& in, const Vec3& q, double t, double inflate) {
  double c = std::numeric_limits<double>::infinity();
  for (const ObstacleEstimate& o : in.obstacles) {
    const Vec2 centre = o.center + t * o.velocity;
    c = std::min(c, (q.head<2>() - centre).norm() - o.radius - inflate);
  }
  return c;
}

UavState own_state(const DecisionInput& in) { return {in.self.q, in.self.psi, in.self.V, in.self.hdot}; }

}  // namespace

SafetyFilter::SafetyFilter(const SafetyFilterParams& params, const VehicleParams& vehicle, double dt)
    : p_(params),
      vehicle_(vehicle),
      dt_(dt),
      rollout_dt_(dt * std::max(1.0, std::round(kRolloutStep / dt))),
      inflate_(vehicle.body_radius + params.margin) {}

Vec3 SafetyFilter::backup_command(const UavState& s, double heading, const Backup& backup, double dt) const {
  const Vec2 ahead(std::cos(s.psi), std::sin(s.psi));
  const Vec2 left(-ahead.y(), ahead.x());
  const double limit = vehicle_.n_max * vehicle_.g;
  // Heading hold: the turn that reaches `heading` in one step of dt, which
  // the kinematics clip to the turn-rate limit.
  const double across = backup.circle ? std::copysign(limit, backup.turn)
                                      : std::clamp(s.V * wrap_angle(heading - s.psi) / dt, -limit, limit);
  const Vec2 u = (backup.fast ? p_.accel : -p_.accel) * ahead + across * left;
  return {u.x(), u.y(), 0.0};
}

Rollout SafetyFilter::start(const DecisionInput& in, const Vec3* first) const {
  Rollout r{own_state(in), 0.0, std::numeric_limits<double>::infinity()};
  if (first) fly(in, r, Vec3(first->x(), first->y(), 0.0), dt_);
  return r;
}

void SafetyFilter::fly(const DecisionInput& in, Rollout& r, const Vec3& u, double dt) const {
  r.state = integrate(r.state, solve_instruction(r.state, u, vehicle_), vehicle_, dt);
  r.t += dt;
  r.worst = std::min(r.worst, clearance(in, r.state.position, r.t, inflate_));
}

double SafetyFilter::backup_clearance(const DecisionInput& in, Rollout r, const Backup& backup) const {
  const double heading = r.state.psi + backup.turn;
  while (r.t < p_.horizon) fly(in, r, backup_command(r.state, heading, backup, rollout_dt_), rollout_dt_);
  return r.worst;
}

BackupChoice SafetyFilter::choose_backup(const DecisionInput& in, const Vec3& u, const Vec3* first,
                                         double floor) const {
  // Preference: least change first, on the side u turns to first.
  const double across = -std::sin(in.self.psi) * u.x() + std::cos(in.self.psi) * u.y();
  const double side = across < 0.0 ? -1.0 : 1.0;
  const double q = kPi / 4.0;
  const std::array<double, 8> turns = {0.0, side * q, side * 2 * q, -side * q, -side * 2 * q, side * 3 * q,
                                       -side * 3 * q, side * kPi};
  const Rollout from = start(in, first);  // every backup starts where `first` leaves the UAV
  BackupChoice best{{}, -std::numeric_limits<double>::infinity(), false};
  const auto consider = [&](const Backup& b) {
    const double c = backup_clearance(in, from, b);
    if (c > best.clearance) best = {b, c, c >= floor};
    return best.safe;
  };
  for (double turn : turns)
    for (bool fast : {true, false})
      if (consider({turn, false, fast})) return best;
  for (double turn : {side, -side})
    if (consider({turn, true, false})) return best;
  return best;
}

Vec3 SafetyFilter::filter(const DecisionInput& in, const Vec3& u, FilterVerdict* verdict) const {
  FilterVerdict v;
  // Nothing within what the UAV and the obstacles can close in one horizon: keep u.
  v.in_reach = std::any_of(in.obstacles.begin(), in.obstacles.end(), [&](const ObstacleEstimate& o) {
    const double closing = (vehicle_.v_max + o.velocity.norm()) * (p_.horizon + dt_);
    return (in.self.q.head<2>() - o.center).norm() - o.radius - inflate_ <= closing;
  });
  Vec3 flown = u;
  if (v.in_reach) {
    // u is kept while it leaves a backup that is safe, or, inside the margin
    // already, one that gets no worse (a UAV must be able to leave). When no
    // backup is safe now either, the one that gets closest is flown if it
    // does better than u followed by any backup.
    const double floor = std::min(0.0, clearance(in, in.self.q, 0.0, inflate_));
    const BackupChoice after_u = choose_backup(in, u, &u, floor);
    if (!after_u.safe) {
      const BackupChoice now = choose_backup(in, u, nullptr, floor);
      if (now.safe || now.clearance > after_u.clearance) {
        v.kept = false;
        v.backup = now.backup;
        const Vec3 c = backup_command(own_state(in), in.self.psi + now.backup.turn, now.backup, dt_);
        flown = {c.x(), c.y(), u.z()};
      }
    }
  }
  if (verdict) *verdict = v;
  return flown;
}

namespace {

class SafetyFilteredController final : public Controller {
 public:
  SafetyFilteredController(std::unique_ptr<Controller> inner, SafetyFilter filter)
      : inner_(std::move(inner)), filter_(filter) {}
  using Controller::decide;
  Decision decide(const DecisionInput& in, ControllerMemory& memory) const override {
    Decision d = inner_->decide(in, memory);
    d.u = filter_.filter(in, d.u);
    return d;
  }

 private:
  std::unique_ptr<Controller> inner_;
  SafetyFilter filter_;
};

}  // namespace

std::unique_ptr<Controller> with_safety_filter(std::unique_ptr<Controller> inner, const SafetyFilterParams& params,
                                               const VehicleParams& vehicle, double dt) {
  if (!params.enabled) return inner;
  return std::make_unique<SafetyFilteredController>(std::move(inner), SafetyFilter(params, vehicle, dt));
}

}  // namespace starling
