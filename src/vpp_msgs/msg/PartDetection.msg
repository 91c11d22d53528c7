# One object perception found standing on the support plane in a depth frame: a known part
# (config/parts.yaml) with its pose, or an unknown object (kind empty), never to be picked.
string kind                          # the part's name; empty: an unknown object
geometry_msgs/Pose pose              # the part's frame in the frame's camera_optical (kind set)
geometry_msgs/Pose world_pose        # the same in world
int32 resting_face                   # into the part's stable resting faces; -1 unknown
float64 confidence                   # of its points within 3 mm of the posed surface, 0..1
float64 fit_mm                       # their mean distance to it
bool refined                         # refined by ViSP's model-based tracker (asked for its kind)
bool tracked                         # the tracker's pose kept (else the depth hypothesis)
geometry_msgs/Point footprint_centre # m, world: the cluster's footprint rectangle's centre on the plane
float64 footprint_yaw                # rad about world z, of its length side
geometry_msgs/Vector3 footprint      # m: its length, width and height above the plane
bool touches_border                  # the cluster reaches the image's edge: maybe cut
# An unknown object's heights above the plane (clusterHeights), empty for a known part: a grid
# of cell_size squares over the footprint rectangle from its corner at -length/2, -width/2 in
# the rectangle's frame (x along the length side), cells_x along it, row-major, x fastest; m.
float64 cell_size
uint32 cells_x
uint32 cells_y
float32[] heights
