# The wrist camera model (report 3.1.3): an ideal pinhole, no skew, no distortion.
# The scene builder writes these into the MuJoCo camera; CameraInfo is derived from the
# compiled MuJoCo model (vpp_world/camera_model.h), never typed in anywhere else.
fovy_deg: 60.0   # vertical angle of view, degrees
width: 1024      # pixels
height: 1024     # pixels
rate_hz: 30.0    # frames per second of simulated time
# The registered depth stream beside the colour one (camera/depth/image_rect_raw): a wrist
# stereo camera of the RealSense D405's class, whose left imager is the colour camera
# (Intel's D405 datasheet: 7 to 50 cm ideal range, 18 mm baseline). Its error grows with
# the square of the range (a disparity error of subpixel_rms px: 1.3 mm at 0.43 m, the
# table from q_ob); the background beside a nearer object's left edge, which the right
# imager cannot see, reads no depth, and so do grazing surfaces, dark pixels (too little
# texture to match) and what is out of range.
depth:
  min_range: 0.07          # m
  max_range: 1.0           # m
  baseline: 0.018          # m: the right imager this far along the optical x
  focal_px: 650.0          # px: the depth imager's focal length at 1280 x 720
  subpixel_rms: 0.08       # px: the disparity's RMS error
  grazing_deg: 78          # deg between the view ray and the surface normal, and beyond
  dark_luminance: 0.04     # 0..1 in the colour frame ...
  dark_hole_fraction: 0.5  # ... reads no depth with this probability
