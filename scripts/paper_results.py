#!/usr/bin/env python3
"""Runs the paper comparison and writes docs/RESULTS.md.

For each paper scenario, each controller configuration (starling literal,
starling calibrated, olfati_saber, plus the labelled sensitivity variants) and
each sensor (raycast, oracle), runs `starling run` over several seeds and
tabulates each run's comparison statistics as `starling stats` prints them
(mean and spread over the seeds): the summary.json numbers and the order
parameter over the avoidance window, computed by the same C++ code that judges
the claims in `starling compare`. Python 3 standard library only.

    python3 scripts/paper_results.py                      # build/, seeds 1-5, 2 jobs
    python3 scripts/paper_results.py --bin build-ctl/src/cli/starling --seeds 1 2 3 4 5 --jobs 2
"""

import argparse
import concurrent.futures
import datetime
import json
import math
import os
import pathlib
import platform
import shlex
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENARIOS = ["obstacle_dense", "dynamic_threat", "static_and_dynamic"]
SENSORS = ["raycast", "oracle"]

# (label, controller type, --set assignments). The first three are the
# comparison the paper makes; the rest are sensitivity variants of documented
# switches, reported separately and not part of any preset.
CONFIGS = [
    ("starling literal", "starling", ["controller.profile=literal"]),
    ("starling calibrated", "starling", ["controller.profile=calibrated"]),
    ("olfati_saber", "olfati_saber", []),
]
VARIANTS = [
    ("calibrated, c5 = 8 (larger evasion gain)", "starling", ["controller.profile=calibrated", "controller.c5=8"]),
    ("calibrated, position_form per_metre", "starling",
     ["controller.profile=calibrated", "controller.position_form=per_metre"]),
    ("calibrated, vehicle.rear_command_turn (extension)", "starling",
     ["controller.profile=calibrated", "vehicle.rear_command_turn=true"]),
]


def run_one(binary, scenario, controller, sets, sensor, seed, out_dir):
    out = out_dir / f"{scenario}" / f"{controller}-{'_'.join(s.split('=')[1] for s in sets) or 'default'}" / sensor / str(seed)
    cmd = [str(binary), "run", str(ROOT / "scenarios" / f"{scenario}.yaml"), "--set", f"seed={seed}",
           "--controller", controller, "--sensor", sensor, "--quiet", "--force", "--threads", "1", "--out", str(out)]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    summary = json.loads((out / "summary.json").read_text())
    # The comparison statistics as `starling compare` computes them, avoidance window included
    # (docs/REPORTS.md): one definition, in the C++ code, not another one here.
    stats = json.loads(subprocess.run([str(binary), "stats", str(out)], check=True, capture_output=True,
                                      text=True).stdout)["runs"][0]["metrics"]
    (out / "trajectory.csv").unlink(missing_ok=True)  # large, and not needed here
    return {
        "safety_min": stats["safety.min"],
        "clearance_min": stats["min_obstacle_clearance.min"],
        "uav_distance_min": stats["min_uav_distance.min"],
        "order_mean": stats["order.mean"],
        "order_min": stats["order.min"],
        "window_order_mean": stats["avoidance.order_mean"],
        "window_order_min": stats["avoidance.order_min"],
        "final_tracking": stats["final.tracking_error"],
        "uavs_in_zone": stats["contacts.uavs_ever_in_obstacle_zone"],
        "obstacle_contact_steps": summary["contacts"]["obstacle_contact_steps"],
        "uav_pair_contacts": stats["contacts.uav_pair_contacts_total"],
        "complete": summary["complete"],
        "wall_seconds": json.loads((out / "timing.json").read_text())["wall_seconds"],
    }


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

    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for scenario in scenarios:
            for label, controller, sets in configs:
                for sensor in sensors:
                    for seed in args.seeds:
                        key = (scenario, label, sensor, seed)
                        jobs[key] = pool.submit(run_one, binary, scenario, controller, sets, sensor, seed, out_dir)
        results = {k: f.result() for k, f in jobs.items()}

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
