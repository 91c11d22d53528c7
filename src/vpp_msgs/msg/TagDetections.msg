# The AprilTags (tag36h11) of one frame; published by perception only while subscribed.
Header header                      # the image's
uint8 status
uint8 OK = 0                       # at least one tag with a pose
uint8 NO_TAG = 1
uint8 BAD_IMAGE = 2                # the detector refused the frame
string message                     # why, in words, when status is not OK
vpp_msgs/TagDetection[] tags
