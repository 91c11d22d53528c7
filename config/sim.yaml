# MuJoCo model options and the joint controller of the simulated robot (vpp_sim).
# Joint limits, velocities and efforts are not here: they come from the URDF.
# Read whole by vpp_sim::loadSimOptions into vpp_sim::SimOptions: the top-level keys are the
# MJCF's physics and actuators, `controller` and `safety` the simulator's (`safety`'s box is
# read by vpp_world::loadWorkspaceBox, for the planner too).
timestep: 0.001          # s: 1 kHz physics (contacts of a 125 g cube stay stable; see vpp_sim/README.md)
integrator: euler        # MuJoCo 2.2: euler, rk4 or implicit (the controller runs between mj_step1 and mj_step2)
impratio: 1              # MuJoCo frictional-to-normal impedance ratio (10 cost 40% more time, no better grasp)
noslip_iterations: 0     # MuJoCo no-slip solver passes; stiff pads (vpp_sim) already hold a cube within 1 mm
part_multiccd: enable    # while parts are out (enable, disable): MuJoCo's multi-point convex collisions
arm_kp: [3000, 3000, 2000, 2000, 800, 400, 200]   # N m / rad, PD position gain
arm_kv: [120, 120, 80, 80, 30, 12, 6]              # N m s / rad, PD velocity gain
arm_armature: [0.4, 0.4, 0.3, 0.3, 0.15, 0.1, 0.05] # kg m^2 reflected rotor inertia
gripper_kp: 10000        # N / m, finger position servo (saturates at the force limit when blocked)
gripper_kv: 40           # N s / m, finger servo damping (explicit in Euler: kv * dt / 0.05 kg < 1)
gripper_force: 100       # N, default grip force limit (2F-85: 20 to 235 N)

controller:
  initial_arm: [0, 0, 0, 0, 0, 0, 0]  # rad: the arm starts straight up
  initial_gripper_width: 0.085        # m: open
  velocity_timeout: 0.1               # s without a joint velocity command: hold position
  path_tolerance: 0.1                 # rad of tracking error that aborts a trajectory
  goal_tolerance: 0.002               # rad: a trajectory succeeds within this of its end
  goal_time: 1.0                      # s after the last point to get within goal_tolerance
  gripper_speed: 0.15                 # m/s of opening change (2F-85: 0.02 to 0.15)
  start_tolerance: 0.02               # rad: a first point at time 0 must be this close
  stop_acceleration: 8.0              # rad/s^2: a cancelled trajectory brakes to rest at this (the motions' own)

# Enforced by the simulator before any arm command reaches the physics, with the URDF's
# position and velocity limits (vpp_sim/README.md, "Safety limits").
safety:
  max_acceleration: 10.0              # rad/s^2, every arm joint (the URDF has no acceleration limits)
  workspace_min: [-0.5, -1.0, 0.01]   # m, world: the flange and the tool point stay inside this box
  workspace_max: [1.1, 1.0, 1.5]

# The simulated camera's offset from the URDF's nominal mount, in the nominal optical frame
# (x right, y down, z forward): what a real mount's tolerances do and what `make handeye`
# must measure. Only the rendered camera moves; no other node sees it. The sim node's
# camera_mount_error parameter ("tx ty tz roll pitch yaw") overrides it.
camera_mount_error:
  translation_mm: [0, 0, 0]
  rotation_deg: [0, 0, 0]     # roll, pitch, yaw about the optical x, y, z
