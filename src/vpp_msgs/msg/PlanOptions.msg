# Options of a planning request to vpp_motion's motion_node. Zero / empty fields take the
# node's parameters (~planner, ~timeout, ~margin).
string planner          # baseline_prm, prm, prmstar, lazyprmstar, rrtconnect, bitstar
float64 timeout         # s: first solution (whole budget for prmstar, lazyprmstar, bitstar)
float64 margin          # m: clearance of every configuration; negative: ~margin (0 is allowed)
float64 held_object_edge  # m: plan holding an object, as a cube of this edge about the tool frame; 0: none
geometry_msgs/Point held_object_centre  # m: that cube's centre in the tool frame (a part gripped high reaches below the pads); zero: the tool frame's origin
float64 velocity_scale  # (0, 1] of the URDF's velocity limits; 0: 1
float64 finger_opening  # m, pad to pad, held through the motion; 0: fully open (the safe default)
vpp_msgs/Box[] obstacles  # for this request only: objects seen (a detected cube not being picked)
string held_part                 # the part held (config/parts.yaml), inside the held cube: its solids are checked where the cube is near something; empty: the cube is the object
geometry_msgs/Pose held_part_pose  # the held part's frame in the tool frame
