#!/usr/bin/python3
"""P step by step against its 2 ms mean, over a window of a sloshing3D run: the pressure flip of issue 11.

    plotInstantPressure.py OUT.png T0 T1 CASE [CASE2 ...]

Each CASE has the tutorial's `wallPressure` (the 2 ms mean) and may have `pInstant`, the same probes without a
window (longRunsOnDevice.sh's FUNCTIONS). Draws both walls over [T0, T1] and prints, for each case with
pInstant, its wet samples after 1 s (the 20-step mean above 400 Pa): how many are exactly 0 (a clamped
negative pressure) and the RMS of the second difference over the mean (about 0.05 for a smooth hump, 2-5 when
it flips every other step).
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tutorials",
                                "sloshing3D"))
from plotSloshing import WALLS, read_series  # noqa: E402


def flip_figures(series, column):
    t, p = series[:, 0], np.nan_to_num(series[:, column])
    wet = (np.convolve(p, np.ones(20) / 20, "same") > 400) & (t > 1)
    second = p[2:] - 2 * p[1:-1] + p[:-2]
    return wet.sum(), np.mean(p[wet] == 0), np.sqrt(np.mean(second[wet[1:-1]] ** 2)) / p[wet].mean()


def main(out, t0, t1, cases):
    fig, axes = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    for case in cases:
        name = os.path.basename(os.path.normpath(case))
        mean = read_series(case, "wallPressure", "p")
        instant = (read_series(case, "pInstant", "p")
                   if os.path.isdir(os.path.join(case, "postProcessing", "pInstant")) else None)
        for column, (ax, wall) in enumerate(zip(axes, WALLS), start=1):
            if instant is not None:
                m = (instant[:, 0] >= t0) & (instant[:, 0] <= t1)
                ax.plot(instant[m, 0], instant[m, column], lw=0.5, label=f"{name}, each step")
                n, zeros, swing = flip_figures(instant, column)
                print(f"{name}, wall {wall}: {n} wet samples, {100 * zeros:.2f} % of them 0, "
                      f"RMS second difference / mean {swing:.3f}")
            m = (mean[:, 0] >= t0) & (mean[:, 0] <= t1)
            ax.plot(mean[m, 0], mean[m, column], lw=1.0, label=f"{name}, 2 ms mean")
            ax.set_title(f"P, 0.12 m above the floor on the wall at {wall}", fontsize=10)
            ax.set_ylabel("p at P (Pa)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4:])
