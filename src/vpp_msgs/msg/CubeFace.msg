# One blue face candidate seen by perception (camera optical frame of the header).
string status                      # ok, cut_by_border, no_dot, ambiguous_dot, not_quad, edge_on, pose_failed
geometry_msgs/Pose face_pose       # the seed's object frame: origin M1, x to M2, y to M4, z into the cube
geometry_msgs/Pose cube_pose       # the cube's centre, same axes (valid when status is ok)
float64[8] corners                 # M1..M4 as u, v pixels (ordered when status is ok)
float64 reprojection_rms_px
float64 area_px
