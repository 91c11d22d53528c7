# One AprilTag seen by perception (camera optical frame of the header).
int32 id
string status                      # ok, unknown_id, cut_by_border, too_small, pose_failed
float64 size                       # m, the black square's side from config/tags.yaml (0: unknown id)
geometry_msgs/Pose pose            # the tag frame: centre of the black square, x right, y down, z into the object (valid when ok)
float64[8] corners                 # M1..M4 (top-left, then clockwise) as u, v pixels
float64 reprojection_rms_px
