#!/usr/bin/python3
"""rviz markers for the system (node vpp_viz), live or from a bag: the scene's obstacles
(config/scene.yaml), the cubes perception detects (blue) and, when present, the simulator's
ground truth (green, translucent), and the task's current state as text. Visualisation
only: nothing here feeds the system.

Topics in: /perception/detections, /ground_truth/cubes, /pick_place/feedback.
Topic out: /vpp_viz/markers (visualization_msgs/MarkerArray).
Parameter: ~config_dir (the project's config/).
"""
import math
import os

import rospy
import yaml
from geometry_msgs.msg import Point, Quaternion
from visualization_msgs.msg import Marker, MarkerArray
from vpp_msgs.msg import CubeDetections, ObjectPoses, PickPlaceActionFeedback


def quaternion_from_rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = (math.cos(r / 2), math.sin(r / 2), math.cos(p / 2), math.sin(p / 2),
                              math.cos(y / 2), math.sin(y / 2))
    return Quaternion(x=sr * cp * cy - cr * sp * sy, y=cr * sp * cy + sr * cp * sy,
                      z=cr * cp * sy - sr * sp * cy, w=cr * cp * cy + sr * sp * sy)


def colour(m, rgba):
    m.color.r, m.color.g, m.color.b, m.color.a = rgba


class VizMarkers:
    def __init__(self):
        config = rospy.get_param("~config_dir")
        self.edge = float(yaml.safe_load(open(os.path.join(config, "cube.yaml")))["edge"])
        self.scene = self.scene_markers(yaml.safe_load(open(os.path.join(config, "scene.yaml"))))
        self.pub = rospy.Publisher("/vpp_viz/markers", MarkerArray, queue_size=5, latch=True)
        self.pub.publish(MarkerArray(markers=self.scene))
        rospy.Subscriber("/perception/detections", CubeDetections, self.on_detections, queue_size=2)
        rospy.Subscriber("/ground_truth/cubes", ObjectPoses, self.on_truth, queue_size=2)
        rospy.Subscriber("/pick_place/feedback", PickPlaceActionFeedback, self.on_feedback, queue_size=10)
        self.last_truth = rospy.Time(0)

    def scene_markers(self, scene):
        out = []
        for i, o in enumerate(scene.get("obstacles", [])):
            m = Marker(ns="scene", id=i, action=Marker.ADD)
            m.header.frame_id = "world"
            m.pose.position = Point(*o["pos"])
            m.pose.orientation = quaternion_from_rpy(*o.get("rpy", [0, 0, 0]))
            colour(m, o.get("rgba", [0.7, 0.7, 0.7, 1]))
            if o["type"] == "box":
                m.type = Marker.CUBE
                m.scale.x, m.scale.y, m.scale.z = o["size"]
            elif o["type"] == "cylinder":
                m.type = Marker.CYLINDER
                m.scale.x = m.scale.y = 2 * o["radius"]
                m.scale.z = o["length"]
            elif o["type"] == "bowl":  # its outline: a low cylinder, half transparent
                m.type = Marker.CYLINDER
                m.scale.x = m.scale.y = 2 * (o["radius"] + o.get("wall", 0))
                m.scale.z = o["height"]
                m.pose.position.z += o["height"] / 2
                m.color.a = 0.5
            else:
                continue
            out.append(m)
        return out

    def cube(self, ns, i, header, pose, rgba, lifetime):
        m = Marker(ns=ns, id=i, type=Marker.CUBE, action=Marker.ADD, header=header, pose=pose)
        m.scale.x = m.scale.y = m.scale.z = self.edge
        colour(m, rgba)
        m.lifetime = rospy.Duration(lifetime)
        return m

    def on_detections(self, d):
        ms = [self.cube("detected", i, d.header, f.cube_pose, [0.15, 0.35, 1.0, 0.85], 1.0)
              for i, f in enumerate(d.faces) if f.status == f.OK]
        if ms:
            self.pub.publish(MarkerArray(markers=ms))

    def on_truth(self, t):
        if (t.header.stamp - self.last_truth).to_sec() < 0.1:  # 10 Hz is plenty
            return
        self.last_truth = t.header.stamp
        ms = [self.cube("ground_truth", i, t.header, p, [0.1, 0.9, 0.2, 0.35], 0.5) for i, p in enumerate(t.poses)]
        self.pub.publish(MarkerArray(markers=ms))

    def on_feedback(self, f):
        m = Marker(ns="task_state", id=0, type=Marker.TEXT_VIEW_FACING, action=Marker.ADD)
        m.header.frame_id = "world"
        m.header.stamp = f.header.stamp
        m.pose.position = Point(0.3, -0.6, 1.2)
        m.pose.orientation.w = 1
        m.scale.z = 0.07
        colour(m, [1, 1, 1, 1])
        m.text = "%s: %s" % (f.feedback.state, f.feedback.message[:60])
        self.pub.publish(MarkerArray(markers=[m]))


if __name__ == "__main__":
    rospy.init_node("vpp_viz")
    VizMarkers()
    rospy.spin()
