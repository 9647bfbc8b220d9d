"""Controllers written in Python: the `external` controller and what it is told."""

import numpy as np
import pytest

import starling
from conftest import cli_run, scenario_path

C6, C7 = 1.0, 2.0  # leader_tracking's defaults (src/control/leader_tracking.hpp)


def leader_tracking(observations):
    """u = -c6 (q - q_L) - c7 (p - p_L) from each UAV's own estimate and the leader reference."""
    q = np.array([o["q"] for o in observations])
    p = np.array([o["p"] for o in observations])
    q_l = np.array([o["leader"]["q"] for o in observations])
    p_l = np.array([o["leader"]["p"] for o in observations])
    return -C6 * (q - q_l) - C7 * (p - p_l)


def test_python_leader_tracking_reproduces_the_built_in_controller(tmp_path):
    # The whole dynamic_threat scenario (40 s), realistic conditions: GNSS error and wind
    # make the estimated state differ from the truth, so only the estimate reproduces it.
    cli_run("dynamic_threat", tmp_path / "cli", "--controller", "leader_tracking", "--conditions", "realistic",
            "--threads", "1")
    scenario = starling.load_scenario(scenario_path("dynamic_threat"), {"conditions": "realistic"})
    sim = starling.Simulation(scenario, controller="external")
    sim.record(str(tmp_path / "py"))
    while not sim.done:
        sim.set_commands(leader_tracking(sim.observations()))
        sim.step()
    sim.run()
    a, b = starling.read_run(tmp_path / "cli"), starling.read_run(tmp_path / "py")
    assert len(a.trajectory) == len(b.trajectory) == 50 * 401
    assert a.trajectory.t.iloc[-1] == 40.0
    for c in ("x", "y", "h"):
        assert np.max(np.abs(a.trajectory[c].to_numpy() - b.trajectory[c].to_numpy())) <= 1e-9, c


def test_observations_hold_only_what_a_uav_knows():
    # Realistic conditions: the estimate carries GNSS error, so it is not the true state.
    sim = starling.Simulation(starling.load_scenario(scenario_path("dynamic_threat"),
                                                     {"conditions": "realistic", "swarm.count": 8}),
                              controller="external")
    sim.step(40)
    obs = sim.observations()
    assert len(obs) == 8
    o = obs[3]
    assert set(o) == {"id", "t", "active", "q", "p", "V", "psi", "hdot", "leader", "neighbours", "obstacles"}
    assert set(o["neighbours"]) == {"id", "q", "p", "mode"}
    assert set(o["obstacles"]) == {"track_id", "center", "radius", "velocity", "distance", "bearing", "hits",
                                   "bottom", "top"}
    assert o["id"] == 3 and o["t"] == sim.t and o["active"]
    true = sim.state()
    truth = np.array([true["x"][3], true["y"][3], true["h"][3]])
    assert o["q"].shape == (3,) and not np.array_equal(o["q"], truth)
    assert np.linalg.norm(o["q"] - truth) < 20.0
    assert 3 not in o["neighbours"]["id"]
    assert o["neighbours"]["q"].shape == (len(o["neighbours"]["id"]), 3)


def test_obstacle_estimates_come_from_perception():
    sim = starling.Simulation(starling.load_scenario(scenario_path("obstacle_dense"), {"duration": 10}),
                              controller="external")
    seen = 0
    while not sim.done and not seen:
        sim.step(20)
        seen = sum(len(o["obstacles"]["track_id"]) for o in sim.observations())
    assert seen > 0
    est = next(o["obstacles"] for o in sim.observations() if len(o["obstacles"]["track_id"]))
    assert est["center"].shape[1] == 2 and (est["radius"] > 0).all() and (est["hits"] > 0).all()
    # The paper's cylinders reach from -50 to 400 m: nothing bounds them within the rays' reach.
    assert np.isneginf(est["bottom"]).all() and np.isposinf(est["top"]).all()


def test_commands_go_through_the_vehicle_limits():
    scenario = starling.load_scenario(scenario_path("dynamic_threat"), {"swarm.count": 4, "duration": 2})
    sim = starling.Simulation(scenario, controller="external")
    sim.set_commands(np.tile([1e6, 0.0, 1e6], (4, 1)))  # far beyond any limit
    sim.step(80)
    s = sim.state()
    assert (s["V"] <= 15.0 + 1e-12).all() and (s["hdot"] <= 5.0 + 1e-12).all()
    assert (sim.commands() == np.tile([1e6, 0.0, 1e6], (4, 1))).all()


def test_set_commands_refuses_a_wrong_shape_or_another_controller():
    sim = starling.Simulation(starling.load_scenario(scenario_path("dynamic_threat"), {"swarm.count": 4}),
                              controller="external")
    with pytest.raises(ValueError, match=r"shape \(4, 3\)"):
        sim.set_commands(np.zeros((3, 3)))
    builtin = starling.Simulation(starling.load_scenario(scenario_path("dynamic_threat"), {"swarm.count": 4}))
    with pytest.raises(ValueError, match="controller=\"external\""):
        builtin.set_commands(np.zeros((4, 3)))


def test_a_non_finite_command_is_a_simulation_fault(tmp_path):
    sim = starling.Simulation(starling.load_scenario(scenario_path("dynamic_threat"), {"swarm.count": 4}),
                              controller="external")
    u = np.zeros((4, 3))
    u[2, 0] = np.nan
    sim.set_commands(u)
    with pytest.raises(starling.SimulationFault, match="UAV 2"):
        sim.step()
    assert sim.done
    summary = sim.run(out=None)
    assert summary["status"] == "fault" and "UAV 2" in summary["message"]
