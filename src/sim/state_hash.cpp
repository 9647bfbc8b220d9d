// The State hash: XXH3 over every field, field by field (never raw struct
// bytes, which would read padding), doubles by their bit pattern, containers
// with their sizes and never their capacity. The field list is State::visit's
// and, inside perception, the visit_state of each sensing type.

#include <xxhash.h>

#include <array>
#include <bit>
#include <type_traits>

#include "starling/sim/state.hpp"

namespace starling {

namespace {

class Hasher {
 public:
  Hasher() : state_(XXH3_createState()) { XXH3_64bits_reset(state_); }
  ~Hasher() { XXH3_freeState(state_); }
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;

  std::uint64_t digest() {
    flush();
    return XXH3_64bits_digest(state_);
  }

  /// The visitor's call: the name only documents the field.
  template <class T>
  void operator()(const char*, const T& value) {
    add(value);
  }

 private:
  void word(std::uint64_t w) {
    buffer_[used_++] = w;
    if (used_ == buffer_.size()) flush();
  }
  void flush() {
    XXH3_64bits_update(state_, buffer_.data(), used_ * sizeof(std::uint64_t));
    used_ = 0;
  }

  template <class T>
    requires std::is_integral_v<T> || std::is_enum_v<T>
  void add(T v) {
    if constexpr (std::is_enum_v<T>) word(static_cast<std::uint64_t>(static_cast<std::underlying_type_t<T>>(v)));
    else word(static_cast<std::uint64_t>(v));
  }
  void add(double v) { word(std::bit_cast<std::uint64_t>(v)); }
  template <class Derived>
  void add(const Eigen::MatrixBase<Derived>& m) {
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c) add(static_cast<double>(m(r, c)));
  }
  template <class T>
  void add(const std::vector<T>& v) {
    word(v.size());
    for (const T& x : v) add(x);
  }
  template <class T, std::size_t N>
  void add(const std::array<T, N>& a) {
    for (const T& x : a) add(x);
  }
  template <class A, class B>
  void add(const std::pair<A, B>& p) {
    add(p.first), add(p.second);
  }

  void add(const UavState& u) { add(u.position), add(u.psi), add(u.V), add(u.hdot); }
  void add(const LeaderState& l) { add(l.ref.q), add(l.ref.p), add(l.stopped); }
  void add(const ObstacleEstimate& e) {
    add(e.track_id), add(e.center), add(e.radius), add(e.velocity), add(e.distance), add(e.bearing), add(e.hits);
    add(e.bottom), add(e.top);
  }
  void add(const SensorReading& r) { add(r.time), add(r.origin), add(r.heading), add(r.ranges); }
  void add(const Perception& p) { p.visit_state(*this); }
  void add(const ReadingDelay& d) { d.visit_state(*this); }
  void add(const PerceptionTotals& t) {
    add(t.readings), add(t.returns), add(t.dropped_returns), add(t.tracks_confirmed), add(t.tracks_dropped);
    add(t.track_manoeuvres);
  }
  void add(const ControllerMemory& m) { add(m.rotation.entries()); }
  void add(const NeighbourBroadcast& b) { add(b.id), add(b.q), add(b.p), add(b.mode); }
  void add(const RadioRound& r) { add(r.step), add(r.sent), add(r.broadcasts), add(r.heard); }
  void add(const RadioHeld& h) { add(h.state), add(h.sent); }
  void add(const RadioTotals& t) { add(t.broadcasts), add(t.in_range), add(t.received), add(t.lost); }
  void add(const GnssError& e) { add(e.own), add(e.common); }
  void add(const FaultTotals& f) { add(f.applied), add(f.radio), add(f.sensor), add(f.stop); }
  void add(const LimitCounts& l) { add(l.turn_rate), add(l.speed), add(l.climb); }
  void add(const Metrics& m) {
    add(m.t), add(m.order), add(m.safety), add(m.tracking_error), add(m.altitude_error);
    add(m.min_obstacle_clearance), add(m.min_uav_distance), add(m.obstacle_contacts), add(m.uav_contacts);
    add(m.virtual_zone_uavs), add(m.evading), add(m.following);
  }
  void add(const ContactReport& c) { add(c.obstacle_pairs), add(c.uav_pairs), add(c.in_zone); }

  XXH3_state_t* state_;
  std::array<std::uint64_t, 512> buffer_{};
  std::size_t used_ = 0;
};

}  // namespace

std::uint64_t state_hash(const State& state) {
  Hasher h;
  State::visit(state, h);
  return h.digest();
}

std::vector<std::pair<const char*, std::uint64_t>> state_field_hashes(const State& state) {
  std::vector<std::pair<const char*, std::uint64_t>> out;
  State::visit(state, [&](const char* name, const auto& field) {
    Hasher h;
    h(name, field);
    out.emplace_back(name, h.digest());
  });
  return out;
}

}  // namespace starling
