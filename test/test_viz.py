#!/usr/bin/python3
"""rostest (viz.test): a short bag of the simulated cell, recorded here, rendered by
scripts/viz_bag.py: the keyframes are not blank, show the robot (KUKA orange pixels, none on
the empty scene's frame) and differ from the empty scene; the MP4 has the frames its length
and rate give; a missing or corrupt bag fails with a clear message."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import matplotlib.image
import numpy as np
import rospy
import rosunit
from sensor_msgs.msg import JointState

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
VIZ = [sys.executable, os.path.join(ROOT, "scripts", "viz_bag.py")]
FPS = 5


def orange_pixels(png):
    """KUKA orange pixels in rviz's 3D view (the side panels have orange warning icons)."""
    img = matplotlib.image.imread(png)[..., :3]
    h, w = img.shape[:2]
    img = img[int(0.1 * h):int(0.95 * h), int(0.3 * w):]
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return int(np.count_nonzero((r > 0.6) & (g > 0.15) & (g < 0.6) & (b < 0.25) & (r - g > 0.3)))


def frames_of(video):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=nb_read_frames", "-of", "json", video], capture_output=True, text=True, check=True)
    return int(json.loads(out.stdout)["streams"][0]["nb_read_frames"])


class Viz(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_viz")
        rospy.wait_for_message("/joint_states", JointState, timeout=300)
        cls.dir = tempfile.mkdtemp(prefix="vpp_viz_")
        cls.bag = os.path.join(cls.dir, "short.bag")
        rec = subprocess.Popen(["rosbag", "record", "-q", "-O", cls.bag, "/tf", "/tf_static", "/joint_states",
                                "/clock"], start_new_session=True)
        time.sleep(5)
        os.killpg(rec.pid, signal.SIGINT)
        rec.wait(30)
        for _ in range(150):  # the recorder's child closes the bag after its wrapper exits
            if os.path.isfile(cls.bag) and not os.path.exists(cls.bag + ".active"):
                break
            time.sleep(0.1)
        cls.rendered = subprocess.run(VIZ + ["--bag", cls.bag, "--out", os.path.join(cls.dir, "run"), "--fps", str(FPS)],
                                 capture_output=True, text=True, timeout=240)
        cls.empty = subprocess.run(VIZ + ["--bag", cls.bag, "--empty", "--out", os.path.join(cls.dir, "empty")],
                                   capture_output=True, text=True, timeout=120)

    def test_keyframes_show_the_robot_and_differ_from_the_empty_scene(self):
        self.assertEqual(self.rendered.returncode, 0, self.rendered.stderr)
        self.assertEqual(self.empty.returncode, 0, self.empty.stderr)
        empty_png = os.path.join(self.dir, "empty", "empty.png")
        empty = matplotlib.image.imread(empty_png)[..., :3]
        self.assertLess(orange_pixels(empty_png), 50, "no robot without a bag")
        for name in ["start", "middle", "end"]:
            png = os.path.join(self.dir, "run", "key_%s.png" % name)
            self.assertTrue(os.path.isfile(png), png)
            img = matplotlib.image.imread(png)[..., :3]
            self.assertEqual(img.shape, empty.shape)
            self.assertGreater(float(img.std()), 0.05, "%s is blank" % png)
            self.assertGreater(orange_pixels(png), 2000, "the robot is not in %s" % png)
            self.assertGreater(float(np.abs(img - empty).mean()), 0.005, "%s looks like the empty scene" % png)

    def test_the_video_has_the_frames_its_length_and_rate_give(self):
        self.assertEqual(self.rendered.returncode, 0, self.rendered.stderr)
        import rosbag
        with rosbag.Bag(self.bag) as b:
            seconds = b.get_end_time() - b.get_start_time() + 1.0  # viz_bag.py records a second more
        n = frames_of(os.path.join(self.dir, "run", "run.mp4"))
        self.assertLessEqual(abs(n - seconds * FPS), 3, "%d frames for %.1f s at %d fps" % (n, seconds, FPS))

    def test_a_missing_or_corrupt_bag_fails_with_a_clear_message(self):
        missing = subprocess.run(VIZ + ["--bag", os.path.join(self.dir, "nothing.bag")], capture_output=True, text=True)
        self.assertEqual(missing.returncode, 2)
        self.assertIn("no bag at", missing.stderr)
        corrupt = os.path.join(self.dir, "corrupt.bag")
        with open(corrupt, "wb") as f:
            f.write(b"#ROSBAG V2.0\n" + os.urandom(4096))
        bad = subprocess.run(VIZ + ["--bag", corrupt], capture_output=True, text=True)
        self.assertEqual(bad.returncode, 2)
        self.assertIn("not a readable bag", bad.stderr)


if __name__ == "__main__":
    rosunit.unitrun("vision_pick_place", "viz", Viz)
