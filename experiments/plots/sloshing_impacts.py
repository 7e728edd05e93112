#!/usr/bin/env python3
"""Impacts at a wall pressure sensor of a periodically forced tank (SPHERIC benchmark 10,
experiments/spheric10_sloshing.json; docs/results.md "SPHERIC 10").

For each run folder of a comparison, reads probe_<sensor>.csv (t, p in Pa) and reports, in each
forcing period from release, the time and value of the largest pressure: one lateral impact per
period at a sensor on one wall (`--skip N` leaves out the first N periods). Pressures are printed in mbar (the
benchmark's unit, 1 mbar = 100 Pa). Usage:

    python3 experiments/plots/sloshing_impacts.py results/spheric10_sloshing --period 1.6295 \
        --sensor sensor1 --impacts 4
"""
import argparse
import csv
import math
import os
import sys


def read_probe(path):
    t, p = [], []
    with open(path) as f:
        rows = csv.reader(line for line in f if not line.startswith("#"))
        next(rows, None)  # header
        for row in rows:
            if len(row) >= 2:
                ti, pi = float(row[0]), float(row[1])
                if math.isfinite(ti) and math.isfinite(pi):
                    t.append(ti)
                    p.append(pi)
    return t, p


def impacts(t, p, period, count, skip):
    out = []
    for k in range(skip, skip + count):
        lo, hi = k * period, (k + 1) * period
        best = None
        for ti, pi in zip(t, p):
            if lo <= ti < hi and (best is None or pi > best[1]):
                best = (ti, pi)
        out.append(best)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", help="a compare output folder (one sub-folder per plugin)")
    ap.add_argument("--period", type=float, required=True, help="the forcing period (s)")
    ap.add_argument("--sensor", default="sensor1")
    ap.add_argument("--impacts", type=int, default=4)
    ap.add_argument("--skip", type=int, default=0, help="forcing periods left out at the start")
    a = ap.parse_args()
    print("| plugin | " + " | ".join(f"impact {k}: t (s), p (mbar)" for k in range(1, a.impacts + 1)) + " |")
    print("|---|" + "---:|" * a.impacts)
    for name in sorted(os.listdir(a.folder)):
        path = os.path.join(a.folder, name, f"probe_{a.sensor}.csv")
        if not os.path.isfile(path):
            continue
        t, p = read_probe(path)
        cells = []
        for hit in impacts(t, p, a.period, a.impacts, a.skip):
            cells.append("–" if hit is None else f"{hit[0]:.3f}, {hit[1] / 100.0:.1f}")
        print(f"| {name} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
