#!/usr/bin/python3
"""make bench-conveyor: cubes taken off the moving belt, per belt speed.

Each speed runs on a cell of its own (pick_place.launch conveyor:=true, its own master on
loopback, the simulator in lockstep with wall time): the feeder drops CUBES marked cubes GAP m
of belt travel apart (seeded), and one from_conveyor goal places them in a row on the table
(x 0.45, y from -0.25 in 7 cm steps; at most 8 a batch, the cell reset between batches). The
goal ends when no cube it can meet has come for conveyor_wait s (1.5 drops' time and 5 s, 8 s
at the least).

Per speed: fed (ground truth), placed (the task's word, checked against ground truth), missed by
cause (the goal's cube_outcomes; a cube that went by unseen or untried counts as missed, cause
"untried"), picks_per_minute (placed over the goal's simulated time less the final wait),
tracking error when the fingers close (mm, the tool point against the cube's true centre,
horizontal; px, the IBVS error before the blind descent), placement error (mm, ground truth),
false successes (placed by the task's word, not by ground truth).

Usage: bench_conveyor.py --speeds 0.05,0.1,0.2,0.3 --cubes N --gap G --seed S --jobs J --out DIR
Writes DIR/speeds.csv, DIR/grasps.csv, DIR/summary.json, DIR/conveyor.png and prints a table.
"""
import argparse
import csv
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from bench_common import error_code_name, median, percentile, write_summary  # noqa: E402

ROW_X, ROW_Y0, ROW_STEP, ROW_MAX, ROW_YAW = 0.45, -0.25, 0.07, 8, 0.0
def wait_for(speed, gap):
    """s: the goal's conveyor_wait, longer than the time between two drops."""
    return max(8.0, 1.5 * gap / max(speed, 1e-3) + 5.0)


def cell_main(args):
    """One batch on a running cell (this process's ROS_MASTER_URI): prints one JSON line."""
    import actionlib
    import rospy
    from std_srvs.srv import Trigger
    from vpp_msgs.msg import ConveyorTruth, MovingGraspStatus, ObjectPoses, PickPlaceAction, PickPlaceGoal

    rospy.init_node("bench_conveyor_cell", anonymous=True)
    truth, grasps, conveyor = [], [], [None]
    rospy.Subscriber("/ground_truth/cubes", ObjectPoses,
                     lambda m: truth.append((m.header.stamp.to_sec(), list(zip(m.names, m.poses)))))
    rospy.Subscriber("/vpp_task/moving_grasp", MovingGraspStatus, lambda m: grasps.append(m))
    rospy.Subscriber("/ground_truth/conveyor", ConveyorTruth, lambda m: conveyor.__setitem__(0, m))
    client = actionlib.SimpleActionClient("pick_place", PickPlaceAction)
    if not client.wait_for_server(rospy.Duration(120)):
        print(json.dumps({"error": "no pick_place server"}))
        return
    rospy.wait_for_service("/sim/reset", 60)
    rospy.ServiceProxy("/sim/reset", Trigger)()
    rospy.sleep(0.5)
    g = PickPlaceGoal()
    g.from_conveyor = True
    g.count = args.count
    g.use_target = True
    g.target.x, g.target.y, g.target.z = ROW_X, ROW_Y0, 0.175
    g.row_step.y = ROW_STEP
    g.yaw = ROW_YAW
    client.send_goal(g)
    client.wait_for_result(rospy.Duration(1800))
    r = client.get_result()
    rospy.sleep(1.0)
    out = {"success": r.success, "error_code": r.error_code, "message": r.message,
           "cube_outcomes": list(r.cube_outcomes), "cube_messages": list(r.cube_messages),
           "cubes_placed": r.cubes_placed, "total_time": r.total_time,
           "fed": conveyor[0].fed if conveyor[0] else -1, "in_tray": conveyor[0].in_tray if conveyor[0] else -1}
    # The tool at each close against the true centre of the cube nearest it then.
    rows = []
    for m in grasps:
        t = m.header.stamp.to_sec()
        row = {"status": m.status, "align_rms_px": m.align_rms_px, "encoder": m.encoder, "track_err_mm": None}
        if t > 0 and truth:
            k = min(range(len(truth)), key=lambda i: abs(truth[i][0] - t))
            cubes = truth[k][1]
            if cubes:
                near = min(cubes, key=lambda c: (c[1].position.x - m.tool.x) ** 2 + (c[1].position.y - m.tool.y) ** 2)
                row["track_err_mm"] = 1e3 * math.hypot(m.tool.x - near[1].position.x, m.tool.y - near[1].position.y)
                row["estimate_err_mm"] = 1e3 * math.hypot(m.estimate.x - near[1].position.x,
                                                          m.estimate.y - near[1].position.y)
        rows.append(row)
    out["grasps"] = rows
    # Placement: the cube nearest each target the task says it filled.
    cubes = truth[-1][1] if truth else []
    placements = []
    for k in range(r.cubes_placed):
        tx, ty = ROW_X, ROW_Y0 + k * ROW_STEP
        d = min((math.hypot(c[1].position.x - tx, c[1].position.y - ty) for c in cubes), default=1e9)
        placements.append(1e3 * d)
    out["placement_err_mm"] = placements
    print("CELL " + json.dumps(out), flush=True)


def run_speed(speed, args, index):
    port = 11760 + index
    env = dict(os.environ)
    env["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    env["ROS_IP"] = "127.0.0.1"
    env["ROS_HOME"] = tempfile.mkdtemp(prefix="bench_conveyor_")
    batches, left, b = [], args.cubes, 0
    while left > 0:
        n = min(ROW_MAX, left)
        launch = subprocess.Popen(
            ["roslaunch", "-p", str(port), "vision_pick_place", "pick_place.launch", "conveyor:=true",
             "conveyor_speed:=%g" % speed, "feed_gap:=%g" % args.gap, "feed_seed:=%d" % (args.seed + 100 * index + b),
             "feed_count:=%d" % n, "conveyor_wait:=%g" % wait_for(speed, args.gap)],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            time.sleep(8)
            cell = subprocess.run([sys.executable, os.path.realpath(__file__), "--cell", "--count", str(n)], env=env,
                                  capture_output=True, text=True, timeout=3600)
            line = [x for x in cell.stdout.splitlines() if x.startswith("CELL ")]
            batches.append(json.loads(line[-1][5:]) if line else {"error": cell.stderr[-2000:]})
        finally:
            launch.terminate()
            try:
                launch.wait(30)
            except subprocess.TimeoutExpired:
                launch.kill()
            time.sleep(2)
        left -= n
        b += 1
    return speed, batches


def summarise(speed, batches, gap):
    fed = placed = false = 0
    causes, track, track_px, place, goal_time = {}, [], [], [], 0.0
    rows = []
    for bt in batches:
        if "error" in bt:
            causes["cell_error"] = causes.get("cell_error", 0) + 1
            continue
        fed += max(bt["fed"], 0)
        outcomes = bt["cube_outcomes"]
        ok = [i for i, o in enumerate(outcomes) if o == 0]
        good = [e for e in bt["placement_err_mm"] if e <= 10.0]
        placed += len(good)
        false += len(ok) - len(good)
        place += bt["placement_err_mm"]
        for o in outcomes:
            if o != 0:
                name = error_code_name(o)
                causes[name] = causes.get(name, 0) + 1
        untried = max(bt["fed"], 0) - len(outcomes)
        if untried > 0:
            causes["untried"] = causes.get("untried", 0) + untried
        goal_time += max(bt["total_time"] - wait_for(speed, gap), 1e-6)
        for gr in bt["grasps"]:
            rows.append(dict(speed=speed, **gr))
            if gr["status"] == "held" and gr["track_err_mm"] is not None:
                track.append(gr["track_err_mm"])
                track_px.append(gr["align_rms_px"])
    s = {"speed": speed, "fed": fed, "placed": placed, "missed": fed - placed, "missed_by_cause": causes,
         "placed_fraction": placed / fed if fed else 0.0,
         "picks_per_minute": 60.0 * placed / goal_time if goal_time > 0 else 0.0,
         "grasp_track_err_mm_median": median(track) if track else None,
         "grasp_track_err_mm_p95": percentile(track, 0.95) if track else None,
         "grasp_align_px_median": median(track_px) if track_px else None,
         "placement_err_mm_median": median(place) if place else None,
         "false_successes": false}
    return s, rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cell", action="store_true")
    ap.add_argument("--count", type=int, default=1)
    ap.add_argument("--speeds", default="0.05,0.1,0.2,0.3")
    ap.add_argument("--cubes", type=int, default=8)
    ap.add_argument("--gap", type=float, default=0.8)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="results/bench/conveyor")
    args = ap.parse_args()
    if args.cell:
        return cell_main(args)
    os.makedirs(args.out, exist_ok=True)
    speeds = [float(x) for x in args.speeds.split(",") if x]
    t0 = time.time()
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(lambda iv: run_speed(iv[1], args, iv[0]), enumerate(speeds)))
    summaries, grasp_rows = [], []
    for speed, batches in results:
        s, rows = summarise(speed, batches, args.gap)
        summaries.append(s)
        grasp_rows += rows
    with open(os.path.join(args.out, "speeds.csv"), "w", newline="") as f:
        w = csv.writer(f)
        keys = ["speed", "fed", "placed", "missed", "placed_fraction", "picks_per_minute", "grasp_track_err_mm_median",
                "grasp_track_err_mm_p95", "grasp_align_px_median", "placement_err_mm_median", "false_successes"]
        w.writerow(keys + ["missed_by_cause"])
        for s in summaries:
            w.writerow([s[k] for k in keys] + [json.dumps(s["missed_by_cause"])])
    with open(os.path.join(args.out, "grasps.csv"), "w", newline="") as f:
        keys = ["speed", "status", "encoder", "align_rms_px", "track_err_mm", "estimate_err_mm"]
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in grasp_rows:
            w.writerow(r)
    fmt = lambda v, d=1: "-" if v is None else ("%.*f" % (d, v))  # noqa: E731
    print("%6s %4s %6s %6s %8s %10s %10s %8s %9s %6s  %s" % ("m/s", "fed", "placed", "missed", "placed%", "picks/min",
                                                            "track mm", "p95 mm", "place mm", "false", "missed by cause"))
    for s in summaries:
        print("%6.2f %4d %6d %6d %7.1f%% %10.1f %10s %8s %9s %6d  %s" % (
            s["speed"], s["fed"], s["placed"], s["missed"], 100 * s["placed_fraction"], s["picks_per_minute"],
            fmt(s["grasp_track_err_mm_median"], 2), fmt(s["grasp_track_err_mm_p95"], 2),
            fmt(s["placement_err_mm_median"], 2), s["false_successes"], s["missed_by_cause"]))
    write_summary(args.out, {
        "command": "make bench-conveyor SPEEDS=%s CUBES=%d GAP=%g SEED=%d JOBS=%d" % (args.speeds, args.cubes, args.gap,
                                                                                   args.seed, args.jobs),
        "machine": "%s, %d cores" % (platform.processor() or platform.machine(), os.cpu_count()),
        "date": time.strftime("%Y-%m-%d"), "wall_s": round(time.time() - t0, 1), "cubes": args.cubes, "gap": args.gap,
        "seed": args.seed, "speeds": summaries})
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        xs = [s["speed"] for s in summaries]
        ax.plot(xs, [100 * s["placed_fraction"] for s in summaries], "o-", label="placed, % of fed")
        ax.set_xlabel("belt speed (m/s)")
        ax.set_ylabel("placed (% of fed)")
        ax.set_ylim(0, 105)
        ax2 = ax.twinx()
        ax2.plot(xs, [s["picks_per_minute"] for s in summaries], "s--", color="tab:orange", label="picks a minute")
        ax2.set_ylabel("picks a minute")
        ax.set_title("bench-conveyor: %d cubes a speed, %g m apart" % (args.cubes, args.gap))
        fig.legend(loc="lower left")
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, "conveyor.png"), dpi=100)
    except ImportError:
        pass
    return 0


if __name__ == "__main__":
    sys.exit(main() or 0)
