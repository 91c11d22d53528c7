#!/usr/bin/python3
"""Issue 20's load test: on one running pick_place.launch (its own master), one short-lived
Python actionlib client after another (each: spawn a cube, send one PickPlace goal, wait for
its end, exit), with BUSY busy-loop processes beside the cell. Counts the goals that ended
without the task's own account of them (RECALLED, PREEMPTED, LOST, no result, or a result
with no message).

Usage: load_test_clients.py --clients N --busy B --seed S --out DIR [--wait-clock]
Writes DIR/clients.csv and DIR/summary.json; prints a line per client. Exits non-zero when a
goal ended without the task's account or the cell did not come up.
"""
import argparse
import csv
import json
import multiprocessing
import os
import subprocess
import sys
import time

PORT = 11931

CLIENT = r'''
import sys, actionlib, rospy
from vpp_msgs.msg import PickPlaceAction, PickPlaceGoal
from vpp_msgs.srv import SpawnCubes, SpawnCubesRequest
from actionlib_msgs.msg import GoalStatus
rospy.init_node("load_client_%s" % sys.argv[1], anonymous=True)
rospy.wait_for_service("sim/spawn_cubes", 120)
req = SpawnCubesRequest(count=1, region="table", rng_seed=int(sys.argv[2]), random_face=True)
rospy.ServiceProxy("sim/spawn_cubes", SpawnCubes)(req)
client = actionlib.SimpleActionClient("pick_place", PickPlaceAction)
if not client.wait_for_server(rospy.Duration(120)):
    print("NO_SERVER\t\t"); sys.exit(0)
if sys.argv[4] == "1":  # a goal stamped before the first /clock is stamped 0
    while not rospy.is_shutdown() and rospy.Time.now().is_zero():
        rospy.sleep(0.01)
sys.stderr.write("goal stamp %.3f\n" % rospy.Time.now().to_sec())
client.send_goal(PickPlaceGoal(region=sys.argv[3], yaw=0.3))
done = client.wait_for_result(rospy.Duration(300))
state = GoalStatus.to_string(client.get_state()) if hasattr(GoalStatus, "to_string") else str(client.get_state())
r = client.get_result()
print("%s\t%s\t%s" % (state if done else "NO_RESULT", int(bool(r and r.success)),
                      (r.message if r else "").replace("\t", " ")))
'''

STATES = {"0": "PENDING", "1": "ACTIVE", "2": "PREEMPTED", "3": "SUCCEEDED", "4": "ABORTED", "5": "REJECTED",
          "6": "PREEMPTING", "7": "RECALLING", "8": "RECALLED", "9": "LOST"}


def busy():
    while True:
        pass


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--clients", type=int, default=20)
    ap.add_argument("--busy", type=int, default=2, help="busy-loop processes beside the cell")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", required=True)
    ap.add_argument("--wait-clock", action="store_true",
                    help="each client waits for its first /clock before sending (its goal stamped then)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % PORT, ROS_IP="127.0.0.1")
    log = open(os.path.join(args.out, "cell.log"), "w")
    cell = subprocess.Popen(["roslaunch", "-p", str(PORT), "vision_pick_place", "pick_place.launch"], env=env,
                             stdout=log, stderr=subprocess.STDOUT)
    hogs = [multiprocessing.Process(target=busy, daemon=True) for _ in range(args.busy)]
    for h in hogs:
        h.start()
    rows, t0 = [], time.time()
    try:
        regions = ["table_spot", "bowl", "shelf"]
        for i in range(args.clients):
            start = time.time()
            p = subprocess.run([sys.executable, "-c", CLIENT, str(i), str(args.seed * 1000 + i), regions[i % 3],
                                "1" if args.wait_clock else "0"],
                               env=env, capture_output=True, text=True, timeout=600)
            line = (p.stdout.strip().splitlines() or ["NO_OUTPUT\t0\t" + p.stderr.strip()[-200:]])[-1]
            state, success, message = (line.split("\t") + ["", ""])[:3]
            state = STATES.get(state, state)
            accounted = state in ("SUCCEEDED", "ABORTED") and (success == "1" or message.strip() != "")
            stamp = [x for x in p.stderr.splitlines() if x.startswith("goal stamp")]
            rows.append({"client": i, "state": state, "success": success, "accounted": int(accounted),
                         "goal_stamp": stamp[-1].split()[-1] if stamp else "",
                         "wall_s": round(time.time() - start, 1), "message": message})
            print("client %2d: %-10s %s %5.1f s  stamp %s  %s" % (i, state, "ok " if accounted else "NO ", rows[-1]["wall_s"],
                                                                   rows[-1]["goal_stamp"], message[:80]), flush=True)
    finally:
        for h in hogs:
            h.terminate()
        cell.terminate()
        try:
            cell.wait(60)
        except subprocess.TimeoutExpired:
            cell.kill()
        log.close()
    with open(os.path.join(args.out, "clients.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    summary = {"clients": len(rows), "busy_processes": args.busy, "succeeded": sum(r["success"] == "1" for r in rows),
               "unaccounted": sum(1 - r["accounted"] for r in rows),
               "states": {s: sum(r["state"] == s for r in rows) for s in sorted({r["state"] for r in rows})},
               "wall_s": round(time.time() - t0), "seed": args.seed}
    json.dump(summary, open(os.path.join(args.out, "summary.json"), "w"), indent=2)
    print(json.dumps(summary))
    return 1 if summary["unaccounted"] else 0


if __name__ == "__main__":
    sys.exit(main())
