#!/usr/bin/python3
"""make bench-mixed: scenes of parts without markers, marked cubes, tagged boxes and one
unknown object, a goal per named object.

Usage: bench_mixed.py --scenes N --seed S --jobs K --out DIR [--min-objects 3 --max-objects 6]
Each cell is launch/bench_mixed.launch on its own ROS master (loopback, ports 11631+k)
running scenes k, k+K, ...; their CSVs (a row per goal) are merged into DIR/goals.csv and
summarised into DIR/summary.json: goals, placed, placed_rate, placed_ci95 (Wilson),
still_placed_at_scene_end (judged again after the scene's last goal),
false_successes, wrong_picks (a goal that carried another object than it named),
unknown_moved (goals after which the unknown object had moved: picked or pushed),
neighbours_disturbed, contacts, scenes, scenes_cleared, by_kind (part, marked, box) and
by_object (each part kind), failures; DIR/mixed.png plots placed against asked by object.
Prints a table. Exits non-zero if a cell failed or no goal ran.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import bench_task  # noqa: E402
from bench_common import count_codes, median, merge_cells, wilson_interval, write_summary  # noqa: E402

BASE_PORT = 11631


def cell_command(args, k, stride, port, count):
    return ["roslaunch", "-p", str(port), "vision_pick_place", "bench_mixed.launch",
            "out_csv:=%s" % os.path.join(args.out, "cell%d.csv" % k), "seed:=%d" % args.seed,
            "first:=%d" % k, "stride:=%d" % stride, "count:=%d" % count,
            "min_objects:=%d" % args.min_objects, "max_objects:=%d" % args.max_objects]


def tally(rows):
    placed = sum(r["placed"] == "1" for r in rows)
    return {"goals": len(rows), "placed": placed, "placed_ci95": wilson_interval(placed, len(rows)),
            "still_placed_at_scene_end": sum(r["still_placed"] == "1" for r in rows),
            "false_successes": sum(r["false_success"] == "1" for r in rows),
            "wrong_picks": sum(r["wrong_pick"] == "1" for r in rows)}


def summarise(rows, wall_s, args):
    failures = {}
    for r in rows:
        if r["placed"] != "1":
            cause = r["message"] or "placed off target"
            if r["task_success"] == "1":
                cause = "task reported success, ground truth disagrees"
            if int(r["contacts"]) > 0:
                cause = "contact with the scene: " + r["contact"].rsplit(" at ", 1)[0]
            failures[cause] = failures.get(cause, 0) + 1
    scenes = sorted({r["scene"] for r in rows}, key=int)
    s = tally(rows)
    s.update({
        "placed_rate": s["placed"] / len(rows) if rows else 0.0,
        "unknown_moved": sum(r["unknown_moved"] == "1" for r in rows),
        "neighbours_disturbed": sum(int(r["disturbed"]) for r in rows),
        "contacts": sum(int(r["contacts"]) for r in rows),
        "scenes": len(scenes),
        "scenes_asked": args.scenes,
        "scenes_cleared": sum(all(r["placed"] == "1" for r in rows if r["scene"] == sc) for sc in scenes),
        "objects_per_scene": [args.min_objects, args.max_objects],
        "median_cycle_s": median([float(r["cycle_s"]) for r in rows if r["placed"] == "1"]),
        "by_kind": {k: tally([r for r in rows if r["kind"] == k]) for k in sorted({r["kind"] for r in rows})},
        "by_object": {o: tally([r for r in rows if r["object"] == o])
                      for o in sorted({r["object"] if r["kind"] == "part" else r["kind"] for r in rows})
                      if o not in ("marked", "box")},
        "failures": failures,
        "failures_by_code": count_codes([r for r in rows if r["placed"] != "1"]),
        "seed": args.seed,
        "jobs": args.jobs,
        "wall_s": wall_s,
    })
    return s


def plot(rows, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = sorted({r["object"] if r["kind"] == "part" else r["kind"] for r in rows})
    key = lambda r: r["object"] if r["kind"] == "part" else r["kind"]
    asked = [sum(key(r) == n for r in rows) for n in names]
    placed = [sum(key(r) == n and r["placed"] == "1" for r in rows) for n in names]
    fig, ax = plt.subplots(figsize=(8, 4))
    xs = range(len(names))
    ax.bar([x - 0.2 for x in xs], asked, width=0.4, label="goals")
    ax.bar([x + 0.2 for x in xs], placed, width=0.4, label="placed (ground truth)")
    ax.set_xticks(list(xs))
    ax.set_xticklabels(names, rotation=20)
    ax.set_ylabel("goals over the scenes")
    ax.set_title("Mixed scenes: %d goals, %d placed" % (len(rows), sum(placed)))
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "mixed.png"), dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--min-objects", type=int, default=3)
    ap.add_argument("--max-objects", type=int, default=6)
    ap.add_argument("--out", required=True)
    ap.add_argument("--summarise-only", action="store_true",
                    help="no new scenes: merge and summarise the cell CSVs already in --out")
    args = ap.parse_args()
    if args.scenes < 1 or args.jobs < 1 or not 2 <= args.min_objects <= args.max_objects <= 6:
        ap.error("need --scenes >= 1, --jobs >= 1, 2 <= --min-objects <= --max-objects <= 6")
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    args.trials, args.base_port = args.scenes, BASE_PORT  # run_cells shards `trials`
    t0 = time.time()
    if args.summarise_only:
        ran, cells = True, list(range(args.jobs))
    else:
        ran, cells = bench_task.run_cells(args, cell_command)
    wall = time.time() - t0
    rows = merge_cells(args.out, cells, "goal", "goals.csv")
    if args.summarise_only:
        wall = sum(float(r["wall_s"]) for r in rows) / args.jobs
    if not rows:
        print("bench_mixed: no goal ran (see %s/cell*.log)" % args.out, file=sys.stderr)
        return 1
    s = summarise(rows, wall, args)
    write_summary(args.out, s)
    try:
        plot(rows, args.out)
    except ImportError as e:
        print("bench_mixed: no plot (%s)" % e, file=sys.stderr)
    print("| scene | step | kind | object | task said | carried | placed | err (mm) | disturbed | unknown moved | message |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scene"], r["step"], r["kind"], r["object"], r["task_success"], r["carried"] or "-", r["placed"],
            "%.1f" % float(r["place_err_mm"]) if float(r["place_err_mm"]) >= 0 else "-", r["disturbed"],
            r["unknown_moved"], r["message"][:60]))
    lo, hi = s["placed_ci95"]
    print("\n%d of %d named objects placed (Wilson 95 %%: %.1f-%.1f %%; %d still there at the scene's end), "
          "%d false successes, %d wrong picks, "
          "%d goals after which the unknown object had moved, %d neighbours disturbed, %d contacts, "
          "%d of %d scenes cleared, %.0f s wall" % (
              s["placed"], s["goals"], 100 * lo, 100 * hi, s["still_placed_at_scene_end"], s["false_successes"],
              s["wrong_picks"],
              s["unknown_moved"], s["neighbours_disturbed"], s["contacts"], s["scenes_cleared"], s["scenes"], wall))
    for k, t in s["by_kind"].items():
        print("  %-7s %d of %d placed" % (k, t["placed"], t["goals"]))
    return 0 if ran and s["scenes"] == args.scenes else 1


if __name__ == "__main__":
    sys.exit(main())
