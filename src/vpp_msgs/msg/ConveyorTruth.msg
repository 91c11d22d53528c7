# What the simulated conveyor has done since the last reset (ground truth: evaluation and
# tests only; a real cell's task reads the belt's encoder, conveyor/joint_states).
std_msgs/Header header
bool running            # the drive is on (it may still be ramping)
float64 set_speed       # m/s
float64 travel          # m of belt travel since the reset
float64 speed           # m/s, the ripple included
bool feeding            # the feeder drops objects while the belt runs
uint64 fed              # objects the feeder dropped
uint64 in_tray          # objects that fell off the downstream end into the tray (then parked)
uint64 feed_skipped     # drops left out: no parked object of the kind drawn
string last_in_tray     # the body of the last one
