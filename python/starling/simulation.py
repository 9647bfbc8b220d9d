"""starling.Simulation: one run, stepped from Python (docs/PYTHON.md)."""

import os

from . import _starling
from .scenario import load_scenario


def _with_arguments(scenario, seed, controller, sensor):
    """The scenario reloaded with Simulation's arguments appended as overrides,
    in the order `starling run` appends --controller, --sensor and --seed."""
    extra = []
    if controller is not None:
        extra.append(("controller.type", str(controller), f"controller={controller!r}"))
    if sensor is not None:
        extra.append(("sensor.type", str(sensor), f"sensor={sensor!r}"))
    if seed is not None:
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise ValueError(f"seed={seed!r}: expected an integer >= 0")
        extra.append(("seed", str(seed), f"seed={seed}"))
    if not extra:
        return scenario
    return _starling._load_scenario(scenario.path, list(scenario._override_entries) + extra)


class Simulation(_starling._Simulation):
    """One run of a scenario, stepped from Python.

    Simulation(scenario_or_path, seed=None, controller=None, sensor=None, threads=1)

    scenario_or_path: a Scenario from load_scenario(), or a scenario file path.
    seed, controller, sensor: as `starling run --seed/--controller/--sensor`.
    threads: worker threads (0: all cores); results are identical for any value.

    The simulation starts at t = 0 with the initial state drawn. step(n) advances
    n steps of dt (fewer if the run ends) and returns how many it took; run(out)
    steps to the end, writes the files of `starling run` when out is given, and
    returns the summary (summary.json as a dict). With controller="external",
    observations() gives what each UAV may decide from and set_commands(u) the
    accelerations it flies (see docs/PYTHON.md). snapshot() copies the state and
    the run statistics, restore(state) goes back to it (not while recording),
    and state_hash() fingerprints the state.
    """

    def __init__(self, scenario_or_path, seed=None, controller=None, sensor=None, threads=1):
        if isinstance(scenario_or_path, _starling.Scenario):
            scenario = scenario_or_path
        else:
            scenario = load_scenario(os.fspath(scenario_or_path))
        super().__init__(_with_arguments(scenario, seed, controller, sensor), int(threads))

    def __repr__(self):
        return (f"<starling.Simulation {self.scenario.name}, {self.scenario.controller}, t = {self.t:g} s"
                f"{' (done)' if self.done else ''}>")
