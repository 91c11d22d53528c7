# AprilTag targets: the one home of their ids and sizes. Read by the MuJoCo scene builder
# (vpp_sim paints the tags from the apriltag library's family codes), by perception and by
# the hand-eye calibration. Units: metres. Tag sizes are the black square's side (ViSP's
# and apriltag's convention); a 36h11 tag is 10 cells wide, its black square 8.
family: tag36h11
tagged_cube:             # a white cube with one tag per face
  edge: 0.050
  tag_size: 0.040        # leaves a 5 mm white border on each face
  ids: {px: 0, nx: 1, py: 2, ny: 3, pz: 4, nz: 5}
board:                   # the hand-eye calibration target, lying flat on the table
  cols: 4
  rows: 3
  tag_size: 0.040
  gap: 0.012
  first_id: 100          # ids run along rows from the top-left tag (as the camera sees it upright)
