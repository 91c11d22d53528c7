// Grasping an object on the move (the conveyor), ROS-free over MovingGraspPorts: IBVS on its
// top face with a feed-forward of its estimated motion in the law (the camera moves with the
// target; IBVS corrects what is left), a descent while tracking, below the height where the
// face leaves the view the last centimetres on the estimate alone, the fingers closed while
// the arm moves with the object, and a lift off the belt. The object's motion is estimated
// from the belt's encoder where there is one (the object rests on the belt: its place on the
// belt from the frames, its travel from the encoder), else from the frames alone.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

#include "vpp_motion/kinematics.h"
#include "vpp_task/ibvs.h"
#include "vpp_task/servo_loop.h"
#include "vpp_task/target_motion.h"

namespace vpp_task {

struct BeltReading {
  double stamp = 0;   // s
  double travel = 0;  // m since the belt's reset
  double speed = 0;   // m/s
};

// The object's motion: a point fixed on the belt, or a point moving at constant velocity.
class MovingTargetEstimate {
 public:
  MovingTargetEstimate(const Eigen::Vector3d& belt_direction, bool use_encoder,
                       const MotionFilterParams& params = {});
  void addBelt(const BeltReading& r);
  bool addSighting(double t, const Eigen::Vector3d& centre);  // world
  // A sighting from before (the look that chose the object) with the velocity it was seen at
  // (m/s, world; from the images alone it starts the filter, with the encoder it waits for a
  // belt reading).
  void seed(double t, const Eigen::Vector3d& centre, const Eigen::Vector3d& velocity);
  // Enough to predict: two sightings, or one and the encoder.
  bool ready() const;
  bool usesEncoder() const { return use_encoder_; }
  Eigen::Vector3d position(double t) const;  // predicted, world
  Eigen::Vector3d velocity() const;
  double lastSighting() const { return last_sighting_; }

 private:
  Eigen::Vector3d direction_;
  bool use_encoder_;
  BeltFilter belt_;
  TargetFilter target_;
  Eigen::Vector3d anchor_sum_ = Eigen::Vector3d::Zero();  // sightings less the belt's travel
  int anchors_ = 0;
  double last_sighting_ = -1;
  std::optional<std::pair<double, Eigen::Vector3d>> pending_seed_;
  bool seeded_ = false;
};

class MovingGraspPorts : public ServoPorts {
 public:
  virtual vpp_motion::ArmVector jointsAt(double stamp) = 0;  // the arm when a frame was taken
  virtual std::optional<BeltReading> belt() = 0;             // the latest encoder reading, if any
  virtual void startClose(double opening) = 0;               // returns at once
  // Whether the close has ended; then `holding`: the fingers stopped on something.
  virtual bool closeDone(bool* holding) = 0;
};

struct MovingGraspConfig {
  Eigen::Vector3d belt_direction = Eigen::Vector3d::UnitY();  // world
  bool use_encoder = true;
  // m: the tool this far above where it closes while tracking. The camera sits 65 mm off the
  // tool's axis: from 12 cm the face is at the image's border, from 20 cm well inside.
  double track_height = 0.20;
  double descent_speed = 0.25;  // m/s
  double slow_zone = 0.03;      // m above the close where the descent brakes evenly to rest
  // m above the close: lower, the images are not used (the face nears the image's border).
  double blind_height = 0.12;
  // IBVS error below which the descent starts (px RMS; 12 px is 2 to 3 mm from 20 cm): the
  // descent's last part is on the estimate, whose error is a fraction of that.
  double align_px = 12.0;
  int align_frames = 2;       // frames in a row within it
  double close_opening = 0;   // m: the fingers' target
  double lift_height = 0.05;  // m, at lift_speed (m/s) while moving with the belt
  double lift_speed = 0.2;
  double position_gain = 8.0;   // 1/s: the blind part's correction of the tool's place
  double rotation_gain = 3.0;   // 1/s
  double max_correction = 0.3;  // m/s: the estimate's correction of the tool's place, at most
  // The object is let go when its predicted centre's coordinate along belt_direction passes
  // window_end (world, m) before the fingers close.
  double window_end = 1e9;
  double timeout = 12;  // s
  int max_lost_frames = 15;
  double first_sighting_wait = 2.5;  // s: the object may come into view this long after the start
  double max_jump = 0.03;            // m: the tracked centre between a prediction and a sighting
  double first_jump = 0.06;          // m: the same for the first sighting after the look
  MotionFilterParams filter;
  IbvsParams ibvs = trackingIbvs();
  JointGuard guard;
  // Twice the second look's gains: the error to close is the motion left after the feed-forward.
  static IbvsParams trackingIbvs() {
    IbvsParams p;
    p.gain_at_zero = 4.0;
    p.gain_at_infinity = 1.0;
    return p;
  }
};

struct MovingGraspResult {
  enum class Status { kHeld, kClosedOnNothing, kLeftWindow, kLost, kTimedOut } status = Status::kTimedOut;
  std::string message;
  int frames = 0, sightings = 0;
  double align_rms_px = -1;  // the last IBVS error before the descent went blind
  double frame_age = 0;      // s: mean of now - a frame's stamp when it arrived
  double frame_period = 0;   // s: mean between frames
  // The frames read the face's dot this many quarter turns (about the world's z) from the
  // look's: the object lies turned so from where the look said (the tool_in_face grasp kept).
  int face_quarter_turns = 0;
  double descent_at = -1;  // s: when the descent began
  double closed_at = -1;   // s: when the fingers were told to close
  // World, at the close: the estimated centre of the object and the tool (evaluation compares
  // them with ground truth).
  Eigen::Vector3d estimate_at_close = Eigen::Vector3d::Zero(), tool_at_close = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_at_close = Eigen::Vector3d::Zero();
};

// A stable lower-case name for logs and vpp_msgs/MovingGraspStatus ("left_window").
const char* movingGraspStatusName(MovingGraspResult::Status status);

// `face_world`, `centre_world`: the object's top face and its centre (world) as the look that
// chose it saw them at `seen_at`, moving at `seen_velocity`; `tool_in_face`: the
// tool at the close in the face's frame; `camera_in_tool`: the camera's mount; `face_points`:
// the four IBVS features in the face's frame.
MovingGraspResult runMovingGrasp(MovingGraspPorts& ports, const vpp_motion::Kinematics& camera_kin,
                                 const vpp_motion::Kinematics& tool_kin,
                                 const vpp_world::PinholeIntrinsics& camera,
                                 const std::array<Eigen::Vector3d, 4>& face_points,
                                 const Eigen::Isometry3d& face_world, const Eigen::Vector3d& centre_world,
                                 double seen_at, const Eigen::Vector3d& seen_velocity,
                                 const Eigen::Isometry3d& tool_in_face,
                                 const Eigen::Isometry3d& camera_in_tool, const MovingGraspConfig& config);

}  // namespace vpp_task
