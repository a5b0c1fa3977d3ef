#!/usr/bin/python3
"""The wall pressure at P and the end-wall elevations of sloshing3D runs.

    ./plotSloshing.py CASE [CASE2 ...]

Reads CASE/postProcessing/wallPressure and waterLevel (the newest start time
first, so a restarted run is joined), writes CASE/sloshing-pressure.png and
CASE/sloshing-elevation.png (every case given on the same axes), and prints,
per case and wall, each period's largest pressure and its time, the mean
time between them against 2 pi / omega, and, with two cases, how far their
P histories differ.
"""
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

OMEGA = 4.49                     # rad/s, constant/dynamicMotionDict
PERIOD = 2 * math.pi / OMEGA     # 1.399 s
WALLS = ("x = 0 (reached first)", "x = L (moved towards first)")


def read_series(case, name, field):
    """Rows of postProcessing/<name>/<t0>/<field> over every start time, later starts replacing the overlap."""
    folder = os.path.join(case, "postProcessing", name)
    starts = sorted(os.listdir(folder), key=float)
    rows = []
    for start in starts:
        t0 = float(start)
        rows = [r for r in rows if r[0] < t0]
        with open(os.path.join(folder, start, field)) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                rows.append([float(w) for w in line.split()])
    return np.array(rows)


def impacts(t, p):
    """Each full period's largest pressure after the first (the build-up): (times, peaks)."""
    times, peaks = [], []
    for k in range(1, int(t[-1] / PERIOD)):
        inside = (t >= k * PERIOD) & (t < (k + 1) * PERIOD) & np.isfinite(p)
        if inside.any():
            i = np.argmax(np.where(inside, p, -np.inf))
            times.append(t[i])
            peaks.append(p[i])
    return np.array(times), np.array(peaks)


def main(cases):
    pressure = {c: read_series(c, "wallPressure", "p") for c in cases}
    level = {c: read_series(c, "waterLevel", "elevation") for c in cases}
    fig, axes = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    for c in cases:
        t = pressure[c][:, 0]
        for w, ax in enumerate(axes):
            p = pressure[c][:, 1 + w]
            ax.plot(t, p, lw=0.7, label=c)
            times, peaks = impacts(t, p)
            print(f"{c}: P at the wall {WALLS[w]}: {len(peaks)} periods after the first")
            for tk, pk in zip(times, peaks):
                print(f"    peak {pk:9.1f} Pa at t = {tk:.3f} s")
            if len(times) > 1:
                mean = np.diff(times).mean()
                print(f"    mean time between peaks {mean:.4f} s, 2 pi / omega = {PERIOD:.4f} s "
                      f"({100 * (mean / PERIOD - 1):+.2f} %)")
    for w, ax in enumerate(axes):
        ax.set_ylabel("p at P (Pa)")
        ax.set_title(f"P, 0.12 m above the floor on the wall at {WALLS[w]}", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    for c in cases:
        fig.savefig(os.path.join(c, "sloshing-pressure.png"), dpi=110)
    if len(cases) == 2:
        a, b = (pressure[c] for c in cases)
        for w in range(2):
            pb = np.interp(a[:, 0], b[:, 0], np.nan_to_num(b[:, 1 + w]))
            pa = np.nan_to_num(a[:, 1 + w])
            both = a[:, 0] <= b[-1, 0]
            rms = math.sqrt(np.mean((pa[both] - pb[both]) ** 2))
            print(f"{cases[0]} against {cases[1]}, wall {WALLS[w]}: RMS difference {rms:.1f} Pa, "
                  f"{100 * rms / max(np.abs(pa[both]).max(), 1e-30):.1f} % of the largest")

    fig, ax = plt.subplots(figsize=(11, 4))
    for c in cases:
        for w, style in enumerate(("-", "--")):
            ax.plot(level[c][:, 0], level[c][:, 1 + w], style, lw=0.8, label=f"{c}, 0.02 m from {WALLS[w]}")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("elevation (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    for c in cases:
        fig.savefig(os.path.join(c, "sloshing-elevation.png"), dpi=110)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
