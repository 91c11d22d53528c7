# The task's configurations (seed 2.5).
# Observe configuration q_ob = [0, pi/6, 0, -pi/3, 0, pi/2, 0]: the wrist camera looks
# straight down at the table from 0.52 m above the floor.
q_observe: [0.0, 0.5235987755982988, 0.0, -1.0471975511965976, 0.0, 1.5707963267948966, 0.0]
