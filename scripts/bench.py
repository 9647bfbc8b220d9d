#!/usr/bin/env python3
"""Measures the performance targets of docs/PERFORMANCE.md with the real CLI and
writes bench/results.json. Standard library only.

  python3 scripts/bench.py [--exe build/src/cli/starling] [--repeats 5] [--murmuration-seconds 5]
                           [--murmuration-repeats 3] [--plot PNG]

Targets:
  1. scenarios/obstacle_dense.yaml, whole run with recording: wall time, median of N.
  2. scenarios/murmuration.yaml with 2 threads: real-time factor (median) and peak memory.
  3. cost per UAV-step from 100 to 10,000 UAVs at the same density (murmuration's
     initial density, box scaled with the cube root of the count); the curve is
     plotted to docs/img/performance_cost_curve.png.
  4. 1 vs 2 threads on target 2: speed-up of the medians, and byte-identical outputs.
Each run's wall time is the run's own (timing.json), so process start-up is excluded.
"""
import argparse
import filecmp
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(exe, scenario, out, sets=(), threads=1):
    args = [exe, "run", scenario, "--out", out, "--force", "--quiet", "--threads", str(threads)]
    for s in sets:
        args += ["--set", s]
    # wait4 gives this child's own peak RSS (getrusage(RUSAGE_CHILDREN) would
    # give the maximum over every child so far). stderr goes to a file, so a
    # chatty child can never block on a full pipe.
    with tempfile.TemporaryFile(mode="w+") as err:
        proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=err, text=True)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here: tell Popen not to wait again
        if proc.returncode != 0:
            err.seek(0)
            sys.exit(f"bench: {' '.join(args)} failed ({proc.returncode}):\n{err.read()}")
    peak_kib = usage.ru_maxrss
    with open(os.path.join(out, "timing.json")) as f:
        timing = json.load(f)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return timing, summary, peak_kib


def scaled_box(count, base_count=10000, base_side=170.0):
    side = base_side * (count / base_count) ** (1.0 / 3.0)
    return [f"swarm.count={count}", f"swarm.init.x=[{-side:.3f}, 0]", f"swarm.init.y=[{-side / 2:.3f}, {side / 2:.3f}]",
            f"swarm.init.h=[20, {20 + side:.3f}]", f"leader.start=[{-side / 2:.3f}, 0, {20 + side / 2:.3f}]"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/src/cli/starling"))
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--murmuration-seconds", type=float, default=5.0, help="simulated seconds of the 10,000-UAV runs")
    ap.add_argument("--murmuration-repeats", type=int, default=3, help="runs per thread count of target 2 (medians)")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench/results.json"))
    ap.add_argument("--plot", default=os.path.join(ROOT, "docs/img/performance_cost_curve.png"),
                    help="PNG of the cost curve (gnuplot); empty to skip")
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="starling-bench-")
    scen = lambda name: os.path.join(ROOT, "scenarios", name + ".yaml")
    results = {"machine": {"host": platform.node(), "cpus": os.cpu_count(), "platform": platform.platform()},
               "date": time.strftime("%Y-%m-%d %H:%M:%S"),
               "commit": subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                                        text=True).stdout.strip()}

    # 1. The paper scenario, whole run with recording, single thread and 2 threads.
    for threads in (1, 2):
        walls = []
        for k in range(args.repeats):
            timing, summary, _ = run(args.exe, scen("obstacle_dense"), os.path.join(work, f"t1_{threads}_{k}"), threads=threads)
            walls.append(timing["wall_seconds"])
        steps = summary["steps"]
        med = statistics.median(walls)
        results[f"target1_obstacle_dense_threads{threads}"] = {
            "wall_seconds_median": med, "wall_seconds_min": min(walls), "wall_seconds_max": max(walls),
            "runs": len(walls), "steps_per_second": steps / med, "real_time_factor": summary["simulated_seconds"] / med,
            "uav_steps_per_second": steps * summary["uav_count"] / med, "target_wall_seconds": 0.040}
        print(f"target 1 ({threads} thread(s)): median {med:.3f} s for 40 s simulated "
              f"({summary['simulated_seconds'] / med:.0f}x real time)", file=sys.stderr)

    # 2 and 4. murmuration with 1 and 2 threads, interleaved so that a change in
    # the machine's load hits both alike; medians; outputs must be identical.
    mur = {1: [], 2: []}
    for k in range(args.murmuration_repeats):
        for threads in (1, 2):
            out = os.path.join(work, f"mur_{threads}_{k}")
            timing, summary, peak = run(args.exe, scen("murmuration"), out, [f"duration={args.murmuration_seconds}"],
                                        threads)
            mur[threads].append((timing["wall_seconds"], summary, peak, out))
            print(f"murmuration ({threads} thread(s), run {k + 1}): {timing['real_time_factor']:.3f}x real time, "
                  f"peak RSS {peak / 1024:.0f} MiB", file=sys.stderr)
    wall = {t: statistics.median(r[0] for r in runs) for t, runs in mur.items()}
    s2 = mur[2][0][1]
    peak2 = max(r[2] for r in mur[2])
    out1, out2 = mur[1][0][3], mur[2][0][3]
    identical = all(filecmp.cmp(os.path.join(out1, f), os.path.join(out2, f), shallow=False)
                    for f in ("trajectory.csv", "metrics.csv", "obstacles.csv", "leader.csv", "summary.json"))
    steps2 = s2["steps"]
    results["target2_murmuration_threads2"] = {
        "simulated_seconds": s2["simulated_seconds"], "runs": len(mur[2]), "wall_seconds_median": wall[2],
        "wall_seconds_min": min(r[0] for r in mur[2]), "wall_seconds_max": max(r[0] for r in mur[2]),
        "real_time_factor": s2["simulated_seconds"] / wall[2], "steps_per_second": steps2 / wall[2],
        "uav_steps_per_second": steps2 * s2["uav_count"] / wall[2], "peak_rss_mib": peak2 / 1024,
        "target_real_time_factor": 2.0, "target_peak_rss_mib": 1024}
    results["target4_threads"] = {"speedup_2_over_1": wall[1] / wall[2], "wall_seconds_median_1": wall[1],
                                  "wall_seconds_median_2": wall[2],
                                  "outputs_identical": identical, "target_speedup": 1.7}

    # 3. Cost per UAV-step over n at murmuration's density.
    curve = []
    for n in (100, 300, 1000, 3000, 10000):
        out = os.path.join(work, f"scale_{n}")
        timing, summary, _ = run(args.exe, scen("murmuration"), out, scaled_box(n) + ["duration=2"], threads=1)
        cost = timing["wall_seconds"] / (summary["steps"] * n)
        curve.append({"uavs": n, "wall_seconds": timing["wall_seconds"], "seconds_per_uav_step": cost})
        print(f"n = {n}: {cost * 1e6:.2f} us per UAV-step", file=sys.stderr)
    by_n = {c["uavs"]: c for c in curve}
    results["target3_scaling"] = {"curve": curve,
                                  "ratio_time_10000_over_1000": by_n[10000]["wall_seconds"] / by_n[1000]["wall_seconds"],
                                  "target_ratio": 12}
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    tmp = args.out + ".partial"
    with open(tmp, "w") as f:
        json.dump(results, f, indent=2)
        f.write("\n")
    os.replace(tmp, args.out)
    print(f"bench: wrote {args.out}", file=sys.stderr)
    if args.plot:
        plot_cost_curve(curve, args.plot, results["commit"])


def plot_cost_curve(curve, path, commit):
    """The cost per UAV-step over n (log-log), with gnuplot; skipped if it is missing."""
    if shutil.which("gnuplot") is None:
        print("bench: gnuplot not found, cost curve not plotted", file=sys.stderr)
        return
    data = "".join(f"{c['uavs']} {c['seconds_per_uav_step'] * 1e6}\n" for c in curve)
    script = f"""set terminal pngcairo size 720,420 font ",10"
set output "{path}.partial"
set logscale xy
set grid
set xlabel "UAVs (murmuration density, 2 s simulated, 1 thread)"
set ylabel "wall time per UAV-step (us)"
set title "Cost per UAV-step over swarm size (commit {commit})"
set key off
plot "-" using 1:2 with linespoints lw 2 pt 7
{data}e
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.replace(path + ".partial", path)
    print(f"bench: wrote {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
