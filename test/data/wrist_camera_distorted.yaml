# A calibration of the wrist camera as camera_calibration would write it, with the barrel
# distortion of a wide-angle lens: the model's pinhole (config/camera.yaml, 60 deg over
# 1024 px) and plumb_bob coefficients of the order real webcams get. camera_tools.test puts
# this lens into the simulator's frames and has image_proc take it out again.
image_width: 1024
image_height: 1024
camera_name: wrist_camera
camera_matrix:
  rows: 3
  cols: 3
  data: [886.8100134752652, 0, 511.5, 0, 886.8100134752652, 511.5, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.12, 0.03, 0.0006, -0.0004, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [886.8100134752652, 0, 511.5, 0, 0, 886.8100134752652, 511.5, 0, 0, 0, 1, 0]
