#!/usr/bin/env python3
"""How far perception's obstacle estimates are from the truth over one run
(docs/MODEL.md, Sensing, "Tracking"): at every step, every flying UAV's
estimates (`Simulation.observations()`) against the true obstacles
(`Simulation.obstacles()`, their velocity from the step before). Each estimate
is matched to the obstacle whose true centre is nearest to its centre, within
that obstacle's radius plus --match metres; estimates matched to nothing (a wall
chain's link far from its obstacle's centre, a merged cluster) are counted
apart. Prints percentiles of the velocity and centre errors, for static and
moving obstacles, and optionally writes every matched estimate as CSV.

    PYTHONPATH=build/python python3 scripts/track_errors.py scenarios/static_and_dynamic.yaml \\
        --seed 1 --set controller.profile=safe --set conditions=realistic [--csv errors.csv]

The centre error is in the UAV's own frame: under GNSS error a UAV places
what it sees where it believes it is, so the centre error includes its
position error, while the velocity error does not (docs/MODEL.md, Flight
conditions).
"""

import argparse
import csv
import sys

import numpy as np


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario")
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="as `starling run --set`")
    p.add_argument("--match", type=float, default=5.0, help="m beyond an obstacle's radius within which an estimate is its")
    p.add_argument("--moving-speed", type=float, default=0.1, help="m/s above which an obstacle counts as moving")
    p.add_argument("--csv", help="write every matched estimate (t, uav, obstacle, moving, errors) here")
    return p.parse_args(argv)


def collect(sim, match, moving_speed):
    """Rows (t, uav, obstacle, moving, velocity error, centre error, speed) and the unmatched count."""
    rows, unmatched, previous = [], 0, None
    while not sim.done:
        ob = sim.obstacles()
        centres = np.stack([ob["x"], ob["y"]], axis=1)
        if previous is not None and ob["t"] > previous[1]:
            velocity = (centres - previous[0]) / (ob["t"] - previous[1])
            speed = np.linalg.norm(velocity, axis=1)
            for o in sim.observations():
                if not o["active"]:
                    continue
                est = o["obstacles"]
                for k in range(len(est["radius"])):
                    d = np.linalg.norm(centres - est["center"][k], axis=1)
                    j = int(np.argmin(d))
                    if d[j] > ob["radius"][j] + match:
                        unmatched += 1
                        continue
                    rows.append((o["t"], o["id"], j, bool(speed[j] > moving_speed),
                                 float(np.linalg.norm(est["velocity"][k] - velocity[j])), float(d[j]),
                                 float(np.linalg.norm(est["velocity"][k]))))
        previous = (centres, ob["t"])
        sim.step()
    return rows, unmatched


def summary(rows, unmatched):
    lines = []
    for label, moving in (("static", False), ("moving", True)):
        sel = [r for r in rows if r[3] == moving]
        if not sel:
            lines.append(f"{label}: no estimates")
            continue
        v = np.array([r[4] for r in sel])
        c = np.array([r[5] for r in sel])
        q = lambda a, p: np.percentile(a, p)  # noqa: E731
        lines.append(f"{label}: {len(sel)} estimates; velocity error median {q(v, 50):.2f}, 90 % {q(v, 90):.2f}, "
                     f"99 % {q(v, 99):.2f} m/s; centre error median {q(c, 50):.2f}, 90 % {q(c, 90):.2f} m")
    lines.append(f"unmatched estimates: {unmatched}")
    return "\n".join(lines)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    import starling

    try:
        scenario = starling.load_scenario(args.scenario, args.set)
        sim = starling.Simulation(scenario, seed=args.seed, threads=1)
    except (starling.ScenarioError, ValueError, OSError) as e:
        print(f"track_errors.py: {e}", file=sys.stderr)
        return 2
    rows, unmatched = collect(sim, args.match, args.moving_speed)
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t", "uav", "obstacle", "moving", "velocity_error", "centre_error", "estimated_speed"])
            w.writerows(rows)
    print(summary(rows, unmatched))
    return 0


if __name__ == "__main__":
    sys.exit(main())
