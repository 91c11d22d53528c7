# The cube: the one home of its geometry and colours. Read by the MuJoCo scene builder
# (vpp_sim), by perception (model points) and by evaluation (ground-truth face frames).
# Units: metres, kilograms; colours are linear RGBA in 0..1.
edge: 0.050            # edge length (report 1.2)
mass: 0.125            # kg (report 1.2)
border_width: 0.002    # red band along every edge of every face (report 1.2)
dot_radius: 0.004      # red dot near one corner of each face
dot_inset: 0.009       # distance of the dot's centre from both edges at its corner
face_rgba: [0.08, 0.16, 0.90, 1.0]   # blue
mark_rgba: [0.90, 0.06, 0.06, 1.0]   # red: borders and dots
friction: [1.0, 0.005, 0.0001]       # MuJoCo sliding, torsional, rolling
# Which corner of each face carries the dot. Faces are named by their outward normal in
# the cube's body frame; corners are numbered 0..3 clockwise as seen from outside the
# face (see vpp_world/cube_model.h for where corner 0 is on each face).
dot_corner:
  px: 0
  nx: 1
  py: 2
  ny: 3
  pz: 0
  nz: 2
