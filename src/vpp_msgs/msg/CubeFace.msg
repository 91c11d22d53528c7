# One face of an object seen by perception (camera optical frame of the header): a marked
# cube's blue face, or a tagged cube's or box's face by its AprilTag.
int32 tag_id                       # -1: a marked cube's face; else the tag on it (config/tags.yaml)
uint8 status                       # a marked cube's face: OK to POSE_FAILED; a tag's: OK, CUT_BY_BORDER,
                                   # TOO_SMALL, POSE_FAILED
uint8 OK = 0
uint8 CUT_BY_BORDER = 1            # touches the image border (a tag: a corner within its margin)
uint8 NO_DOT = 2                   # no red dot inside the face: the corners cannot be ordered
uint8 AMBIGUOUS_DOT = 3            # the dot not clearly nearest one corner, or off the diagonal
uint8 NOT_QUAD = 4                 # the outline is not a quadrilateral
uint8 EDGE_ON = 5                  # seen nearly edge-on: too thin to trust
uint8 POSE_FAILED = 6              # no valid pose, or one reprojecting too far from the corners
uint8 TOO_SMALL = 7                # a tag's black square too small in the image
geometry_msgs/Pose face_pose       # the report's object frame: origin M1, x to M2, y to M4, z into the cube
geometry_msgs/Pose cube_pose       # the object's centre, same axes (valid when status is ok)
geometry_msgs/Vector3 size         # m: the face's sides along face_pose's x and y, the object's depth along z
float64[8] corners                 # M1..M4 as u, v pixels (ordered when status is ok); a tag's
                                   # black square's (vpp_world::tagCornersInFaceFrame)
float64 reprojection_rms_px
float64 area_px
