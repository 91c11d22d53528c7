#!/usr/bin/python3
"""rostest (params.test): each node of the product started with bad private parameters,
out of range, NaN, of the wrong type, unknown names. Each logs an error naming every value
it refused with the default it uses instead, a warning per unknown name, and then serves
its interface (a service called here answers)."""
import os
import subprocess
import tempfile
import time
import unittest

import actionlib
import rospy
import rosunit
from std_srvs.srv import Trigger
from vpp_msgs.msg import PickPlaceAction, PickPlaceGoal
from vpp_msgs.srv import DetectCubes, PlanToJoints

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
URDF = os.path.join(ROOT, "urdf", "iiwa14_2f85.urdf")
CONFIG = os.path.join(ROOT, "config")


class Node:
    """A node run by `rosrun` in /bad with `params` (name: YAML text), its log in a file."""

    def __init__(self, package, executable, name, params):
        self.log = tempfile.NamedTemporaryFile("w+", suffix=".log", delete=False)
        args = ["rosrun", package, executable, "__name:=" + name, "__ns:=/bad"]
        args += ["_%s:=%s" % (k, v) for k, v in params.items()]
        self.process = subprocess.Popen(args, stdout=self.log, stderr=subprocess.STDOUT)

    def text(self):
        with open(self.log.name) as f:
            return f.read()

    def stop(self):
        self.process.terminate()
        try:
            self.process.wait(20)
        except subprocess.TimeoutExpired:
            self.process.kill()
        os.unlink(self.log.name)


class BadParameters(unittest.TestCase):
    def started(self, package, executable, name, params, service, refused, unknown):
        node = Node(package, executable, name, params)
        self.addCleanup(node.stop)
        try:
            rospy.wait_for_service(service, timeout=120)
        except rospy.ROSException:
            self.fail("%s never served %s; its log:\n%s" % (name, service, node.text()))
        time.sleep(0.5)  # the unknown-name warnings come just after the services
        log = node.text()
        for p in refused:
            self.assertRegex(log, r"~%s must be .*; using the default" % p, "%s refused ~%s" % (name, p))
        for p in unknown:
            self.assertIn("~%s is not a parameter of this node" % p, log)
        self.assertIsNone(node.process.poll(), "%s is still running" % name)
        return node

    def test_the_simulator_refuses_bad_rates_and_keeps_running(self):
        node = self.started("vpp_sim", "sim_node", "sim_bad",
                     {"urdf": URDF, "config_dir": CONFIG, "realtime_factor": "-2", "camera_rate": ".nan",
                      "clock_rate": "fast", "gl_backend": "vulkan", "joint_state_rat": "100",
                      "checkerboard": "true", "checkerboard_square": "2",
                      "camera_info_url": "file:///nonexistent/wrist_camera.yaml"},
                     "/bad/sim/reset",
                     ["realtime_factor", "camera_rate", "clock_rate", "gl_backend", "checkerboard_square"],
                     ["joint_state_rat"])
        reply = rospy.ServiceProxy("/bad/sim/reset", Trigger)()
        self.assertTrue(reply.success, reply.message)
        self.assertIn("~camera_info_url: cannot read a calibration from /nonexistent/wrist_camera.yaml; using "
                      "the model's", node.text())

    def test_perception_refuses_unknown_methods_and_keeps_running(self):
        self.started("vpp_perception", "perception_node", "perception_bad",
                     {"cube_config": os.path.join(CONFIG, "cube.yaml"), "pose_method": "sift",
                      "chroma_threshold": "2.5", "debug_image_scale": "0", "publish_debug_image": "maybe",
                      "corner": "harris"},
                     "/bad/perception/detect",
                     ["pose_method", "chroma_threshold", "debug_image_scale", "publish_debug_image"], ["corner"])
        reply = rospy.ServiceProxy("/bad/perception/detect", DetectCubes)(timeout=0.5)
        self.assertFalse(reply.success)
        self.assertIn("no camera frame", reply.message)

    def test_motion_refuses_bad_planner_settings_and_keeps_planning(self):
        self.started("vpp_motion", "motion_node", "motion_bad",
                     {"urdf": URDF, "config_dir": CONFIG, "planner": "astar", "timeout": "-1", "margin": ".inf",
                      "baseline_prm_nodes": "3", "acceleration": "[1, 2]", "time_out": "2"},
                     "/bad/motion_bad/plan_to_joints",
                     ["planner", "timeout", "margin", "baseline_prm_nodes", "acceleration"], ["time_out"])
        reply = rospy.ServiceProxy("/bad/motion_bad/plan_to_joints", PlanToJoints)(start=[0.0] * 7, goal=[0.0] * 3)
        self.assertNotEqual(reply.plan.error_code, 0)
        self.assertIn("goal", reply.plan.message)

    def test_the_task_refuses_bad_settings_and_still_answers_goals(self):
        self.started("vpp_task", "task_node", "task_bad",
                     {"urdf": URDF, "config_dir": CONFIG, "grip_force": "500", "max_pick_attempts": "0",
                      "service_timeout": ".nan", "lift": "up", "servo_gain": "0.5"},
                     "/bad/vpp_task/servo_to_cube",
                     ["grip_force", "max_pick_attempts", "service_timeout", "lift"], ["servo_gain"])
        client = actionlib.SimpleActionClient("/bad/pick_place", PickPlaceAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        client.send_goal(PickPlaceGoal(region="garage"))
        self.assertTrue(client.wait_for_result(rospy.Duration(60)))
        result = client.get_result()
        self.assertFalse(result.success)
        self.assertIn("garage", result.message)


if __name__ == "__main__":
    rospy.init_node("test_params")
    rosunit.unitrun("vision_pick_place", "params", BadParameters)
