# The task's configuration (vpp_world::loadTaskConfig): q_ob and the task node's fixed waits
# and margins. The task node's tunable parameters are ROS parameters (vpp_task/README.md).
# Observe configuration q_ob = [0, pi/6, 0, -pi/3, 0, pi/2, 0] (the report's section 2.5): the
# wrist camera looks straight down at the table from 0.52 m above the floor.
q_observe: [0.0, 0.5235987755982988, 0.0, -1.0471975511965976, 0.0, 1.5707963267948966, 0.0]
joint_state_max_age: 0.5      # s: a finger reading this old in simulated and in wall time is no reading
hold_slip: 0.005              # m: fingers this far inside the gap they closed at have lost it
arm_result_timeout: 120       # s, wall: longest wait for one arm goal's result
gripper_result_timeout: 30    # s, simulated (and wall, should the clock stall): longest wait for one gripper goal's result
back_off: 0.05                # m: retreat along the tool axis after a failed approach
detection_attempts: 3         # detection calls per look before "no cube"
detection_timeout: 5          # s, wall: at most this per detection call (and half ~service_timeout)
servo_lost_frames: 10         # frames in a row without the face before the servo fails
top_face_min_cos: 0.9         # the servoed face's normal within 25 deg of straight down (servo_to_cube), of the face approached (a pick)
