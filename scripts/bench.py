#!/usr/bin/env python3
"""Measures the performance targets of docs/PERFORMANCE.md with the real CLI and
writes bench/results.json. Standard library only.

  python3 scripts/bench.py [--exe build/src/cli/starling] [--repeats 5] [--murmuration-repeats 3]
                           [--murmuration-seconds S] [--curve-max 100000] [--plot PNG] [--doc MD]

It also rewrites the table between the bench markers of docs/PERFORMANCE.md.

Targets (docs/PERFORMANCE.md):
  1. Rays nearly free: scenarios/obstacle_dense.yaml on 1 thread with ray-cast sensing against
     the same with --sensor oracle, runs interleaved; medians, real-time factors and their ratio.
  2. The step itself: the oracle run's real-time factor (from 1).
  3. scenarios/murmuration.yaml (topological interaction) over its full duration on 2 threads:
     real-time factor, peak memory, mean order and UAV contacts; and the cost per UAV-step from
     100 to 100,000 UAVs at murmuration's initial density, metric and topological, plotted to
     docs/img/performance_cost_curve.png.
  4. Two cores: 2 threads against 1 on murmuration and on obstacle_dense, byte-identical outputs;
     and what two CPUs give this machine: two 1-thread runs side by side against one alone.
  5. Realism switched on: obstacle_dense with --conditions realistic against ideal, 1 thread.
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


def start(exe, scenario, out, sets=(), threads=1, cpu=None):
    """Starts one run; a 1-thread run on `cpu` alone when it is given (os.sched_setaffinity)."""
    args = [exe, "run", scenario, "--out", out, "--force", "--quiet", "--threads", str(threads)]
    for s in sets:
        args += ["--set", s]
    # stderr goes to a file, so a chatty child can never block on a full pipe.
    err = tempfile.TemporaryFile(mode="w+")
    pin = (lambda: os.sched_setaffinity(0, {cpu})) if cpu is not None and threads == 1 else None
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=err, text=True, preexec_fn=pin)
    return proc, err, args, out


def finish(started):
    """Waits for a run from start(); returns its timing.json, summary.json and peak RSS (KiB)."""
    proc, err, args, out = started
    with err:
        # wait4 gives this child's own peak RSS (getrusage(RUSAGE_CHILDREN) would
        # give the maximum over every child so far).
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here: tell Popen not to wait again
        if proc.returncode != 0:
            err.seek(0)
            sys.exit(f"bench: {' '.join(args)} failed ({proc.returncode}):\n{err.read()}")
    with open(os.path.join(out, "timing.json")) as f:
        timing = json.load(f)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return timing, summary, usage.ru_maxrss


def run(exe, scenario, out, sets=(), threads=1, cpu=None):
    """One run, waited for (start, then finish)."""
    return finish(start(exe, scenario, out, sets, threads, cpu))


def scaled_box(count, base_count=10000, base_side=170.0):
    side = base_side * (count / base_count) ** (1.0 / 3.0)
    return [f"swarm.count={count}", f"swarm.init.x=[{-side:.3f}, 0]", f"swarm.init.y=[{-side / 2:.3f}, {side / 2:.3f}]",
            f"swarm.init.h=[20, {20 + side:.3f}]", f"leader.start=[{-side / 2:.3f}, 0, {20 + side / 2:.3f}]"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/src/cli/starling"))
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--murmuration-seconds", type=float, default=0.0,
                    help="simulated seconds of the 10,000-UAV runs (default: the scenario's own, 20 s)")
    ap.add_argument("--murmuration-repeats", type=int, default=3, help="runs per thread count of murmuration (medians)")
    ap.add_argument("--curve-max", type=int, default=100000, help="largest swarm of the cost curve")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench/results.json"))
    ap.add_argument("--plot", default=os.path.join(ROOT, "docs/img/performance_cost_curve.png"),
                    help="PNG of the cost curve (gnuplot); empty to skip")
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs/PERFORMANCE.md"),
                    help="Markdown file whose block between the bench markers is replaced by the results table; empty to skip")
    ap.add_argument("--cpu", type=int, default=os.cpu_count() - 1,
                    help="CPU every 1-thread run is pinned to, so the runs of a ratio share one core (default: the "
                         "last; -1: not pinned). On a shared VM one core can be slower than another for some runs")
    args = ap.parse_args()
    cpu = args.cpu if args.cpu >= 0 and os.cpu_count() > 1 else None
    work = tempfile.mkdtemp(prefix="starling-bench-")
    scen = lambda name: os.path.join(ROOT, "scenarios", name + ".yaml")
    results = {"machine": {"host": platform.node(), "cpus": os.cpu_count(), "platform": platform.platform(),
                           "single_thread_cpu": cpu},
               "date": time.strftime("%Y-%m-%d %H:%M:%S"),
               "commit": subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                                        text=True).stdout.strip()}

    def interleaved(variants, repeats):
        """Runs every (name, scenario, sets, threads) variant `repeats` times, interleaved so a
        change of the machine's load hits all alike; returns name -> list of (wall, summary, peak, out)."""
        runs = {name: [] for name, *_ in variants}
        for k in range(repeats):
            for name, scenario, sets, threads in variants:
                out = os.path.join(work, f"{name}_{k}")
                timing, summary, peak = run(args.exe, scenario, out, sets, threads, cpu)
                runs[name].append((timing["wall_seconds"], summary, peak, out))
                print(f"{name} run {k + 1}: {timing['wall_seconds']:.3f} s, "
                      f"{summary['simulated_seconds'] / timing['wall_seconds']:.2f}x real time", file=sys.stderr)
        return runs

    def same_outputs(a, b):
        return all(filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False)
                   for f in ("trajectory.csv", "metrics.csv", "obstacles.csv", "leader.csv", "summary.json"))

    def stats(runs):
        walls = [r[0] for r in runs]
        summary = runs[0][1]
        med = statistics.median(walls)
        return {"wall_seconds_median": med, "wall_seconds_min": min(walls), "wall_seconds_max": max(walls),
                "runs": len(walls), "simulated_seconds": summary["simulated_seconds"],
                "real_time_factor": summary["simulated_seconds"] / med,
                "uav_steps_per_second": summary["steps"] * summary["uav_count"] / med,
                "peak_rss_mib": max(r[2] for r in runs) / 1024}

    # 1, 2, 4 and 5 on the paper scenario.
    dense = scen("obstacle_dense")
    od = interleaved([("dense_raycast_1", dense, ["sensor.type=raycast"], 1),
                      ("dense_oracle_1", dense, ["sensor.type=oracle"], 1),
                      ("dense_raycast_2", dense, ["sensor.type=raycast"], 2),
                      ("dense_realistic_1", dense, ["sensor.type=raycast", "conditions=realistic"], 1)], args.repeats)
    st = {name: stats(runs) for name, runs in od.items()}
    results["obstacle_dense"] = st
    results["target1_rays"] = {
        "raycast_real_time_factor": st["dense_raycast_1"]["real_time_factor"],
        "ratio_raycast_over_oracle": st["dense_raycast_1"]["wall_seconds_median"] / st["dense_oracle_1"]["wall_seconds_median"],
        "target_real_time_factor": 100, "target_ratio": 1.5}
    results["target2_step"] = {"oracle_real_time_factor": st["dense_oracle_1"]["real_time_factor"],
                               "target_real_time_factor": 300}
    results["target5_realistic"] = {
        "ratio_realistic_over_ideal": st["dense_realistic_1"]["wall_seconds_median"] / st["dense_raycast_1"]["wall_seconds_median"],
        "target_ratio": 1.3}

    # What a second CPU can give on this machine: the ray-cast run alone on each of two CPUs,
    # then on both at once as two processes. On two real cores the pair takes as long as one
    # run alone (2x the throughput); on a VM whose CPUs share a core or its memory path, less,
    # and target 4's speed-ups are bounded by it.
    if cpu is not None:
        pair = (cpu, 0 if cpu != 0 else 1)
        alone, together = {c: [] for c in pair}, []
        for k in range(args.repeats):
            for c in pair:
                alone[c].append(run(args.exe, dense, os.path.join(work, f"alone_{c}_{k}"), ["sensor.type=raycast"], 1, c)[0])
            started = [start(args.exe, dense, os.path.join(work, f"pair_{c}_{k}"), ["sensor.type=raycast"], 1, c)
                       for c in pair]
            together += [finish(s)[0] for s in started]
        med = lambda timings: statistics.median(t["wall_seconds"] for t in timings)
        # Per CPU too: on a shared VM one CPU can run the same work a third slower than the other
        # for minutes at a time, and the 1-thread runs are all on the first of the pair.
        results["machine"]["two_cpus"] = {"cpus": list(pair),
                                          "alone_wall_seconds_median": {str(c): med(alone[c]) for c in pair},
                                          "together_wall_seconds_median": med(together),
                                          "throughput": 2 * med(alone[pair[0]] + alone[pair[1]]) / med(together)}
        print(f"two CPUs: {results['machine']['two_cpus']}", file=sys.stderr)

    # 3 and 4 on murmuration, full duration unless told otherwise.
    sets = [f"duration={args.murmuration_seconds}"] if args.murmuration_seconds else []
    mur = interleaved([("murmuration_1", scen("murmuration"), sets, 1), ("murmuration_2", scen("murmuration"), sets, 2)],
                      args.murmuration_repeats)
    m1, m2 = stats(mur["murmuration_1"]), stats(mur["murmuration_2"])
    s2 = mur["murmuration_2"][0][1]
    m2.update({"order_mean": s2["order"]["mean"], "uav_contacts_max": s2["uav_contacts"]["max"],
               "safety_min": s2["safety"]["min"], "target_real_time_factor": 1.0, "target_peak_rss_mib": 1024,
               "target_order_mean": 0.9})
    results["target3_murmuration_threads2"] = m2
    results["target4_threads"] = {
        "murmuration_speedup": m1["wall_seconds_median"] / m2["wall_seconds_median"],
        "obstacle_dense_speedup": st["dense_raycast_1"]["wall_seconds_median"] / st["dense_raycast_2"]["wall_seconds_median"],
        "outputs_identical": same_outputs(mur["murmuration_1"][0][3], mur["murmuration_2"][0][3])
        and same_outputs(od["dense_raycast_1"][0][3], od["dense_raycast_2"][0][3]),
        "target_speedup": 1.8}

    # 3. Cost per UAV-step over n at murmuration's density, both interaction modes.
    curve = {"metric": [], "topological": []}
    for n in [n for n in (100, 300, 1000, 3000, 10000, 30000, 100000) if n <= args.curve_max]:
        for mode in curve:
            out = os.path.join(work, f"scale_{mode}_{n}")
            timing, summary, peak = run(args.exe, scen("murmuration"), out,
                                        scaled_box(n) + ["duration=2", f"controller.interaction={mode}"], threads=1,
                                        cpu=cpu)
            cost = timing["wall_seconds"] / (summary["steps"] * n)
            curve[mode].append({"uavs": n, "wall_seconds": timing["wall_seconds"], "seconds_per_uav_step": cost,
                                "peak_rss_mib": peak / 1024})
            print(f"n = {n}, {mode}: {cost * 1e6:.2f} us per UAV-step", file=sys.stderr)
            shutil.rmtree(out)
    results["cost_curve"] = curve
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    tmp = args.out + ".partial"
    with open(tmp, "w") as f:
        json.dump(results, f, indent=2)
        f.write("\n")
    os.replace(tmp, args.out)
    print(f"bench: wrote {args.out}", file=sys.stderr)
    if args.plot:
        plot_cost_curve(curve, args.plot, results["commit"])
    if args.doc:
        write_table(results, args.doc)


BEGIN, END = "<!-- bench.py: begin -->", "<!-- bench.py: end -->"


def verdict(ok):
    return "**met**" if ok else "**not met**"


def two_cpus_note(m):
    """What the machine's two CPUs gave while the targets were measured (target 4's row)."""
    alone = ", ".join(f"CPU {c} {m['alone_wall_seconds_median'][str(c)]:.3f} s" for c in m["cpus"])
    return (f" (the ray-cast run alone: {alone}; two at once, one per CPU: {m['throughput']:.2f}x the throughput "
            "of one alone)")


def write_table(r, path):
    """Replaces the block between BEGIN and END in `path` with the targets against the measurements."""
    od, t1, t2, t3, t4, t5 = (r["obstacle_dense"], r["target1_rays"], r["target2_step"], r["target3_murmuration_threads2"],
                              r["target4_threads"], r["target5_realistic"])
    ray, orc = od["dense_raycast_1"], od["dense_oracle_1"]
    curve = r["cost_curve"]
    per = lambda mode: ", ".join(f"{c['uavs']:,}: {c['seconds_per_uav_step'] * 1e6:.2f}" for c in curve[mode])
    rows = [
        ("1. rays nearly free: `obstacle_dense`, ray-cast, 1 thread", ">= 100x real time, and <= 1.5x the oracle run",
         f"{t1['raycast_real_time_factor']:.0f}x real time (median {ray['wall_seconds_median']:.3f} s of {ray['runs']}); "
         f"{t1['ratio_raycast_over_oracle']:.2f}x the oracle run",
         verdict(t1["raycast_real_time_factor"] >= 100 and t1["ratio_raycast_over_oracle"] <= 1.5)),
        ("2. the step: `obstacle_dense`, oracle, 1 thread", ">= 300x real time",
         f"{t2['oracle_real_time_factor']:.0f}x (median {orc['wall_seconds_median']:.3f} s of {orc['runs']})",
         verdict(t2["oracle_real_time_factor"] >= 300)),
        (f"3. `murmuration`, 10,000 UAVs, {t3['simulated_seconds']:g} s, 2 threads", ">= 1x real time, < 1 GiB, order >= 0.9, no UAV contact",
         f"{t3['real_time_factor']:.2f}x (median {t3['wall_seconds_median']:.1f} s of {t3['runs']}), {t3['peak_rss_mib']:.0f} MiB, "
         f"order {t3['order_mean']:.3f}, UAV contacts at most {t3['uav_contacts_max']:g} pairs",
         verdict(t3["real_time_factor"] >= 1 and t3["peak_rss_mib"] < 1024 and t3["order_mean"] >= 0.9
                 and t3["uav_contacts_max"] == 0)),
        ("4. two cores: 2 threads against 1", ">= 1.8x on both, byte-identical outputs",
         f"murmuration {t4['murmuration_speedup']:.2f}x, obstacle_dense {t4['obstacle_dense_speedup']:.2f}x; outputs "
         + ("identical" if t4["outputs_identical"] else "**differ**")
         + (two_cpus_note(r["machine"]["two_cpus"]) if "two_cpus" in r["machine"] else ""),
         verdict(min(t4["murmuration_speedup"], t4["obstacle_dense_speedup"]) >= 1.8 and t4["outputs_identical"])),
        ("5. realism: `obstacle_dense --conditions realistic`, 1 thread", "<= 1.3x the ideal run",
         f"{t5['ratio_realistic_over_ideal']:.2f}x", verdict(t5["ratio_realistic_over_ideal"] <= 1.3)),
    ]
    m = r["machine"]
    lines = [BEGIN,
             f"Measured on {r['date']} at commit {r['commit']} with `python3 scripts/bench.py` ({m['cpus']} CPUs, "
             f"{m['platform']}); medians of runs interleaved across the variants, wall time of the run itself "
             "(timing.json)"
             + (f"; every 1-thread run pinned to CPU {m['single_thread_cpu']}" if m.get("single_thread_cpu") is not None
                else "")
             + ". Written by the command; do not edit by hand.",
             "",
             "| target | goal | measured | verdict |", "|---|---|---|---|"]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows]
    lines += ["", "Cost per UAV-step (us, `murmuration` at its initial density, 2 s, 1 thread), metric: " + per("metric")
              + "; topological: " + per("topological") + ".", END]
    with open(path) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        sys.exit(f"bench: {path} has no {BEGIN} ... {END} block")
    head, rest = text.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        f.write(head + "\n".join(lines) + tail)
    os.replace(tmp, path)
    print(f"bench: wrote the table of {path}", file=sys.stderr)


def plot_cost_curve(curve, path, commit):
    """The cost per UAV-step over n (log-log), with gnuplot; skipped if it is missing."""
    if shutil.which("gnuplot") is None:
        print("bench: gnuplot not found, cost curve not plotted", file=sys.stderr)
        return
    blocks = "".join("".join(f"{c['uavs']} {c['seconds_per_uav_step'] * 1e6}\n" for c in curve[mode]) + "e\n"
                     for mode in ("metric", "topological"))
    script = f"""set terminal pngcairo size 720,420 font ",10"
set output "{path}.partial"
set logscale xy
set grid
set xlabel "UAVs (murmuration density, 2 s simulated, 1 thread)"
set ylabel "wall time per UAV-step (us)"
set title "Cost per UAV-step over swarm size (commit {commit})"
set key top left
plot "-" using 1:2 with linespoints lw 2 pt 7 title "metric (every neighbour within R)", \\
     "-" using 1:2 with linespoints lw 2 pt 5 title "topological (7 nearest)"
{blocks}"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.replace(path + ".partial", path)
    print(f"bench: wrote {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
