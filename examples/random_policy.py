#!/usr/bin/env python3
"""One episode of starling.env.ParallelSwarmEnv with a random policy.

Every agent samples its acceleration command uniformly from its action space;
the episode ends when every UAV has crashed, been stopped by a fault or reached
the end of the run (truncation).

    PYTHONPATH=build/python python3 examples/random_policy.py [--duration 5] [--seed 1]
"""

import argparse
import pathlib

import numpy as np

from starling.env import ParallelSwarmEnv

ROOT = pathlib.Path(__file__).resolve().parent.parent


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duration", type=float, default=5.0, help="episode length, s (default %(default)s)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--steps-per-action", type=int, default=4, help="simulation steps per action (dt = 0.025 s)")
    args = ap.parse_args()
    env = ParallelSwarmEnv(ROOT / "scenarios" / "dynamic_threat.yaml", overrides={"duration": args.duration},
                           steps_per_action=args.steps_per_action)
    rng = np.random.default_rng(args.seed)
    observations, infos = env.reset(seed=args.seed)
    total = {a: 0.0 for a in env.possible_agents}
    ended = {}
    steps = 0
    while env.agents:
        # Uniform in the bounds: works for a Gymnasium Box and for the plain description alike.
        actions = {a: rng.uniform(env.action_space(a).low, env.action_space(a).high) for a in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)
        steps += 1
        for a, r in rewards.items():
            total[a] += r
        for a in rewards:
            if terminations[a]:
                ended[a] = f"terminated at t = {infos[a]['t']:.2f} s"
            elif truncations[a]:
                ended[a] = "truncated"
    crashed = sum(1 for v in ended.values() if v.startswith("terminated"))
    print(f"{steps} steps of {args.steps_per_action} x dt; {crashed} of {env.max_num_agents} UAVs terminated, "
          f"the rest truncated; mean return {np.mean(list(total.values())):.2f}")


if __name__ == "__main__":
    main()
