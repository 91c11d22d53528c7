# A box in a planning request (vpp_motion): an object the motion keeps clear of, beside the
# scene's own obstacles (config/scene.yaml).
string name                 # in the planner's messages, e.g. "cube 2"
geometry_msgs/Pose pose     # its centre and axes, in world
geometry_msgs/Vector3 size  # m: full extents along its own axes
# A part of config/parts.yaml the box bounds (empty: the box is the object): the planner
# checks the part's own solids, lying at part_pose (world), where the box is near, and keeps
# parts.yaml's pose_allowance beyond its margin from them. The part must lie inside the box.
string part
geometry_msgs/Pose part_pose
