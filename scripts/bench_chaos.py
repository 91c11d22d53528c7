#!/usr/bin/python3
"""make bench-chaos: pick-and-place goals on the full system, one seeded random fault injected
at a seeded random moment of each (launch/bench_chaos.launch, vpp_eval's bench_chaos), on K
independent cells.

Usage: bench_chaos.py --runs N --seed S --jobs K --out DIR [--faults kill_task,knock_cube,...]
                      [--regions bowl,shelf,...]
Faults: SIGKILL or SIGSTOP (2-10 s wall) of perception, motion or the task; /clock paused
2-10 s wall (sim/pause); every frame dropped, frames delayed 0.3 s (a fifth dropped), or black
frames (sim/cover_camera) for 2-10 s; the held cube knocked out (sim/drop_held_cube) on the way
to the place. A goal reported failed, or lost with its task, is sent once more.
Writes DIR/runs.csv, DIR/summary.json (runs, injected, placed, placed_ci95, placed_first_goal,
false_successes, cubes_lost (neither placed nor within 2 cm of where the task's last result
says it is), cubes_off_table (neither placed nor resting within the table's reach), collisions, limit_violations, first_failures (reported with a
cause, lost with a killed task, silent), median and p95 recover_s, by_fault) and
DIR/outcomes.png. Prints a table. Exits non-zero if a cell failed to run.
"""
import argparse
import collections
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import bench_task  # noqa: E402
from bench_common import count_codes, merge_cells, percentile, wilson_interval, write_summary  # noqa: E402

BASE_PORT = 11811


def cell_command(args, k, stride, port, count):
    return ["roslaunch", "-p", str(port), "vision_pick_place", "bench_chaos.launch",
            "out_csv:=%s" % os.path.join(args.out, "cell%d.csv" % k), "seed:=%d" % args.seed,
            "first:=%d" % k, "stride:=%d" % stride, "count:=%d" % count, "faults:=%s" % args.faults] + \
        (["regions:=%s" % args.regions] if args.regions else [])


def first_failure_kind(r):
    """How a failed first goal ended: 'reported' (aborted with a cause), 'lost' (its task died:
    actionlib's LOST) or 'silent' (no result, or a result without a cause)."""
    if r["first_state"] == "ABORTED" and r["first_message"].strip():
        return "reported"
    if r["first_state"] == "LOST":
        return "lost"
    return "silent"


def tally(rows):
    placed = [r for r in rows if r["placed"] == "1"]
    recover = [float(r["recover_s"]) for r in rows if r["injected"] == "1"]
    failed_first = [r for r in rows if r["first_success"] != "1"]
    return {
        "runs": len(rows),
        "injected": sum(r["injected"] == "1" for r in rows),
        "placed": len(placed),
        "placed_first_goal": sum(r["first_success"] == "1" and r["placed"] == "1" for r in rows),
        "false_successes": sum(r["false_success"] == "1" for r in rows),
        "cubes_lost": sum(r["lost"] == "1" for r in rows),
        "cubes_off_table": sum(r.get("off_table") == "1" for r in rows),
        "collisions": sum(int(r["contacts"]) > 0 for r in rows),
        "limit_violations": sum(int(r["limit_violations"]) > 0 for r in rows),
        "max_speed_ratio": round(max(float(r["max_speed_ratio"]) for r in rows), 3) if rows else None,
        "first_failures": dict(collections.Counter(first_failure_kind(r) for r in failed_first)),
        "median_recover_s": round(statistics.median(recover), 1) if recover else None,
        "p95_recover_s": round(percentile(recover, 0.95), 1) if recover else None,
    }


def causes(rows, key):
    """The most common messages (their first clause), with counts."""
    c = collections.Counter(r[key].split(";")[0][:90] for r in rows if r[key])
    return dict(c.most_common(6))


def summarise(rows, wall_s, seed):
    s = tally(rows)
    s["placed_ci95"] = [round(x, 4) for x in wilson_interval(s["placed"], s["runs"])]
    s["by_fault"] = {}
    for kind in sorted({r["fault"] for r in rows}):
        sub = [r for r in rows if r["fault"] == kind]
        t = tally(sub)
        t["first_failure_causes"] = causes([r for r in sub if r["first_success"] != "1"], "first_message")
        t["first_failure_codes"] = count_codes([r for r in sub if r["first_success"] != "1"],
                                                          "first_error_code")
        t["unplaced_causes"] = causes([r for r in sub if r["placed"] != "1"],
                                      "second_message" if any(r["resent"] == "1" for r in sub) else "first_message")
        s["by_fault"][kind] = t
    s["lost_why"] = [r["lost_why"] for r in rows if r["lost"] == "1"]
    s["off_table_why"] = [r["off_table_why"] for r in rows if r.get("off_table") == "1"]
    s["limit_worst"] = [r["limit_worst"] for r in rows if int(r["limit_violations"]) > 0][:10]
    s["contacts_seen"] = [r["contact"] for r in rows if int(r["contacts"]) > 0][:10]
    s["wall_s"] = round(wall_s)
    s["seed"] = seed
    return s


def plot(summary, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    kinds = list(summary["by_fault"])
    first = [summary["by_fault"][k]["placed_first_goal"] for k in kinds]
    second = [summary["by_fault"][k]["placed"] - summary["by_fault"][k]["placed_first_goal"] for k in kinds]
    missed = [summary["by_fault"][k]["runs"] - summary["by_fault"][k]["placed"] for k in kinds]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.barh(kinds, first, color="tab:green", label="placed by the first goal")
    ax.barh(kinds, second, left=first, color="tab:olive", label="placed by the goal sent again")
    ax.barh(kinds, missed, left=[a + b for a, b in zip(first, second)], color="tab:red", label="not placed")
    ax.set_xlabel("runs")
    ax.invert_yaxis()
    ax.set_title("Outcomes by fault: %d runs, %d placed, %d false successes, %d cubes lost, %d off the table" %
                 (summary["runs"], summary["placed"], summary["false_successes"], summary["cubes_lost"],
                  summary["cubes_off_table"]), fontsize=9)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "outcomes.png"), dpi=120)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--faults", default="", help="comma-separated fault kinds (default: every kind)")
    ap.add_argument("--regions", default="", help="comma-separated places the goals go to (default: every place)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--summarise-only", action="store_true", help="no new run: summarise the cell CSVs in --out")
    args = ap.parse_args()
    if args.runs < 1 or args.jobs < 1:
        print("bench_chaos: --runs and --jobs must be >= 1", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    cells = argparse.Namespace(trials=args.runs, jobs=args.jobs, seed=args.seed, out=args.out, base_port=BASE_PORT,
                                faults=args.faults, regions=args.regions)
    t0 = time.time()
    ran = True
    if not args.summarise_only:
        ran, _ = bench_task.run_cells(cells, cell_command)
    wall = time.time() - t0
    rows = merge_cells(args.out, range(args.jobs), "run", "runs.csv")
    if not rows:
        print("bench_chaos: no run finished (see %s/cell*.log)" % args.out, file=sys.stderr)
        return 1
    s = summarise(rows, wall, args.seed)
    write_summary(args.out, s)
    plot(s, args.out)
    print("%-16s %5s %5s %6s %6s %5s %5s %5s %5s %5s %9s %8s" % (
        "fault", "runs", "inj", "placed", "first", "false", "lost", "off", "coll", "limit", "recover_s", "silent"))
    for kind, t in list(s["by_fault"].items()) + [("all", s)]:
        print("%-16s %5d %5d %6d %6d %5d %5d %5d %5d %5d %9s %8d" % (
            kind, t["runs"], t["injected"], t["placed"], t["placed_first_goal"], t["false_successes"],
            t["cubes_lost"], t["cubes_off_table"], t["collisions"], t["limit_violations"], t["median_recover_s"],
            t["first_failures"].get("silent", 0)))
    print("placed %d / %d (Wilson 95 %%: %.1f-%.1f %%), %.0f s wall" % (
        s["placed"], s["runs"], 100 * s["placed_ci95"][0], 100 * s["placed_ci95"][1], wall))
    if s["runs"] != args.runs:
        print("bench_chaos: %d of %d runs finished" % (s["runs"], args.runs), file=sys.stderr)
    return 0 if ran and s["runs"] == args.runs else 1


if __name__ == "__main__":
    sys.exit(main())
