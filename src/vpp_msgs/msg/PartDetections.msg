# Perception's answer for one registered depth frame (with its colour frame): what stands on
# the support plane, known parts and unknown objects.
std_msgs/Header header            # the depth frame's stamp and frame (camera_optical)
uint8 status
uint8 OK = 0                      #   some object found (known or not)
uint8 NO_OBJECT = 1               #   the plane, and nothing on it
uint8 NO_PLANE = 2                #   no support plane within the view
uint8 BAD_IMAGE = 3               #   the depth or colour image or its camera_info refused
uint8 NO_TRANSFORM = 4            #   the camera's pose in world at the frame's stamp unknown
uint8 FAILED = 5                  #   the detector failed on the frame (an internal error)
string message                    # why, in words, when status is not OK
float64[4] plane                  # world: normal x y z and offset (n . p = offset on it)
vpp_msgs/PartDetection[] objects  # known parts first (best fit first), then unknown objects
float64 refine_time               # s of wall time the tracker took over the frame
