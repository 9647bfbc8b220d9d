// The gatekeeper safety filter, docs/MODEL.md "The safety filter".
#include "starling/control/safety_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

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
  v.choice("safety_filter_motion", motion, kFilterMotionNames,
           "where an estimate is expected over the horizon: moved on by its estimated velocity, (swept) anywhere "
           "between standing still and there, or (reversing) there or as far back");
  v.flag("safety_filter_within_fan", within_fan,
         "near an obstacle bounded vertically, climb and descend no more steeply than the sensor's top and bottom "
         "rings look");
  v.flag("safety_filter_neighbours", neighbours,
         "keep clear of the other UAVs too, each moving on at its broadcast velocity (docs/MODEL.md, The safety "
         "filter)");
  v.number("safety_filter_neighbour_margin", neighbour_margin, Bound::non_negative(),
           "m, kept between two bodies when safety_filter_neighbours is on");
}

namespace {

/// m, from position q to the prism of estimate o moved on by its velocity
/// for `t` seconds (its circle between its bottom and top; the horizontal
/// distance where those are open); `swept`: to the nearest of the prisms
/// moved on for any time in [0, t]; `reversing`: moved on or back.
double prism_distance(const ObstacleEstimate& o, const Vec3& q, double t, FilterMotion motion) {
  const Vec2 travel = t * o.velocity;
  Vec2 centre = o.center + travel;
  if (motion != FilterMotion::estimated) {
    const double length2 = travel.squaredNorm();
    const double back = motion == FilterMotion::reversing ? -1.0 : 0.0;
    const double along = length2 > 0.0 ? std::clamp((q.head<2>() - o.center).dot(travel) / length2, back, 1.0) : 0.0;
    centre = o.center + along * travel;
  }
  const double across = (q.head<2>() - centre).norm() - o.radius;
  const double up = o.vertical_gap(q.z());
  return across > 0.0 && up > 0.0 ? std::hypot(across, up) : std::max(across, up);
}

/// m, between the centres of position q and UAV b moved on by its broadcast velocity for t.
double uav_distance(const NeighbourBroadcast& b, const Vec3& q, double t) { return (q - (b.q + t * b.p)).norm(); }

/// Clearance of position q at time t to every estimate in reach and the
/// ground: the smallest distance less `inflate` (body + margin); and to every
/// UAV in reach, less `around.uav_inflate`.
double clearance(const Surroundings& around, const Vec3& q, double t, double inflate) {
  double c = q.z() - around.ground - inflate;
  around.obstacles.for_each(
      [&](const ObstacleEstimate& o) { c = std::min(c, prism_distance(o, q, t, around.motion) - inflate); });
  around.uavs.for_each(
      [&](const NeighbourBroadcast& b) { c = std::min(c, uav_distance(b, q, t) - around.uav_inflate); });
  return c;
}

bool bounded(const ObstacleEstimate& o) { return std::isfinite(o.bottom) || std::isfinite(o.top); }

UavState own_state(const DecisionInput& in) { return {in.self.q, in.self.psi, in.self.V, in.self.hdot}; }

}  // namespace

SafetyFilter::SafetyFilter(const SafetyFilterParams& params, const VehicleParams& vehicle, double dt,
                           std::optional<double> ground, double sensor_elevation)
    : p_(params),
      vehicle_(vehicle),
      dt_(dt),
      rollout_dt_(dt * std::max(1.0, std::round(kRolloutStep / dt))),
      inflate_(vehicle.body_radius + params.margin),
      climb_reach_(std::max(vehicle.climb_max, -vehicle.glide_min)),
      // A single ring looks only level, a sensor that sees all round bounds nothing:
      // no limit either way (with one ring nothing above or below is ever seen).
      fan_slope_(params.within_fan && sensor_elevation > 0.0 && sensor_elevation < 0.5 * kPi
                     ? std::tan(sensor_elevation)
                     : std::numeric_limits<double>::infinity()),
      ground_(ground) {}

Vec3 SafetyFilter::within_fan(const DecisionInput& in, Vec3 u) const {
  if (!std::isfinite(fan_slope_)) return u;
  // u_z is the climb rate's rate: the climb rate after one step is hdot + u_z dt.
  const double steepest = fan_slope_ * in.self.p.head<2>().norm();
  u.z() = std::clamp(u.z(), (-steepest - in.self.hdot) / dt_, (steepest - in.self.hdot) / dt_);
  return u;
}

Vec3 SafetyFilter::backup_command(const UavState& s, double heading, const Backup& backup, double dt) const {
  const Vec2 ahead(std::cos(s.psi), std::sin(s.psi));
  const Vec2 left(-ahead.y(), ahead.x());
  const double limit = vehicle_.n_max * vehicle_.g;
  // Heading hold: the turn that reaches `heading` in one step of dt, which
  // the kinematics clip to the turn-rate limit.
  const double across = backup.circle ? std::copysign(limit, backup.turn)
                                      : std::clamp(s.V * wrap_angle(heading - s.psi) / dt, -limit, limit);
  const Vec2 u = (backup.fast ? p_.accel : -p_.accel) * ahead + across * left;
  // The vertical channel is a double integrator (u_z is the climb rate's
  // rate): reach the climb rate asked for in one step, at most at `accel`.
  double climb_rate = s.hdot;
  switch (backup.vertical) {
    case VerticalBackup::keep: break;
    case VerticalBackup::level: climb_rate = 0.0; break;
    case VerticalBackup::climb: climb_rate = vehicle_.climb_max; break;
    case VerticalBackup::descend: climb_rate = vehicle_.glide_min; break;
  }
  return {u.x(), u.y(), std::clamp((climb_rate - s.hdot) / dt, -p_.accel, p_.accel)};
}

bool SafetyFilter::reachable(const DecisionInput& in, const ObstacleEstimate& o) const {
  // The last rollout step ends before horizon + rollout_dt_ (the first step
  // is dt_ <= rollout_dt_); a UAV moves at most v_max horizontally and
  // climb_reach_ vertically, the estimate at its velocity.
  const double horizon = p_.horizon + rollout_dt_;
  const double across = (in.self.q.head<2>() - o.center).norm() - o.radius - inflate_;
  return across <= (vehicle_.v_max + o.velocity.norm()) * horizon &&
         o.vertical_gap(in.self.q.z()) - inflate_ <= climb_reach_ * horizon;
}

bool SafetyFilter::reachable(const DecisionInput& in, const NeighbourBroadcast& b) const {
  const double horizon = p_.horizon + rollout_dt_;
  // In 3-D: the UAV's fastest is v_max across and climb_reach_ up or down.
  const double apart = (in.self.q - b.q).norm() - 2.0 * vehicle_.body_radius - p_.neighbour_margin;
  return apart <= (std::hypot(vehicle_.v_max, climb_reach_) + b.p.norm()) * horizon;
}

Rollout SafetyFilter::start(const Surroundings& around, const Vec3* first) const {
  Rollout r{around.self, 0.0, std::numeric_limits<double>::infinity()};
  if (first) fly(around, r, *first, dt_);
  return r;
}

void SafetyFilter::fly(const Surroundings& around, Rollout& r, const Vec3& u, double dt) const {
  r.state = integrate(r.state, solve_instruction(r.state, u, vehicle_), vehicle_, dt);
  r.t += dt;
  r.worst = std::min(r.worst, clearance(around, r.state.position, r.t, inflate_));
}

double SafetyFilter::backup_clearance(const Surroundings& around, Rollout r, const Backup& backup,
                                      double give_up) const {
  const double heading = r.state.psi + backup.turn;
  while (r.t < p_.horizon && r.worst > give_up)
    fly(around, r, backup_command(r.state, heading, backup, rollout_dt_), rollout_dt_);
  return r.worst;
}

BackupChoice SafetyFilter::choose_backup(const Surroundings& around, const Vec3& u, const Vec3* first, double floor,
                                         VerticalBackup away) const {
  // Preference: least change first, on the side u turns to first.
  const double psi = around.self.psi;
  const double across = -std::sin(psi) * u.x() + std::cos(psi) * u.y();
  const double side = across < 0.0 ? -1.0 : 1.0;
  const double q = kPi / 4.0;
  const std::array<double, 8> turns = {0.0, side * q, side * 2 * q, -side * q, -side * 2 * q, side * 3 * q,
                                       -side * 3 * q, side * kPi};
  // Vertically: level off, then climb or descend away, then the other way;
  // only the climb rate held when altitude cannot matter.
  const VerticalBackup toward = away == VerticalBackup::climb ? VerticalBackup::descend : VerticalBackup::climb;
  const std::array<VerticalBackup, 3> verticals = {VerticalBackup::level, away, toward};
  const std::span<const VerticalBackup> tried = away == VerticalBackup::keep
                                                   ? std::span<const VerticalBackup>(&away, 1)
                                                   : std::span<const VerticalBackup>(verticals);
  const Rollout from = start(around, first);  // every backup starts where `first` leaves the UAV
  BackupChoice best{{}, -std::numeric_limits<double>::infinity(), false};
  const auto consider = [&](Backup b) {
    for (VerticalBackup v : tried) {
      b.vertical = v;
      // The best so far is unsafe (else it was returned): a backup that
      // falls to its clearance can no longer be chosen, so stop flying it.
      const double c = backup_clearance(around, from, b, best.clearance);
      if (c > best.clearance) best = {b, c, c >= floor};
      if (best.safe) return true;
    }
    return false;
  };
  for (double turn : turns)
    for (bool fast : {true, false})
      if (consider({turn, false, fast})) return best;
  for (double turn : {side, -side})
    if (consider({turn, true, false})) return best;
  return best;
}

SafetyFilter::GateChoice SafetyFilter::gate(const Surroundings& around, const Vec3& u, VerticalBackup away) const {
  // u is kept while it leaves a backup that is safe, or, inside the margin
  // already, one that gets no worse (a UAV must be able to leave). When no
  // backup is safe now either, the one that gets closest is flown if it
  // does better than u followed by any backup.
  const double floor = std::min(0.0, clearance(around, around.self.position, 0.0, inflate_));
  const BackupChoice after_u = choose_backup(around, u, &u, floor, away);
  if (after_u.safe) return {false, {}, true};
  const BackupChoice now = choose_backup(around, u, nullptr, floor, away);
  return {now.safe || now.clearance > after_u.clearance, now.backup, now.safe};
}

Vec3 SafetyFilter::filter(const DecisionInput& in, const Vec3& commanded, FilterVerdict* verdict) const {
  FilterVerdict v;
  // Nothing within what the UAV and the obstacles can close in one horizon:
  // keep u. Among what is within it, the nearest estimate bounded vertically
  // decides which way a backup climbs or descends first.
  Surroundings around;
  around.self = own_state(in);
  around.obstacles.all = in.obstacles;
  around.motion = p_.motion;
  VerticalBackup away = VerticalBackup::keep;
  bool bounded_in_reach = false;
  double nearest = std::numeric_limits<double>::infinity();
  for (const ObstacleEstimate& o : in.obstacles) {
    if (!reachable(in, o)) continue;
    around.obstacles.add(o);
    if (!bounded(o)) continue;
    bounded_in_reach = true;
    const double gap = std::max((in.self.q.head<2>() - o.center).norm() - o.radius, o.vertical_gap(in.self.q.z()));
    if (gap >= nearest) continue;
    nearest = gap;
    // Below the middle of its span (or under an obstacle open above): descend.
    const double middle = std::isfinite(o.bottom) && std::isfinite(o.top) ? 0.5 * (o.bottom + o.top)
                          : std::isfinite(o.bottom)                       ? std::numeric_limits<double>::infinity()
                                                                          : -std::numeric_limits<double>::infinity();
    away = in.self.q.z() < middle ? VerticalBackup::descend : VerticalBackup::climb;
  }
  if (p_.neighbours) {
    around.uavs.all = in.neighbours;
    around.uav_inflate = 2.0 * vehicle_.body_radius + p_.neighbour_margin;
    for (const NeighbourBroadcast& b : in.neighbours)
      if (reachable(in, b)) around.uavs.add(b);
  }
  // The ground is a top below every UAV: in reach, it is the nearest bounded surface when
  // nothing bounded is nearer.
  if (ground_ && in.self.q.z() - *ground_ - inflate_ <= climb_reach_ * (p_.horizon + rollout_dt_)) {
    around.ground = *ground_;
    if (in.self.q.z() - *ground_ < nearest) away = VerticalBackup::climb;
  }
  v.in_reach = !around.obstacles.empty() || !around.uavs.empty() || std::isfinite(around.ground);
  v.vertical = away != VerticalBackup::keep;
  // Near an obstacle bounded vertically, where no ray looks no estimate can warn
  // of the rest of it: the command is kept within the fan before it is checked;
  // the backups stay free to use the vehicle's whole climb and glide.
  const Vec3 u = bounded_in_reach ? within_fan(in, commanded) : commanded;
  Vec3 flown = u;
  if (v.in_reach) {
    GateChoice g = gate(around, u, away);
    // The other UAVs are never traded for obstacle safety within a decision:
    // when no backup keeps clear of both, the filter decides as if they were
    // not there.
    const bool obstacles_in_reach = !around.obstacles.empty() || std::isfinite(around.ground);
    if (!g.safe && !around.uavs.empty() && obstacles_in_reach) {
      around.uavs.clear();
      g = gate(around, u, away);
    }
    if (g.replace) {
      v.kept = false;
      v.backup = g.backup;
      const Vec3 c = backup_command(around.self, in.self.psi + g.backup.turn, g.backup, dt_);
      flown = {c.x(), c.y(), g.backup.vertical == VerticalBackup::keep ? u.z() : c.z()};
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
                                               const ControllerContext& context) {
  if (!params.enabled) return inner;
  return std::make_unique<SafetyFilteredController>(
      std::move(inner),
      SafetyFilter(params, context.vehicle, context.dt, context.ground_height, context.sensor_elevation));
}

}  // namespace starling
