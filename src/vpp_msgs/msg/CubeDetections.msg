# Perception's answer for one camera frame. Poses are valid only for faces with status ok.
std_msgs/Header header             # stamp and frame of the image (camera_optical)
uint8 status                       # what happened to the frame as a whole:
uint8 OK = 0                       #   a face to grasp (chosen)
uint8 NO_CUBE = 1                  #   no usable face of a cube or tagged object
uint8 DARK_FRAME = 2               #   a covered lens or no light: nothing looked for
uint8 BAD_IMAGE = 3                #   the image or its camera_info refused (encoding, size, intrinsics)
string message                     # why, in words, when status is not OK
string pose_method                 # visp, posit, posit_baseline or ippe
int32 chosen                       # index of the face to grasp (largest valid), -1 if none
vpp_msgs/CubeFace[] faces          # every candidate, largest first
