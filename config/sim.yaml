# MuJoCo model options for the simulated robot (vpp_sim). Limits come from the URDF.
timestep: 0.001          # s: 1 kHz physics
integrator: implicit     # MuJoCo 2.2: euler, rk4 or implicit
arm_kp: [3000, 3000, 2000, 2000, 800, 400, 200]   # N m / rad, position servo gain
arm_kv: [120, 120, 80, 80, 30, 12, 6]              # N m s / rad, velocity damping gain
arm_armature: [0.4, 0.4, 0.3, 0.3, 0.15, 0.1, 0.05] # kg m^2 reflected rotor inertia
gripper_kp: 2000         # N / m, finger position servo
gripper_force: 100       # N, grip force limit (2F-85: 20 to 235 N)
