#!/usr/bin/env python3
"""Compares the wall time of two configurations of one scenario in one benchmark run.

Each configuration is an executable plus `--set` overrides; runs alternate
between them (A, B, A, B, ...) so that a change in the machine's load hits
both alike. Prints the medians, their ratio B / A, and each run's wall time
(timing.json: the run's own time, process start-up excluded).

  # the same scenario before and after a change (two builds)
  python3 scripts/bench_compare.py --a-exe ../base/build/src/cli/starling --b-exe build/src/cli/starling
  # ray-cast against oracle sensing with one build
  python3 scripts/bench_compare.py --b-set sensor.type=oracle
"""

import argparse
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench import ROOT, run  # noqa: E402  (the same runner as the performance targets)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    default_exe = os.path.join(ROOT, "build/src/cli/starling")
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios/obstacle_dense.yaml"))
    ap.add_argument("--a-exe", default=default_exe)
    ap.add_argument("--b-exe", default=default_exe)
    ap.add_argument("--a-set", action="append", default=[], help="key=value override of A (repeatable)")
    ap.add_argument("--b-set", action="append", default=[], help="key=value override of B (repeatable)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    if args.repeats < 1:
        sys.exit("bench_compare: --repeats must be at least 1")
    work = tempfile.mkdtemp(prefix="starling-compare-")
    walls = {"A": [], "B": []}
    configs = (("A", args.a_exe, args.a_set), ("B", args.b_exe, args.b_set))
    for k in range(args.repeats):
        for name, exe, sets in configs:
            timing, _, _ = run(exe, args.scenario, os.path.join(work, f"{name}{k}"), sets, args.threads)
            walls[name].append(timing["wall_seconds"])
            print(f"run {k + 1}/{args.repeats} {name}: {timing['wall_seconds']:.3f} s", file=sys.stderr)
    med = {n: statistics.median(w) for n, w in walls.items()}
    for name, exe, sets in configs:
        print(f"{name}: {exe} {' '.join('--set ' + s for s in sets)}")
        print(f"   median {med[name]:.3f} s over {args.repeats} (min {min(walls[name]):.3f}, max {max(walls[name]):.3f})")
    print(f"B / A = {med['B'] / med['A']:.3f}")


if __name__ == "__main__":
    main()
