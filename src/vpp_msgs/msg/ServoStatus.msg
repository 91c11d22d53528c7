# One step of vpp_task's IBVS loop (topic vpp_task/servo_status), for plots and rviz.
std_msgs/Header header            # stamp of the image the step used; frame camera_optical
int32 iteration                   # 0, 1, ... within one servo run
float64 rms_px                    # RMS distance of the four corners from their desired pixels
geometry_msgs/Twist camera_twist  # commanded, camera frame: m/s and rad/s (zero on the last step)
