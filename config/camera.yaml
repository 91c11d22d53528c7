# The wrist camera model (report 3.1.3): an ideal pinhole, no skew, no distortion.
# The scene builder writes these into the MuJoCo camera; CameraInfo is derived from the
# compiled MuJoCo model (vpp_world/camera_model.h), never typed in anywhere else.
fovy_deg: 60.0   # vertical angle of view, degrees
width: 1024      # pixels
height: 1024     # pixels
rate_hz: 30.0    # frames per second of simulated time
