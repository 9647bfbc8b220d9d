#include "starling/sensing/tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <cmath>

namespace starling {

bool SensorView::reaches(const Vec2& center, double radius) const { return (center - origin).norm() - radius <= range; }

bool SensorView::sees(const Vec2& center, double radius) const {
  if (!reaches(center, radius)) return false;
  const Vec2 d = center - origin;
  const double dist = d.norm();
  // From inside an obstacle rays see none of it (they leave through back
  // faces): not seeing it there is no evidence that it has gone.
  if (dist <= radius) return false;
  if (half_fov >= kPi) return true;
  const double off = std::fabs(wrap_angle(std::atan2(d.y(), d.x()) - heading));
  return off - std::asin(std::min(1.0, radius / dist)) <= half_fov;
}

TrackerParams TrackerParams::from(const SensorConfig& c) {
  TrackerParams p;
  p.confirm_hits = c.confirm_hits;
  p.confirm_window = c.confirm_window;
  p.delete_misses = c.delete_misses;
  p.accel_noise = c.track_accel_noise;
  // A fitted centre is good to a few centimetres on exact hits and degrades
  // with range noise; the 5 cm floor also covers the tessellation.
  p.fit_sigma = 0.05 + c.range_noise + c.mesh_tolerance;
  p.memory = c.track_memory;
  p.manoeuvre_sigma = c.track_manoeuvre_sigma;
  // The fixed sigma above counts the range noise once, whatever the arc; a few
  // noisy hits on a short arc fit a centre that is off by far more, most of
  // all along the bearing (a static cylinder 13.5 m away read 12 m/s under
  // 3 cm of noise: TrackFitCovariance). With the fit's own covariance that
  // part comes from where the hits lie, and the floor keeps the rest.
  p.fit_floor = 0.05 + c.mesh_tolerance;
  if (c.track_fit_covariance) {
    const double hit_sigma = std::max(c.range_noise, c.track_fit_hit_sigma);
    p.fit_range_variance = hit_sigma * hit_sigma;
  }
  return p;
}

namespace {

/// Initial velocity uncertainty of a new filter, m/s: obstacles as fast as a UAV.
constexpr double kInitialSpeedSigma = 15.0;
/// Gate slack beyond the circles' radii, m: a track whose velocity is not
/// known yet still catches an obstacle that moved between readings.
constexpr double kGateSlack = 1.0;

/// A face's motion is seen only along its normal; links at a corner may jump
/// from one face to the next: a link whose normal is more than this angle off
/// the track's starts the face filter afresh (cosine of 30 deg).
constexpr double kFaceTurnCos = 0.8660254037844387;
/// m, added to the fit sigma for a link's offset along its face normal: a
/// link's centroid lies on the face, but near a corner or a face's end its
/// hits may include the next face's.
constexpr double kFaceSlack = 0.1;

/// Velocity sigma added at a filter restart, m/s: a manoeuvre may change the
/// velocity by as much as an obstacle's speed.
constexpr double kManoeuvreSpeedSigma = kInitialSpeedSigma;

/// Readings among the last n (n <= 32) in which the track was associated.
int hits_in_last(std::uint32_t history, int n) {
  const std::uint32_t mask = n >= 32 ? ~0u : (1u << n) - 1u;
  return std::popcount(history & mask);
}

}  // namespace

VerticalExtent Tracker::Track::extent() const {
  VerticalExtent x = extents[0];
  for (const VerticalExtent& e : extents) x = {std::min(x.bottom, e.bottom), std::max(x.top, e.top)};
  return x;
}

void Tracker::predict(Track& track, double t) const {
  const double dt = t - track.time;
  if (dt <= 0.0) return;
  // One axis of continuous white-noise acceleration of spectral density q:
  // the (position, velocity) transition and noise, shared by both filters.
  const double q = params_.accel_noise * params_.accel_noise;
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity(), Q;
  F(0, 1) = dt;
  Q << q * dt * dt * dt / 3.0, q * dt * dt / 2.0, q * dt * dt / 2.0, q * dt;
  if (track.filtered) {
    // State (x, y, vx, vy): each axis is the 1-D model.
    Eigen::Matrix4d F4 = Eigen::Matrix4d::Identity(), Q4 = Eigen::Matrix4d::Zero();
    for (int axis = 0; axis < 2; ++axis)
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
          F4(axis + 2 * r, axis + 2 * c) = F(r, c);
          Q4(axis + 2 * r, axis + 2 * c) = Q(r, c);
        }
    track.x = F4 * track.x;
    track.P = F4 * track.P * F4.transpose() + Q4;
  }
  if (track.face) {
    track.f = F * track.f;
    track.Pf = F * track.Pf * F.transpose() + Q;
  }
  track.center += track.velocity() * dt;
  if (track.shape_from_fit) track.center = track.x.head<2>();
  track.time = t;
}

bool Tracker::manoeuvred(double squared_mahalanobis) {
  // The first fit beyond the gate restarts: waiting for a second one in a row
  // (against outliers) cost static_and_dynamic's safe profile 100 -> 92
  // zone-free seeds in ideal conditions and 70 -> 48 under the realistic
  // preset (docs/MODEL.md, Tracking).
  const double gate = params_.manoeuvre_sigma;
  if (gate <= 0.0 || squared_mahalanobis <= gate * gate) return false;
  ++counts_.manoeuvres;
  return true;
}

void Tracker::absorb(Track& track, const ClusterMeasurement& m, double t) {
  track.hits = m.hits;
  track.last_seen = t;
  std::copy_backward(track.extents.begin(), track.extents.end() - 1, track.extents.end());
  track.extents[0] = {m.bottom, m.top};
  if (!m.circle.fitted) {
    // An extent circle is the best description of what was seen, but its
    // centre moves with the viewpoint: it never feeds the velocity.
    track.center = m.circle.center;
    track.radius = m.circle.radius;
    track.shape_from_fit = false;
    if (m.face_normal != Vec2::Zero()) absorb_face(track, m);
    return;
  }
  const double r2 = params_.fit_sigma * params_.fit_sigma;
  Eigen::Matrix2d R = r2 * Eigen::Matrix2d::Identity();
  if (params_.fit_range_variance > 0.0)
    R = params_.fit_floor * params_.fit_floor * Eigen::Matrix2d::Identity() +
        params_.fit_range_variance * m.circle.center_spread;
  if (!track.filtered) {
    track.filtered = true;
    track.x << m.circle.center, 0.0, 0.0;
    track.P.setZero();
    track.P.topLeftCorner<2, 2>() = R;
    track.P.bottomRightCorner<2, 2>() = kInitialSpeedSigma * kInitialSpeedSigma * Eigen::Matrix2d::Identity();
  } else {
    const Eigen::Matrix2d S_inverse = (track.P.topLeftCorner<2, 2>() + R).inverse();
    const Eigen::Vector2d innovation = m.circle.center - track.x.head<2>();
    if (manoeuvred(innovation.dot(S_inverse * innovation))) {
      // A constant-velocity filter would take the step for noise and follow
      // a reversal over about half a second: start again at the measurement,
      // the velocity kept but loose, so the next fit measures the new one.
      // A centre that jumped (a cluster that split) is not read as motion:
      // the restart moves the position, not the velocity.
      track.x.head<2>() = m.circle.center;
      track.P.topLeftCorner<2, 2>() = R;
      track.P.topRightCorner<2, 2>().setZero();
      track.P.bottomLeftCorner<2, 2>().setZero();
      track.P.bottomRightCorner<2, 2>() += kManoeuvreSpeedSigma * kManoeuvreSpeedSigma * Eigen::Matrix2d::Identity();
    } else {
      const Eigen::Matrix<double, 4, 2> K = track.P.leftCols<2>() * S_inverse;
      track.x += K * innovation;
      track.P -= K * track.P.topRows<2>();
      track.P = 0.5 * (track.P + track.P.transpose());  // keep it symmetric against round-off
    }
  }
  ++track.fits;
  track.fitted_radius += (m.circle.radius - track.fitted_radius) / std::min(track.fits, 10);
  track.center = track.x.head<2>();
  track.radius = track.fitted_radius;
  track.shape_from_fit = true;
}

void Tracker::absorb_face(Track& track, const ClusterMeasurement& m) {
  // A link's centroid lies on its face wherever along the face the link
  // falls, so its offset along the face normal moves only if the face does
  // (not as the viewpoint slides along a static wall): a 1-D filter of that
  // offset gives the face's normal velocity; along the face nothing is seen.
  const double r2 = (params_.fit_sigma + kFaceSlack) * (params_.fit_sigma + kFaceSlack);
  if (!track.face || track.face_normal.dot(m.face_normal) < kFaceTurnCos) {
    track.face = true;
    track.face_normal = m.face_normal;
    track.f << m.face_normal.dot(m.circle.center), 0.0;
    track.Pf = Eigen::Vector2d(r2, kInitialSpeedSigma * kInitialSpeedSigma).asDiagonal();
    return;
  }
  const double innovation = track.face_normal.dot(m.circle.center) - track.f(0);
  if (manoeuvred(innovation * innovation / (track.Pf(0, 0) + r2))) {
    track.f(0) += innovation;
    track.Pf = Eigen::Vector2d(r2, track.Pf(1, 1) + kManoeuvreSpeedSigma * kManoeuvreSpeedSigma).asDiagonal();
    return;
  }
  const Eigen::Vector2d K = track.Pf.col(0) / (track.Pf(0, 0) + r2);
  track.f += K * innovation;
  track.Pf -= K * track.Pf.row(0);
  track.Pf = 0.5 * (track.Pf + track.Pf.transpose());
}

bool Tracker::expired(const Track& track, const SensorView& view) const {
  if (!view.reaches(track.center, track.radius)) return true;
  if (view.time - track.last_seen > params_.memory) return true;
  if (track.confirmed) return track.misses >= params_.delete_misses;
  // Tentative: dropped once M of N can no longer be reached.
  const int window = std::min(track.readings, params_.confirm_window);
  const int missed = window - hits_in_last(track.history, window);
  return missed > params_.confirm_window - params_.confirm_hits;
}

void Tracker::update(const SensorView& view, std::span<const ClusterMeasurement> clusters) {
  const double t = view.time;
  for (Track& track : tracks_) predict(track, t);

  // Gated nearest neighbour: every (track, cluster) pair whose centres are
  // closer than the larger radius plus slack and three sigma of the
  // prediction, taken greedily by distance (ties by track, then cluster).
  pairs_.clear();
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const Track& track = tracks_[k];
    const double sigma = track.filtered ? std::sqrt(track.P(0, 0) + track.P(1, 1)) : 0.0;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      const double d = (clusters[c].circle.center - track.center).norm();
      const double gate = std::max(track.radius, clusters[c].circle.radius) + kGateSlack + 3.0 * sigma;
      if (d <= gate) pairs_.push_back({d, static_cast<int>(k), static_cast<int>(c)});
    }
  }
  std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) {
    if (a.cost != b.cost) return a.cost < b.cost;
    return a.track != b.track ? a.track < b.track : a.cluster < b.cluster;
  });
  assigned_track_.assign(tracks_.size(), -1);
  assigned_cluster_.assign(clusters.size(), -1);
  for (const Pair& p : pairs_) {
    if (assigned_track_[static_cast<std::size_t>(p.track)] >= 0 || assigned_cluster_[static_cast<std::size_t>(p.cluster)] >= 0)
      continue;
    assigned_track_[static_cast<std::size_t>(p.track)] = p.cluster;
    assigned_cluster_[static_cast<std::size_t>(p.cluster)] = p.track;
  }

  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    Track& track = tracks_[k];
    track.history <<= 1;
    ++track.readings;
    const int c = assigned_track_[k];
    if (c >= 0) {
      track.history |= 1u;
      track.misses = 0;
      absorb(track, clusters[static_cast<std::size_t>(c)], t);
    } else if (view.sees(track.center, track.radius)) {
      ++track.misses;
    }
  }
  // Drop, then confirm; ids ascend, so the list stays sorted.
  std::erase_if(tracks_, [&](const Track& track) {
    const bool gone = expired(track, view);
    if (gone && track.confirmed) ++counts_.dropped;
    return gone;
  });
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (assigned_cluster_[c] >= 0) continue;
    Track track;
    track.id = next_id_++;
    track.time = t;
    track.history = 1u;
    track.readings = 1;
    absorb(track, clusters[c], t);
    track.extents.fill(track.extents[0]);  // no earlier readings: the first one in every slot
    tracks_.push_back(track);
  }
  for (Track& track : tracks_) {
    if (track.confirmed) continue;
    if (hits_in_last(track.history, params_.confirm_window) >= params_.confirm_hits) {
      track.confirmed = true;
      ++counts_.confirmed;
    }
  }
}

void Tracker::reported_at(double t, std::vector<ObstacleEstimate>& out) const {
  out.clear();
  for (const Track& track : tracks_) {
    if (!track.confirmed) continue;
    ObstacleEstimate e;
    e.track_id = track.id;
    e.center = track.center + track.velocity() * (t - track.time);
    e.radius = track.radius;
    e.velocity = track.velocity();
    e.hits = track.hits;
    const VerticalExtent x = track.extent();
    e.bottom = x.bottom;
    e.top = x.top;
    out.push_back(e);
  }
}

}  // namespace starling
