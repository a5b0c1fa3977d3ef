#!/usr/bin/python3
"""The frequency and decay of the free first sloshing mode of a freeSloshing2D or freeSloshing3D run.

    ./naturalFrequency.py [CASE]     (default: this folder)

Takes h, the still-water depth, as the generated fluid's area over the tank
length in 2D (the log's fluid count times l0^2 / L), its volume over the
floor in 3D (count l0^3 / (L W), W = 0.48 m), and omega_1 = sqrt(g k tanh(k h)),
k = pi / L (../shared/validation/analytic_sloshing_natural_frequencies.csv).
Fits eta(t) = c + A exp(-d t) cos(w t + phi) over the first five periods to
  - the first mode's amplitude a1(t) = (2 / L) int eta cos(pi x / L) dx, from the
    gauges along the tank (alongTank, at the middles of equal parts of it), and
  - the elevation 0.02 m from the left end wall (endWalls, first column),
and prints, for each, w against omega_1, the amplitude kept after five
periods (exp(-5 d T)) and each period's half-swing; writes
naturalFrequency.png. The targets (issue 13): w within 1 % of omega_1 and at
least half the amplitude kept over five periods.
"""
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import curve_fit

L, W, G = 0.79, 0.48, 9.81


def series(case, name):
    """postProcessing/<name>/<t0>/elevation over every start time of a restarted run, later starts replacing the overlap."""
    folder = os.path.join(case, "postProcessing", name)
    rows = []
    for start in sorted(os.listdir(folder), key=float):
        rows = [r for r in rows if r[0] < float(start)]
        with open(os.path.join(folder, start, "elevation")) as f:
            rows += [[float(w) for w in line.split()] for line in f if line.strip() and not line.startswith("#")]
    return np.array(rows)


def locations(case, name):
    """The x of each gauge, from the '# Probe i (x y z)' lines of its file."""
    folder = os.path.join(case, "postProcessing", name)
    start = sorted(os.listdir(folder), key=float)[0]
    with open(os.path.join(folder, start, "elevation")) as f:
        return np.array([float(m.group(1)) for m in (re.match(r"# Probe \d+ \(([^ ]+) ", line) for line in f) if m])


def depth(case):
    """The still-water depth of the generated fluid: its particles' area over L (2D), volume over L W (3D)."""
    # Allrun's log.mpsSolver, or the first call's of tests/benchmarks/longRunsOnDevice.sh (log.mpsSolver.1).
    logs = [f for f in ("log.mpsSolver", "log.mpsSolver.1") if os.path.isfile(os.path.join(case, f))]
    if not logs:
        sys.exit(f"naturalFrequency.py: no log.mpsSolver in {case}: the depth is taken from its particle count")
    log = open(os.path.join(case, logs[0])).read()
    m = re.search(r"Particles: (\d+) fluid.*, ([23])D, spacing ([0-9.e-]+) m", log)
    dimensions = int(m.group(2))
    return int(m.group(1)) * float(m.group(3)) ** dimensions / (L if dimensions == 2 else L * W)


def decaying(t, c, a, d, w, phi):
    return c + a * np.exp(-d * t) * np.cos(w * t + phi)


def fit(t, y, w1, what):
    period = 2 * math.pi / w1
    inside = t <= 5 * period
    guess = [y[inside].mean(), y[0] - y[inside].mean(), 0.05, w1, 0]
    p, _ = curve_fit(decaying, t[inside], y[inside], p0=guess, maxfev=20000)
    if p[1] < 0:  # one sign for the amplitude
        p[1], p[4] = -p[1], p[4] + math.pi
    explained = 1 - np.var(y[inside] - decaying(t[inside], *p)) / np.var(y[inside])
    kept = math.exp(-p[2] * 5 * period)
    swings = [0.5 * np.ptp(y[(t >= k * period) & (t < (k + 1) * period)]) for k in range(int(t[-1] / period))]
    print(f"{what}: omega {abs(p[3]):.4f} rad/s ({100 * (abs(p[3]) / w1 - 1):+.2f} % of omega_1), "
          f"amplitude kept over five periods {kept:.2f}, fit explains {100 * explained:.0f} %; "
          "half-swing per period (mm): " + " ".join(f"{1000 * s:.1f}" for s in swings))
    return p, abs(p[3]) / w1 - 1, kept


def main(case):
    h = depth(case)
    k = math.pi / L
    w1 = math.sqrt(G * k * math.tanh(k * h))
    print(f"{case}: h = {h:.5f} m, omega_1 = {w1:.4f} rad/s (period {2 * math.pi / w1:.4f} s)")
    along = series(case, "alongTank")
    t = along[:, 0]
    x = locations(case, "alongTank")  # the middles of equal parts of [0, L]
    a1 = (2 / L) * (along[:, 1:] * np.cos(np.pi * x / L)).sum(axis=1) * (L / len(x))
    wall = series(case, "endWalls")
    fig, axes = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    for ax, (tt, y, what) in zip(axes, ((t, a1, "first mode a1"), (wall[:, 0], wall[:, 1], "elevation 0.02 m from x = 0"))):
        p, error, kept = fit(tt, y, w1, what)
        ax.plot(tt, 1000 * y, lw=0.8, label="clMPS")
        ax.plot(tt, 1000 * decaying(tt, *p), "--", lw=1,
                label=f"fit: omega {100 * error:+.1f} % of omega_1, x{kept:.2f} over 5 periods")
        ax.plot(tt, 1000 * (p[0] + p[1] * np.cos(w1 * tt + p[4])), ":", lw=1, label="undamped at omega_1")
        ax.set_ylabel(f"{what} (mm)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("t (s)")
    fig.suptitle(f"Free first-mode sloshing, L = {L} m, h = {h:.4f} m", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(case, "naturalFrequency.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__)))
