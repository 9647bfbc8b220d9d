"""starling.read_run(): a run directory (docs/FORMATS.md) as pandas DataFrames.

The files are read by the same strict C++ readers as `starling plot` and
`compare`: a cut-short last line, a missing column, a non-numeric cell, NaN, an
empty file or another format_version is refused with RunDirError naming the file
and line. Columns beyond the documented ones (a later format) are ignored.
"""

import json
import os

from . import _starling

# (numeric columns, text columns, integer columns) of each CSV, in file order.
_TABLES = {
    "trajectory": (["t", "id", "x", "y", "h", "psi", "V", "hdot"], ["mode"], ["id"]),
    "leader": (["t", "x", "y", "h", "vx", "vy", "vh"], [], []),
    "obstacles": (["t", "id", "x", "y", "h", "radius", "min_clearance"], ["shape"], ["id"]),
    "metrics": (["t", "order", "safety", "tracking_error", "altitude_error", "min_obstacle_clearance",
                 "min_uav_distance", "obstacle_contacts", "uav_contacts", "virtual_zone_uavs", "evading",
                 "following"], [], ["obstacle_contacts", "uav_contacts", "virtual_zone_uavs", "evading", "following"]),
}
_HEADERS = {
    "trajectory": ["t", "id", "x", "y", "h", "psi", "V", "hdot", "mode"],
    "obstacles": ["t", "id", "shape", "x", "y", "h", "radius", "min_clearance"],
}


class Run:
    """A recorded run: DataFrames trajectory, leader, obstacles and metrics (the CSV
    columns, SI units), dicts summary (summary.json), scenario (the resolved
    scenario.yaml) and timing (timing.json, None if absent), and its dir."""

    def __init__(self, dir, trajectory, leader, obstacles, metrics, summary, scenario, timing):
        self.dir = dir
        self.trajectory = trajectory
        self.leader = leader
        self.obstacles = obstacles
        self.metrics = metrics
        self.summary = summary
        self.scenario = scenario
        self.timing = timing

    def __repr__(self):
        return (f"<starling.Run {self.dir}: {self.summary['scenario']}, {self.summary['controller']}, "
                f"{len(self.metrics)} samples>")


def _table(pd, dir, name):
    numeric, text, integer = _TABLES[name]
    file = os.path.join(dir, name + ".csv")
    columns = _starling._read_table(file, numeric, text)
    for c in integer:  # the format writes these as integers; a fraction is a mangled file
        v = columns[c]
        bad = (v != v.round()).nonzero()[0]
        if len(bad):
            raise _starling.RunDirError(f"{file}:{bad[0] + 2}: column \"{c}\": expected an integer, "
                                        f"found {v[bad[0]]:g}")
        columns[c] = v.astype("int64")
    return pd.DataFrame(columns, columns=_HEADERS.get(name, numeric))


def read_run(dir):
    """Reads a run directory written by `starling run` (or Simulation.run(out)).

    Raises RunDirError naming the file (and line) if it is not a complete, valid run
    directory of this format version.
    """
    import pandas as pd  # only read_run needs pandas

    dir = os.fspath(dir)
    _starling._check_run_dir(dir)  # every check of the C++ reader, before anything is built
    summary = _starling._read_summary(os.path.join(dir, "summary.json"))
    with open(os.path.join(dir, "scenario.yaml"), encoding="utf-8") as f:
        scenario = _starling._yaml_to_python(f.read())
    timing_file = os.path.join(dir, "timing.json")
    timing = None
    if os.path.exists(timing_file):
        try:
            with open(timing_file, encoding="utf-8") as f:
                timing = json.load(f)
        except ValueError as e:
            raise _starling.RunDirError(f"{timing_file}: not valid JSON: {e}") from None
    tables = {name: _table(pd, dir, name) for name in _TABLES}
    return Run(dir, tables["trajectory"], tables["leader"], tables["obstacles"], tables["metrics"], summary,
               scenario, timing)
