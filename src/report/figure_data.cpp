#include "starling/report/figure_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "starling/common/math.hpp"
#include "starling/common/number_format.hpp"
#include "starling/record/atomic_file.hpp"

namespace starling::report {

namespace {

constexpr int kCircleVertices = 64;
constexpr int kSweptCopies3d = 4;  ///< surfaces drawn along a moving obstacle's path in 3-D

/// Builds one data file line by line.
class DataText {
 public:
  DataText& operator<<(double v) {
    if (!line_start_) text_ += ' ';
    if (std::isfinite(v))
      append_double(text_, v);
    else
      text_ += "NaN";
    line_start_ = false;
    return *this;
  }
  void end_line() {
    text_ += '\n';
    line_start_ = true;
  }
  void blank() { end_line(); }
  const std::string& str() const { return text_; }

 private:
  std::string text_;
  bool line_start_ = true;
};

void save(const std::filesystem::path& dir, const std::string& tag, const char* kind, const DataText& d) {
  write_file_atomically(dir / (tag + "_" + kind + ".dat"), d.str());
}

/// Unwraps recorded headings (rad) so consecutive samples never jump by more than pi.
std::vector<double> unwrap(const std::vector<double>& psi) {
  std::vector<double> out(psi.size());
  for (std::size_t k = 0; k < psi.size(); ++k) out[k] = k == 0 ? psi[0] : out[k - 1] + wrap_angle(psi[k] - psi[k - 1]);
  return out;
}

/// Leader heading (rad), unwrapped; held through samples where it does not move horizontally.
std::vector<double> leader_heading(const LeaderTrack& l) {
  std::vector<double> raw(l.t.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < raw.size(); ++k)
    if (std::hypot(l.vx[k], l.vy[k]) > 1e-9) raw[k] = std::atan2(l.vy[k], l.vx[k]);
  // Hold the last defined heading forward, then back-fill the start.
  double last = std::numeric_limits<double>::quiet_NaN();
  for (double& v : raw) std::isfinite(v) ? void(last = v) : void(v = last);
  last = 0.0;
  for (auto it = raw.rbegin(); it != raw.rend(); ++it) std::isfinite(*it) ? void(last = *it) : void(*it = last);
  return unwrap(raw);
}

/// A mesh obstacle as the figures draw it: its bounding box (c moves to the box's middle).
ObstacleSpec as_drawn(const ObstacleSpec& o, Vec3& c) {
  if (o.shape != ShapeType::mesh) return o;
  ObstacleSpec box = o;
  box.shape = ShapeType::box;
  box.size = o.mesh->hi - o.mesh->lo;
  c += 0.5 * (o.mesh->lo + o.mesh->hi);
  return box;
}

/// Outline of an obstacle's horizontal footprint, grown by `grow` m, centred at c.
std::vector<Vec2> footprint(const ObstacleSpec& shape, Vec3 c, double grow) {
  const ObstacleSpec o = as_drawn(shape, c);
  std::vector<Vec2> p;
  if (o.shape == ShapeType::box) {
    const double hx = o.size.x() / 2 + grow, hy = o.size.y() / 2 + grow;
    p = {{c.x() - hx, c.y() - hy}, {c.x() + hx, c.y() - hy}, {c.x() + hx, c.y() + hy}, {c.x() - hx, c.y() + hy}};
  } else {
    const double r = o.radius + grow;
    for (int k = 0; k < kCircleVertices; ++k) {
      const double a = 2 * kPi * k / kCircleVertices;
      p.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
    }
  }
  p.push_back(p.front());  // closed
  return p;
}

void add_polygon(DataText& d, const std::vector<Vec2>& p) {
  for (const Vec2& v : p) (d << v.x() << v.y()).end_line();
  d.blank();
}

/// Centre positions along the run, dense enough that consecutive footprints overlap.
std::vector<Vec3> swept_centres(const ObstacleSpec& o, const std::vector<double>& times) {
  Vec3 unused = Vec3::Zero();
  const ObstacleSpec d = as_drawn(o, unused);
  const double step = 0.25 * (d.shape == ShapeType::box ? std::min(d.size.x(), d.size.y()) : 2 * d.radius);
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const Vec3 c = o.center_at(times[k]);
    if (k > 0) {
      const Vec3 prev = o.center_at(times[k - 1]);
      const int pieces = static_cast<int>(std::ceil((c - prev).norm() / step));
      for (int j = 1; j < pieces; ++j)
        out.push_back(o.center_at(times[k - 1] + (times[k] - times[k - 1]) * j / pieces));
    }
    out.push_back(c);
  }
  return out;
}

/// A surface vertex; outside the plotted x-y range it is written undefined, so pm3d
/// drops the quadrangles there instead of drawing past the axes.
void vertex(DataText& d, double x, double y, double z, const Extent& e) {
  if (x < e.x0 || x > e.x1 || y < e.y0 || y > e.y1) x = y = z = std::numeric_limits<double>::quiet_NaN();
  (d << x << y << z).end_line();
}

/// One obstacle surface as pm3d scans (single blank line between scans), cut to the extent's z band.
void add_surface(DataText& d, const ObstacleSpec& shape, Vec3 c, const Extent& e) {
  const ObstacleSpec o = as_drawn(shape, c);
  const double z0 = e.z0, z1 = e.z1;
  if (o.shape == ShapeType::cylinder) {
    const double lo = std::max(o.z_min + (c.z() - o.center.z()), z0),
                 hi = std::min(o.z_max + (c.z() - o.center.z()), z1);
    if (lo >= hi) return;
    for (double z : {lo, hi}) {
      for (int k = 0; k <= kCircleVertices / 2; ++k) {
        const double a = 2 * kPi * k / (kCircleVertices / 2);
        vertex(d, c.x() + o.radius * std::cos(a), c.y() + o.radius * std::sin(a), z, e);
      }
      d.blank();
    }
  } else if (o.shape == ShapeType::sphere) {
    constexpr int lat = 12, lon = 24;
    for (int i = 0; i <= lat; ++i) {
      const double el = -kPi / 2 + kPi * i / lat;
      for (int k = 0; k <= lon; ++k) {
        const double az = 2 * kPi * k / lon;
        vertex(d, c.x() + o.radius * std::cos(el) * std::cos(az), c.y() + o.radius * std::cos(el) * std::sin(az),
               std::clamp(c.z() + o.radius * std::sin(el), z0, z1), e);
      }
      d.blank();
    }
  } else {
    const Vec3 h = o.size / 2;
    const double lo = std::max(c.z() - h.z(), z0), hi = std::min(c.z() + h.z(), z1);
    if (lo >= hi) return;
    const double xs[] = {-1, 1, 1, -1, -1}, ys[] = {-1, -1, 1, 1, -1};
    for (double z : {lo, hi}) {  // the four sides as one ring
      for (int k = 0; k < 5; ++k) vertex(d, c.x() + xs[k] * h.x(), c.y() + ys[k] * h.y(), z, e);
      d.blank();
    }
    d.blank();  // new surface: the top
    for (double y : {-1.0, 1.0}) {
      for (double x : {-1.0, 1.0}) vertex(d, c.x() + x * h.x(), c.y() + y * h.y(), hi, e);
      d.blank();
    }
  }
  d.blank();  // two blank lines end a surface
}

}  // namespace

Extent flight_extent(const std::vector<const RunData*>& runs) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Extent e{inf, -inf, inf, -inf, inf, -inf};
  auto grow = [&](double x, double y, double h) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(h)) return;
    e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x);
    e.y0 = std::min(e.y0, y), e.y1 = std::max(e.y1, y);
    e.z0 = std::min(e.z0, h), e.z1 = std::max(e.z1, h);
  };
  for (const RunData* r : runs) {
    for (const UavTrack& u : r->uavs)
      for (std::size_t k = 0; k < u.t.size(); ++k) grow(u.x[k], u.y[k], u.h[k]);
    for (std::size_t k = 0; k < r->leader.t.size(); ++k) grow(r->leader.x[k], r->leader.y[k], r->leader.h[k]);
  }
  if (!(e.x0 <= e.x1)) return Extent{};
  auto pad = [](double& lo, double& hi) {
    const double p = std::max(10.0, 0.1 * (hi - lo));
    lo -= p, hi += p;
  };
  pad(e.x0, e.x1), pad(e.y0, e.y1), pad(e.z0, e.z1);
  return e;
}

bool has_moving_obstacles(const RunData& run) {
  return std::any_of(run.scenario.obstacles.begin(), run.scenario.obstacles.end(),
                     [](const ObstacleSpec& o) { return o.motion.type != MotionType::fixed; });
}

void SeriesRanges::merge(const SeriesRanges& o) {
  t1 = std::max(t1, o.t1);
  V0 = std::min(V0, o.V0), V1 = std::max(V1, o.V1);
  psi0 = std::min(psi0, o.psi0), psi1 = std::max(psi1, o.psi1);
  h0 = std::min(h0, o.h0), h1 = std::max(h1, o.h1);
  order0 = std::min(order0, o.order0);
  e_max = std::max(e_max, o.e_max);
  eh0 = std::min(eh0, o.eh0), eh1 = std::max(eh1, o.eh1);
  safety0 = std::min(safety0, o.safety0);
  clear0 = std::min(clear0, o.clear0), clear1 = std::max(clear1, o.clear1);
  uav_count = std::max(uav_count, o.uav_count);
}

namespace {

/// Range of a series' finite values; one with none leaves the defaults alone.
struct Span {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void into(double& a, double& b) const {
    if (lo <= hi) a = lo, b = hi;
  }
};

struct SeriesSpans {
  Span V, psi, h, order, e, eh, safety, clear, t;

  SeriesRanges ranges(int uav_count) const {
    SeriesRanges r;
    double unused = 0;
    t.into(unused, r.t1);
    V.into(r.V0, r.V1);
    psi.into(r.psi0, r.psi1);
    h.into(r.h0, r.h1);
    order.into(r.order0, unused);
    e.into(unused, r.e_max);
    eh.into(r.eh0, r.eh1);
    safety.into(r.safety0, unused);
    clear.into(r.clear0, r.clear1);
    r.uav_count = uav_count;
    return r;
  }
};

void write_uav_data(const RunData& run, double final_leader_psi, const std::filesystem::path& dir,
                    const std::string& tag, SeriesSpans& s) {
  DataText d;
  for (const UavTrack& u : run.uavs) {
    std::vector<double> psi = unwrap(u.psi);
    // Whole turns are arbitrary after unwrapping: end nearest the leader's heading.
    if (!psi.empty()) {
      const double shift = 2 * kPi * std::round((final_leader_psi - psi.back()) / (2 * kPi));
      for (double& p : psi) p += shift;
    }
    for (std::size_t k = 0; k < u.t.size(); ++k) {
      (d << u.t[k] << u.x[k] << u.y[k] << u.h[k] << u.V[k] << psi[k] * 180 / kPi).end_line();
      s.t.add(u.t[k]), s.V.add(u.V[k]), s.psi.add(psi[k] * 180 / kPi), s.h.add(u.h[k]);
    }
    d.blank(), d.blank();
  }
  save(dir, tag, "uav", d);
}

void write_leader_data(const RunData& run, const std::vector<double>& leader_psi, const std::filesystem::path& dir,
                       const std::string& tag, SeriesSpans& s) {
  DataText d;
  const LeaderTrack& l = run.leader;
  for (std::size_t k = 0; k < l.t.size(); ++k) {
    const double V = std::hypot(l.vx[k], l.vy[k]), psi = leader_psi[k] * 180 / kPi;
    (d << l.t[k] << l.x[k] << l.y[k] << l.h[k] << V << psi).end_line();
    s.V.add(V), s.psi.add(psi), s.h.add(l.h[k]);
  }
  save(dir, tag, "leader", d);
}

void write_metrics_data(const RunData& run, const std::filesystem::path& dir, const std::string& tag,
                        SeriesSpans& s) {
  DataText d;
  for (const Metrics& m : run.metrics) {
    s.t.add(m.t), s.order.add(m.order), s.e.add(m.tracking_error), s.eh.add(m.altitude_error);
    s.safety.add(m.safety);
    (d << m.t << m.order << m.safety << m.tracking_error << m.altitude_error
       << run.uav_count - m.evading - m.following << m.evading << m.following)
        .end_line();
  }
  save(dir, tag, "metrics", d);
}

void write_clearance_data(const RunData& run, const std::filesystem::path& dir, const std::string& tag,
                          SeriesSpans& s) {
  DataText d;
  for (const ObstacleTrack& o : run.obstacles) {
    for (std::size_t k = 0; k < o.t.size(); ++k) {
      (d << o.t[k] << o.min_clearance[k]).end_line();
      s.clear.add(o.min_clearance[k]);
    }
    d.blank(), d.blank();
  }
  save(dir, tag, "clear", d);
}

/// Footprints, zones, swept areas, paths and 3-D surfaces of the obstacles.
void write_obstacle_data(const RunData& run, const Extent& extent, const std::filesystem::path& dir,
                         const std::string& tag) {
  std::vector<double> times;  // the recorded sample times
  for (const Metrics& m : run.metrics) times.push_back(m.t);
  DataText obs, zone, swept, path, surf;
  for (const ObstacleSpec& o : run.scenario.obstacles) {
    const Vec3 c0 = o.center_at(0.0);
    add_polygon(obs, footprint(o, c0, 0.0));
    if (o.motion.type == MotionType::fixed) {
      add_polygon(zone, footprint(o, c0, run.scenario.virtual_zone_clearance));
      add_surface(surf, o, c0, extent);
      continue;
    }
    for (const Vec3& c : swept_centres(o, times)) add_polygon(swept, footprint(o, c, 0.0));
    for (double t : times) {
      const Vec3 c = o.center_at(t);
      // A cylinder's centre is mid-height, usually far outside the flight band: draw its path on the floor.
      (path << c.x() << c.y() << (o.shape == ShapeType::cylinder ? extent.z0 : c.z())).end_line();
    }
    path.blank();
    const double t_end = times.empty() ? 0.0 : times.back();
    for (int k = 0; k < kSweptCopies3d; ++k)
      add_surface(surf, o, o.center_at(t_end * k / (kSweptCopies3d - 1)), extent);
  }
  save(dir, tag, "obs_xy", obs);
  save(dir, tag, "zone_xy", zone);
  save(dir, tag, "swept_xy", swept);
  save(dir, tag, "path_xy", path);
  save(dir, tag, "obs3d", surf);
}

}  // namespace

SeriesRanges write_figure_data(const RunData& run, const Extent& extent, const std::filesystem::path& dir,
                               const std::string& tag) {
  SeriesSpans spans;
  const std::vector<double> leader_psi = leader_heading(run.leader);
  write_uav_data(run, leader_psi.empty() ? 0.0 : leader_psi.back(), dir, tag, spans);
  write_leader_data(run, leader_psi, dir, tag, spans);
  write_metrics_data(run, dir, tag, spans);
  write_clearance_data(run, dir, tag, spans);
  write_obstacle_data(run, extent, dir, tag);
  return spans.ranges(run.uav_count);
}

}  // namespace starling::report
