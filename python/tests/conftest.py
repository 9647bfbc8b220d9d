"""Shared fixtures of the Python package's tests: where the sources and the
`starling` executable are (ctest passes both), and a CLI runner."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("STARLING_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXE = os.environ.get("STARLING_EXE", str(SOURCE / "build" / "src" / "cli" / "starling"))
# The run files that must match byte for byte (timing.json holds wall-clock times).
RUN_FILES = ("trajectory.csv", "leader.csv", "obstacles.csv", "metrics.csv", "summary.json", "scenario.yaml")


def scenario_path(name):
    return str(SOURCE / "scenarios" / f"{name}.yaml")


def cli_run(scenario, out, *args):
    """`starling run` into out; returns the completed process (check=True)."""
    cmd = [EXE, "run", scenario_path(scenario), "--out", str(out), "--quiet", *args]
    return subprocess.run(cmd, check=True, capture_output=True, text=True)


@pytest.fixture(scope="session")
def dense_cli_run(tmp_path_factory):
    """A short obstacle_dense run from the CLI, shared by the read_run tests."""
    out = tmp_path_factory.mktemp("cli") / "obstacle_dense"
    cli_run("obstacle_dense", out, "--set", "duration=2", "--seed", "3", "--threads", "1")
    return out
