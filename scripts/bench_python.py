#!/usr/bin/env python3
"""Benchmark: obstacle_dense stepped one step at a time from Python (built-in
controller, recording the run's files) against the same `starling run`
(docs/PERFORMANCE.md, "Python"). Both wall times are the runs' own timing.json
(from building the simulation to the last file written), so process and
interpreter start-up are left out of both. Runs alternate, medians are reported.

    PYTHONPATH=build/python python3 scripts/bench_python.py [--runs 5] [--bin build/src/cli/starling]
"""

import argparse
import filecmp
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(ROOT, "scenarios", "obstacle_dense.yaml")


def cli(exe, out):
    subprocess.run([exe, "run", SCENARIO, "--out", out, "--force", "--quiet", "--threads", "1"], check=True)
    with open(os.path.join(out, "timing.json")) as f:
        return json.load(f)["wall_seconds"]


def python_steps(out):
    import starling

    start = time.perf_counter()  # as timing.json: from building the simulation on
    sim = starling.Simulation(SCENARIO, threads=1)
    if out:
        sim.record(out, force=True)
    while not sim.done:
        sim.step()
    sim.run()
    if out:
        with open(os.path.join(out, "timing.json")) as f:
            return json.load(f)["wall_seconds"]
    return time.perf_counter() - start


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "src", "cli", "starling"))
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    times = {"cli": [], "python": [], "python_no_files": []}
    with tempfile.TemporaryDirectory() as work:
        a, b = os.path.join(work, "cli"), os.path.join(work, "py")
        for k in range(args.runs):
            times["cli"].append(cli(args.bin, a))
            times["python"].append(python_steps(b))
            times["python_no_files"].append(python_steps(None))
            print(f"run {k + 1}: cli {times['cli'][-1]:.3f} s, python {times['python'][-1]:.3f} s, "
                  f"python without files {times['python_no_files'][-1]:.3f} s", file=sys.stderr)
        identical = all(filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False)
                        for f in ("trajectory.csv", "leader.csv", "obstacles.csv", "metrics.csv", "summary.json"))
    med = {k: statistics.median(v) for k, v in times.items()}
    print(json.dumps({"runs": args.runs, "median_wall_seconds": med, "ratio_python_over_cli": med["python"] / med["cli"],
                      "target_ratio": 1.2, "outputs_identical": identical}, indent=2))


if __name__ == "__main__":
    main()
