#!/usr/bin/python3
"""Plots of bench_plan's CSVs.

Usage: plot_plan.py RESULTS_DIR   (reads plan.csv and seed_table.csv, writes
planning_time.png, path_length.png and seed_table.png there)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PLANNERS = ["baseline_prm", "prm", "prmstar", "lazyprmstar", "rrtconnect", "bitstar"]


def main():
    out = sys.argv[1]
    rows = list(csv.DictReader(open(os.path.join(out, "plan.csv"))))
    by = {p: [r for r in rows if r["planner"] == p] for p in PLANNERS}

    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.boxplot([[float(r["time_ms"]) for r in by[p]] for p in PLANNERS], labels=PLANNERS, showfliers=True)
    ax.set_yscale("log")
    ax.set_ylabel("planning time per query (ms, log)")
    ax.set_title("Planning time, %d queries (optimising planners use their whole budget)" % len(by["rrtconnect"]))
    ax.grid(True, axis="y", which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "planning_time.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(8, 4.5))
    raw = [[float(r["raw_path_rad"]) for r in by[p] if r["solved"] == "1"] for p in PLANNERS]
    smooth = [[float(r["path_rad"]) for r in by[p] if r["solved"] == "1"] for p in PLANNERS]
    pos = range(len(PLANNERS))
    ax.boxplot(raw, positions=[p - 0.18 for p in pos], widths=0.3, labels=PLANNERS, showfliers=False)
    b = ax.boxplot(smooth, positions=[p + 0.18 for p in pos], widths=0.3, labels=PLANNERS, showfliers=False,
                   patch_artist=True)
    for patch in b["boxes"]:
        patch.set_facecolor("#9ecae1")
    ax.set_xticks(list(pos))
    ax.set_xticklabels(PLANNERS)
    ax.set_ylabel("total joint motion (rad)")
    ax.set_title("Path length: planner's path (white) and after shortcut + B-spline (blue)")
    ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "path_length.png"), dpi=120)

    table = list(csv.DictReader(open(os.path.join(out, "seed_table.csv"))))
    labels = ["N=%s K=%s" % (r["N"], r["K"]) for r in table]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    x = range(len(table))
    a1.bar([i - 0.2 for i in x], [float(r["seed_build_s"]) for r in table], 0.4, label="seed (MATLAB, 2018)")
    a1.bar([i + 0.2 for i in x], [float(r["build_s"]) for r in table], 0.4, label="replica (this machine)")
    a1.set_yscale("log")
    a1.set_ylabel("roadmap build time (s, log)")
    a2.bar([i - 0.2 for i in x], [float(r["seed_path_rad"]) for r in table], 0.4, label="seed")
    a2.bar([i + 0.2 for i in x], [float(r["path_rad"]) for r in table], 0.4, label="replica")
    a2.set_ylabel("total joint motion on the report's query (rad)")
    for a in (a1, a2):
        a.set_xticks(list(x))
        a.set_xticklabels(labels, fontsize=8)
        a.legend()
        a.grid(True, axis="y", alpha=0.3)
    fig.suptitle("Seed Table 3: PRM with different graph complexity")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "seed_table.png"), dpi=120)
    print("wrote %s/{planning_time,path_length,seed_table}.png" % out)


if __name__ == "__main__":
    main()
