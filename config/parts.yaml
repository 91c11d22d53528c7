# Parts without markers: the one home of their geometry, mass, colour and grasps. Read by
# the MuJoCo scene builder (vpp_sim) and by `make part-models`, which writes the tracker's
# ViSP .cao models and reference meshes (config/parts/<name>.cao, .obj) from here.
# Units: metres, kilograms; colours linear RGBA 0..1 (matte: no specular).
#
# Shapes, each in the part's own frame:
#   prism:    a simple polygon `profile` ([x, y] corners counter-clockwise seen from +z; not
#             necessarily convex) extruded along z over `height`, z from -height/2 to height/2
#   cylinder: `radius`, `length` along z, centred on the origin
#   tee:      a pipe (`radius`, `length`) along x centred on the origin and a branch
#             (`branch_radius`) along +z from the pipe's axis to `branch_top`
# Grasps: where the fingers may close (`centre`, in the part's frame) and along which axis
# (`close_along`); the fingers come from any direction square to it that clears the part
# and its neighbours; the width there is the part's own (computed, never typed).
pool_copies: 2                  # of each part in the simulator's pool, after the tagged boxes
rolling_friction: 0.005         # m: MuJoCo's rolling friction of the parts (their slide and spin are the cube's);
                                # let go on its side, a cylinder crept on MuJoCo's soft contacts: 5 mm/s at
                                # 0.0001, 0.1-0.2 mm/s at 0.001 (a neighbour "disturbed" over a scene), 0.01 mm/s at 0.005
pose_allowance: 0.003           # m: a part seen is kept this much further from its solids than from a box
                                # (the planner and the fingers check a seen part's solids where its box is near;
                                # the issue's bound on a pose's error; bench_part_pose's worst is 2.0 mm)
parts:
  - name: cylinder              # a turned nylon bar end
    shape: cylinder
    radius: 0.020
    length: 0.070
    mass: 0.100
    rgba: [0.80, 0.80, 0.76, 1]
    grasps:
      - {centre: [0, 0, 0], close_along: [1, 0, 0]}      # across the diameter: any x-y axis
      - {centre: [0, 0, 0.015], close_along: [1, 0, 0]}
      - {centre: [0, 0, -0.015], close_along: [1, 0, 0]}
  - name: l_bracket             # a folded aluminium angle, 30 mm wide
    shape: prism
    profile: [[-0.025, -0.020], [0.025, -0.020], [0.025, -0.010], [-0.015, -0.010],
              [-0.015, 0.020], [-0.025, 0.020]]
    height: 0.030
    mass: 0.065
    rgba: [0.62, 0.51, 0.37, 1]  # close to the table's top
    grasps:
      - {centre: [0.005, -0.015, 0], close_along: [0, 0, 1]}   # across its width, on the long leg
      - {centre: [-0.020, 0.005, 0], close_along: [0, 0, 1]}   # on the short leg
      - {centre: [0.005, -0.015, 0], close_along: [0, 1, 0]}   # across the long leg's thickness
      - {centre: [0, -0.015, 0], close_along: [1, 0, 0]}       # across the long leg's length (lying flat)
  - name: t_fitting             # a solid pipe tee
    shape: tee
    radius: 0.013
    length: 0.080
    branch_radius: 0.011
    branch_top: 0.035
    mass: 0.090
    rgba: [0.25, 0.27, 0.30, 1]  # dark grey
    grasps:
      - {centre: [0.027, 0, 0], close_along: [0, 1, 0]}   # on the pipe beside the branch
      - {centre: [-0.027, 0, 0], close_along: [0, 1, 0]}
      - {centre: [0, 0, 0.026], close_along: [1, 0, 0]}   # on the branch
      - {centre: [0, 0, 0], close_along: [0, 1, 0]}       # on the pipe over the branch (standing on it)
  - name: hex_prism             # a 36 mm across-flats hexagon bar piece
    shape: prism
    profile: [[0.020785, 0], [0.010392, 0.018], [-0.010392, 0.018], [-0.020785, 0],
              [-0.010392, -0.018], [0.010392, -0.018]]
    height: 0.030
    mass: 0.120
    rgba: [0.70, 0.70, 0.66, 1]  # as the shelf's posts
    grasps:
      - {centre: [0, 0, 0], close_along: [0, 1, 0]}     # across two flats
      - {centre: [0, 0, 0], close_along: [0, 0, 1]}     # across the ends
  - name: plain_box             # the tagged boxes' size, with no tag
    shape: prism
    profile: [[-0.020, -0.030], [0.020, -0.030], [0.020, 0.030], [-0.020, 0.030]]
    height: 0.030
    mass: 0.072
    rgba: [0.72, 0.72, 0.68, 1]  # alike the hex prism
    grasps:
      - {centre: [0, 0, 0], close_along: [1, 0, 0]}
      - {centre: [0, 0, 0], close_along: [0, 0, 1]}
      - {centre: [0, 0, 0], close_along: [0, 1, 0]}
# Objects of no kind the cell is told of: the simulator's pool holds pool_copies of each and
# spawns them as it does parts (sim/spawn_cubes' `parts` names them); perception and the task
# never read this list, so each is to them an unknown object: reported, never picked, and an
# obstacle. Same keys as a part's; grasps optional.
unknown_objects:
  - name: wedge                 # a rubber door wedge, 70 x 50 x 40 mm
    shape: prism
    profile: [[-0.035, -0.020], [0.035, -0.020], [0, 0.030]]
    height: 0.040
    mass: 0.080
    rgba: [0.35, 0.42, 0.33, 1]
