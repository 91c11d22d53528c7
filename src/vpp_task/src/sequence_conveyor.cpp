// from_conveyor goals: the arm watches the belt upstream, meets the next object ahead of it,
// grasps it on the move (TaskPorts::graspMoving) and places it as any other.
#include <algorithm>
#include <cmath>

#include "format.h"
#include "vpp_task/sequence.h"

namespace vpp_task {
using detail::format;
namespace {

// The tool straight down over `point`, its x along `along` (level).
Eigen::Isometry3d toolDownAt(const Eigen::Vector3d& point, const Eigen::Vector3d& along) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z(0, 0, -1), x = Eigen::Vector3d(along.x(), along.y(), 0).normalized();
  t.linear().col(0) = x;
  t.linear().col(1) = z.cross(x);
  t.linear().col(2) = z;
  t.translation() = point;
  return t;
}

}  // namespace

bool PickPlaceSequence::onBelt(const ObjectFace& face) const {
  const vpp_world::ConveyorSpec& belt = config_.scene.conveyor;
  const Eigen::Vector3d in = belt.pose.inverse() * face.centre();
  const double height = topFace(face).size.z();
  return std::abs(in.y()) < belt.width / 2 && std::abs(in.x()) < belt.length / 2 &&
         std::abs(in.z() - height / 2) < 0.01;
}

void PickPlaceSequence::conveyorObjects(const SequenceGoal& goal, SequenceResult* r) {
  const vpp_world::ConveyorSpec& belt = config_.scene.conveyor;
  const ConveyorConfig& cc = config_.conveyor;
  if (!belt.enabled)
    throw TaskFailure(Outcome::kInvalidGoal, "from_conveyor: the task has no conveyor (~conveyor)");
  const int count = std::max(1, goal.count);
  if (count > 1 && !(goal.row_step.allFinite() && goal.row_step.norm() >= 1.2 * config_.edge))
    throw TaskFailure(Outcome::kInvalidGoal,
                      "from_conveyor with a count above 1 needs a row_step of at least 1.2 cube edges");
  const Eigen::Vector3d dir = belt.direction();
  const double window_end = belt.surfacePoint(cc.window_end).dot(dir);
  home_tool_ = toolDownAt(belt.surfacePoint(cc.watch_at, 0, cc.watch_height), dir);
  meet_lead_ = cc.meet_lead;
  too_late_.clear();
  std::vector<Eigen::Vector3d> put;  // the targets filled: verify's neighbours
  struct Reset {
    std::optional<Eigen::Isometry3d>& home;
    const std::vector<Eigen::Vector3d>*& placed;
    ~Reset() { home.reset(), placed = nullptr; }
  } reset{home_tool_, placed_};
  ports_.setObstacles({});  // what lies on the belt moves: no obstacle stays where it was seen
  int placed = 0, in_a_row = 0, tried = 0;
  placed_ = &put;
  while (placed < count) {
    const std::string label = "cube " + std::to_string(tried + 1);
    ports_.feedback("observe", label + ": to the belt's watch pose");
    ports_.startGrip(config_.open, "open");
    ports_.moveTool(*home_tool_, 0, "watch the belt");
    ObjectFace face;
    Eigen::Vector3d velocity;
    double seen_at = 0;
    ports_.feedback("detect", label + ": waiting for a cube on the belt");
    if (!nextOnBelt(window_end, &face, &velocity, &seen_at, r))
      throw NoObjectSeen(format("from_conveyor: no cube came along the belt in %.0f s", cc.wait) +
                         format(" (%.0f placed)", placed) +
                         (cc.use_encoder && !ports_.belt() ? "; the belt's encoder is silent" : ""));
    ++tried;
    const Eigen::Vector3d target = goal.target + placed * goal.row_step;
    Outcome outcome = Outcome::kSucceeded;
    std::string message;
    try {
      takeFromBelt(face, velocity, seen_at, target, goal.yaw, window_end, r);
      put.push_back(seen_placed_);
      ++placed;
      ++r->cubes_placed;
      in_a_row = 0;
      message = format("placed (seen %.1f mm from the target)", r->verified_err * 1e3);
    } catch (const LetGo& e) {
      outcome = e.outcome;
      message = e.what();
      ++in_a_row;
      ports_.stop();
      // Straight up first: the objects on the belt are no obstacles of the planned moves.
      const Eigen::Isometry3d tool = tool_.tipPose(ports_.joints());
      const double up = std::clamp(home_tool_->translation().z() - tool.translation().z(), 0.0, 0.10);
      try {
        if (up > 0.01) ports_.moveLine(Eigen::Translation3d(0, 0, up) * tool, "up off the belt");
      } catch (const ArmFailure&) {
        throw;
      } catch (const TaskFailure& f) {
        ports_.feedback("conveyor", std::string(f.what()) + "; planning back from here");
      }
    }
    r->cube_outcomes.push_back(outcome);
    r->cube_messages.push_back(label + ": " + message);
    ports_.feedback("conveyor", label + ": " + message);
    if (in_a_row >= cc.max_misses)
      throw TaskFailure(Outcome::kLetGo, format("%.0f cubes in a row got away (", in_a_row) + message + ")");
  }
  r->message = format("%.0f cubes placed from the belt, ", placed) + format("%.0f let go", tried - placed);
}

bool PickPlaceSequence::nextOnBelt(double window_end, ObjectFace* face, Eigen::Vector3d* velocity,
                                   double* seen_at, SequenceResult* r) {
  const ConveyorConfig& cc = config_.conveyor;
  const MovingGraspConfig& g = cc.grasp;
  const Eigen::Vector3d dir = config_.scene.conveyor.direction();
  const double give_up = ports_.now() + cc.wait;
  // From the images alone the belt's speed comes from two looks: the object nearest where
  // the first saw one, along the travel.
  std::optional<std::pair<double, std::vector<Eigen::Vector3d>>> before;
  while (ports_.now() < give_up) {
    std::vector<ObjectFace> seen;
    try {
      ports_.detect("watch the belt", {}, nullptr);
      seen = ports_.facesSeen();
    } catch (const NoObjectSeen&) {
      before.reset();
      continue;
    }
    const double t = ports_.lastLookStamp();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    bool known = false;
    if (cc.use_encoder) {
      if (const auto b = ports_.belt()) v = b->speed * dir, known = true;
    } else if (before && t > before->first + 1e-3) {
      double best = 1e9, along = 0;
      for (const auto& f : seen)
        for (const auto& p : before->second) {
          const Eigen::Vector3d d = f.centre() - p;
          const double off = (d - d.dot(dir) * dir).norm();
          if (off < 0.01 && d.dot(dir) > -0.005 && off + std::abs(d.dot(dir)) < best)
            best = off + std::abs(d.dot(dir)), along = d.dot(dir);
        }
      if (best < 1e8) v = along / (t - before->first) * dir, known = true;
    }
    std::vector<Eigen::Vector3d> centres;
    for (const auto& f : seen) centres.push_back(f.centre());
    before = std::make_pair(t, centres);
    if (!known) continue;
    // The most downstream object seen from above that the arm still meets, descends on and
    // closes on before the window's end.
    const double late = window_end - v.norm() * (cc.meet_lead + g.track_height / g.descent_speed + 0.5);
    const ObjectFace* best = nullptr;
    for (const auto& f : seen) {
      const ObjectFace top = topFace(f);
      if (-top.pose.linear().col(2).z() < config_.top_face_min_cos || !onBelt(f)) continue;
      const double s = f.centre().dot(dir) + v.norm() * (ports_.now() - t);
      if (s < late) {
        if (!best || f.centre().dot(dir) > best->centre().dot(dir)) best = &f;
        continue;
      }
      // Too late to meet: let go, and said once.
      bool said = false;
      for (const auto& [at, p] : too_late_) said = said || (p + v * (t - at) - f.centre()).norm() < 0.03;
      if (said) continue;
      too_late_.emplace_back(t, f.centre());
      const std::string why = format("a cube %.0f cm before the window's end, too late to meet: let go",
                                     (window_end - f.centre().dot(dir)) * 100);
      r->cube_outcomes.push_back(Outcome::kLetGo);
      r->cube_messages.push_back("cube seen late: " + why);
      ports_.feedback("conveyor", why);
    }
    if (!best) continue;
    *face = *best;
    *velocity = v;
    *seen_at = t;
    return true;
  }
  return false;
}

void PickPlaceSequence::takeFromBelt(ObjectFace face, const Eigen::Vector3d& velocity, double seen_at,
                                     const Eigen::Vector3d& target, double yaw, double window_end,
                                     SequenceResult* r) {
  const ConveyorConfig& cc = config_.conveyor;
  const Eigen::Vector3d dir = config_.scene.conveyor.direction();
  face = topFace(face);
  picked_ = face;
  last_seen_ = face.centre();
  const PlaceGeometry place_geometry = placeGeometry(target, yaw, face);
  // Where the arm meets it: where it will be after the lead, and a little beyond.
  // The lead: the configured one until a meet has been timed, then the last ones'.
  if (!(meet_lead_ > 0)) meet_lead_ = cc.meet_lead;
  const double lead = meet_lead_ + (ports_.now() - seen_at);
  ObjectFace meet = face;
  meet.pose = Eigen::Translation3d(velocity * lead + cc.meet_ahead * dir) * face.pose;
  if (meet.centre().dot(dir) > window_end)
    throw LetGo(
        format("it would pass the window's end before the arm got there (%.2f m/s)", velocity.norm()));
  Eigen::Isometry3d grasp;
  try {
    grasp = chooseGrasp(meet, place_geometry);
  } catch (const TaskFailure& f) {
    throw LetGo(std::string("no grasp where the arm would meet it: ") + f.what(), f.outcome);
  }
  const Eigen::Isometry3d close = backOff(grasp, graspOffset(meet));
  const Eigen::Isometry3d tool_in_face = meet.pose.inverse() * close;
  ports_.feedback("plan_pregrasp",
                  format("ahead of the cube, %.0f cm above where it closes", cc.grasp.track_height * 100));
  if (opening_ < config_.open - 1e-6) ports_.startGrip(opening_, "open to the cube's width");
  const double move_from = ports_.now();
  try {
    ports_.moveTool(backOff(close, cc.grasp.track_height), 0, "meet the cube");
    meet_lead_ = 0.5 * meet_lead_ + 0.5 * (ports_.now() - move_from);
  } catch (const ArmFailure&) {
    throw;
  } catch (const TaskFailure& f) {
    throw LetGo(std::string("the move to meet it: ") + f.what(), f.outcome);
  }
  ObjectFace held = meet;
  held.pose = tool_in_face.inverse();
  ports_.closingOn(HeldObject{held, picked_, grasp_width_});
  ports_.feedback("servo", std::string("IBVS with the belt's motion fed forward (") +
                               (cc.use_encoder ? "encoder" : "images alone") + "), descending on the move");
  MovingGraspConfig mc = cc.grasp;
  mc.belt_direction = dir;
  mc.use_encoder = cc.use_encoder;
  mc.window_end = window_end;
  mc.close_opening = 0;
  const MovingGraspResult g = ports_.graspMoving(face, seen_at, velocity, tool_in_face, mc);
  r->ibvs_iterations += g.frames;
  r->ibvs_final_rms_px = g.align_rms_px;
  ++r->pick_attempts;
  if (g.status != MovingGraspResult::Status::kHeld) {
    ports_.startGrip(config_.open, "open");
    const Outcome o =
        g.status == MovingGraspResult::Status::kLeftWindow ? Outcome::kLetGo : Outcome::kGraspFailed;
    throw LetGo(std::string(movingGraspStatusName(g.status)) + ": " + g.message, o);
  }
  if (g.face_quarter_turns != 0) {
    // The frames read the dot a quarter turn from the look: the object lies so in the fingers.
    const Eigen::Vector3d c = meet.centre();
    const Eigen::Isometry3d as_seen =
        Eigen::Translation3d(c) *
        Eigen::AngleAxisd(-g.face_quarter_turns * M_PI / 2, Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(-c) * meet.pose;
    held.pose = close.inverse() * as_seen;
    ports_.closingOn(HeldObject{held, picked_, grasp_width_});
    ports_.feedback("grasp", format("the close look read the dot %.0f quarter turns from the first",
                                    g.face_quarter_turns));
  }
  last_seen_ = g.estimate_at_close;
  transit_from_ = tool_.tipPose(ports_.joints()).translation();
  placeHeld(held, place_geometry, yaw, r);
}

}  // namespace vpp_task
