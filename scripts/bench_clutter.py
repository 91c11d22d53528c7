#!/usr/bin/python3
"""make bench-clutter: scenes of several cubes, each cleared by one all_cubes goal.

Usage: bench_clutter.py --scenes N --seed S --out DIR [--min-cubes 3 --max-cubes 6 --min-separation 0.065
                        --touching M --towers T --tower-cubes 5]
Runs launch/bench_clutter.launch on its own ROS master (a free loopback port) and writes
DIR/scenes.csv (a row per scene), DIR/summary.json (over the row scenes with cubes apart:
scenes, cubes, cubes_placed, placed_rate, false_successes, neighbours_disturbed,
scenes_cleared, median_cycle_per_cube_s, failures by cause; over those with touching pairs
the same under "touching"; over the tower scenes: towers, towers_built (every
cube on the tower, each level within 2 mm of the one below), tower_levels_median,
tower_max_level_offset_mm, tower_false_successes, tower_failures) and DIR/clutter.png.
Prints a table.
Exits non-zero when the run failed.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import bench_task  # noqa: E402
from bench_common import count_codes, median, wilson_interval  # noqa: E402


def summarise(all_rows, wall_s, args):
    rows = [r for r in all_rows if r["region"] != "tower" and r["touching"] == "0"]
    touching = [r for r in all_rows if r["region"] != "tower" and r["touching"] == "1"]
    towers = [r for r in all_rows if r["region"] == "tower"]
    s = summarise_rows(rows)
    s.update({
        "scenes_asked": args.scenes,
        "touching": summarise_rows(touching),
        "towers": len(towers),
        "towers_built": sum(int(r["placed"]) == int(r["cubes"]) and float(r["max_level_offset_mm"]) <= 2.0
                            for r in towers),
        "tower_levels_median": median([int(r["placed"]) for r in towers]) if towers else None,
        "tower_max_level_offset_mm": max([float(r["max_level_offset_mm"]) for r in towers], default=None),
        "tower_false_successes": sum(int(r["false_successes"]) for r in towers),
        "tower_failures": failures(towers),
        "min_separation_m": args.min_separation,
        "cubes_per_scene": [args.min_cubes, args.max_cubes],
        "seed": args.seed,
        "wall_s": wall_s,
    })
    return s


def failures(rows):
    out = {}
    for r in rows:
        if int(r["placed"]) < int(r["cubes"]):
            cause = r["message"] or "placed off target"
            out[cause] = out.get(cause, 0) + 1
    return out


def summarise_rows(rows):
    cubes = sum(int(r["cubes"]) for r in rows)
    placed = sum(int(r["placed"]) for r in rows)
    per_cube = [float(r["cycle_s"]) / int(r["placed"]) for r in rows if int(r["placed"]) > 0]
    return {
        "scenes": len(rows),
        "cubes": cubes,
        "cubes_placed": placed,
        "placed_rate": placed / cubes if cubes else 0.0,
        "placed_ci95": wilson_interval(placed, cubes),
        "false_successes": sum(int(r["false_successes"]) for r in rows),
        "failures_by_code": count_codes([r for r in rows if int(r["placed"]) < int(r["cubes"])]),
        "neighbours_disturbed": sum(int(r["disturbed"]) for r in rows),
        "scenes_cleared": sum(int(r["placed"]) == int(r["cubes"]) for r in rows),
        "median_cycle_per_cube_s": median(per_cube) if per_cube else None,
        "failures": failures(rows),
    }


def plot(all_rows, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    towers = [r for r in all_rows if r["region"] == "tower"]
    fig, (ax, tx) = plt.subplots(1, 2, figsize=(11, 4), gridspec_kw={"width_ratios": [2, 1]})
    kinds = [("0", "apart"), ("1", "touching")]
    sizes = sorted({int(r["cubes"]) for r in all_rows if r["region"] != "tower"})
    width = 0.8 / (3 * len(kinds))
    for j, (flag, name) in enumerate(kinds):
        rows = [r for r in all_rows if r["region"] != "tower" and r["touching"] == flag]
        for k, (what, key) in enumerate([("cubes", "cubes"), ("placed", "placed"), ("disturbed", "disturbed")]):
            vals = [sum(int(r[key]) for r in rows if int(r["cubes"]) == n) for n in sizes]
            off = (3 * j + k) * width - 0.4 + width / 2
            ax.bar([i + off for i in range(len(sizes))], vals, width=width, label="%s: %s" % (name, what))
    ax.set_xticks(range(len(sizes)))
    ax.set_xticklabels(["%d cubes" % n for n in sizes])
    ax.set_ylabel("count over the scenes")
    ax.set_title("Rows: centres >= %.1f cm apart, or touching pairs" % (100 * all_rows[0]["sep"]))
    ax.legend(fontsize=7, ncol=2)
    if towers:
        offsets = [float(r["max_level_offset_mm"]) for r in towers]
        levels = [int(r["placed"]) for r in towers]
        tx.scatter(levels, offsets)
        tx.axhline(2.0, color="grey", linestyle="--", label="goal: 2 mm")
        tx.set_xlabel("tower levels built (ground truth)")
        tx.set_ylabel("largest level offset (mm)")
        tx.set_title("%d towers of %s cubes" % (len(towers), towers[0]["cubes"]))
        tx.set_ylim(0, max(2.5, max(offsets) * 1.1))
        most = int(towers[0]["cubes"])
        tx.set_xticks(range(most + 1))
        tx.set_xlim(-0.5, most + 0.5)
        tx.legend(fontsize=7)
    else:
        tx.axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "clutter.png"), dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--min-cubes", type=int, default=3)
    ap.add_argument("--max-cubes", type=int, default=6)
    ap.add_argument("--min-separation", type=float, default=0.065)
    ap.add_argument("--touching", type=int, default=0)
    ap.add_argument("--towers", type=int, default=0)
    ap.add_argument("--tower-cubes", type=int, default=5)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    if (args.scenes < 0 or args.towers < 0 or args.touching < 0 or args.scenes + args.touching + args.towers < 1 or
            not 1 <= args.min_cubes <= args.max_cubes or args.min_separation <= 0 or args.tower_cubes < 1):
        ap.error("need --scenes, --touching, --towers >= 0 (one at least of them), 1 <= --min-cubes <= --max-cubes, "
                 "--min-separation > 0, --tower-cubes >= 1")
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "scenes.csv")
    port = bench_task.free_port()
    cmd = ["roslaunch", "-p", str(port), "vision_pick_place", "bench_clutter.launch", "out_csv:=%s" % path,
           "seed:=%d" % args.seed, "scenes:=%d" % args.scenes, "min_cubes:=%d" % args.min_cubes,
           "max_cubes:=%d" % args.max_cubes, "min_separation:=%g" % args.min_separation,
           "touching:=%d" % args.touching, "towers:=%d" % args.towers, "tower_cubes:=%d" % args.tower_cubes]
    t0 = time.time()
    with open(os.path.join(args.out, "cell.log"), "w") as log:
        rc = subprocess.call(cmd, env=bench_task.cell_env(port), stdout=log, stderr=subprocess.STDOUT)
    wall = time.time() - t0
    rows = list(csv.DictReader(open(path))) if os.path.isfile(path) else []
    if rc != 0 or not rows:
        print("bench_clutter: the run failed (exit %d, %d scenes; see %s/cell.log)" % (rc, len(rows), args.out),
              file=sys.stderr)
        return 1
    s = summarise(rows, wall, args)
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(s, f, indent=2)
    for r in rows:
        r["sep"] = args.min_separation
    try:
        plot(rows, args.out)
    except ImportError as e:
        print("bench_clutter: no plot (%s)" % e, file=sys.stderr)
    print("| scene | cubes | to | placed (tower: levels) | task said | false successes | disturbed | "
          "max level offset (mm) | cycle (s) | message |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %.1f | %s |" % (
            r["scene"], r["cubes"], r["region"] + (" (touching)" if r["touching"] == "1" else ""), r["placed"], r["claimed"], r["false_successes"], r["disturbed"],
            r["max_level_offset_mm"] if r["region"] == "tower" else "-", float(r["cycle_s"]), r["message"][:70]))
    print("\n%d of %d cubes placed (Wilson 95 %%: %.1f-%.1f %%), %d false successes, %d neighbours disturbed, "
          "%d of %d scenes cleared, %.0f s wall" % (
              s["cubes_placed"], s["cubes"], 100 * s["placed_ci95"][0], 100 * s["placed_ci95"][1],
              s["false_successes"], s["neighbours_disturbed"], s["scenes_cleared"], s["scenes"], wall))
    t = s["touching"]
    if t["scenes"]:
        print("touching pairs: %d of %d cubes placed (Wilson 95 %%: %.1f-%.1f %%), %d false successes, "
              "%d neighbours disturbed" % (t["cubes_placed"], t["cubes"], 100 * t["placed_ci95"][0],
                                          100 * t["placed_ci95"][1], t["false_successes"],
                                          t["neighbours_disturbed"]))
    if s["towers"]:
        print("towers: %d of %d built (every cube, each level within 2 mm), median %s levels, max level offset "
              "%.2f mm, %d false successes" % (s["towers_built"], s["towers"], s["tower_levels_median"],
                                               s["tower_max_level_offset_mm"], s["tower_false_successes"]))
    return 0 if len(rows) == args.scenes + args.touching + args.towers else 1


if __name__ == "__main__":
    sys.exit(main())
