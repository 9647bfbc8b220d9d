#!/usr/bin/env python3
"""Markdown table of a sweep's aggregate.csv (docs/SWEEPS.md): one row per
(scenario, controller, grid point), the success rate with its Wilson 95%
interval and, for each figure asked for, the mean with its 95% t-interval.

  scripts/sweep_table.py DIR/aggregate.csv [--figures safety.min order.mean ...] [--digits 3]
"""
import argparse
import csv
import sys

DEFAULT_FIGURES = ["safety.min", "order.mean", "min_obstacle_clearance.min", "tracking_error.mean",
                   "final.tracking_error", "contacts.uav_contact_steps"]


def fmt(value, digits):
    return f"{float(value):.{digits}g}" if value != "" else "-"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("aggregate")
    ap.add_argument("--figures", nargs="+", default=DEFAULT_FIGURES)
    ap.add_argument("--digits", type=int, default=3, help="significant digits (default 3)")
    args = ap.parse_args()
    with open(args.aggregate, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{args.aggregate}: no rows")
    header = list(rows[0].keys())
    identity = header[:header.index("runs")]
    for fig in args.figures:
        if fig + ".mean" not in header:
            sys.exit(f"{args.aggregate}: no figure '{fig}' (columns are FIGURE.mean, ...)")
    cols = identity + ["runs", "success rate [95% CI]"] + [f"{f} [95% CI]" for f in args.figures]
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    for r in rows:
        cells = [r[k] if r[k] != "" else "-" for k in identity]
        cells.append(r["runs"] if r["runs"] == r["complete"] else f'{r["complete"]}/{r["runs"]} complete')
        cells.append(f'{100 * float(r["success_rate"]):.0f}% [{100 * float(r["success_ci_low"]):.0f}, '
                     f'{100 * float(r["success_ci_high"]):.0f}]')
        for f in args.figures:
            mean, lo, hi = r[f + ".mean"], r[f + ".ci_low"], r[f + ".ci_high"]
            cell = fmt(mean, args.digits)
            if lo != "":
                cell += f" [{fmt(lo, args.digits)}, {fmt(hi, args.digits)}]"
            cells.append(cell)
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
