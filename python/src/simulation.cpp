// starling.Simulation: a RunSession (the same run driver, statistics and
// recorder as `starling run`) stepped from Python, its state read into NumPy,
// and the commands of the `external` controller set from Python.

#include <pybind11/stl.h>

#include <atomic>
#include <cmath>

#include "bindings.hpp"
#include "starling/control/external.hpp"
#include "starling/record/run_recorder.hpp"
#include "starling/record/run_scenario.hpp"
#include "starling/record/session_checkpoint.hpp"
#include "starling/sim/simulation.hpp"

namespace starling::python {

namespace {

using namespace pybind11::literals;

/// Steps between checks for Ctrl-C while C++ runs without the GIL.
constexpr std::int64_t kSignalPollSteps = 64;

template <class F>
py::array_t<double> doubles(std::size_t n, F&& value) {
  py::array_t<double> a(static_cast<py::ssize_t>(n));
  auto w = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) w(static_cast<py::ssize_t>(i)) = value(i);
  return a;
}

template <class F>
py::array_t<std::int64_t> integers(std::size_t n, F&& value) {
  py::array_t<std::int64_t> a(static_cast<py::ssize_t>(n));
  auto w = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) w(static_cast<py::ssize_t>(i)) = value(i);
  return a;
}

/// n x k doubles, row i = value(i) (a Vec2 or Vec3).
template <int K, class F>
py::array_t<double> rows(std::size_t n, F&& value) {
  py::array_t<double> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(K)});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = value(i);
    for (int k = 0; k < K; ++k) w(static_cast<py::ssize_t>(i), k) = v[k];
  }
  return a;
}

py::array_t<double> vec3(const Vec3& v) {
  return doubles(3, [&](std::size_t k) { return v[static_cast<int>(k)]; });
}

/// A NumPy array of str (like the CSV's text columns).
template <class F>
py::object strings(std::size_t n, F&& value) {
  // numpy.array, looked up once (kept alive for the interpreter's lifetime on purpose).
  static const py::object* array = new py::object(py::module_::import("numpy").attr("array"));
  py::list l(n);
  for (std::size_t i = 0; i < n; ++i) l[i] = py::str(std::string(value(i)));
  return (*array)(l, "dtype"_a = "U");
}

}  // namespace

class PySimulation {
 public:
  PySimulation(const ScenarioHandle& scenario, int threads)
      : scenario_(scenario), threads_(threads), run_(std::make_unique<RunSession>(*scenario.scenario, threads)) {
    sim().keep_readings();
    external_ = dynamic_cast<ExternalController*>(&sim().controller());
  }

  Simulation& sim() { return run_->simulation(); }
  const ScenarioHandle& scenario() const { return scenario_; }
  double t() { return sim().time(); }
  std::int64_t step_index() { return sim().step_index(); }
  bool done() const { return run_->done() || run_->finished(); }
  std::size_t uav_count() { return sim().uavs().size(); }

  std::int64_t step(std::int64_t n) {
    if (n < 0) throw py::value_error("step(n): n must be >= 0, got " + std::to_string(n));
    check_open("step()");
    std::int64_t taken = 0;
    while (taken < n && !run_->done()) {
      {
        py::gil_scoped_release release;
        const std::int64_t until = std::min(n, taken + kSignalPollSteps);
        for (; taken < until && !run_->done(); ++taken) run_->step();
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return taken;
  }

  void record(const std::string& out, bool force) {
    check_open("record()");
    py::gil_scoped_release release;
    run_->record_to(out, force);
  }

  py::object run(const std::optional<std::string>& out, bool force, bool quiet) {
    check_open("run()");
    if (out) record(*out, force);
    std::atomic<bool> stop{false};
    bool interrupted = false;
    RunOptions options;
    options.quiet = quiet;
    options.threads = threads_;
    options.stop = &stop;
    RunResult result;
    {
      py::gil_scoped_release release;
      run_->on_step([&](const Simulation& s) {
        if (s.step_index() % kSignalPollSteps != 0) return;
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {
          PyErr_Clear();  // raised again below, once the run's files are finished
          interrupted = true;
          stop = true;
        }
      });
      try {
        result = run_to_end(*run_, options);
      } catch (...) {
        run_->on_step(nullptr);
        throw;
      }
      run_->on_step(nullptr);
    }
    if (interrupted) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
    summary_ = to_python(result.summary);
    return summary_;
  }

  py::object summary() const { return summary_; }

  py::dict state() {
    const auto uavs = sim().uavs();
    const auto modes = sim().modes();
    const auto flying = sim().flying();
    std::vector<std::size_t> ids;  // trajectory.csv leaves out UAVs that left the flight
    for (std::size_t i = 0; i < uavs.size(); ++i)
      if (flying[i]) ids.push_back(i);
    const std::size_t n = ids.size();
    py::dict d;
    d["t"] = sim().time();
    d["id"] = integers(n, [&](std::size_t k) { return static_cast<std::int64_t>(ids[k]); });
    d["x"] = doubles(n, [&](std::size_t k) { return uavs[ids[k]].position.x(); });
    d["y"] = doubles(n, [&](std::size_t k) { return uavs[ids[k]].position.y(); });
    d["h"] = doubles(n, [&](std::size_t k) { return uavs[ids[k]].position.z(); });
    d["psi"] = doubles(n, [&](std::size_t k) { return wrap_angle(uavs[ids[k]].psi); });
    d["V"] = doubles(n, [&](std::size_t k) { return uavs[ids[k]].V; });
    d["hdot"] = doubles(n, [&](std::size_t k) { return uavs[ids[k]].hdot; });
    d["mode"] = strings(n, [&](std::size_t k) { return kModeNames[static_cast<std::size_t>(modes[ids[k]])]; });
    return d;
  }

  py::array_t<bool> flags(std::span<const std::uint8_t> f) {
    py::array_t<bool> a(static_cast<py::ssize_t>(f.size()));
    auto w = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < f.size(); ++i) w(static_cast<py::ssize_t>(i)) = f[i] != 0;
    return a;
  }

  py::dict leader() {
    const LeaderReference& l = sim().leader();
    py::dict d;
    d["t"] = sim().time();
    d["x"] = l.q.x();
    d["y"] = l.q.y();
    d["h"] = l.q.z();
    d["vx"] = l.p.x();
    d["vy"] = l.p.y();
    d["vh"] = l.p.z();
    return d;
  }

  py::dict obstacles() {
    const auto& specs = sim().scenario().obstacles;
    std::vector<ObstacleRow> r;
    for (std::size_t k = 0; k < specs.size(); ++k) r.push_back(obstacle_row(sim(), k));
    const std::size_t n = r.size();
    py::dict d;
    d["t"] = sim().time();
    d["id"] = integers(n, [](std::size_t k) { return static_cast<std::int64_t>(k); });
    d["shape"] = strings(n, [&](std::size_t k) { return kShapeNames[static_cast<std::size_t>(specs[k].shape)]; });
    d["x"] = doubles(n, [&](std::size_t k) { return r[k].center.x(); });
    d["y"] = doubles(n, [&](std::size_t k) { return r[k].center.y(); });
    d["h"] = doubles(n, [&](std::size_t k) { return r[k].center.z(); });
    d["radius"] = doubles(n, [&](std::size_t k) { return r[k].radius; });
    d["min_clearance"] = doubles(n, [&](std::size_t k) { return r[k].min_clearance; });
    return d;
  }

  py::dict metrics() {
    const Metrics& m = sim().metrics();
    py::dict d;
    d["t"] = sim().time();  // the metrics' own t stays put once every UAV stopped; the CSV writes the step's
    d["order"] = m.order;
    d["safety"] = m.safety;
    d["tracking_error"] = m.tracking_error;
    d["altitude_error"] = m.altitude_error;
    d["min_obstacle_clearance"] = m.min_obstacle_clearance;
    d["min_uav_distance"] = m.min_uav_distance;
    d["obstacle_contacts"] = m.obstacle_contacts;
    d["uav_contacts"] = m.uav_contacts;
    d["virtual_zone_uavs"] = m.virtual_zone_uavs;
    d["evading"] = m.evading;
    d["following"] = m.following;
    return d;
  }

  py::dict rays(int uav) {
    check_uav(uav);
    const SensorReading& r = sim().reading(uav);
    const auto& fan = sim().ray_fan().rays();
    const std::size_t n = r.ranges.size();
    py::dict d;
    d["t"] = r.time;
    d["origin"] = vec3(r.origin);
    d["heading"] = r.heading;
    d["ranges"] = doubles(n, [&](std::size_t k) { return r.ranges[k]; });
    d["azimuth"] = doubles(n, [&](std::size_t k) { return fan[k].azimuth; });
    d["elevation"] = doubles(n, [&](std::size_t k) { return fan[k].elevation; });
    return d;
  }

  py::list observations() {
    check_open("observations()");
    // Sensing ahead is for the step to come; at the end there is none, and the
    // obstacle estimates stay those of the last step (the summary counts only real scans).
    if (!run_->done()) sim().sense_ahead();
    const auto flying = sim().flying();
    py::list out;
    for (std::size_t i = 0; i < uav_count(); ++i) {
      const DecisionInput in = sim().decision_input(static_cast<int>(i), inbox_);
      py::dict o;
      o["id"] = static_cast<int>(i);
      o["t"] = in.t;
      o["active"] = flying[i] != 0;
      o["q"] = vec3(in.self.q);
      o["p"] = vec3(in.self.p);
      o["V"] = in.self.V;
      o["psi"] = in.self.psi;
      o["hdot"] = in.self.hdot;
      o["leader"] = py::dict("q"_a = vec3(in.leader.q), "p"_a = vec3(in.leader.p));
      const auto& nb = in.neighbours;
      o["neighbours"] = py::dict(
          "id"_a = integers(nb.size(), [&](std::size_t k) { return static_cast<std::int64_t>(nb[k].id); }),
          "q"_a = rows<3>(nb.size(), [&](std::size_t k) { return nb[k].q; }),
          "p"_a = rows<3>(nb.size(), [&](std::size_t k) { return nb[k].p; }),
          "mode"_a = strings(nb.size(), [&](std::size_t k) { return kModeNames[static_cast<std::size_t>(nb[k].mode)]; }));
      const auto& ob = in.obstacles;
      o["obstacles"] = py::dict(
          "track_id"_a = integers(ob.size(), [&](std::size_t k) { return static_cast<std::int64_t>(ob[k].track_id); }),
          "center"_a = rows<2>(ob.size(), [&](std::size_t k) { return ob[k].center; }),
          "radius"_a = doubles(ob.size(), [&](std::size_t k) { return ob[k].radius; }),
          "velocity"_a = rows<2>(ob.size(), [&](std::size_t k) { return ob[k].velocity; }),
          "distance"_a = doubles(ob.size(), [&](std::size_t k) { return ob[k].distance; }),
          "bearing"_a = doubles(ob.size(), [&](std::size_t k) { return ob[k].bearing; }),
          "hits"_a = integers(ob.size(), [&](std::size_t k) { return static_cast<std::int64_t>(ob[k].hits); }),
          "bottom"_a = doubles(ob.size(), [&](std::size_t k) { return ob[k].bottom; }),
          "top"_a = doubles(ob.size(), [&](std::size_t k) { return ob[k].top; }));
      out.append(std::move(o));
    }
    return out;
  }

  void set_commands(const py::array_t<double, py::array::c_style | py::array::forcecast>& u) {
    if (!external_)
      throw py::value_error("set_commands(): the controller is '" + std::string(sim().scenario().controller.type()) +
                            "'; commands are taken only with controller=\"external\"");
    const std::size_t n = uav_count();
    if (u.ndim() != 2 || static_cast<std::size_t>(u.shape(0)) != n || u.shape(1) != 3) {
      std::string shape;
      for (py::ssize_t k = 0; k < u.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(u.shape(k));
      throw py::value_error("set_commands(u): expected an array of shape (" + std::to_string(n) + ", 3), got (" +
                            shape + ")");
    }
    auto r = u.unchecked<2>();
    commands_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      commands_[i] = {r(static_cast<py::ssize_t>(i), 0), r(static_cast<py::ssize_t>(i), 1), r(static_cast<py::ssize_t>(i), 2)};
    external_->set_commands(commands_);
  }

  py::object commands() {
    if (!external_) return py::none();
    const auto c = external_->commands();
    return rows<3>(c.size(), [&](std::size_t i) { return c[i]; });
  }

  void check_uav(int uav) {
    if (uav < 0 || static_cast<std::size_t>(uav) >= uav_count())
      throw py::index_error("UAV " + std::to_string(uav) + ": expected an id 0 to " + std::to_string(uav_count() - 1));
  }

  std::shared_ptr<const SessionCheckpoint> snapshot() {
    check_open("snapshot()");
    return std::make_shared<const SessionCheckpoint>(run_->checkpoint());
  }

  void restore(const SessionCheckpoint& checkpoint) {
    check_open("restore()");
    py::gil_scoped_release release;
    run_->restore(checkpoint);
  }

  std::uint64_t state_hash() { return sim().state_hash(); }

 private:
  void check_open(const char* what) const {
    if (run_->finished()) throw std::runtime_error(std::string(what) + ": the run is finished (run() was called)");
  }

  ScenarioHandle scenario_;
  int threads_;
  std::unique_ptr<RunSession> run_;
  ExternalController* external_ = nullptr;
  std::vector<NeighbourBroadcast> inbox_;
  std::vector<Vec3> commands_;
  py::object summary_ = py::none();
};

void bind_simulation(py::module_& m) {
  py::class_<SessionCheckpoint, std::shared_ptr<SessionCheckpoint>>(
      m, "SimulationState",
      "A copy of a Simulation's state and run statistics, from snapshot(); restore() puts it back")
      .def_property_readonly("step_index", [](const SessionCheckpoint& c) { return c.state.step; })
      .def_property_readonly(
          "hash", [](const SessionCheckpoint& c) { return state_hash(c.state); },
          "the state's hash (XXH3 over every field), as Simulation.state_hash() gives it")
      .def("__repr__", [](const SessionCheckpoint& c) {
        return "<starling.SimulationState at step " + std::to_string(c.state.step) + ">";
      });
  py::class_<PySimulation>(m, "_Simulation")
      .def(py::init([](const ScenarioHandle& s, int threads) {
             try {  // setting up can refuse the scenario too (a swarm that does not fit its initial box)
               return std::make_unique<PySimulation>(s, threads);
             } catch (const ScenarioError&) {
               throw;
             } catch (const InputError& e) {
               throw ScenarioError(e.what());
             }
           }),
           py::arg("scenario"), py::arg("threads") = 1)
      .def_property_readonly("scenario", &PySimulation::scenario)
      .def_property_readonly("t", &PySimulation::t)
      .def_property_readonly("step_index", &PySimulation::step_index)
      .def_property_readonly("done", &PySimulation::done)
      .def_property_readonly("uav_count", &PySimulation::uav_count)
      .def("step", &PySimulation::step, py::arg("n") = 1)
      .def("record", &PySimulation::record, py::arg("out"), py::arg("force") = false)
      .def("run", &PySimulation::run, py::arg("out") = py::none(), py::arg("force") = false, py::arg("quiet") = true)
      .def_property_readonly("summary", &PySimulation::summary)
      .def("state", &PySimulation::state)
      .def("flying", [](PySimulation& s) { return s.flags(s.sim().flying()); })
      .def("in_obstacle_zone", [](PySimulation& s) { return s.flags(s.sim().in_zone()); })
      .def("leader", &PySimulation::leader)
      .def("obstacles", &PySimulation::obstacles)
      .def("metrics", &PySimulation::metrics)
      .def("rays", &PySimulation::rays, py::arg("uav"))
      .def("observations", &PySimulation::observations)
      .def("set_commands", &PySimulation::set_commands, py::arg("u"))
      .def("commands", &PySimulation::commands)
      .def("snapshot", &PySimulation::snapshot)
      .def("restore", &PySimulation::restore, py::arg("state"))
      .def("state_hash", &PySimulation::state_hash);
}

}  // namespace starling::python
