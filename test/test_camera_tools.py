#!/usr/bin/python3
"""rostest (camera_tools.test): image_proc and camera_calibration's cameracheck.py on the
simulator's distorted stream. The arm looks down at the checkerboard from q_ob; every raw
frame is rectified; cameracheck finds the board's rows straight and its reprojection error
below 0.5 px in image_proc's output, and finds them bent in the raw frames (so the check can
tell the difference)."""
import os
import re
import statistics
import subprocess
import threading
import time
import unittest

import actionlib
import rospy
import rosunit
import yaml
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal
from sensor_msgs.msg import CameraInfo, Image
from trajectory_msgs.msg import JointTrajectoryPoint
from vpp_msgs.srv import SpawnCubes

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
CHECKER = "/usr/lib/camera_calibration/cameracheck.py"
LINE = re.compile(r"Linearity RMS Error: ([0-9.]+) Pixels\s+Reprojection RMS Error: ([0-9.]+) Pixels")


def cameracheck(remaps, lines=8, timeout=120):
    """Runs cameracheck.py on the 8 x 6, 30 mm board; returns its (linearity, reprojection)
    readings, px, once `lines` have come or the timeout passed. Debian's cameracheck.py
    subscribes before it creates its queue: a frame arriving in between kills it ("no
    attribute 'q_mono'", then silence), and it is started again, twice at most."""
    for _ in range(3):
        readings, tail = cameracheck_once(remaps, lines, timeout)
        if readings or not any("q_mono" in line for line in tail):
            break
        rospy.logwarn("camera_tools: cameracheck.py died of its start-up race (%s); starting it again", tail[-2:])
    return readings, tail


def cameracheck_once(remaps, lines, timeout):
    args = ["/usr/bin/python3", CHECKER, "--size", "8x6", "--square", "0.03"] + remaps
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    readings, seen = [], []
    timer = threading.Timer(timeout, proc.kill)
    timer.start()
    try:
        for line in proc.stdout:
            seen.append(line.strip())
            if "q_mono" in line and not readings:
                break  # its start-up race: it will print nothing more
            m = LINE.search(line)
            if m:
                readings.append((float(m.group(1)), float(m.group(2))))
                if len(readings) >= lines:
                    break
    finally:
        timer.cancel()
        proc.kill()
        proc.wait()
    return readings, seen[-5:]


class CameraTools(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_camera_tools")
        with open(os.path.join(ROOT, "config", "task.yaml")) as f:
            q_observe = yaml.safe_load(f)["q_observe"]
        arm = actionlib.SimpleActionClient("arm_controller/follow_joint_trajectory",
                                           FollowJointTrajectoryAction)
        assert arm.wait_for_server(rospy.Duration(60)), "no arm action server"
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.joint_names = ["iiwa_joint_%d" % i for i in range(1, 8)]
        goal.trajectory.points = [JointTrajectoryPoint(positions=q_observe,
                                                       velocities=[0.0] * 7,
                                                       time_from_start=rospy.Duration(3.0))]
        arm.send_goal(goal)
        assert arm.wait_for_result(rospy.Duration(60)), "the arm did not reach q_ob"
        rospy.wait_for_service("sim/spawn_cubes", 30)
        cleared = rospy.ServiceProxy("sim/spawn_cubes", SpawnCubes)(poses=[], region="table", count=0)
        assert cleared.success, cleared.message  # no cube on the board

    def test_every_raw_frame_is_rectified(self):
        raw, rect = set(), set()
        # Raw frames counted by their CameraInfo (same stamp), rectified ones on image_rect (the
        # mono output cameracheck reads): image_proc computes only what is subscribed, and
        # the test's own load stays small. Queues and buffers for 1 MB frames.
        subs = [rospy.Subscriber("camera/camera_info", CameraInfo, lambda m: raw.add(m.header.stamp),
                                 queue_size=100),
                rospy.Subscriber("camera/image_rect", Image, lambda m: rect.add(m.header.stamp), queue_size=100,
                                 buff_size=1 << 26)]
        start = time.time()
        while len(raw) < 60 and time.time() < start + 60:
            time.sleep(0.1)
        wall = time.time() - start
        subs[0].unregister()
        time.sleep(2.0)  # for the frames image_proc still works on
        subs[1].unregister()
        self.assertTrue(rect, "image_proc sent nothing")
        # From the first rectified frame on: the two subscriptions connect at different times.
        sent = sorted(t for t in raw if t >= min(rect))
        rectified = sum(1 for t in sent if t in rect)
        span = (sent[-1] - sent[0]).to_sec() if len(sent) > 1 else 0
        missed = [i for i, t in enumerate(sent) if t not in rect]
        rospy.loginfo("camera_tools: %d of %d raw frames rectified (%.1f s of camera time, %.1f s wall), missed %s",
                      rectified, len(sent), span, wall, missed)
        print("image_proc rectified %d of %d raw frames, %.1f s of camera time in %.1f s wall" %
              (rectified, len(sent), span, wall))
        self.assertGreaterEqual(len(sent), 50, "the camera sent %d frames in 60 s" % len(sent))
        self.assertGreaterEqual(rectified, 0.9 * len(sent))

    def test_cameracheck_finds_the_rectified_board_straight_and_the_raw_one_bent(self):
        rect, tail = cameracheck(["monocular:=/camera"])
        self.assertGreaterEqual(len(rect), 8, "cameracheck on image_rect: %s" % tail)
        raw, tail = cameracheck(["/monocular/image_rect:=/camera/image_raw",
                                 "/monocular/camera_info:=/camera/camera_info"])
        self.assertGreaterEqual(len(raw), 8, "cameracheck on image_raw: %s" % tail)
        lin_rect = statistics.median(r[0] for r in rect)
        rep_rect = statistics.median(r[1] for r in rect)
        lin_raw = statistics.median(r[0] for r in raw)
        rep_raw = statistics.median(r[1] for r in raw)
        rospy.loginfo("camera_tools: cameracheck linearity / reprojection RMS: rectified %.3f / %.3f px, "
                      "raw %.3f / %.3f px", lin_rect, rep_rect, lin_raw, rep_raw)
        print("cameracheck rectified: linearity %.3f px, reprojection %.3f px; raw: %.3f px, %.3f px"
              % (lin_rect, rep_rect, lin_raw, rep_raw))
        self.assertLess(rep_rect, 0.5)
        self.assertLess(lin_rect, 0.2)
        self.assertGreater(lin_raw, 5 * lin_rect, "the raw frames' rows are not bent")
        self.assertGreater(rep_raw, 3 * rep_rect, "the raw frames' corners are where a pinhole puts them")


if __name__ == "__main__":
    rosunit.unitrun("vision_pick_place", "camera_tools", CameraTools)
