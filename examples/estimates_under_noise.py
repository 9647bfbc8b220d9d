#!/usr/bin/env python3
"""What the UAVs' perception makes of an obstacle field as the lidar's range noise grows.

Flies a scenario (any controller) once per `sensor.range_noise` value and, once a second,
reads every UAV's obstacle estimates (Simulation.observations(), what the controllers see):
how many estimates a UAV holds on average, and the spread of their radii, beside the radii
the scenario file gives its round obstacles. docs/ROBUSTNESS.md quotes its output.

    PYTHONPATH=build/python python3 examples/estimates_under_noise.py \\
        [--scenario scenarios/obstacle_dense.yaml] [--noise 0 0.03 0.1] [--seconds 12] [--seed 1]
"""

import argparse
import pathlib

import numpy as np

import starling

ROOT = pathlib.Path(__file__).resolve().parent.parent


def probe(path, noise, seconds, seed):
    scenario = starling.load_scenario(path, {"sensor.range_noise": noise, "seed": seed})
    sim = starling.Simulation(scenario)
    per_second = round(1.0 / scenario.dt)
    held, radii = [], []
    for step in range(1, round(seconds / scenario.dt) + 1):
        sim.step()
        if step % per_second:
            continue
        for o in sim.observations():
            held.append(len(o["obstacles"]["radius"]))
            radii.extend(o["obstacles"]["radius"])
    return np.array(held), np.array(radii)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", default=str(ROOT / "scenarios" / "obstacle_dense.yaml"))
    ap.add_argument("--noise", type=float, nargs="+", default=[0.0, 0.03, 0.1], help="m, sensor.range_noise values")
    ap.add_argument("--seconds", type=float, default=12.0, help="s of flight to sample")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    if args.seconds <= 0 or any(n < 0 for n in args.noise):
        ap.error("--seconds must be positive and --noise values non-negative")

    obstacles = starling.load_scenario(args.scenario).to_dict().get("obstacles", [])
    true_radii = sorted({o["radius"] for o in obstacles if "radius" in o})
    print(f"{pathlib.Path(args.scenario).name}, seed {args.seed}, {args.seconds:g} s sampled once a second; "
          f"radii in the file: {', '.join(f'{r:g}' for r in true_radii) or 'none'} m")
    print("range_noise (m) | estimates per UAV and sample | radius p10 / median / p90 (m) | estimates")
    for noise in args.noise:
        held, radii = probe(args.scenario, noise, args.seconds, args.seed)
        spread = (" / ".join(f"{np.percentile(radii, q):.2f}" for q in (10, 50, 90)) if radii.size else "none")
        print(f"{noise:g} | {held.mean():.2f} | {spread} | {radii.size}")


if __name__ == "__main__":
    main()
