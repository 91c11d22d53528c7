# One move of vpp_motion's plan_sequence: to joint positions (planned as plan_to_joints
# plans them) or, with `joints` empty, along a straight line of the tool to `pose` (as
# plan_cartesian).
float64[] joints                # iiwa_joint_1..7 (rad); empty: the straight line to `pose`
geometry_msgs/PoseStamped pose  # the tool frame; frame_id "world" (or empty)
vpp_msgs/PlanOptions options    # this move's held cube, margin, finger opening, obstacles, velocity scale
