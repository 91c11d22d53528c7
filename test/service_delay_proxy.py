#!/usr/bin/env python3
"""Fault injection for faults.test: the motion node's three planning services, forwarded
to the real node after ~delay seconds (wall; read at each call, so a test can make the
motion node "answer late" by setting the parameter). Not part of the product."""
import time

import rospy
from vpp_msgs.srv import PlanCartesian, PlanToJoints, PlanToPose


def forward(name, kind):
    target = rospy.ServiceProxy("/vpp_motion/" + name, kind)

    def handle(req):
        delay = float(rospy.get_param("~delay", 0.0))
        if delay > 0:
            rospy.logwarn("service_delay_proxy: holding %s for %.1f s", name, delay)
            time.sleep(delay)
        return target(req)

    return rospy.Service("~" + name, kind, handle)


if __name__ == "__main__":
    rospy.init_node("delayed_motion")
    rospy.wait_for_service("/vpp_motion/plan_to_joints")
    services = [forward(n, k) for n, k in (("plan_to_joints", PlanToJoints), ("plan_to_pose", PlanToPose),
                                           ("plan_cartesian", PlanCartesian))]
    rospy.spin()
