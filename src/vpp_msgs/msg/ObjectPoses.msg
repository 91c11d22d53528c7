# Poses of named objects in header.frame_id (ground truth: evaluation and tests only).
std_msgs/Header header
string[] names
geometry_msgs/Pose[] poses
