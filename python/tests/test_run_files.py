"""A run from Python writes the files of the same `starling run`, byte for byte."""

import json
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import starling
from conftest import RUN_FILES, cli_run, scenario_path


def same_files(a, b):
    return {f: (a / f).read_bytes() == (b / f).read_bytes() for f in RUN_FILES}


@pytest.mark.parametrize("controller, sensor", [("olfati_saber", None), ("starling", "oracle")])
def test_run_matches_the_cli_byte_for_byte(tmp_path, controller, sensor):
    args = ["--set", "duration=2", "--controller", controller, "--seed", "5", "--threads", "1"]
    cli_run("obstacle_dense", tmp_path / "cli", *args, *(["--sensor", sensor] if sensor else []))
    scenario = starling.load_scenario(scenario_path("obstacle_dense"), {"duration": 2})
    sim = starling.Simulation(scenario, seed=5, controller=controller, sensor=sensor, threads=2)  # threads change nothing
    summary = sim.run(out=str(tmp_path / "py"))
    assert same_files(tmp_path / "cli", tmp_path / "py") == {f: True for f in RUN_FILES}
    assert summary["complete"] and summary["seed"] == 5 and summary["controller"] == controller
    assert summary["sensor"] == (sensor or "raycast")
    assert summary["steps"] == 80 and sim.done and sim.t == 2.0
    assert summary == json.loads((tmp_path / "py" / "summary.json").read_text()) == sim.summary
    with pytest.raises(RuntimeError, match="finished"):
        sim.step()


def test_ctrl_c_finishes_the_files_then_raises_keyboard_interrupt(tmp_path):
    out = tmp_path / "run"
    script = textwrap.dedent(f"""
        import starling
        sim = starling.Simulation({scenario_path("obstacle_dense")!r}, threads=1)
        print("started", flush=True)
        try:
            sim.run(out={str(out)!r})
        except KeyboardInterrupt:
            print("interrupted", flush=True)
        """)
    with subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True) as child:
        assert child.stdout.readline() == "started\n"
        time.sleep(0.5)
        child.send_signal(signal.SIGINT)
        assert child.stdout.read() == "interrupted\n" and child.wait(timeout=60) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "interrupted" and not summary["complete"] and 0 < summary["simulated_seconds"] < 40
    assert starling.read_run(out).metrics.t.iloc[-1] <= summary["simulated_seconds"]


def test_stepping_by_hand_records_the_same_run(tmp_path):
    cli_run("dynamic_threat", tmp_path / "cli", "--set", "duration=1", "--set", "swarm.count=12", "--threads", "1")
    sim = starling.Simulation(starling.load_scenario(scenario_path("dynamic_threat"),
                                                     ["duration=1", "swarm.count=12"]))
    sim.record(str(tmp_path / "py"))
    assert sim.step(7) == 7
    while not sim.done:
        sim.observations()  # sensing ahead must not change the run
        sim.step()
    assert sim.step(5) == 0
    sim.run()
    assert all(same_files(tmp_path / "cli", tmp_path / "py").values())


def test_state_is_the_trajectory_row_and_metrics_the_metrics_row(tmp_path):
    cli_run("obstacle_dense", tmp_path / "cli", "--set", "duration=0.1", "--threads", "1")
    sim = starling.Simulation(starling.load_scenario(scenario_path("obstacle_dense"), {"duration": 0.1}))
    sim.step(4)  # the sample at t = 0.1 (record_every = 4)
    run = starling.read_run(tmp_path / "cli")
    rows = run.trajectory[run.trajectory.t == sim.t]
    state = sim.state()
    assert list(state) == ["t", "id", "x", "y", "h", "psi", "V", "hdot", "mode"]
    for c in ("x", "y", "h", "psi", "V", "hdot"):
        assert (rows[c].to_numpy() == state[c]).all(), c
    assert list(rows["mode"]) == list(state["mode"])
    metrics = run.metrics.iloc[-1].to_dict()
    assert {k: float(v) for k, v in sim.metrics().items()} == {k: float(v) for k, v in metrics.items()}
    leader = run.leader.iloc[-1].to_dict()
    assert sim.leader() == leader
    obstacles = sim.obstacles()
    recorded = run.obstacles[run.obstacles.t == sim.t]
    assert (recorded["min_clearance"].to_numpy() == obstacles["min_clearance"]).all()
    assert list(recorded["shape"]) == list(obstacles["shape"])


def test_rays_are_the_last_scan_of_the_fan():
    sim = starling.Simulation(scenario_path("obstacle_dense"), threads=1)
    sim.step(40)
    rays = sim.rays(0)
    assert rays["ranges"].shape == rays["azimuth"].shape == (36 * 5,)
    assert rays["t"] <= sim.t and rays["t"] > 0
    returned = rays["ranges"][rays["ranges"] != float("inf")]
    assert ((returned >= 0) & (returned <= 15.0)).all()
    try:
        sim.rays(50)
    except IndexError as e:
        assert "expected an id 0 to 49" in str(e)
    else:
        raise AssertionError("rays(50) of 50 UAVs was accepted")
