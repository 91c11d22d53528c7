# The answer of vpp_motion's planning services.
int32 error_code
int32 SUCCESS = 0
int32 INVALID_REQUEST = -1     # NaN, wrong sizes, outside the joint limits, unknown planner, bad frame
int32 START_IN_COLLISION = -2
int32 GOAL_IN_COLLISION = -3
int32 UNREACHABLE = -4         # no IK solution within the joint limits
int32 NO_PATH = -5             # the planner found nothing in its time
int32 CARTESIAN_BROKEN = -6    # the straight line hits something, a limit or a jump
string message
# Starts at the request's start (time 0) at rest and ends at rest; positions and
# velocities at each point, ready for arm_controller/follow_joint_trajectory.
trajectory_msgs/JointTrajectory trajectory
float64 planning_time   # s of wall time
float64 path_length     # rad: total joint motion
float64 duration        # s: the trajectory's duration
float64 fraction        # plan_cartesian: the part of the line achieved (1 on success)
