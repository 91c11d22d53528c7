# The robot's contacts with the scene since the simulator started (ground truth: evaluation
# and tests only; vpp_sim::SceneContactMonitor says what counts).
std_msgs/Header header
uint64 count
string last   # "body vs body at t s" of the last one counted; empty before the first
