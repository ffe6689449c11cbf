#!/usr/bin/env python3
"""Markdown tables for docs/accuracy.md from the sweeps measure.sh wrote.

Usage: docs/accuracy/tables.py /tmp/vermeer-accuracy NAME...

Per curve: its first and last render (seconds, RMSE), and the exchange
rate k in RMSE ~ seconds^-k fitted over its renders (least squares in
log-log; renders with an RMSE of 0 left out): doubling the time divides the
error by 2^k; "time flat" where the slowest render took less than 1.5 times
the fastest (the setting changes the error, not the time)."""
import csv
import math
import sys


def fit(points):
    pts = [(math.log(t), math.log(e)) for t, e in points if t > 0 and e > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None
    return -sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def main():
    folder = sys.argv[1]
    for name in sys.argv[2:]:
        rows = list(csv.DictReader(open(f"{folder}/{name}/sweep.csv")))
        print(f"\n**{name}**\n")
        print("| curve | values | first: s, RMSE | last: s, RMSE | k (RMSE ~ s^-k) | reference |")
        print("|---|---|---|---|---|---|")
        curves = {}
        for r in rows:
            key = r["parameter"] if r["renderer"] == "vermeer" else "POV-Ray " + r["parameter"]
            curves.setdefault(key, []).append(r)
        for key, rs in curves.items():
            pts = [(float(r["seconds"]), float(r["rmse"])) for r in rs]
            k = fit(pts)
            times = [t for t, _ in pts]
            # A curve whose renders all take about as long says nothing of a
            # rate: its setting changes the error, not the time.
            flat = max(times) < 1.5 * min(times)
            values = ", ".join(r["value"] for r in rs)
            first, last = rs[0], rs[-1]
            print(f"| {key} | {values} | {float(first['seconds']):.3g}, {float(first['rmse']):.3g} | "
                  f"{float(last['seconds']):.3g}, {float(last['rmse']):.3g} | "
                  f"{'-' if k is None else ('time flat' if flat else f'{k:.2f}')} | {rs[0]['reference']} |")


main()
