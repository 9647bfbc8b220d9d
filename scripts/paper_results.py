#!/usr/bin/env python3
"""Runs the paper comparison and writes docs/RESULTS.md.

For each paper scenario, each controller configuration (starling literal,
starling calibrated, olfati_saber, plus the labelled sensitivity variants) and
each sensor (raycast, oracle), runs the seeds as `starling sweep`s (the one
experiment engine: its run list, overrides, resume and executor) and
tabulates each run's comparison statistics as `starling stats` prints them
(mean and spread over the seeds): the summary.json numbers and the order
parameter over the avoidance window, computed by the same C++ code that judges
the claims in `starling compare`. Python 3 standard library only.

    python3 scripts/paper_results.py                      # build/, seeds 1-5, 2 jobs
    python3 scripts/paper_results.py --bin build-ctl/src/cli/starling --seeds 1 2 3 4 5 --jobs 2
"""

import argparse
import csv
import datetime
import json
import math
import pathlib
import platform
import shlex
import shutil
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENARIOS = ["obstacle_dense", "dynamic_threat", "static_and_dynamic"]
SENSORS = ["raycast", "oracle"]

# (label, controller type, fixed overrides). The first three are the
# comparison the paper makes; the rest are sensitivity variants of documented
# switches, reported separately and not part of any preset.
CONFIGS = [
    ("starling literal", "starling", {"controller.profile": "literal"}),
    ("starling calibrated", "starling", {"controller.profile": "calibrated"}),
    ("olfati_saber", "olfati_saber", {}),
]
VARIANTS = [
    ("calibrated, c5 = 8 (larger evasion gain)", "starling", {"controller.profile": "calibrated", "controller.c5": 8}),
    ("calibrated, position_form per_metre", "starling",
     {"controller.profile": "calibrated", "controller.position_form": "per_metre"}),
    ("calibrated, vehicle.rear_command_turn (extension)", "starling",
     {"controller.profile": "calibrated", "vehicle.rear_command_turn": "true"}),
]


def sweep_config(binary, name, scenarios, controller, sets, sensors, seeds, out_dir, jobs):
    """Runs one configuration as a sweep (bases x sensors x seeds, runs kept); returns
    {(scenario, sensor, seed): per-run statistics}."""
    out = out_dir / name
    shutil.rmtree(out, ignore_errors=True)  # every call runs afresh: a rebuilt binary must not reuse runs
    out.mkdir(parents=True)
    sweep = out / "sweep.yaml"
    lines = ["base:"] + [f"  - {ROOT / 'scenarios' / (s + '.yaml')}" for s in scenarios]
    lines += [f"controllers: [{controller}]", f"seeds: [{', '.join(map(str, seeds))}]",
              f"grid: {{sensor.type: [{', '.join(sensors)}]}}"]
    if sets:
        lines.append("set: {" + ", ".join(f"{k}: {v}" for k, v in sets.items()) + "}")
    sweep.write_text("\n".join(lines) + "\n")
    subprocess.run([str(binary), "sweep", str(sweep), "--out", str(out / "sweep"), "--jobs", str(jobs),
                    "--keep-runs", "--no-plots", "--quiet"], check=True)
    with open(out / "sweep" / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    dirs = [out / "sweep" / "runs" / r["run_id"] for r in rows]
    # The comparison statistics as `starling compare` computes them, avoidance window included
    # (docs/REPORTS.md): one definition, in the C++ code, not another one here.
    stats = json.loads(subprocess.run([str(binary), "stats", *map(str, dirs)], check=True, capture_output=True,
                                      text=True).stdout)["runs"]
    results = {}
    for row, d, st in zip(rows, dirs, stats):
        m = st["metrics"]
        results[(row["scenario"], row["sensor.type"], int(row["seed"]))] = {
            "safety_min": m["safety.min"],
            "clearance_min": m["min_obstacle_clearance.min"],
            "uav_distance_min": m["min_uav_distance.min"],
            "order_mean": m["order.mean"],
            "order_min": m["order.min"],
            "window_order_mean": m["avoidance.order_mean"],
            "window_order_min": m["avoidance.order_min"],
            "final_tracking": m["final.tracking_error"],
            "uavs_in_zone": m["contacts.uavs_ever_in_obstacle_zone"],
            "obstacle_contact_steps": float(row["contacts.obstacle_contact_steps"]),
            "uav_pair_contacts": m["contacts.uav_pair_contacts_total"],
            "complete": st["complete"],
            "wall_seconds": json.loads((d / "timing.json").read_text())["wall_seconds"],
        }
        (d / "trajectory.csv").unlink(missing_ok=True)  # large, and not needed here
    return results


def cell(values, digits):
    values = [v for v in values if v is not None and not math.isnan(v)]
    if not values:
        return "n/a"
    m = statistics.fmean(values)
    s = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{m:.{digits}f} ± {s:.{digits}f}"


COLUMNS = [
    ("min safety", "safety_min", 3),
    ("min obstacle clearance (m)", "clearance_min", 2),
    ("min UAV distance (m)", "uav_distance_min", 2),
    ("mean order", "order_mean", 4),
    ("min order", "order_min", 3),
    ("avoidance mean order", "window_order_mean", 4),
    ("avoidance min order", "window_order_min", 3),
    ("final tracking error (m)", "final_tracking", 2),
    ("UAVs ever in a zone", "uavs_in_zone", 1),
    ("obstacle-contact steps", "obstacle_contact_steps", 0),
    ("UAV pair contacts", "uav_pair_contacts", 0),
]


def table(rows):
    head = "| configuration | sensor | " + " | ".join(c[0] for c in COLUMNS) + " |"
    sep = "|---|---|" + "---|" * len(COLUMNS)
    lines = [head, sep]
    for label, sensor, runs in rows:
        cells = [cell([r[key] for r in runs], d) for _, key, d in COLUMNS]
        lines.append(f"| {label} | {sensor} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=str(ROOT / "build" / "src" / "cli" / "starling"))
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out-dir", default="/tmp/starling-paper-results")
    ap.add_argument("--output", default=str(ROOT / "docs" / "RESULTS.md"))
    ap.add_argument("--no-variants", action="store_true", help="skip the sensitivity variants")
    ap.add_argument("--scenarios", nargs="+", default=SCENARIOS, choices=SCENARIOS)
    ap.add_argument("--sensors", nargs="+", default=SENSORS, choices=SENSORS)
    args = ap.parse_args()
    scenarios, sensors = args.scenarios, args.sensors
    binary = pathlib.Path(args.bin).resolve()
    out_dir = pathlib.Path(args.out_dir)
    configs = CONFIGS + ([] if args.no_variants else VARIANTS)

    results = {}
    for index, (label, controller, sets) in enumerate(configs):
        print(f"[{index + 1}/{len(configs)}] {label}", flush=True)
        runs = sweep_config(binary, f"config{index}", scenarios, controller, sets, sensors, args.seeds, out_dir,
                            args.jobs)
        for (scenario, sensor, seed), r in runs.items():
            results[(scenario, label, sensor, seed)] = r

    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    command = "python3 scripts/paper_results.py " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    wall = sum(r["wall_seconds"] for r in results.values())
    doc = [
        "# Results: the paper's comparison, starling against the Olfati-Saber baseline",
        "",
        f"Produced by `{command.strip()}` (commit {commit}, {datetime.date.today()}, "
        f"{platform.machine()}, {len(results)} runs, {wall:.0f} s of simulation wall time). "
        "Do not edit by hand; rerun the command.",
        "",
        "Each cell is the mean ± sample standard deviation over seeds " + ", ".join(map(str, args.seeds)) +
        " of the per-run value in `summary.json` (minima and means over every step). "
        "*Avoidance* order is over each run's avoidance window (docs/REPORTS.md: from the first to the last "
        "recorded sample in which some UAV is within sensor range of an obstacle surface, ground truth), which "
        "excludes the initial transient; the whole-run minimum order is the random initial state. *Min safety* is 1 - (UAVs whose body touches an "
        "obstacle zone) / n (docs/MODEL.md, World and contacts); *contacts* are summed over steps. Raycast and oracle rows of the same "
        "configuration are adjacent.",
        "",
        "The configurations: `starling literal` and `starling calibrated` are the two presets "
        "(docs/MODEL.md, Controllers); `olfati_saber` is the baseline with its documented defaults (docs/MODEL.md, `olfati_saber`). "
        "The sensitivity variants below the line change one documented switch of the calibrated preset; "
        "they are not presets and not what the claims are tested on.",
        "",
    ]
    for scenario in scenarios:
        doc += [f"## {scenario}", ""]
        rows = []
        for label, _, _ in CONFIGS:
            for sensor in sensors:
                rows.append((label, sensor, [results[(scenario, label, sensor, s)] for s in args.seeds]))
        doc += [table(rows), ""]
        if not args.no_variants:
            rows = []
            for label, _, _ in VARIANTS:
                for sensor in sensors:
                    rows.append((label, sensor, [results[(scenario, label, sensor, s)] for s in args.seeds]))
            doc += ["Sensitivity variants of the calibrated preset (not presets):", "",
                    table(rows), ""]
        if sensors != SENSORS:
            continue
        # The cost of the finite ray fan in clearance.
        doc += ["Ray fan cost (raycast minus oracle, mean over seeds):", "",
                "| configuration | min obstacle clearance (m) | min safety |", "|---|---|---|"]
        for label, _, _ in CONFIGS:
            ray = [results[(scenario, label, "raycast", s)] for s in args.seeds]
            orc = [results[(scenario, label, "oracle", s)] for s in args.seeds]
            dc = statistics.fmean(r["clearance_min"] for r in ray) - statistics.fmean(r["clearance_min"] for r in orc)
            ds = statistics.fmean(r["safety_min"] for r in ray) - statistics.fmean(r["safety_min"] for r in orc)
            doc.append(f"| {label} | {dc:+.2f} | {ds:+.3f} |")
        doc.append("")
    incomplete = [k for k, r in results.items() if not r["complete"]]
    if incomplete:
        doc += ["Incomplete runs (numerical fault): " + ", ".join("/".join(map(str, k)) for k in incomplete), ""]
    text = "\n".join(doc)
    marker = "<!-- analysis -->"
    out_path = pathlib.Path(args.output)
    # Keep any hand-written analysis below the marker.
    if out_path.exists() and marker in out_path.read_text():
        text += "\n" + marker + out_path.read_text().split(marker, 1)[1]
    out_path.write_text(text if text.endswith("\n") else text + "\n")
    print(f"wrote {out_path} ({len(results)} runs)")


if __name__ == "__main__":
    main()
