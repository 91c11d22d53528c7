#!/usr/bin/python3
"""Plots of bench_pose's CSV (the report's Figs. 9 and 10, then the tilted case).

Usage: plot_pose.py RESULTS_DIR   (reads pose.csv, writes quiver_observe.png,
yaw_error.png and position_error.png there)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    out = sys.argv[1]
    rows = list(csv.DictReader(open(os.path.join(out, "pose.csv"))))
    methods = ["visp", "posit", "posit_baseline", "ippe", "apriltag_visp", "apriltag_ippe", "apriltag_visp_tag"]

    # Seed Fig. 9: arrows from true to estimated position, camera at q_ob (visp), scaled.
    obs = [r for r in rows if r["scenario"] == "observe" and r["method"] == "visp" and r["detected"] == "1"]
    fig, ax = plt.subplots(figsize=(7, 7))
    tx = [1e3 * float(r["true_x"]) for r in obs]
    ty = [1e3 * float(r["true_y"]) for r in obs]
    dx = [1e3 * (float(r["est_x"]) - float(r["true_x"])) for r in obs]
    dy = [1e3 * (float(r["est_y"]) - float(r["true_y"])) for r in obs]
    q = ax.quiver(tx, ty, dx, dy, angles="xy", scale_units="xy", scale=0.02, width=0.003)
    ax.quiverkey(q, 0.85, 1.03, 0.5, "0.5 mm (x50)", labelpos="E")
    ax.set_xlabel("x in the camera frame (mm)")
    ax.set_ylabel("y in the camera frame (mm)")
    ax.set_title("Position error at q_ob, ViSP, %d cubes (arrows x50)" % len(obs))
    ax.invert_yaxis()
    ax.set_aspect("equal")
    fig.savefig(os.path.join(out, "quiver_observe.png"), dpi=110, bbox_inches="tight")

    # Seed Fig. 10 and the tilted case: yaw and position error per method.
    for key, name, unit in (("err_yaw_deg", "yaw_error.png", "deg"), ("err_pos_mm", "position_error.png", "mm")):
        fig, axes = plt.subplots(1, 2, figsize=(14, 4.8), sharey=True)
        for ax, scenario in zip(axes, ("observe", "tilted")):
            data = [[float(r[key]) for r in rows if r["scenario"] == scenario and r["method"] == m
                     and r["detected"] == "1"] for m in methods]
            ax.boxplot(data, labels=[m.replace("apriltag_", "tag ") for m in methods], showfliers=True)
            ax.tick_params(axis="x", labelrotation=30)
            ax.set_yscale("log")
            ax.set_title("%s (%s)" % (scenario, "camera at q_ob" if scenario == "observe" else "tilted up to 30 deg"))
            ax.set_ylabel("%s error (%s)" % (key.split("_")[1], unit))
            ax.grid(True, which="both", alpha=0.3)
        fig.savefig(os.path.join(out, name), dpi=110, bbox_inches="tight")
    print("wrote %s/{quiver_observe,yaw_error,position_error}.png" % out)


if __name__ == "__main__":
    main()
