"""load_scenario() validates as the CLI does; bad input raises ScenarioError with file and line."""

import subprocess

import pytest

import starling
from conftest import EXE, SOURCE, scenario_path

BAD = SOURCE / "tests" / "data" / "bad_scenarios"


def refusal(name):
    try:
        starling.Simulation(starling.load_scenario(f"bad_scenarios/{name}"))
    except starling.ScenarioError as e:
        return str(e)
    return "(accepted)"


def test_every_bad_scenario_is_refused_with_the_cli_message(monkeypatch):
    monkeypatch.chdir(BAD.parent)  # the .expected messages name bad_scenarios/NAME.yaml
    files = sorted(p.name for p in BAD.glob("*.yaml"))
    assert len(files) >= 30
    for name in files:
        expected = (BAD / name).with_suffix(".expected").read_text().strip()
        assert refusal(name) == expected, name


@pytest.mark.parametrize("overrides, cli_args", [
    ({"dt": 0}, ["--set", "dt=0"]),
    ({"controller.alpah": 1.5}, ["--set", "controller.alpah=1.5"]),
    ({"obstacles.7.radius": 2}, ["--set", "obstacles.7.radius=2"]),
])
def test_a_bad_override_is_refused_with_the_cli_message(overrides, cli_args, tmp_path):
    with pytest.raises(starling.ScenarioError) as e:
        starling.load_scenario(scenario_path("dynamic_threat"), overrides)
    cli = subprocess.run([EXE, "run", scenario_path("dynamic_threat"), "--out", str(tmp_path / "x"), *cli_args],
                         capture_output=True, text=True)
    assert cli.returncode == 2 and f"error: {e.value}\n" == cli.stderr and "--set " in str(e.value)


def test_a_bad_argument_of_simulation_names_it():
    with pytest.raises(starling.ScenarioError, match=r"controller='boids'.*controller\.type: expected one of"):
        starling.Simulation(scenario_path("dynamic_threat"), controller="boids")
    with pytest.raises(ValueError, match="seed=-1"):
        starling.Simulation(scenario_path("dynamic_threat"), seed=-1)


def test_a_file_error_has_file_line_and_column(tmp_path):
    f = tmp_path / "s.yaml"
    f.write_text("name: x\nduration: 2\ndt: 0.025\nleader: {start: [0, 0, 0], velocity: [1, 1, 0]}\n"
                 "swarm: {count: many}\n")
    with pytest.raises(starling.ScenarioError) as e:
        starling.load_scenario(f)
    assert str(e.value).startswith(f"{f}:5:")
    assert "swarm.count" in str(e.value)
    assert isinstance(e.value, starling.InputError) and isinstance(e.value, ValueError)


def test_overrides_are_applied_as_the_cli_applies_set():
    s = starling.load_scenario(scenario_path("obstacle_dense"),
                               {"duration": 2, "swarm.count": 7, "leader.velocity": [5, 5, 0], "seed": 9})
    assert (s.duration, s.uav_count, s.seed, s.step_count) == (2.0, 7, 9, 80)
    assert s.overrides == ["duration=2", "swarm.count=7", "leader.velocity=[5, 5, 0]", "seed=9"]
    d = s.to_dict()
    assert d["swarm"]["count"] == 7 and d["leader"]["velocity"] == [5.0, 5.0, 0.0] and d["name"] == "obstacle_dense"
    assert starling.load_scenario(scenario_path("obstacle_dense"), ["swarm.count=7"]).uav_count == 7
