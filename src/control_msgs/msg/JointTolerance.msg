# Tolerance of one joint, by name, for a FollowJointTrajectory goal.
# Each value: 0 uses the controller's default, a negative value (-1) disables the check,
# a positive value is the tolerance (rad, rad/s, rad/s^2 for a revolute joint).
string name
float64 position
float64 velocity
float64 acceleration
