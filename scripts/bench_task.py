#!/usr/bin/python3
"""make bench-task: randomised pick-and-place trials on K independent cells.

Usage: bench_task.py --trials N --seed S --jobs K --out DIR
       bench_task.py --backend slurm --shards K --trials N --seed S --out SHARED_DIR
Each cell is launch/bench_task.launch on its own ROS master (loopback, ports 11611+k
locally; a free port on its node under Slurm) running trials k, k+K, ...; their CSVs are
merged into DIR/trials.csv, summarised into DIR/summary.json (trials, successes,
success_ci95 (Wilson), median_cycle_s, median_place_err_mm, median_yaw_err_deg, phase_s,
wall_s, trials_per_hour, median_bound_s, median_ratio_to_bound, ...) and plotted
(cycle_time.png, phases.png, errors.png, bound.png). Prints
a table. Exits non-zero if a cell or shard failed to run.
"""
import argparse
import csv
import os
import shlex
import shutil
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from bench_common import count_codes, median, merge_cells, percentile, wilson_interval, write_summary  # noqa: E402

PHASES = ["perception_s", "planning_s", "execution_s", "manipulation_s", "servoing_s"]
BOUND_PARTS = ["bound_arm_s", "bound_gripper_s", "bound_camera_s"]
BASE_PORT = 11611


def cell_command(args, k, stride, port, count):
    """roslaunch of one cell: trials k, k + stride, ... (count of them) on its own master."""
    return ["roslaunch", "-p", str(port), "vision_pick_place", "bench_task.launch",
            "out_csv:=%s" % os.path.join(args.out, "cell%d.csv" % k), "seed:=%d" % args.seed,
            "first:=%d" % k, "stride:=%d" % stride, "count:=%d" % count,
            "camera_mount:=%s" % (os.path.abspath(args.camera_mount) if args.camera_mount else ""),
            "camera_mount_error:=%s" % args.camera_mount_error, "tagged:=%d" % args.tagged,
            "boxes:=%d" % args.boxes, "parts:=%s" % args.parts] + (
                ["regions:=%s" % args.regions] if args.regions else [])


def cell_env(port):
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_IP="127.0.0.1")
    env.pop("ROS_HOSTNAME", None)
    return env


def run_cells(args, command=None):
    """BACKEND=local: K cells on this machine, ports 11611 + k (args.base_port + k); each
    `command(args, k, stride, port, count)` (default cell_command)."""
    procs = []
    for k in range(args.jobs):
        count = len(range(k, args.trials, args.jobs))
        if count == 0:
            continue
        port = getattr(args, "base_port", BASE_PORT) + k
        log = open(os.path.join(args.out, "cell%d.log" % k), "w")
        procs.append((k, subprocess.Popen((command or cell_command)(args, k, args.jobs, port, count),
                                          env=cell_env(port),
                                          stdout=log, stderr=subprocess.STDOUT), log))
    ok = True
    for k, p, log in procs:
        rc = p.wait()
        log.close()
        if rc != 0:
            print("cell %d exited with %d (see %s/cell%d.log)" % (k, rc, args.out, k), file=sys.stderr)
            ok = False
    return ok, [k for k, _, _ in procs]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_shard(args):
    """One Slurm array task: shard SLURM_ARRAY_TASK_ID of --shards, on a free loopback port."""
    k = int(os.environ["SLURM_ARRAY_TASK_ID"])
    count = len(range(k, args.trials, args.shards))
    if count == 0:
        return 0
    port = free_port()
    print("shard %d of %d: %d trials on %s, master port %d" % (k, args.shards, count, socket.gethostname(), port),
          flush=True)
    with open(os.path.join(args.out, "cell%d.log" % k), "w") as log:
        return subprocess.call(cell_command(args, k, args.shards, port, count), env=cell_env(port),
                               stdout=log, stderr=subprocess.STDOUT)


def run_slurm(args):
    """BACKEND=slurm: the trials as a job array of --shards tasks (sbatch --wait); --out must be
    on a filesystem every node sees. Returns (every shard ran, the shards)."""
    shards = [k for k in range(args.shards) if len(range(k, args.trials, args.shards)) > 0]
    cmd = ["sbatch", "--wait", "--parsable", "--job-name=vpp_bench_task", "--array=0-%d" % (len(shards) - 1),
           "--cpus-per-task=%d" % args.slurm_cpus, "--output=%s" % os.path.join(args.out, "shard%a.slurm.log"),
           "--wrap", " ".join(shlex.quote(a) for a in [sys.executable, os.path.abspath(__file__), "--run-shard",
                                                      "--trials", str(args.trials), "--seed", str(args.seed),
                                                      "--shards", str(args.shards), "--out", args.out,
                                                      "--camera-mount", args.camera_mount,
                                                      "--camera-mount-error", args.camera_mount_error,
                                                      "--tagged", str(args.tagged), "--boxes", str(args.boxes),
                                                      "--parts", args.parts, "--regions", args.regions])]
    print("bench_task: submitting %d shards: %s" % (len(shards), " ".join(cmd[:7])), flush=True)
    rc = subprocess.call(cmd, stdout=subprocess.DEVNULL)
    ok = rc == 0
    for k in shards:
        path = os.path.join(args.out, "cell%d.csv" % k)
        want = len(range(k, args.trials, args.shards))
        got = len(list(csv.DictReader(open(path)))) if os.path.isfile(path) else 0
        if got != want:
            print("shard %d ran %d of its %d trials (see %s/shard%d.slurm.log and cell%d.log)" %
                  (k, got, want, args.out, k, k), file=sys.stderr)
            ok = False
    if rc != 0:
        print("sbatch --wait exited with %d: a shard failed" % rc, file=sys.stderr)
    return ok, shards


def summarise(rows, wall_s, args):
    ok = [r for r in rows if r["success"] == "1"]
    failures = {}
    for r in rows:
        if r["success"] != "1":
            cause = r["message"] or "placed off target"
            if r["task_success"] == "1":
                cause = "task reported success, ground truth disagrees"
            if int(r.get("contacts") or 0) > 0:
                cause = "contact with the scene: " + r["contact"].rsplit(" at ", 1)[0]
            failures[cause] = failures.get(cause, 0) + 1
    f = lambda key, rs: [float(r[key]) for r in rs]
    bounded = [r for r in ok if float(r.get("bound_s") or 0) > 0]
    ratios = [float(r["cycle_s"]) / float(r["bound_s"]) for r in bounded]
    return {
        "trials": len(rows),
        "trials_asked": args.trials,
        "successes": len(ok),
        "success_rate": len(ok) / len(rows) if rows else 0.0,
        "success_ci95": wilson_interval(len(ok), len(rows)),
        "false_successes": sum(r["false_success"] == "1" for r in rows),
        # The robot's contacts with the scene (ground_truth/scene_contacts); any fails a trial.
        "contacts": sum(int(r.get("contacts") or 0) for r in rows),
        "trials_with_contacts": sum(int(r.get("contacts") or 0) > 0 for r in rows),
        "median_cycle_s": median(f("cycle_s", ok)),
        "p95_cycle_s": percentile(f("cycle_s", ok), 0.95),
        "median_place_err_mm": median(f("place_err_mm", ok)),
        "max_place_err_mm": max(f("place_err_mm", ok)) if ok else None,
        "median_yaw_err_deg": median(f("yaw_err_deg", ok)),
        "max_yaw_err_deg": max(f("yaw_err_deg", ok)) if ok else None,
        "phase_s": {p[:-2]: median(f(p, ok)) for p in PHASES},
        # The physical bound of each trial (bench_task_node's CycleBound) and cycle / bound.
        "median_bound_s": median(f("bound_s", bounded)),
        "bound_s": {k[6:-2]: median(f(k, bounded)) for k in BOUND_PARTS},
        "median_ratio_to_bound": median(ratios),
        "p95_ratio_to_bound": percentile(ratios, 0.95),
        "median_ibvs_iterations": median(f("ibvs_iterations", ok)),
        "median_ibvs_final_rms_px": median(f("ibvs_final_rms_px", ok)),
        "median_trial_wall_s": median(f("wall_s", rows)),
        "wall_s": wall_s,
        "trials_per_hour": 3600 * len(rows) / wall_s if wall_s > 0 else None,
        "jobs": args.jobs,
        "backend": args.backend,
        "shards": args.shards if args.backend == "slurm" else None,
        "seed": args.seed,
        "camera_mount": args.camera_mount,
        "camera_mount_error": args.camera_mount_error,
        "tagged": args.tagged,
        "boxes": args.boxes,
        "regions": args.regions or "table_spot,bowl,shelf",
        "by_object": {kind: {"trials": sum(r.get("object") == kind for r in rows),
                             "successes": sum(r.get("object") == kind for r in ok),
                             "false_successes": sum(r.get("object") == kind and r["false_success"] == "1"
                                                    for r in rows),
                             "median_place_err_mm": median(f("place_err_mm", [r for r in ok
                                                                              if r.get("object") == kind]))}
                      for kind in sorted({r.get("object", "marked") for r in rows})},
        "parts": parts_summary(rows, ok) if args.parts else None,
        "failures": failures,
        "failures_by_code": count_codes([r for r in rows if r["success"] != "1"]),
        "by_region": {reg: {"trials": sum(r["region"] == reg for r in rows),
                            "successes": sum(r["region"] == reg for r in ok),
                            "median_cycle_s": median(f("cycle_s", [r for r in ok if r["region"] == reg]))}
                      for reg in sorted({r["region"] for r in rows})},
    }


def parts_summary(rows, ok):
    """Per part kind (the `object` column): trials, placed with Wilson's 95 % interval, false
    successes and the placement's medians (ground truth; the pose at q_ob is bench-part-pose's)."""
    out = {}
    for kind in sorted({r["object"] for r in rows}):
        rs, placed = [r for r in rows if r["object"] == kind], [r for r in ok if r["object"] == kind]
        out[kind] = {"trials": len(rs), "placed": len(placed), "success_ci95": wilson_interval(len(placed), len(rs)),
                     "false_successes": sum(r["false_success"] == "1" for r in rs),
                     "place_err_mm_median": median([float(r["place_err_mm"]) for r in placed]),
                     "yaw_err_deg_median": median([float(r["yaw_err_deg"]) for r in placed]),
                     "median_cycle_s": median([float(r["cycle_s"]) for r in placed]),
                     "faces": sorted({r["top_face"] for r in rs})}
    return out


def plot(rows, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in rows if r["success"] == "1"]
    if not ok:
        return
    regions = sorted({r["region"] for r in ok})
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.hist([[float(r["cycle_s"]) for r in ok if r["region"] == g] for g in regions], bins=20, stacked=True,
            label=regions)
    ax.axvline(5, color="k", ls="--", label="goal 5 s (median)")
    ax.axvline(23.75, color="r", ls=":", label="the report: 23.75 s")
    ax.set_xlabel("cycle time (s, simulated)")
    ax.set_ylabel("trials")
    ax.legend()
    ax.set_title("Cycle time, %d placed cubes" % len(ok))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cycle_time.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(7, 4))
    bottom = [0.0] * len(regions)
    for p in PHASES:
        vals = [median([float(r[p]) for r in ok if r["region"] == g]) for g in regions]
        ax.bar(regions, vals, bottom=bottom, label=p[:-2])
        bottom = [b + v for b, v in zip(bottom, vals)]
    ax.set_ylabel("median time (s, simulated)")
    ax.set_title("Cycle phases by target (the report's Table 4 phases)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "phases.png"), dpi=120)

    bounded = [r for r in ok if float(r.get("bound_s") or 0) > 0]
    if bounded:
        point_plot(os.path.join(out, "bound.png"), [float(r["bound_s"]) for r in bounded],
                   [float(r["cycle_s"]) for r in bounded], "physical bound (s)", "cycle (s, simulated)",
                   "Cycle against its physical bound (median ratio %.2f)" %
                   median([float(r["cycle_s"]) / float(r["bound_s"]) for r in bounded]))
    kinds = sorted({r["object"] for r in rows if r.get("object") not in ("marked", "box", "tagged_cube")})
    if kinds:  # parts without markers: placed and placement error by kind
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
        a1.bar(kinds, [100 * sum(r["object"] == k for r in ok) / max(1, sum(r["object"] == k for r in rows))
                       for k in kinds])
        a1.axhline(99, color="k", ls="--", label="goal 99 %")
        a1.set_ylabel("placed (% of trials)")
        a1.legend()
        a2.boxplot([[float(r["place_err_mm"]) for r in ok if r["object"] == k] or [0] for k in kinds], labels=kinds)
        a2.set_ylabel("placement error (mm, ground truth)")
        for a in (a1, a2):
            a.tick_params(axis="x", rotation=30)
        fig.suptitle("Parts without markers, %d trials" % len(rows))
        fig.tight_layout()
        fig.savefig(os.path.join(out, "parts.png"), dpi=120)
        plt.close(fig)
    point_plot(os.path.join(out, "errors.png"), [float(r["place_err_mm"]) for r in ok],
               [float(r["yaw_err_deg"]) for r in ok], "placement error (mm, ground truth)", "yaw error (deg)",
               "Placement accuracy", size=(6, 4))


def point_plot(path, xs, ys, xlabel, ylabel, title, size=(8, 4)):
    """One series of points with a grid, written to `path` (bench_soak uses it too)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=size)
    ax.plot(xs, ys, ".")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", required=True)
    ap.add_argument("--backend", choices=["local", "slurm"], default="local",
                    help="local: --jobs cells here; slurm: --shards array tasks through sbatch")
    ap.add_argument("--shards", type=int, default=4, help="slurm: array tasks (each one cell)")
    ap.add_argument("--camera-mount", default="", help="hand-eye calibration file the cells use (empty: the URDF's)")
    ap.add_argument("--camera-mount-error", default="",
                    help="'tx ty tz roll pitch yaw' (mm, deg): the simulated camera off its mount (empty: sim.yaml's)")
    ap.add_argument("--tagged", type=int, default=0,
                    help="0: one marked cube a trial; N: a marked cube and N tagged cubes, the goal naming one "
                         "tagged cube by a random one of its tags (judged on that cube)")
    ap.add_argument("--boxes", type=int, default=0,
                    help="N tagged boxes (40 x 60 x 30 mm) a trial beside them, the goal naming one of the tagged "
                         "cubes and boxes")
    ap.add_argument("--parts", default="",
                    help="part kinds (config/parts.yaml, comma separated, or all): a trial is one part alone, "
                         "named by the goal's object, kind trial mod their number; empty: cubes")
    ap.add_argument("--regions", default="", help="places of scene.yaml, comma separated (empty: table_spot,bowl,shelf)")
    ap.add_argument("--slurm-cpus", type=int, default=1, help="slurm: --cpus-per-task of each shard")
    ap.add_argument("--run-shard", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--summarise-only", action="store_true",
                    help="no new trials: merge and summarise the cell CSVs already in --out (an interrupted run; "
                         "wall time then estimated as the trials' wall time / jobs)")
    args = ap.parse_args()
    if args.trials < 1 or args.jobs < 1 or args.shards < 1 or args.slurm_cpus < 1:
        print("bench_task: --trials, --jobs, --shards and --slurm-cpus must be at least 1", file=sys.stderr)
        return 2
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    if args.run_shard:
        return run_shard(args)
    t0 = time.time()
    if args.summarise_only:
        ran, cells = True, list(range(args.shards if args.backend == "slurm" else args.jobs))
    elif args.backend == "slurm":
        if not shutil.which("sbatch"):
            print("bench_task: BACKEND=slurm needs sbatch (Debian: slurm-client) and a cluster", file=sys.stderr)
            return 2
        ran, cells = run_slurm(args)
    else:
        ran, cells = run_cells(args)
    wall = time.time() - t0
    rows = merge_cells(args.out, cells, "trial", "trials.csv")
    if args.summarise_only:
        wall = sum(float(r["wall_s"]) for r in rows) / args.jobs
    s = summarise(rows, wall, args)
    write_summary(args.out, s)
    plot(rows, args.out)
    fmt = lambda v, spec: ("%" + spec) % v if v is not None else "-"
    print("%-22s %s" % ("trials run / asked", "%d / %d" % (s["trials"], args.trials)))
    lo, hi = s["success_ci95"]
    print("%-22s %s" % ("placed (1 cm, 5 deg)", "%d (%.1f %%; Wilson 95 %% interval %.1f to %.1f %%)" % (
        s["successes"], 100 * s["success_rate"], 100 * lo, 100 * hi)))
    print("%-22s %d" % ("false successes", s["false_successes"]))
    print("%-22s %d in %d trials (goal 0)" % ("contacts with scene", s["contacts"], s["trials_with_contacts"]))
    print("%-22s %s s (p95 %s s; goal 5, p95 7; the report 23.75)" % ("median cycle", fmt(s["median_cycle_s"], ".2f"),
                                                         fmt(s["p95_cycle_s"], ".2f")))
    print("%-22s %s mm (max %s)" % ("median place error", fmt(s["median_place_err_mm"], ".2f"),
                                    fmt(s["max_place_err_mm"], ".2f")))
    print("%-22s %s deg (max %s)" % ("median yaw error", fmt(s["median_yaw_err_deg"], ".2f"),
                                     fmt(s["max_yaw_err_deg"], ".2f")))
    for p, v in s["phase_s"].items():
        print("%-22s %s s" % ("  " + p, fmt(v, ".2f")))
    print("%-22s %s s (arm %s, gripper %s, camera %s); cycle / bound median %s (p95 %s; goal 1.3)" % (
        "physical bound", fmt(s["median_bound_s"], ".2f"), fmt(s["bound_s"]["arm"], ".2f"),
        fmt(s["bound_s"]["gripper"], ".2f"), fmt(s["bound_s"]["camera"], ".2f"),
        fmt(s["median_ratio_to_bound"], ".2f"), fmt(s["p95_ratio_to_bound"], ".2f")))
    for reg, v in s["by_region"].items():
        print("%-22s %d / %d placed, median %s s" % ("  " + reg, v["successes"], v["trials"],
                                                    fmt(v["median_cycle_s"], ".2f")))
    for kind, v in (s["parts"] or {}).items():
        lo, hi = v["success_ci95"]
        print("%-22s %d / %d placed (Wilson %.1f to %.1f %%), median %s mm, %s deg, %s s" % (
            "  " + kind, v["placed"], v["trials"], 100 * lo, 100 * hi, fmt(v["place_err_mm_median"], ".2f"),
            fmt(v["yaw_err_deg_median"], ".2f"), fmt(v["median_cycle_s"], ".2f")))
    for cause, n in sorted(s["failures"].items(), key=lambda kv: -kv[1]):
        print("  failure x%d: %s" % (n, cause))
    cells_used = "%d Slurm shards" % args.shards if args.backend == "slurm" else "%d cells" % args.jobs
    print("%-22s %.0f s on %s (%s trials an hour)" % ("wall", wall, cells_used, fmt(s["trials_per_hour"], ".0f")))
    return 0 if ran and (args.summarise_only or s["trials"] == args.trials) else 1


if __name__ == "__main__":
    sys.exit(main())
