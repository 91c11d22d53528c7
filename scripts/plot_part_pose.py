#!/usr/bin/python3
"""Box plots of bench_part_pose's errors by part and method.

Usage: plot_part_pose.py RESULTS_DIR   (reads part_pose.csv, writes part_pose_error.png there)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METHODS = ["depth", "edges", "edges+klt", "edges+depth", "edges+klt+depth", "kept", "kept_by_edges"]


def main():
    out = sys.argv[1]
    rows = [r for r in csv.DictReader(open(os.path.join(out, "part_pose.csv"))) if r["right_part"] == "1"]
    parts = sorted({r["part"] for r in rows})
    fig, axes = plt.subplots(2, 1, figsize=(11, 8), sharex=True)
    for ax, key, label, cap in ((axes[0], "pos_mm", "position error (mm)", 5), (axes[1], "angle_deg", "angle error (deg)", 3)):
        data, ticks, labels = [], [], []
        for i, p in enumerate(parts):
            for j, m in enumerate(METHODS):
                data.append([min(cap, float(r[key])) for r in rows if r["part"] == p and r["method"] == m])
                ticks.append(i * (len(METHODS) + 1) + j)
                labels.append(m if i == 0 else "")
        bp = ax.boxplot(data, positions=ticks, widths=0.7, showfliers=True, patch_artist=True)
        colours = plt.cm.tab10.colors
        for k, b in enumerate(bp["boxes"]):
            b.set_facecolor(colours[k % len(METHODS)])
        ax.set_ylabel(label + " (capped at %g)" % cap)
        ax.grid(axis="y", alpha=0.3)
    axes[1].set_xticks([i * (len(METHODS) + 1) + (len(METHODS) - 1) / 2 for i in range(len(parts))])
    axes[1].set_xticklabels(parts)
    handles = [plt.Rectangle((0, 0), 1, 1, color=plt.cm.tab10.colors[k]) for k in range(len(METHODS))]
    axes[0].legend(handles, METHODS, ncol=3, fontsize=8, loc="upper right")
    axes[0].set_title("Part pose at q_ob against ground truth, by part and feature set")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "part_pose_error.png"), dpi=110)


if __name__ == "__main__":
    main()
