#!/usr/bin/env python3
"""Plots a recorded run with matplotlib (headless, Agg): the flight paths seen
from above with the obstacles, and the order, safety and tracking error over time.

    PYTHONPATH=build/python python3 examples/plot_run.py RUN_DIR [--out RUN_DIR/run.png]
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

import starling  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--out", help="PNG to write (default RUN_DIR/run.png)")
    args = ap.parse_args()
    run = starling.read_run(args.run_dir)
    out = args.out or os.path.join(args.run_dir, "run.png")

    fig, (paths, series) = plt.subplots(1, 2, figsize=(12, 5.5))
    for _, track in run.trajectory.groupby("id"):
        paths.plot(track.x, track.y, lw=0.6, alpha=0.7)
    paths.plot(run.leader.x, run.leader.y, "k--", lw=1.2, label="virtual leader")
    last = run.obstacles[run.obstacles.t == run.obstacles.t.max()] if len(run.obstacles) else run.obstacles
    for _, o in last.iterrows():
        paths.add_patch(plt.Circle((o.x, o.y), o.radius, color="tab:purple", alpha=0.35))
    paths.set(xlabel="x (m)", ylabel="y (m)", aspect="equal",
              title=f"{run.summary['scenario']}: {run.summary['controller']}, seed {run.summary['seed']}")
    paths.legend(loc="upper left")

    m = run.metrics
    series.plot(m.t, m.order, label="order")
    series.plot(m.t, m.safety, label="safety")
    series.set(xlabel="t (s)", ylabel="order, safety", ylim=(-1.05, 1.05))
    tracking = series.twinx()
    tracking.plot(m.t, m.tracking_error, color="tab:gray", lw=0.8, label="tracking error")
    tracking.set_ylabel("tracking error (m)")
    series.legend(loc="lower left")
    tracking.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
