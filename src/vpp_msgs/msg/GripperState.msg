# The gripper as its own sensors report it (no ground truth).
std_msgs/Header header
float64 width          # finger opening (m)
float64 target_width   # commanded opening (m)
float64 max_effort     # force limit in use (N)
float64 effort         # force the fingers apply (N)
bool moving
bool holding           # closing, stopped short of the target: an object is held
