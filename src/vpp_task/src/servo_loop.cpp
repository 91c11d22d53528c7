#include "vpp_task/servo_loop.h"

#include "vpp_task/sequence.h"

namespace vpp_task {

ServoLoopResult runServoLoop(ServoPorts& ports, const vpp_motion::Kinematics& camera_kin,
                             IbvsController& ibvs, const Eigen::Vector3d& cube_centre_world,
                             const ServoLoopConfig& config) {
  ServoLoopResult r;
  const double t0 = ports.now();
  // Tracked in the camera frame: with several cubes in view, perception's chosen face may
  // belong to another one.
  Eigen::Vector3d tracked = camera_kin.tipPose(ports.joints()).inverse() * cube_centre_world;
  int lost = 0;
  bool moving = false;  // a velocity commanded since the last stop: an arm never set moving needs no stop
  auto stop = [&] {
    if (moving) ports.stop();
    moving = false;
  };
  ServoFrame frame;
  while (ports.nextFrame(t0 + config.timeout_s, &frame)) {
    const int k = trackFace(frame.faces, tracked, config.max_jump);
    if (k < 0) {
      stop();
      if (++lost > config.max_lost_frames)
        throw RetryableFailure("servo: the cube was lost from view (" + frame.status + ")");
      continue;
    }
    lost = 0;
    tracked = frame.faces[k].cube_centre;
    const IbvsStep st = ibvs.step(frame.corners[k], frame.poses[k]);
    r.final_rms_px = st.rms_px;
    if (r.iterations == 0) r.first_rms_px = st.rms_px;
    r.converged = st.rms_px < config.rms_goal_px;
    ServoReport report;
    report.iteration = r.iterations++;
    report.rms_px = st.rms_px;
    if (!r.converged) report.twist = st.twist;
    ports.report(report);
    if (r.converged) break;
    ports.commandVelocity(cameraTwistToJointVelocities(camera_kin, ports.joints(), st.twist, {}));
    moving = r.moved = true;
  }
  stop();
  return r;
}

}  // namespace vpp_task
