# One face of an object seen by perception (camera optical frame of the header): a marked
# cube's blue face, or a tagged cube's or box's face by its AprilTag.
int32 tag_id                       # -1: a marked cube's face; else the tag on it (config/tags.yaml)
string status                      # ok, cut_by_border, no_dot, ambiguous_dot, not_quad, edge_on, pose_failed;
                                   # a tag's: ok, cut_by_border, too_small, pose_failed
geometry_msgs/Pose face_pose       # the seed's object frame: origin M1, x to M2, y to M4, z into the cube
geometry_msgs/Pose cube_pose       # the object's centre, same axes (valid when status is ok)
geometry_msgs/Vector3 size         # m: the face's sides along face_pose's x and y, the object's depth along z
float64[8] corners                 # M1..M4 as u, v pixels (ordered when status is ok); a tag's
                                   # black square's (vpp_world::tagCornersInFaceFrame)
float64 reprojection_rms_px
float64 area_px
