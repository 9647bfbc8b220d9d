#!/usr/bin/env python3
"""A flocking controller written in Python, flying scenarios/dynamic_threat.yaml.

Each UAV decides from its own observation only (Simulation.observations(): its
estimated state, the neighbours it received, its obstacle estimates and the
leader reference) and commands an acceleration (m/s^2), which the instruction
solver turns into autopilot commands under the vehicle limits:

    u = navigation (PD toward the leader) + separation from close neighbours
        + velocity consensus with the neighbours + repulsion from perceived obstacles

    PYTHONPATH=build/python python3 examples/python_controller.py [--out out/python_controller] [--duration 40]
"""

import argparse
import pathlib

import numpy as np

import starling

ROOT = pathlib.Path(__file__).resolve().parent.parent
C_NAV_Q, C_NAV_P = 0.5, 1.5   # 1/s^2, 1/s: PD toward the leader
SEPARATION = 4.0              # m, neighbours closer than this push apart
C_SEP, C_ALIGN = 3.0, 0.5     # m/s^2 per m of intrusion; 1/s toward the neighbours' mean velocity
C_OBST, OBST_RANGE = 40.0, 12.0  # m/s^2 at the surface; m from the surface where repulsion starts


def decide(o):
    """One UAV's command from its own observation."""
    q, p = o["q"], o["p"]
    u = -C_NAV_Q * (q - o["leader"]["q"]) - C_NAV_P * (p - o["leader"]["p"])
    nb = o["neighbours"]
    if len(nb["id"]):
        away = q - nb["q"]
        d = np.linalg.norm(away, axis=1)
        close = (d > 1e-9) & (d < SEPARATION)
        u += C_SEP * ((SEPARATION - d[close]) / d[close]) @ away[close]
        u += C_ALIGN * (nb["p"].mean(axis=0) - p)
    ob = o["obstacles"]
    for center, radius, distance in zip(ob["center"], ob["radius"], ob["distance"]):
        gap = distance - radius  # m from the estimated surface
        if gap < OBST_RANGE and distance > 1e-9:
            direction = np.append((q[:2] - center) / distance, 0.0)
            u += C_OBST * (1.0 - max(gap, 0.0) / OBST_RANGE) ** 2 * direction
    return u


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="out/python_controller", help="run directory to write (default %(default)s)")
    ap.add_argument("--duration", type=float, help="override the scenario duration, s")
    args = ap.parse_args()
    overrides = {"duration": args.duration} if args.duration else {}
    scenario = starling.load_scenario(ROOT / "scenarios" / "dynamic_threat.yaml", overrides)
    sim = starling.Simulation(scenario, controller="external")
    sim.record(args.out, force=True)
    while not sim.done:
        sim.set_commands(np.array([decide(o) for o in sim.observations()]))
        sim.step()
    s = sim.run()
    print(f"{s['scenario']}: {s['steps']} steps; min safety {s['safety']['min']:.3f}, "
          f"mean order {s['order']['mean']:.3f}, final tracking error {s['final']['tracking_error']:.1f} m, "
          f"UAVs ever in an obstacle zone {s['contacts']['uavs_ever_in_obstacle_zone']}; files in {args.out}")


if __name__ == "__main__":
    main()
