# The world around the robot, in the world frame (= iiwa_link_0, REP-103: x forward,
# y left, z up; metres, radians). Read by the MuJoCo scene builder (vpp_sim) and by the
# motion planner's collision model: no obstacle is typed anywhere else.
#
# Obstacle types: box (size = full extents x y z), cylinder (radius, length along its z),
# bowl (radius = inner radius, height, wall = wall thickness, segments = wall pieces;
# expanded into a cylinder bottom and a ring of boxes).
obstacles:
  # The table is a 2 cm top on a narrower base: against one 0.15 m box, MuJoCo 2.2's
  # box-box collision sometimes gave a turned cube a deep spurious contact and threw it.
  - name: table
    type: box
    pos: [0.60, 0.0, 0.14]
    rpy: [0, 0, 0]
    size: [0.50, 0.70, 0.02]
    rgba: [0.62, 0.50, 0.36, 1]
  - name: table_base
    type: box
    pos: [0.60, 0.0, 0.065]
    rpy: [0, 0, 0]
    size: [0.44, 0.64, 0.13]
    rgba: [0.50, 0.40, 0.29, 1]
  - name: shelf_board_low
    type: box
    pos: [0.30, 0.62, 0.15]
    rpy: [0, 0, 0]
    size: [0.30, 0.40, 0.02]
    rgba: [0.85, 0.85, 0.80, 1]
  - name: shelf_board_top
    type: box
    pos: [0.30, 0.62, 0.33]
    rpy: [0, 0, 0]
    size: [0.30, 0.40, 0.02]
    rgba: [0.85, 0.85, 0.80, 1]
  - name: shelf_side_left
    type: box
    pos: [0.30, 0.83, 0.17]
    rpy: [0, 0, 0]
    size: [0.30, 0.02, 0.34]
    rgba: [0.70, 0.70, 0.66, 1]
  - name: shelf_side_right
    type: box
    pos: [0.30, 0.41, 0.17]
    rpy: [0, 0, 0]
    size: [0.30, 0.02, 0.34]
    rgba: [0.70, 0.70, 0.66, 1]
  - name: bowl
    type: bowl
    pos: [0.42, -0.52, 0.0]
    rpy: [0, 0, 0]
    radius: 0.09
    height: 0.06
    wall: 0.008
    segments: 16
    rgba: [0.20, 0.60, 0.30, 1]

# Where cubes are put down: the pose of the cube's centre when placed (yaw is chosen by
# the goal). z is the height of the cube's centre resting on that surface.
places:
  table_spot: {pos: [0.50, 0.18, 0.175]}
  shelf: {pos: [0.30, 0.62, 0.365]}
  # approach: m above the place its pre-place is (default: the task's ~above_place). The
  # bowl stands on the floor beside the table: from 10 cm above it, below the table top,
  # the held cube's way around the table edge took 3.5 to 4.7 s; from 24 cm, about 1.3 s.
  bowl: {pos: [0.42, -0.52, 0.033], approach: 0.24}

# Named regions cubes are spawned in, uniform over x, y and yaw; z is the resting height
# of the cube's centre. The table's is where the task works from q_ob (test_grasp_choice
# checks both): every cube in it is wholly in the wrist camera's view there (|y| <= 0.145,
# x <= 0.69: perception refuses a face cut by the image border), and within the top-down
# grasp (x >= 0.42: nearer, a cube within 5 cm of y = 0 needs A4 beyond its limit).
spawn_regions:
  table: {x: [0.42, 0.69], y: [-0.145, 0.145], z: 0.175}

# The cube pool: MuJoCo cannot add bodies at run time, so the scene holds `pool` cubes;
# those not in use are parked in a row behind the robot, out of the wrist camera's view,
# where they neither collide nor move.
cubes:
  pool: 8
  parking_origin: [-0.8, -0.5, 0.025]
  parking_step: [0.0, 0.2, 0.0]
  # The default scene: cube centres and yaw (rad) on the table.
  initial:
    - {pos: [0.55, 0.05, 0.175], yaw: 0.4}
    - {pos: [0.48, -0.10, 0.175], yaw: -0.9}
    - {pos: [0.64, -0.02, 0.175], yaw: 1.7}

# A fixed camera for pictures of the whole cell (not used by the robot).
overview_camera:
  pos: [1.65, -1.35, 1.25]
  lookat: [0.35, 0.0, 0.25]
  fovy_deg: 45.0
  width: 1280
  height: 960

floor_rgba: [0.45, 0.47, 0.50, 1]

# The conveyor, in the scene only with conveyor:=true (then the table starts empty and the
# pool holds cube_pool marked cubes). The belt crosses the table in front of the robot and
# carries what lies on it along its x (pos: the centre of its top; yaw: its travel, +y here,
# from the robot's right to its left). Its upstream end, where the feeder drops objects, is
# out of the arm's reach; its downstream end empties into a tray on the floor.
conveyor:
  pos: [0.62, -0.10, 0.17]
  yaw: 1.5707963
  length: 1.30
  width: 0.14
  thickness: 0.02
  speed: 0.10             # m/s: the drive's set speed (sim_node's ~conveyor_speed overrides)
  acceleration: 0.5       # m/s^2: start and stop ramps
  ripple: 0.02            # of the speed, a sine
  ripple_period: 0.7      # s
  encoder_rate: 83.3      # Hz: conveyor/joint_states (KUKA ConveyorTech samples every 12 ms)
  feeder:
    at: 0.06              # m from the upstream end
    gap: 0.25             # m of belt travel between drops (sim_node's ~feed_gap overrides)
    gap_jitter: 0.0       # m: each gap uniform within gap +- this
    lateral_jitter: 0.02  # m: across the belt, uniform
    drop_height: 0.005    # m above the belt
    weights: {marked: 1, tagged: 0, boxes: 0}
  cube_pool: 20
  tray: {size: [0.20, 0.20, 0.08], wall: 0.01}
  rgba: [0.15, 0.15, 0.17, 1]
  frame_rgba: [0.45, 0.45, 0.48, 1]
