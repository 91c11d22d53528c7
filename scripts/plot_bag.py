#!/usr/bin/python3
"""Plots of a recorded run, as PNG (what people read a run from):
  ibvs.png      per servo run, the IBVS feature error (RMS px, log) and the commanded camera
                twist's size against the time since the run began, from /vpp_task/servo_status
  joints.png    each arm joint's position and velocity against its URDF limits, from
                /joint_states
  timeline.png  the task's phases per goal against time, from /pick_place/feedback, and below
                them when the arm and when the fingers move, from /joint_states (the
                fingers open and close while the arm moves: issue 16's overlap)
A plot whose topic the bag lacks is skipped with a line saying so.

Usage: plot_bag.py BAG OUT_DIR
"""
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
ARM = ["iiwa_joint_%d" % i for i in range(1, 8)]
FINGER = "gripper_finger_left_joint"
MOVING_ARM, MOVING_FINGER = 0.01, 0.002  # rad/s of any arm joint, m/s of the finger: moving
STATE_COLOURS = {"observe": "#4c72b0", "detect": "#55a868", "plan_pregrasp": "#8172b2", "servo": "#c44e52",
                 "grasp": "#dd8452", "lift": "#937860", "place": "#da8bc3", "release": "#8c8c8c",
                 "verify": "#ccb974", "home": "#64b5cd", "recover": "#000000"}


def urdf_limits():
    root = ET.parse(os.path.join(ROOT, "urdf", "iiwa14_2f85.urdf")).getroot()
    out = {}
    for j in root.findall("joint"):
        lim = j.find("limit")
        if j.get("name") in ARM and lim is not None:
            out[j.get("name")] = (float(lim.get("lower")), float(lim.get("upper")), float(lim.get("velocity")))
    return out


def plot_ibvs(msgs, t0, out):
    """One curve per servo run (iteration 0 starts one), against the time since its start."""
    runs = []
    for m in msgs:
        if m.iteration == 0 or not runs:
            runs.append([])
        runs[-1].append(m)
    fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for k, run in enumerate(runs):
        t_start = run[0].header.stamp.to_sec()
        t = [m.header.stamp.to_sec() - t_start for m in run]
        label = "run %d at %.1f s: %d steps, %.2f px" % (k + 1, t_start - t0, len(run), run[-1].rms_px)
        line, = a.semilogy(t, [max(m.rms_px, 1e-3) for m in run], ".-", ms=4, lw=0.8, label=label)
        lin = [(m.camera_twist.linear.x ** 2 + m.camera_twist.linear.y ** 2 + m.camera_twist.linear.z ** 2) ** 0.5
               for m in run]
        ang = [(m.camera_twist.angular.x ** 2 + m.camera_twist.angular.y ** 2 + m.camera_twist.angular.z ** 2) ** 0.5
               for m in run]
        b.plot(t, lin, ".-", ms=3, lw=0.8, color=line.get_color())
        b.plot(t, ang, "x--", ms=3, lw=0.6, color=line.get_color())
    a.axhline(0.5, color="k", ls="--", lw=0.8, label="goal 0.5 px")
    a.set_ylabel("feature error, RMS (px)")
    a.legend(fontsize=7)
    a.grid(True, which="both", alpha=0.3)
    b.set_ylabel("|camera twist|: m/s (dots), rad/s (crosses)")
    b.set_xlabel("simulated time since the servo run started (s)")
    b.grid(True, alpha=0.3)
    a.set_title("IBVS second look: %d runs, %d steps" % (len(runs), len(msgs)))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "ibvs.png"), dpi=110)
    plt.close(fig)


def plot_joints(msgs, t0, out):
    limits = urdf_limits()
    index = {n: i for i, n in enumerate(msgs[0].name)}
    t = [m.header.stamp.to_sec() - t0 for m in msgs]
    fig, axes = plt.subplots(7, 2, figsize=(11, 12), sharex=True)
    for r, name in enumerate(ARM):
        lo, hi, vmax = limits[name]
        k = index[name]
        axes[r][0].plot(t, [m.position[k] for m in msgs], lw=0.8)
        axes[r][1].plot(t, [m.velocity[k] if len(m.velocity) > k else 0 for m in msgs], lw=0.8)
        for a, bound in [(axes[r][0], (lo, hi)), (axes[r][1], (-vmax, vmax))]:
            for v in bound:
                a.axhline(v, color="r", ls="--", lw=0.7)
            a.grid(True, alpha=0.3)
        axes[r][0].set_ylabel("A%d (rad)" % (r + 1))
        axes[r][1].set_ylabel("rad/s")
    axes[0][0].set_title("position, URDF limits dashed")
    axes[0][1].set_title("velocity, URDF limits dashed")
    for a in axes[-1]:
        a.set_xlabel("simulated time (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "joints.png"), dpi=100)
    plt.close(fig)


def moving_spans(joints, t0, moving):
    """[(start, end)] of the joint states where moving(message) holds, times from t0."""
    spans, start = [], None
    for m in joints:
        t = m.header.stamp.to_sec() - t0
        if moving(m) and start is None:
            start = t
        elif not moving(m) and start is not None:
            spans.append((start, t))
            start = None
    if start is not None:
        spans.append((start, joints[-1].header.stamp.to_sec() - t0))
    return spans


def motion_rows(joints, t0):
    """The arm's and the fingers' moving spans (empty without velocities in the bag)."""
    if not joints or not joints[0].velocity:
        return []
    index = {n: i for i, n in enumerate(joints[0].name)}
    arm = [index[n] for n in ARM if n in index]
    rows = [("arm moving", moving_spans(joints, t0, lambda m: max(abs(m.velocity[k]) for k in arm) > MOVING_ARM))]
    if FINGER in index:
        k = index[FINGER]
        rows.append(("fingers moving", moving_spans(joints, t0, lambda m: abs(m.velocity[k]) > MOVING_FINGER)))
    return rows


def plot_timeline(feedback, end, t0, out, joints=()):
    goals = []  # per goal id: [(t, state)]
    ids = {}
    for t, m in feedback:
        gid = m.status.goal_id.id
        if gid not in ids:
            ids[gid] = len(goals)
            goals.append([])
        goals[ids[gid]].append((t - t0, m.feedback.state))
    rows = motion_rows(joints, t0)
    fig, ax = plt.subplots(figsize=(11, max(2.6, 1.2 + 0.5 * (len(goals) + len(rows)))))
    seen = set()
    for g, events in enumerate(goals):
        for i, (t, s) in enumerate(events):
            t_next = events[i + 1][0] if i + 1 < len(events) else (goals[g + 1][0][0] if g + 1 < len(goals) else end - t0)
            if t_next <= t:
                continue
            ax.barh(g, t_next - t, left=t, color=STATE_COLOURS.get(s, "#999999"),
                    label=s if s not in seen else None, edgecolor="none")
            seen.add(s)
    for r, (name, spans) in enumerate(rows):
        ax.broken_barh([(a, b - a) for a, b in spans], (len(goals) + r - 0.3, 0.6), color="#333333")
    ax.set_yticks(range(len(goals) + len(rows)))
    ax.set_yticklabels(["goal %d" % (g + 1) for g in range(len(goals))] + [name for name, _ in rows])
    ax.invert_yaxis()
    ax.set_xlabel("simulated time from the bag's start (s)")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title("Task phases per goal")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "timeline.png"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    import rosbag
    path, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    with rosbag.Bag(path) as bag:
        t0, end = bag.get_start_time(), bag.get_end_time()
        servo = [m for _, m, _ in bag.read_messages(topics=["/vpp_task/servo_status"])]
        # rosbag keeps a relative name as given (pick_place.launch records `joint_states`).
        joints = [m for _, m, _ in bag.read_messages(topics=["/joint_states", "joint_states"])]
        feedback = [(t.to_sec(), m) for _, m, t in bag.read_messages(topics=["/pick_place/feedback"])]
    for name, msgs, plot in [("ibvs.png", servo, lambda: plot_ibvs(servo, t0, out)),
                             ("joints.png", joints, lambda: plot_joints(joints, t0, out)),
                             ("timeline.png", feedback, lambda: plot_timeline(feedback, end, t0, out, joints))]:
        if msgs:
            plot()
            print("plot_bag: %s" % os.path.join(out, name))
        else:
            print("plot_bag: %s skipped: the bag has none of its messages" % name)


if __name__ == "__main__":
    main()
