# The task's grasp on the move (from_conveyor), once per cube tried: at the close, what the
# task estimated and where the tool was (world). Evaluation compares them with ground truth.
std_msgs/Header header        # stamp: when the fingers were told to close (0: they never were)
string status                 # held, closed_on_nothing, left_window, lost, timed_out
string message
bool encoder                  # the motion estimated from the belt's encoder (else the frames alone)
int32 frames
int32 sightings
float64 align_rms_px          # the last IBVS error before the descent went on the estimate alone
geometry_msgs/Point estimate  # the object's centre, estimated at the close
geometry_msgs/Point tool      # the tool point at the close
geometry_msgs/Vector3 velocity  # the estimated velocity at the close, m/s
float64 descent_at            # s: when the descent began (-1: never)
float64 frame_age             # s: a frame's mean age (now - its stamp) when it arrived
float64 frame_period          # s: mean time between frames
