# One AprilTag seen by perception (camera optical frame of the header).
int32 id
uint8 status
uint8 OK = 0
uint8 UNKNOWN_ID = 1               # decoded, but config/tags.yaml gives no size for its id: no pose
uint8 CUT_BY_BORDER = 2            # a corner within the border margin
uint8 TOO_SMALL = 3                # the black square's shortest side below min_side_px
uint8 POSE_FAILED = 4              # no pose, or one reprojecting worse than max_reprojection_px
float64 size                       # m, the black square's side from config/tags.yaml (0: unknown id)
geometry_msgs/Pose pose            # the tag frame: centre of the black square, x right, y down, z into the object (valid when ok)
float64[8] corners                 # M1..M4 (top-left, then clockwise) as u, v pixels
float64 reprojection_rms_px
