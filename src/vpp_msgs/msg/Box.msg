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
# An object seen only as points (no part): its heights on a grid of cell_size squares over the
# box's x-y from its (-x, -y) corner, cells_x along x, row-major, x fastest, each a column that
# tall (m) from the box's bottom face; the box's z must point up. The planner checks those
# columns where the box is near, with parts.yaml's pose_allowance. Empty: the box is the object.
float64 cell_size
uint32 cells_x
float32[] heights
