"""Starling, the fixed-wing UAV swarm simulator, from Python (docs/PYTHON.md).

    import starling
    sim = starling.Simulation("scenarios/obstacle_dense.yaml", seed=3)
    summary = sim.run(out="out/obstacle_dense")   # the files of `starling run`
    run = starling.read_run("out/obstacle_dense")  # pandas DataFrames

Units are SI throughout: m, s, rad, m/s, m/s^2.
"""

from ._starling import (
    RUN_FORMAT_VERSION,
    InputError,
    OutputError,
    RunDirError,
    Scenario,
    ScenarioError,
    SimulationFault,
    SimulationState,
    __version__,
)
from .scenario import load_scenario
from .simulation import Simulation
from .run import Run, read_run
from . import env

__all__ = [
    "RUN_FORMAT_VERSION", "InputError", "OutputError", "RunDirError", "Scenario", "ScenarioError", "SimulationFault",
    "Simulation", "SimulationState", "Run", "load_scenario", "read_run", "env", "__version__",
]
