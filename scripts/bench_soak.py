#!/usr/bin/python3
"""make bench-soak: one cell places N cubes in succession without a restart (each trial
spawns a fresh cube at a seeded random pose: bench_task's trials, on one master), while the
resident memory of every node is sampled from /proc every few seconds.

Usage: bench_soak.py --cubes N --seed S --out DIR [--sample-s 5] [--bound-mb 50]
Writes DIR/trials.csv, DIR/rss.csv (wall_s, node, pid, rss_mb), DIR/summary.json (cubes,
successes, false_successes, failures by cause, rss_growth_mb: the largest growth of any
node once warm, rss_growth_mb_by_node, restarts_by_node,
the stated bound, cycle-time drift), and rss.png, cycle_drift.png. Prints a table. Exits
non-zero when the cell failed, a false success occurred or a node grew beyond the bound.
"""
import argparse
import csv
import os
import statistics
import sys
import threading
import time
import xmlrpc.client

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import bench_task  # noqa: E402
from bench_common import merge_cells, write_summary  # noqa: E402

PORT = 11711
CALLER = "/bench_soak"


def node_pids(master_uri):
    """{node name: pid} of every node registered with the master (empty if it is not up)."""
    try:
        master = xmlrpc.client.ServerProxy(master_uri)
        _, _, state = master.getSystemState(CALLER)
        names = {n for group in state for _, nodes in group for n in nodes}
        out = {}
        for name in names:
            code, _, uri = master.lookupNode(CALLER, name)
            if code != 1:
                continue
            try:
                code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(CALLER)
                if code == 1:
                    out[name] = pid
            except (OSError, xmlrpc.client.Error):
                pass
        return out
    except (OSError, xmlrpc.client.Error):
        return {}


def rss_mb(pid):
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


class Sampler(threading.Thread):
    def __init__(self, master_uri, period, path):
        super().__init__(daemon=True)
        self.master_uri, self.period, self.path = master_uri, period, path
        self.stop = threading.Event()
        self.rows = []
        self.t0 = time.time()

    def run(self):
        with open(self.path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["wall_s", "node", "pid", "rss_mb"])
            while not self.stop.wait(self.period):
                now = time.time() - self.t0
                for name, pid in sorted(node_pids(self.master_uri).items()):
                    mb = rss_mb(pid)
                    if mb is not None:
                        self.rows.append((now, name, pid, mb))
                        w.writerow(["%.1f" % now, name, pid, "%.1f" % mb])
                f.flush()


def growth(rows, warm_s):
    """Per node: RSS at the end minus RSS once warm (the first sample after warm_s, s into
    the run), on the node's last process; and how often its pid changed (respawns)."""
    by_node = {}
    for t, name, pid, mb in rows:
        by_node.setdefault(name, []).append((t, pid, mb))
    grown, restarts = {}, {}
    for name, samples in by_node.items():
        pids = [p for _, p, _ in samples]
        restarts[name] = sum(a != b for a, b in zip(pids, pids[1:]))
        last = [s for s in samples if s[1] == pids[-1]]
        warm = [s for s in last if s[0] >= warm_s] or last
        grown[name] = round(statistics.median(mb for _, _, mb in last[-3:]) - warm[0][2], 1)
    return grown, restarts


def drift(ok):
    """Least-squares slope of cycle time (s) per cube, and the medians of the first and last
    fifths."""
    if len(ok) < 5:
        return None
    xs = [int(r["trial"]) for r in ok]
    ys = [float(r["cycle_s"]) for r in ok]
    mx, my = statistics.mean(xs), statistics.mean(ys)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    n = max(1, len(ys) // 5)
    return {"slope_s_per_cube": round(slope, 4), "median_first_fifth_s": round(statistics.median(ys[:n]), 2),
            "median_last_fifth_s": round(statistics.median(ys[-n:]), 2)}


def plot(rss_rows, ok, out, bound):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name in sorted({r[1] for r in rss_rows}):
        pts = [(t, mb) for t, n, _, mb in rss_rows if n == name]
        ax.plot([p[0] / 60 for p in pts], [p[1] for p in pts], label=name)
    ax.set_xlabel("wall time (min)")
    ax.set_ylabel("resident memory (MB)")
    ax.set_yscale("log")
    ax.set_title("Memory of every node over the soak (bound on growth: %g MB)" % bound)
    ax.legend(fontsize=7, loc="upper left", ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rss.png"), dpi=120)
    bench_task.point_plot(os.path.join(out, "cycle_drift.png"), [int(r["trial"]) + 1 for r in ok],
                          [float(r["cycle_s"]) for r in ok], "cube", "cycle time (s, simulated)",
                          "Cycle time over the soak, %d cubes placed" % len(ok))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cubes", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", required=True)
    ap.add_argument("--sample-s", type=float, default=5.0)
    ap.add_argument("--bound-mb", type=float, default=50.0, help="largest RSS growth of a node that passes")
    ap.add_argument("--summarise-only", action="store_true",
                    help="no new run: summarise the cell0.csv and rss.csv already in --out")
    args = ap.parse_args()
    if args.cubes < 1 or not args.sample_s > 0:
        print("bench_soak: --cubes must be >= 1 and --sample-s > 0", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    cell = argparse.Namespace(trials=args.cubes, jobs=1, seed=args.seed, out=args.out, base_port=PORT,
                               camera_mount="", camera_mount_error="", tagged=0, boxes=0, backend="local", shards=1)
    rss_path = os.path.join(args.out, "rss.csv")
    if args.summarise_only:
        ran = True
        rss_rows = [(float(r["wall_s"]), r["node"], int(r["pid"]), float(r["rss_mb"]))
                    for r in csv.DictReader(open(rss_path))]
    else:
        sampler = Sampler("http://127.0.0.1:%d" % PORT, args.sample_s, rss_path)
        t0 = time.time()
        sampler.start()
        ran, _ = bench_task.run_cells(cell)
        sampler.stop.set()
        sampler.join()
        wall = time.time() - t0
        rss_rows = sampler.rows
    rows = merge_cells(args.out, [0], "trial", "trials.csv")
    if args.summarise_only:
        wall = sum(float(r["wall_s"]) for r in rows)
    s = bench_task.summarise(rows, wall, cell)
    # Warm once a tenth of the cubes are done: the allocators' pools fill over the first
    # minutes (run 1: perception 99.6 MB after one cube, 108.7 MB after 15, then flat).
    warm_s = sum(float(r["wall_s"]) for r in rows[:max(1, len(rows) // 10)])
    grown, restarts = growth(rss_rows, warm_s)
    ok = [r for r in rows if r["success"] == "1"]
    summary = {
        "cubes": s["trials"], "cubes_asked": args.cubes, "successes": s["successes"],
        "false_successes": s["false_successes"], "failures": s["failures"],
        "rss_growth_mb": max(grown.values()) if grown else None, "rss_growth_mb_by_node": grown,
        "rss_growth_bound_mb": args.bound_mb, "restarts_by_node": restarts,
        "rss_final_mb_by_node": {n: round(mb, 1) for _, n, _, mb in rss_rows},
        "rss_warm_after_s": round(warm_s),
        "cycle_drift": drift(ok), "median_cycle_s": s["median_cycle_s"],
        "median_place_err_mm": s["median_place_err_mm"], "wall_s": round(wall), "seed": args.seed,
    }
    write_summary(args.out, summary)
    if rss_rows:
        plot(rss_rows, ok, args.out, args.bound_mb)
    print("%-28s %d / %d" % ("cubes run / asked", summary["cubes"], args.cubes))
    print("%-28s %d" % ("placed (1 cm, 5 deg)", summary["successes"]))
    print("%-28s %d" % ("false successes", summary["false_successes"]))
    for cause, n in sorted(summary["failures"].items(), key=lambda kv: -kv[1]):
        print("  failure x%d: %s" % (n, cause))
    print("%-28s %s" % ("cycle drift", summary["cycle_drift"]))
    print("%-28s %-10s %-10s %s" % ("node", "final MB", "growth MB", "restarts"))
    for name in sorted(grown):
        print("  %-26s %-10.1f %-10.1f %d" % (name, summary["rss_final_mb_by_node"][name], grown[name],
                                              restarts[name]))
    print("%-28s %.0f s" % ("wall", wall))
    bad = (not ran or summary["cubes"] != args.cubes or summary["false_successes"] > 0 or
           (summary["rss_growth_mb"] or 0) > args.bound_mb)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
