#include "starling/render/web_replay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "starling/common/errors.hpp"
#include "starling/common/file_text.hpp"
#include "starling/render/mesh.hpp"
#include "starling/render/recorded_run.hpp"
#include "starling/report/csv_table.hpp"
#include "starling/report/run_dir.hpp"

// Layout of the JSON (read by assets/web/view_data.js):
//   run        names and settings (scenario, controller, dt, sample period, every, ...)
//   summary    summary.json as written;  scenario_yaml  the run's resolved scenario.yaml text
//   t          kept sample times, s
//   uav        pos: Int16 (sample, uav, x/y/h) on the grid origin + (q + 32767) * step;
//              psi: Int16, psi * 32767 / pi;  V, hdot: Int16, cm/s;  mode: Uint8 (kModeNames)
//   leader     Float32 (sample, x/y/h)
//   obstacles  shape, radius, z (cylinder range), size (box), moving, and either
//              center [x, y, h] (static) or path: Float32 (sample, x/y/h) (moving)
//   metrics    t, order, safety, tracking_error, min_obstacle_clearance (null = none)
//   mesh       Float32 triangle vertices of assets/uav.obj (body frame)
// Typed arrays are little-endian bytes in base64, as every browser's typed arrays read them.

namespace starling::render {

namespace {

constexpr int kQuantSteps = 65534;  // Int16 codes -32767..32767

/// The metrics.csv columns the page plots.
const std::vector<std::string> kPlotted = {"t", "order", "safety", "tracking_error", "min_obstacle_clearance"};

double rounded(double v, double unit) { return std::isfinite(v) ? std::round(v / unit) * unit : v; }

template <class T>
std::string packed(const std::vector<T>& v) {
  return base64(v.data(), v.size() * sizeof(T));
}

std::int16_t clamp16(double v) {
  return static_cast<std::int16_t>(std::clamp(std::lround(v), -32767L, 32767L));
}

std::string read_whole(const std::filesystem::path& file) {
  if (auto text = read_file_text(file)) return std::move(*text);
  throw InputError(file.string() + ": cannot read");
}

/// The four plotted metrics, thinned to kMaxPlotPoints (a missing minimum becomes null).
nlohmann::json plot_metrics(const report::CsvTable& m) {
  const std::size_t stride = std::max<std::size_t>(1, (m.rows() + kMaxPlotPoints - 1) / kMaxPlotPoints);
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& name : kPlotted) {
    const auto& col = m.num(name);
    nlohmann::json values = nlohmann::json::array();
    for (std::size_t k = 0; k < col.size(); k += stride) values.push_back(rounded(col[k], 1e-4));
    out[name] = std::move(values);
  }
  return out;
}

/// Per-axis quantisation grid over every kept position.
struct Grid {
  std::array<double, 3> origin{}, step{};
  explicit Grid(const std::vector<double>& xyz) {
    for (int a = 0; a < 3; ++a) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t k = a; k < xyz.size(); k += 3) lo = std::min(lo, xyz[k]), hi = std::max(hi, xyz[k]);
      if (!(lo <= hi)) lo = hi = 0;
      origin[a] = lo;
      step[a] = std::max((hi - lo) / kQuantSteps, 1e-4);  // 0.1 mm at best
    }
  }
  std::int16_t code(double v, int axis) const { return clamp16((v - origin[axis]) / step[axis] - 32767.0); }
};

nlohmann::json obstacle_json(const ObstacleView& o) {
  nlohmann::json j = {{"shape", std::string(kShapeNames[static_cast<std::size_t>(o.shape)])}, {"moving", o.moving}};
  if (o.shape != ShapeType::box) j["radius"] = o.radius;
  if (o.shape == ShapeType::cylinder) j["z"] = {o.z_min, o.z_max};
  if (o.shape == ShapeType::box) j["size"] = {o.size.x(), o.size.y(), o.size.z()};
  if (o.shape == ShapeType::mesh) {  // obstacle-frame triangles about the centre
    nlohmann::json v = nlohmann::json::array(), t = nlohmann::json::array();
    for (const Vec3& p : o.mesh->vertices) v.insert(v.end(), {p.x(), p.y(), p.z()});
    for (const auto& tri : o.mesh->triangles) t.insert(t.end(), {tri[0], tri[1], tri[2]});
    j["vertices"] = std::move(v);
    j["triangles"] = std::move(t);
    j.erase("radius");
  }
  return j;
}

}  // namespace

int automatic_every(long long uav_count, long long samples) {
  const long long total = std::max(1LL, uav_count) * std::max(1LL, samples);
  return static_cast<int>(std::max(1LL, (total + kUavSampleBudget - 1) / kUavSampleBudget));
}

std::string base64(const void* data, std::size_t bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t k = 0; k < bytes; k += 3) {
    const unsigned b = (p[k] << 16) | (k + 1 < bytes ? p[k + 1] << 8 : 0) | (k + 2 < bytes ? p[k + 2] : 0);
    out += kAlphabet[(b >> 18) & 63];
    out += kAlphabet[(b >> 12) & 63];
    out += k + 1 < bytes ? kAlphabet[(b >> 6) & 63] : '=';
    out += k + 2 < bytes ? kAlphabet[b & 63] : '=';
  }
  return out;
}

namespace {

/// The recorded samples a replay keeps (every `every`-th), as the arrays the
/// viewer reads; the obstacles' descriptions come from the first kept sample.
struct ReplaySamples {
  std::vector<double> times, xyz;
  std::vector<std::int16_t> psi, speed, climb;
  std::vector<std::uint8_t> mode;
  std::vector<float> leader;
  std::vector<std::vector<float>> paths;  ///< per obstacle, its centre at each kept sample
  nlohmann::json obstacles = nlohmann::json::array();

  void add(const SceneSnapshot& s) {
    if (times.empty()) paths.resize(s.obstacles.size());
    times.push_back(rounded(s.t, 1e-6));
    for (const UavView& u : s.uavs) {
      xyz.insert(xyz.end(), {u.position.x(), u.position.y(), u.position.z()});
      psi.push_back(clamp16(u.psi * 32767.0 / kPi));
      speed.push_back(clamp16(u.V * 100.0));
      climb.push_back(clamp16(u.hdot * 100.0));
      mode.push_back(static_cast<std::uint8_t>(u.mode));
    }
    const Vec3 l = s.leader.value_or(Vec3::Zero());
    leader.insert(leader.end(), {static_cast<float>(l.x()), static_cast<float>(l.y()), static_cast<float>(l.z())});
    for (std::size_t o = 0; o < s.obstacles.size(); ++o) {
      const Vec3& c = s.obstacles[o].center;
      paths[o].insert(paths[o].end(), {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())});
    }
    if (times.size() == 1)
      for (const ObstacleView& o : s.obstacles) obstacles.push_back(obstacle_json(o));
  }

  /// Writes the arrays into the replay's JSON.
  void into(nlohmann::json& j) const {
    const Grid grid(xyz);
    std::vector<std::int16_t> pos(xyz.size());
    for (std::size_t k = 0; k < xyz.size(); ++k) pos[k] = grid.code(xyz[k], static_cast<int>(k % 3));
    j["t"] = times;
    j["uav"] = {{"origin", grid.origin}, {"step", grid.step}, {"pos", packed(pos)},  {"psi", packed(psi)},
                {"V", packed(speed)},    {"hdot", packed(climb)}, {"mode", packed(mode)}};
    j["leader"] = packed(leader);
    j["obstacles"] = obstacles;
    for (std::size_t o = 0; o < paths.size(); ++o) {
      nlohmann::json& oj = j["obstacles"][o];
      if (oj["moving"].get<bool>())
        oj["path"] = packed(paths[o]);
      else
        oj["center"] = {paths[o][0], paths[o][1], paths[o][2]};
    }
  }
};

}  // namespace

WebReplayData encode_web_replay(const std::filesystem::path& run_dir, const WebReplayOptions& options) {
  const report::RunDir dir = report::open_run_dir(run_dir);
  const TriangleMesh mesh = load_obj_mesh(options.uav_mesh);
  WebReplayData out;
  nlohmann::json& j = out.json;
  j["format"] = 1;
  j["summary"] = dir.summary;
  const report::CsvTable metrics = report::read_csv_table(dir.file("metrics.csv"), kPlotted);
  j["metrics"] = plot_metrics(metrics);
  const long long uav_count = j["summary"]["uav_count"].get<long long>();

  RecordedRun run(run_dir);
  const Scenario& sc = run.scenario();
  j["scenario_yaml"] = read_whole(run_dir / "scenario.yaml");
  // One metrics row per recorded sample: the sample count before streaming the trajectory.
  out.every = options.every > 0 ? options.every : automatic_every(uav_count, static_cast<long long>(metrics.rows()));

  ReplaySamples samples;
  SceneSnapshot s;
  for (long long k = 0; run.next(s); ++k) {
    ++out.recorded;
    if (k % out.every != 0) continue;
    if (static_cast<long long>(s.uavs.size()) != uav_count)
      throw InputError((run_dir / "summary.json").string() + ": uav_count is " + std::to_string(uav_count) +
                       " but trajectory.csv has " + std::to_string(s.uavs.size()) + " UAVs at t = " + std::to_string(s.t));
    samples.add(s);
  }
  if (samples.times.empty()) throw InputError((run_dir / "trajectory.csv").string() + ": no samples");
  out.samples = samples.times.size();
  samples.into(j);
  j["mesh"] = packed(mesh.positions);
  if (sc.ground_height) j["ground"] = *sc.ground_height;  // h of the scenario's ground plane
  j["run"] = {{"scenario", sc.name},
              {"controller", std::string(sc.controller.type())},
              {"dt", sc.dt},
              {"record_every", sc.record_every},
              {"sample_period", sc.dt * sc.record_every},
              {"duration", sc.duration},
              {"safety_margin", sc.safety_margin},
              {"body_radius", sc.vehicle.body_radius},
              {"uav_count", uav_count},
              {"every", out.every},
              {"recorded_samples", out.recorded},
              {"modes", kModeNames}};
  return out;
}

}  // namespace starling::render
