# The AprilTags (tag36h11) of one frame; published by perception only while subscribed.
Header header                      # the image's
string status                      # ok (at least one tag with a pose), no_tag, bad_image
string message
vpp_msgs/TagDetection[] tags
