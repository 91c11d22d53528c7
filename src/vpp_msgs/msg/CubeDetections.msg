# Perception's answer for one camera frame. Poses are valid only for faces with status ok.
std_msgs/Header header             # stamp and frame of the image (camera_optical)
string status                      # ok, no_cube, dark_frame (a covered lens: nothing looked for), bad_image: what happened to the frame as a whole
string message                     # why, in words, when status is not ok
string pose_method                 # visp, posit, posit_baseline or ippe
int32 chosen                       # index of the face to grasp (largest valid), -1 if none
vpp_msgs/CubeFace[] faces          # every candidate, largest first
