# Sent on camera/frame_demand by a consumer of the camera that needs its frames only at
# times (vpp_perception: while a detect request waits or someone subscribes to its output).
# A simulated camera renders only the frames someone needs: every frame while a subscriber
# that never sent a demand is connected (rviz, a bag), else the frames stamped at or after
# `not_before` while some demand is active. A real camera driver streams and ignores it.
Header header     # stamp: when it was sent
bool active       # false: this consumer needs no frames now
time not_before   # the first frame time it needs (zero: any)
