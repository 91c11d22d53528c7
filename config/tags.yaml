# AprilTag targets: the one home of their ids and sizes. Read by the MuJoCo scene builder
# (vpp_sim paints the tags from the apriltag library's family codes), by perception and by
# the hand-eye calibration. Units: metres. Tag sizes are the black square's side (ViSP's
# and apriltag's convention); a 36h11 tag is 10 cells wide, its black square 8.
family: tag36h11
tagged_cube:             # white cubes with one tag per face; their body is the marked cube's
                         # (cube.yaml: edge, mass, friction), so the task grasps them alike
  count: 3               # in the simulator's pool beside the marked cubes
  tag_size: 0.040        # leaves a 5 mm white border on each face
  ids: {px: 0, nx: 1, py: 2, ny: 3, pz: 4, nz: 5}   # the first cube's; cube k's are these + 6 k
board:                   # the hand-eye calibration target, lying flat on the table
  cols: 4
  rows: 3
  tag_size: 0.040
  gap: 0.012
  first_id: 100          # ids run along rows from the top-left tag (as the camera sees it upright)
tagged_box:              # white boxes of another size, one tag per face, grasped across their
                         # narrowest side under the top face; body as the marked cube's
                         # (friction; mass by volume at the cube's density)
  count: 2               # in the simulator's pool after the tagged cubes
  size: {x: 0.040, y: 0.060, z: 0.030}
  ids: {px: 60, nx: 61, py: 62, ny: 63, pz: 64, nz: 65}   # the first box's; box k's are these + 6 k
  tag_sizes: {px: 0.020, nx: 0.020, py: 0.020, ny: 0.020, pz: 0.030, nz: 0.030}
