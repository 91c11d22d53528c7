#include "vpp_task/moving_grasp.h"

#include <algorithm>
#include <cmath>

#include "vpp_task/face_tracking.h"

namespace vpp_task {

MovingTargetEstimate::MovingTargetEstimate(const Eigen::Vector3d& belt_direction, bool use_encoder,
                                           const MotionFilterParams& params)
    : direction_(belt_direction.normalized()), use_encoder_(use_encoder), target_(params) {
  MotionFilterParams encoder = params;
  encoder.measurement_noise = 1e-5;  // an encoder's count, against a camera's millimetre
  belt_ = BeltFilter(encoder);
}

void MovingTargetEstimate::addBelt(const BeltReading& r) {
  if (use_encoder_ && (belt_.measurements() == 0 || r.stamp > belt_.lastTime()))
    belt_.update(r.stamp, Eigen::Matrix<double, 1, 1>(r.travel));
  // The seed's travel is the belt's then: known once the encoder's velocity is (two readings).
  if (pending_seed_ && belt_.measurements() > 1) {
    const auto [t, centre] = *pending_seed_;
    pending_seed_.reset();
    addSighting(t, centre);
  }
}

void MovingTargetEstimate::seed(double t, const Eigen::Vector3d& centre, const Eigen::Vector3d& velocity) {
  if (!centre.allFinite() || !velocity.allFinite() || !std::isfinite(t)) return;
  if (!use_encoder_) {
    target_.start(t, centre, velocity, 0.02);
    last_sighting_ = t;
    seeded_ = true;
    return;
  }
  if (belt_.measurements() > 1)
    addSighting(t, centre);
  else
    pending_seed_ = std::make_pair(t, centre);
}

bool MovingTargetEstimate::addSighting(double t, const Eigen::Vector3d& centre) {
  if (!centre.allFinite() || !std::isfinite(t)) return false;
  last_sighting_ = std::max(last_sighting_, t);
  if (!use_encoder_) return target_.update(t, centre);
  if (belt_.measurements() == 0) return false;
  anchor_sum_ += centre - belt_.position(t)[0] * direction_;
  ++anchors_;
  return true;
}

bool MovingTargetEstimate::ready() const {
  return use_encoder_ ? anchors_ > 0 && belt_.measurements() > 1 : target_.measurements() > 1 || seeded_;
}

Eigen::Vector3d MovingTargetEstimate::position(double t) const {
  if (!use_encoder_) return target_.position(t);
  return anchor_sum_ / std::max(anchors_, 1) + belt_.position(t)[0] * direction_;
}

Eigen::Vector3d MovingTargetEstimate::velocity() const {
  return use_encoder_ ? Eigen::Vector3d(belt_.velocity()[0] * direction_) : target_.velocity();
}

const char* movingGraspStatusName(MovingGraspResult::Status status) {
  switch (status) {
    case MovingGraspResult::Status::kHeld:
      return "held";
    case MovingGraspResult::Status::kClosedOnNothing:
      return "closed_on_nothing";
    case MovingGraspResult::Status::kLeftWindow:
      return "left_window";
    case MovingGraspResult::Status::kLost:
      return "lost";
    case MovingGraspResult::Status::kTimedOut:
      break;
  }
  return "timed_out";
}

namespace {

// The camera's twist (its frame) that moves the tool point at `v` (world) while turning at
// `w` (world).
Twist cameraTwistForTool(const Eigen::Isometry3d& camera, const Eigen::Isometry3d& tool,
                         const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  const Eigen::Vector3d v_camera = v + w.cross(camera.translation() - tool.translation());
  Twist t;
  t << camera.linear().transpose() * v_camera, camera.linear().transpose() * w;
  return t;
}

// The face seen (world) turned by `quarter_turns` * 90 deg about the world's z through its
// centre (`centre_in_face`, in the face frame).
Eigen::Isometry3d turned(const Eigen::Isometry3d& face, const Eigen::Vector3d& centre_in_face,
                         int quarter_turns) {
  const Eigen::Vector3d c = face * centre_in_face;
  return Eigen::Translation3d(c) * Eigen::AngleAxisd(quarter_turns * M_PI / 2, Eigen::Vector3d::UnitZ()) *
         Eigen::Translation3d(-c) * face;
}

// The quarter turns that bring `seen`'s x axis nearest `expected`'s (both level).
int quarterTurnsTo(const Eigen::Isometry3d& seen, const Eigen::Isometry3d& expected) {
  const Eigen::Vector3d a = seen.linear().col(0), b = expected.linear().col(0);
  const double d = std::remainder(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 2 * M_PI);
  return static_cast<int>(std::lround(d / (M_PI / 2)));
}

// `corners` reordered to follow `points` as `camera_to_face` projects them.
Corners matchedCorners(const Corners& corners, const std::array<Eigen::Vector3d, 4>& points,
                       const Eigen::Isometry3d& camera_to_face, const vpp_world::PinholeIntrinsics& camera) {
  Corners out = corners;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d want = vpp_world::project(camera, camera_to_face * points[i]);
    int best = 0;
    for (int j = 1; j < 4; ++j)
      if ((corners[j] - want).norm() < (corners[best] - want).norm()) best = j;
    out[i] = corners[best];
  }
  return out;
}

Eigen::Isometry3d raised(const Eigen::Isometry3d& tool_in_face, double h) {
  // The face's z points into the object: up is its -z.
  return Eigen::Translation3d(0, 0, -h) * tool_in_face;
}

}  // namespace

MovingGraspResult runMovingGrasp(MovingGraspPorts& ports, const vpp_motion::Kinematics& camera_kin,
                                 const vpp_motion::Kinematics& tool_kin,
                                 const vpp_world::PinholeIntrinsics& camera,
                                 const std::array<Eigen::Vector3d, 4>& face_points,
                                 const Eigen::Isometry3d& face_world, const Eigen::Vector3d& centre_world,
                                 double seen_at, const Eigen::Vector3d& seen_velocity,
                                 const Eigen::Isometry3d& tool_in_face,
                                 const Eigen::Isometry3d& camera_in_tool, const MovingGraspConfig& c) {
  using Status = MovingGraspResult::Status;
  MovingGraspResult r;
  MovingTargetEstimate estimate(c.belt_direction, c.use_encoder, c.filter);
  const Eigen::Vector3d dir = c.belt_direction.normalized();
  // The face last seen and its object's centre then (world): the face now is it moved with the estimate.
  Eigen::Isometry3d face_seen = face_world;
  // The face's centre in its frame (the features are symmetric about it): a sighting whose dot
  // is read a quarter turn from the look's is turned back, so the wrist does not turn.
  Eigen::Vector3d face_centre = Eigen::Vector3d::Zero();
  for (const auto& pt : face_points) face_centre += pt / 4;
  face_centre.z() = 0;
  bool turns_known = false;
  Eigen::Vector3d centre_seen = centre_world;
  bool seen_here = false;  // a sighting in this run's frames
  enum class Phase { kTrack, kDescend, kBlind, kClose, kLift } phase = Phase::kTrack;
  const double t0 = ports.now();
  double descent_start = 0, lift_start = 0;
  int aligned = 0, lost = 0;
  bool moving = false;
  const auto finish = [&](Status s, const std::string& why) {
    if (moving) ports.stop();
    r.status = s;
    r.message = why;
    return r;
  };
  if (const auto b = ports.belt()) estimate.addBelt(*b);
  estimate.seed(seen_at, centre_world, seen_velocity);
  ServoFrame frame;
  double frame_period = 1.0 / 30, last_now = -1;  // s: between frames, measured
  while (ports.nextFrame(t0 + c.timeout, &frame)) {
    ++r.frames;
    const double arrived = ports.now();
    if (last_now >= 0) frame_period = 0.8 * frame_period + 0.2 * (arrived - last_now);
    if (frame.stamp > 0) r.frame_age += (arrived - frame.stamp - r.frame_age) / r.frames;
    if (last_now >= 0) r.frame_period += (arrived - last_now - r.frame_period) / std::max(1, r.frames - 1);
    last_now = arrived;
    if (const auto b = ports.belt()) estimate.addBelt(*b);
    const double tf = frame.stamp > 0 ? frame.stamp : ports.now();
    const Eigen::Isometry3d camera_then = camera_kin.tipPose(ports.jointsAt(tf));
    const Eigen::Vector3d predicted = estimate.ready() ? estimate.position(tf) : centre_seen;
    const Eigen::Vector3d look_for = camera_then.inverse() * predicted;
    const double jump = seen_here ? c.max_jump : c.first_jump;
    const int k = trackFace(frame.faces, look_for, jump);
    if (k >= 0) {
      centre_seen = camera_then * frame.faces[k].cube_centre;
      face_seen = camera_then * frame.poses[k];
      if (!turns_known) {
        r.face_quarter_turns = quarterTurnsTo(face_seen, face_world);
        turns_known = true;
      }
      if (r.face_quarter_turns != 0) {
        face_seen = turned(face_seen, face_centre, r.face_quarter_turns);
        frame.poses[k] = camera_then.inverse() * face_seen;
        frame.corners[k] = matchedCorners(frame.corners[k], face_points, frame.poses[k], camera);
      }
      seen_here = true;
      estimate.addSighting(tf, centre_seen);
      ++r.sightings;
      lost = 0;
    } else if (++lost > c.max_lost_frames && phase == Phase::kTrack &&
               (seen_here || ports.now() - t0 > c.first_sighting_wait)) {
      return finish(Status::kLost, std::string(seen_here ? "the object was lost from view ("
                                                         : "the object did not come into view (") +
                                       frame.status + ")");
    }
    if (!estimate.ready()) continue;

    const double now = ports.now();
    const vpp_motion::ArmVector q = ports.joints();
    const Eigen::Isometry3d camera_now = camera_kin.tipPose(q), tool_now = tool_kin.tipPose(q);
    const Eigen::Vector3d p = estimate.position(now), v = estimate.velocity();
    const Eigen::Isometry3d face_now = Eigen::Translation3d(p - centre_seen) * face_seen;
    if (phase < Phase::kClose && p.dot(dir) > c.window_end)
      return finish(Status::kLeftWindow, "the object left the reachable window before the fingers closed");

    double h = c.track_height, rate = 0;  // the tool's height above its close, and its rate (m/s)
    if (phase == Phase::kDescend || phase == Phase::kBlind) {
      // At descent_speed, then braking evenly over the last slow_zone to rest at the close.
      const double v0 = c.descent_speed, z = std::min(c.slow_zone, c.track_height);
      const double brake = v0 * v0 / (2 * z), t_slow = (c.track_height - z) / v0, t = now - descent_start;
      if (t < t_slow) {
        h = c.track_height - v0 * t;
        rate = -v0;
      } else {
        const double u = std::min(t - t_slow, v0 / brake);
        h = std::max(0.0, z - v0 * u + 0.5 * brake * u * u);
        rate = -(v0 - brake * u);
      }
      // Held until the next frame: no further down than the close by then.
      rate = -std::min(-rate, h / std::max(frame_period, 1e-3));
    } else if (phase != Phase::kTrack) {
      h = 0;
    }
    // Below the blind height, or once the face has left the view on the way down, the estimate guides.
    if (phase == Phase::kDescend && (h < c.blind_height || k < 0)) phase = Phase::kBlind;

    // On the estimate: the tool to where it closes (raised by h), moving with the object.
    const Eigen::Isometry3d want = face_now * raised(tool_in_face, h);
    Eigen::Vector3d correction = c.position_gain * (want.translation() - tool_now.translation());
    if (correction.norm() > c.max_correction) correction *= c.max_correction / correction.norm();
    Eigen::Vector3d vt = v + Eigen::Vector3d(0, 0, rate) + correction;
    const Eigen::AngleAxisd turn(want.linear() * tool_now.linear().transpose());
    Eigen::Vector3d w = c.rotation_gain * turn.angle() * turn.axis();

    Twist twist = Twist::Zero();
    ServoReport report;
    report.iteration = r.frames - 1;
    if (phase == Phase::kTrack || phase == Phase::kDescend) {
      if (k < 0) {  // no face to servo on in this frame (not yet, or cut by the border): the estimate's
        twist = cameraTwistForTool(camera_now, tool_now, vt, w);
      } else {
        IbvsController ibvs(camera, face_points, (raised(tool_in_face, h) * camera_in_tool).inverse(),
                            c.ibvs);
        const IbvsStep st = ibvs.step(frame.corners[k], frame.poses[k]);
        report.rms_px = r.align_rms_px = st.rms_px;
        twist = st.twist;
        twist.head<3>() += camera_now.linear().transpose() * (v + Eigen::Vector3d(0, 0, rate));
        if (phase == Phase::kTrack) {
          aligned = st.rms_px < c.align_px ? aligned + 1 : 0;
          if (aligned >= c.align_frames) {
            // Let go now when the object would leave the window before the close.
            const double close_at = now + c.track_height / c.descent_speed;
            if (estimate.position(close_at).dot(dir) > c.window_end)
              return finish(Status::kLeftWindow,
                            "the object would leave the reachable window before the close");
            phase = Phase::kDescend;
            descent_start = r.descent_at = now;
          }
        }
      }
    } else {
      if (phase == Phase::kBlind && h <= 0) {
        phase = Phase::kClose;
        ports.startClose(c.close_opening);
        r.closed_at = now;
        r.estimate_at_close = p;
        r.tool_at_close = tool_now.translation();
        r.velocity_at_close = v;
      } else if (phase == Phase::kClose) {
        bool holding = false;
        if (ports.closeDone(&holding)) {
          if (!holding) return finish(Status::kClosedOnNothing, "the fingers closed on nothing");
          phase = Phase::kLift;
          lift_start = now;
        }
      } else if (phase == Phase::kLift) {
        if (now - lift_start >= c.lift_height / c.lift_speed) {
          ports.stop();
          r.status = Status::kHeld;
          r.message = "held";
          return r;
        }
        vt = v + Eigen::Vector3d(0, 0, c.lift_speed);
        w.setZero();
      }
      twist = cameraTwistForTool(camera_now, tool_now, vt, w);
    }
    report.twist = twist;
    ports.report(report);
    ports.commandVelocity(cameraTwistToJointVelocities(camera_kin, q, twist, c.guard));
    moving = true;
  }
  return finish(Status::kTimedOut, "no frame, or the time was out, before the close");
}

}  // namespace vpp_task
