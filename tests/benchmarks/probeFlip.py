#!/usr/bin/python3
"""The every-other-step pressure flip of issue 11 at one probe, per time window.

    probeFlip.py CASE PROBES COLUMN FROM:TO [FROM:TO ...]
    e.g. probeFlip.py tutorials/damBreak3D boxFront 0 1.5:2.8 2.8:6     (P1)
         probeFlip.py tutorials/damBreak2D wallPressure 0 0.4:0.7 0.7:0.9

Reads postProcessing/PROBES/<t0>/p over every start time of a restarted run
(later starts replacing the overlap) and prints, for each window (FROM, TO],
the samples' mean, std/mean and the share of samples that are exactly 0 (a
negative solution clamped to 0: the flip's low half), as the validation
tests measure them (DamBreak2D's wall probe).
"""
import os
import sys

import numpy as np


def read_probes(case, name):
    folder = os.path.join(case, "postProcessing", name)
    rows = []
    for start in sorted(os.listdir(folder), key=float):
        rows = [r for r in rows if r[0] < float(start)]
        with open(os.path.join(folder, start, "p")) as f:
            rows += [[float(w) for w in line.split()] for line in f if line.strip() and not line.startswith("#")]
    return np.array(rows)


def main(case, name, column, windows):
    data = read_probes(case, name)
    t, p = data[:, 0], data[:, 1 + int(column)]
    for window in windows:
        start, end = (float(v) for v in window.split(":"))
        inside = p[(t > start) & (t <= end)]
        if inside.size == 0:
            print(f"{case} {name}[{column}] ({start:g}, {end:g}] s: no samples (the run ends at {t[-1]:g} s)")
            continue
        print(f"{case} {name}[{column}] ({start:g}, {end:g}] s: mean {inside.mean():.0f} Pa, "
              f"std/mean {inside.std() / inside.mean():.2f}, zero samples {100 * np.mean(inside == 0):.1f} % "
              f"of {inside.size}")


if __name__ == "__main__":
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:])
