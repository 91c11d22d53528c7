#!/usr/bin/env python3
"""Draws docs/node_graph.png: the nodes of pick_place.launch and what flows between them
(topics, services, actions), as the package READMEs list them. Run: scripts/node_graph.py."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyBboxPatch  # noqa: E402

NODES = {  # name: (x, y, colour, what)
    "vpp_sim": (1.0, 3.0, "#f4c28b", "MuJoCo 2.2 cell\n(or the real drivers)"),
    "robot_state_publisher": (1.0, 0.6, "#dddddd", "URDF -> tf"),
    "vpp_perception": (5.0, 4.6, "#9ec5f0", "cubes, corners, face poses"),
    "vpp_motion": (5.0, 0.9, "#b8e0b0", "KDL IK, capsules, OMPL"),
    "vpp_task": (9.0, 3.0, "#e6b8e0", "sequence + IBVS"),
    "client": (12.6, 3.0, "#ffffff", "your client,\nbench_task, demo"),
}
EDGES = [  # from, to, label, bend
    ("vpp_sim", "vpp_perception", "camera/image_raw, camera_info", 0.15),
    ("vpp_perception", "vpp_sim", "camera/frame_demand", 0.15),
    ("vpp_sim", "robot_state_publisher", "joint_states", 0.0),
    ("vpp_sim", "vpp_motion", "joint_states", -0.1),
    ("vpp_sim", "vpp_task", "joint_states, camera_info", 0.0),
    ("vpp_task", "vpp_sim", "FollowJointTrajectory (arm), GripperCommand (actions)", -0.1),
    ("vpp_task", "vpp_perception", "perception/detect (srv),\nperception/detections (servoing)", -0.15),
    ("vpp_task", "vpp_motion", "plan_to_joints / plan_to_pose /\nplan_cartesian (srv)", 0.15),
    ("client", "vpp_task", "pick_place (action)", 0.0),
    ("robot_state_publisher", "vpp_perception", "tf", 0.35),
]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "docs", "node_graph.png")
    fig, ax = plt.subplots(figsize=(13, 5.6))
    ax.set_xlim(-0.6, 14.2)
    ax.set_ylim(-0.3, 5.6)
    ax.axis("off")
    w, h = 2.3, 0.95
    for name, (x, y, colour, what) in NODES.items():
        ax.add_patch(FancyBboxPatch((x - w / 2, y - h / 2), w, h, boxstyle="round,pad=0.05", fc=colour, ec="black"))
        ax.text(x, y + 0.15, name, ha="center", va="center", fontsize=10, weight="bold")
        ax.text(x, y - 0.22, what, ha="center", va="center", fontsize=7.5)
    for a, b, label, bend in EDGES:
        (xa, ya), (xb, yb) = NODES[a][:2], NODES[b][:2]
        ax.annotate("", xy=(xb, yb), xytext=(xa, ya),
                    arrowprops=dict(arrowstyle="-|>", lw=1.2, color="#333333", shrinkA=38, shrinkB=38,
                                    connectionstyle="arc3,rad=%.2f" % bend))
        mx, my = (xa + xb) / 2, (ya + yb) / 2
        dx, dy = xb - xa, yb - ya
        mx += bend * dy * 0.5
        my -= bend * dx * 0.5
        ax.text(mx, my, label, ha="center", va="center", fontsize=7.5,
                bbox=dict(fc="white", ec="none", alpha=0.85, pad=1))
    ax.set_title("pick_place.launch: nodes and their interfaces (robot:=hardware swaps vpp_sim for the drivers)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
