# A box in a planning request (vpp_motion): an object the motion keeps clear of, beside the
# scene's own obstacles (config/scene.yaml).
string name                 # in the planner's messages, e.g. "cube 2"
geometry_msgs/Pose pose     # its centre and axes, in world
geometry_msgs/Vector3 size  # m: full extents along its own axes
