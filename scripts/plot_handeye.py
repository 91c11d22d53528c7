#!/usr/bin/python3
"""Plot of bench_handeye's CSV: the calibrated mount's error against the true one by the
number of poses, without and with pixel noise.

Usage: plot_handeye.py RESULTS_DIR   (reads handeye.csv, writes handeye.png there)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    out = sys.argv[1]
    rows = [r for r in csv.DictReader(open(os.path.join(out, "handeye.csv"))) if float(r["err_mm"]) >= 0]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, key, unit, goal in ((axes[0], "err_mm", "mm", 0.3), (axes[1], "err_deg", "deg", 0.03)):
        for noise in sorted({float(r["noise_px"]) for r in rows}):
            pts = sorted((int(r["poses"]), float(r[key])) for r in rows if float(r["noise_px"]) == noise)
            ax.plot([p for p, _ in pts], [e for _, e in pts], "o", alpha=0.6,
                    label="pixel noise sigma %g" % noise)
        ax.axhline(goal, color="r", linestyle="--", label="goal %g %s" % (goal, unit))
        ax.set_yscale("log")
        ax.set_xlabel("poses asked for")
        ax.set_ylabel("mount error (%s)" % unit)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("Eye-in-hand calibration against the simulator's true camera mount")
    fig.savefig(os.path.join(out, "handeye.png"), dpi=110, bbox_inches="tight")
    print("wrote %s/handeye.png" % out)


if __name__ == "__main__":
    main()
