// The second look's closed loop, ROS-free: frames in, joint velocities out, over ServoPorts.
// task_node implements the ports over perception's detections and the arm's action; the
// unit test over a kinematic world.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "vpp_motion/kinematics.h"
#include "vpp_task/face_tracking.h"
#include "vpp_task/ibvs.h"

namespace vpp_task {

// One perception frame: every face seen (camera frame), each with its four ordered corners.
struct ServoFrame {
  std::vector<FaceSighting> faces;
  std::vector<Corners> corners;          // px, M1..M4, per face
  std::vector<Eigen::Isometry3d> poses;  // camera -> face, per face
  std::string status;                    // perception's account when no face is usable
  double stamp = 0;                      // s (ServoPorts::now()'s clock): when the frame was taken
};

// One IBVS step as the loop reports it.
struct ServoReport {
  int iteration = 0;
  double rms_px = 0;
  Twist twist = Twist::Zero();  // commanded camera twist (zero once converged)
};

class ServoPorts {
 public:
  virtual ~ServoPorts() = default;
  virtual double now() = 0;  // s: the clock the timeout counts in
  // Blocks until a frame newer than the last one returned; false when none came before
  // `deadline` (on now()) or none will (shutdown).
  virtual bool nextFrame(double deadline, ServoFrame* frame) = 0;
  virtual vpp_motion::ArmVector joints() = 0;
  virtual void commandVelocity(const vpp_motion::ArmVector& qd) = 0;  // rad/s
  virtual void stop() = 0;                                            // the arm at rest
  virtual void report(const ServoReport& /*step*/) {}
};

struct ServoLoopConfig {
  double rms_goal_px = 0.5;  // converged below this
  double timeout_s = 15;     // on ServoPorts::now()
  int max_lost_frames = 10;  // frames in a row without the tracked face: lost
  double max_jump = 0.03;    // m: the tracked cube's centre between frames
};

struct ServoLoopResult {
  bool converged = false;
  bool moved = false;  // a velocity was commanded (else the arm stayed where the first frame was)
  int iterations = 0;
  double first_rms_px = -1, final_rms_px = -1;
};

// IBVS with `ibvs` until its RMS error is below the goal or the time is out; the cube
// servoed on is tracked by its centre, starting at `cube_centre_world`. Throws
// RetryableFailure (sequence.h) when the cube is lost from view. Stops the arm at the end and
// when the cube is out of view, if it set it moving (a first frame within the goal: no motion).
ServoLoopResult runServoLoop(ServoPorts& ports, const vpp_motion::Kinematics& camera_kin,
                             IbvsController& ibvs, const Eigen::Vector3d& cube_centre_world,
                             const ServoLoopConfig& config);

}  // namespace vpp_task
