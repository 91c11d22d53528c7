#include "vpp_task/sequence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "format.h"
#include "vpp_task/grasp.h"

namespace vpp_task {

namespace {

constexpr double kAtObserve = 0.002;  // rad: the controller's goal tolerance

// A failure's outcome; kInternal for an exception that is not a TaskFailure.
Outcome outcomeOfException(const std::exception& e) {
  const auto* f = dynamic_cast<const TaskFailure*>(&e);
  return f ? f->outcome : Outcome::kInternal;
}

}  // namespace

using detail::format;

std::vector<double> HeldObject::toNumbers() const {
  std::vector<double> v;
  for (const ObjectFace* f : {&in_tool, &picked}) {
    const Eigen::Quaterniond q(f->pose.linear());
    const Eigen::Vector3d& t = f->pose.translation();
    v.insert(v.end(), {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w(), f->size.x(), f->size.y(), f->size.z(),
                       f->grip_height, f->reach});
  }
  v.push_back(grasp_width);
  v.push_back(gap);
  return v;
}

bool HeldObject::fromNumbers(const std::vector<double>& v, HeldObject* out) {
  if (v.size() != 26 || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
    return false;
  HeldObject h;
  size_t i = 0;
  for (ObjectFace* f : {&h.in_tool, &h.picked}) {
    const Eigen::Quaterniond q(v[i + 6], v[i + 3], v[i + 4], v[i + 5]);
    if (!(q.norm() > 0.5)) return false;
    f->pose = Eigen::Isometry3d::Identity();
    f->pose.linear() = q.normalized().toRotationMatrix();
    f->pose.translation() = Eigen::Vector3d(v[i], v[i + 1], v[i + 2]);
    f->size = Eigen::Vector3d(v[i + 7], v[i + 8], v[i + 9]);
    f->grip_height = v[i + 10], f->reach = v[i + 11];
    i += 12;
  }
  h.grasp_width = v[24];
  h.gap = v[25];
  *out = h;
  return true;
}

Eigen::Vector3d HeldObject::pickedTarget(double edge) const {
  return picked.centre() - Eigen::Vector3d(0, 0, 0.5 * (picked.size.z() - edge));
}

PickPlaceSequence::PickPlaceSequence(const vpp_motion::Kinematics& tool, const SequenceConfig& config,
                                     TaskPorts& ports, vpp_motion::CollisionModel* fingers)
    : tool_(tool), config_(config), ports_(ports), fingers_(fingers), opening_(config.open) {}

SequenceResult PickPlaceSequence::run(const SequenceGoal& goal) {
  SequenceResult r;
  std::string cube_label;  // the cube in hand, for cube_messages
  try {
    if (!goal.target.allFinite())
      throw TaskFailure(Outcome::kInvalidGoal, "the target holds NaN or infinity");
    if (!std::isfinite(goal.yaw)) throw TaskFailure(Outcome::kInvalidGoal, "the target yaw is not a number");
    if (goal.all_cubes && !(goal.row_step.allFinite() && goal.row_step.norm() >= 1.2 * config_.edge))
      throw TaskFailure(
          Outcome::kInvalidGoal,
          "all_cubes needs a row_step of at least 1.2 cube edges: the cubes would land on each other");
    if (goal.all_cubes) {
      // A cube turned from the row is longer along it: at 45 deg, 70.7 mm for a 50 mm edge.
      const double turn = goal.yaw - std::atan2(goal.row_step.y(), goal.row_step.x());
      const double along = config_.edge * (std::abs(std::cos(turn)) + std::abs(std::sin(turn)));
      if (goal.row_step.norm() < along + 0.002)
        throw TaskFailure(
            Outcome::kInvalidGoal,
            format("all_cubes: turned %.0f deg from the row, the cubes are ", turn * 180 / M_PI) +
                format("%.1f mm long along it; a row_step of %.1f mm would have them touch", along * 1e3,
                       goal.row_step.norm() * 1e3));
    }
    if (goal.stack && goal.all_cubes)
      throw TaskFailure(Outcome::kInvalidGoal, "stack and all_cubes exclude each other");
    if (goal.onto_cube && goal.all_cubes)
      throw TaskFailure(Outcome::kInvalidGoal, "onto_cube and all_cubes exclude each other");
    std::vector<Eigen::Vector3d> placed;  // not to be picked again when still in view
    Eigen::Vector3d target = goal.target;
    if (goal.named_cube && (goal.all_cubes || goal.stack))
      throw TaskFailure(Outcome::kInvalidGoal,
                        "a goal naming its cube moves that one cube: not with all_cubes or stack");
    named_cube_ = goal.named_cube;
    if (!(goal.above_place >= 0) || !std::isfinite(goal.above_place))
      throw TaskFailure(Outcome::kInvalidGoal, "above_place must be zero (the task's) or a positive height");
    above_place_ = goal.above_place > 0 ? goal.above_place : config_.above_place;
    found_below_ = 0;
    if (goal.onto_cube) {
      placed.push_back(cubeSeenNear(goal.target));
      found_below_ = 1;
      target = placed.back() + Eigen::Vector3d(0, 0, config_.edge);
    }
    if (goal.from_conveyor) {
      if (goal.all_cubes || goal.stack || goal.onto_cube || goal.named_cube)
        throw TaskFailure(
            Outcome::kInvalidGoal,
            "from_conveyor takes the objects as they come: not with all_cubes, stack, onto_cube, "
            "a tag or a part");
      conveyorObjects(goal, &r);
      r.success = true;
      r.outcome = Outcome::kSucceeded;
      r.last_seen = last_seen_;
      return r;
    }
    // A target given by a point may stand on an object: found in the first look.
    support_check_ = !goal.all_cubes && !goal.stack && !goal.onto_cube;
    const int cubes = goal.all_cubes || goal.stack ? config_.max_cubes : 1;
    for (int k = 0; k < cubes; ++k) {
      cube_label = "cube " + std::to_string(k + 1);
      bool none_left = false;
      if (k > 0)
        target = goal.stack ? Eigen::Vector3d(placed.back() + Eigen::Vector3d(0, 0, config_.edge))
                            : Eigen::Vector3d(goal.target + k * goal.row_step);
      placeOne(k, target, goal.yaw, &placed, &r, &none_left);
      if (none_left) {
        cube_label.clear();
        break;
      }
      r.cube_messages.push_back(cube_label + ": " + r.message);
      cube_label.clear();
    }
    if (goal.all_cubes) r.message = std::to_string(r.cubes_placed) + " cubes placed";
    if (goal.stack) r.message = "a tower of " + std::to_string(r.cubes_placed) + " cubes built";
    r.success = true;
    r.outcome = Outcome::kSucceeded;
  } catch (const std::exception& e) {
    ports_.stop();
    r.success = false;
    r.outcome = outcomeOfException(e);
    r.message = e.what();
    if (!cube_label.empty()) r.cube_messages.push_back(cube_label + ": " + e.what());
  }
  r.last_seen = last_seen_;
  return r;
}

SequenceResult PickPlaceSequence::putDown(const HeldObject& held, const Eigen::Vector3d& target, double yaw) {
  SequenceResult r;
  try {
    if (!target.allFinite() || !std::isfinite(yaw))
      throw TaskFailure(Outcome::kInvalidGoal, "put-down: the target is not finite");
    above_place_ = config_.above_place;
    placed_ = nullptr;
    grasp_width_ = held.grasp_width;
    put_down_seed_.reset();
    ports_.feedback("recover", "putting down the object the fingers hold");
    // Off whatever surface the object may be on or near; from high in transit the line may
    // leave the workspace, and the planned pre-place starts from where the arm is.
    try {
      ports_.moveLine(backOff(tool_.tipPose(ports_.joints()), config_.lift), "lift");
    } catch (const ArmFailure&) {
      throw;
    } catch (const TaskFailure& f) {
      ports_.feedback("recover", std::string(f.what()) + "; to the pre-place from here");
    }
    if (!ports_.holding()) throw ObjectDropped("put-down: the object slipped out of the gripper");
    placeHeld(held.in_tool, placeGeometry(target, yaw, held.picked), yaw, &r);
    r.success = true;
    r.outcome = Outcome::kSucceeded;
    r.cubes_placed = 1;
    r.message = format("put down (seen %.1f mm from the target)", r.verified_err * 1e3);
  } catch (const std::exception& e) {
    ports_.stop();
    r.success = false;
    r.outcome = outcomeOfException(e);
    r.message = e.what();
  }
  r.last_seen = last_seen_;
  return r;
}

ObjectFace PickPlaceSequence::look(const std::string& what, const std::vector<Eigen::Vector3d>& placed,
                                   const Eigen::Vector3d* near) {
  const ObjectFace face = ports_.detect(what, placed, near);
  last_seen_ = face.centre();
  return face;
}

// Fingers open, the arm at q_ob. A goal after another starts where that one ended, at q_ob:
// no move to make.
void PickPlaceSequence::toObserve() {
  ports_.grip(config_.open, "open");
  if (vpp_motion::linfDistance(ports_.joints(), config_.q_observe) > kAtObserve)
    ports_.moveJoints(config_.q_observe, 0, "observe");
}

// Cube k from the first look at q_ob to its target. A cube that slips out in transit is
// looked for again from q_ob (then from above where it slipped out) and picked anew, once; *none_left when,
// in a later round of all_cubes, no cube is left in view.
void PickPlaceSequence::placeOne(int k, Eigen::Vector3d target, double yaw,
                                 std::vector<Eigen::Vector3d>* placed, SequenceResult* r, bool* none_left) {
  std::string dropped;   // why the cube was lost in transit, once it was
  bool staged = false;   // put down on the table once to be grasped anew
  bool staging = false;  // in this round
  for (;;) {
    const bool after_staging = staging;
    staging = false;
    ports_.feedback("observe", "to q_ob");
    toObserve();
    ports_.feedback("detect", after_staging     ? "looking at the cube put down"
                              : dropped.empty() ? "first look"
                                                : "looking for the cube that slipped out");
    ObjectFace face;
    std::vector<Eigen::Vector3d> taken = *placed;  // what the table has on it, seen from q_ob
    try {
      face = look("first look", *placed, nullptr);
      for (const auto& f : ports_.facesSeen()) taken.push_back(f.centre());
      if (support_check_ && k == 0 && dropped.empty() && !after_staging) onSupport(&target, placed, &face);
    } catch (const NoObjectSeen& e) {
      if (after_staging || (dropped.empty() && k == 0)) throw;
      if (dropped.empty()) {
        ports_.feedback("detect", "no cube left in view");
        *none_left = true;
        return;
      }
      face = lookWhereDropped(dropped, *placed);
    }
    Eigen::Vector3d goes_to = target;
    double turned_to = yaw;
    checkPlaceClear(face, *placed, target, yaw);
    try {
      face = chooseCube(face, *placed, target, yaw, named_cube_);
    } catch (const TaskFailure& f) {
      // No grasp of it reaches the target (a cube knocked onto the floor in front of the
      // shelf, whose grasps that clear the shelf put the wrist where the shelf's place is
      // out of reach): one that reaches a spot on the table may, and from there a grasp
      // from straight above reaches the target.
      const ObjectFace top = topFace(face);
      const double as_lying = faceYaw(top.pose);
      const auto spot = stagingSpot(taken, face.centre());
      if (staged || !spot || !reachesFrom(top, *spot, as_lying, target, yaw)) throw;
      try {
        face = chooseCube(face, *placed, *spot, as_lying, true);
      } catch (const TaskFailure&) {
        throw f;
      }
      ports_.feedback("detect", std::string(f.what()) +
                                    format("; putting it down on the table at (%.3f, ", spot->x()) +
                                    format("%.3f) to grasp it anew", spot->y()));
      staged = staging = true;
      goes_to = *spot;
      turned_to = as_lying;
    }
    last_seen_ = face.centre();
    try {
      placed_ = placed;
      cube_target_ = goes_to;
      pickAndPlace(face, goes_to, turned_to, r);
      if (staging) continue;
      break;
    } catch (const ObjectDropped& e) {
      if (!dropped.empty()) throw;
      staging = false;
      dropped = e.what();
      ++r->drops;
      ports_.stop();
      dropped_at_ = tool_.tipPose(ports_.joints()).translation();
      ports_.feedback("recover", dropped + "; looking for it again from q_ob");
    }
  }
  placed->push_back(seen_placed_);
  ++r->cubes_placed;
  r->message = format("placed (seen %.1f mm from the target)", r->verified_err * 1e3);
}

void PickPlaceSequence::pickAndPlace(ObjectFace face, const Eigen::Vector3d& cube_target, double yaw,
                                     SequenceResult* r) {
  {
    const Eigen::Vector3d c = face.centre(), n = -face.pose.linear().col(2);
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s at (%.3f, %.3f, %.3f), face normal (%.2f, %.2f, %.2f), yaw %.2f",
                  (face.size.array() - config_.edge).abs().maxCoeff() < 1e-3 ? "cube" : "box", c.x(), c.y(),
                  c.z(), n.x(), n.y(), n.z(), faceYaw(face.pose));
    ports_.feedback("detect", buf);
  }
  // The gripper comes from above: the first look only needs the object's centre and edges,
  // so a side face perception chose serves through the top face it implies.
  face = topFace(face);
  picked_ = face;
  const PlaceGeometry place_geometry = placeGeometry(cube_target, yaw, face);
  // Refuse an unreachable place before touching the cube (the arm stays at q_ob).
  chooseGrasp(face, place_geometry);
  // The fingers open only as far as the grasp needs (the close is shorter, and beside
  // neighbours they keep out of the gaps), closing to that on the way to the pre-grasp.
  if (opening_ < config_.open - 1e-6)
    ports_.startGrip(opening_, format("open to the object's width and %.0f mm", config_.narrow_open * 1e3));
  ObjectFace held;  // the grasped face in the tool frame
  for (int attempt = 1;; ++attempt) {
    r->pick_attempts = attempt;
    try {
      held = pickOnce(face, place_geometry, r);
      break;
    } catch (const RetryableFailure& f) {
      if (attempt >= config_.max_pick_attempts)
        throw TaskFailure(f.outcome,
                          std::string(f.what()) + " (after " + std::to_string(attempt) + " attempts)");
      face = recover(f.what(), attempt, face.centre());
    }
  }
  // Straight back along the approach (planned without the cube, whose enclosing sphere starts
  // inside the table top), and on to the place in the same motion. Off a tilted grasp that is
  // the way in, which the approach found clear; straight up may meet what is beside the cube.
  const Eigen::Isometry3d lifted = backOff(tool_.tipPose(ports_.joints()), config_.lift);
  transit_from_ = lifted.translation();
  placeHeld(held, place_geometry, yaw, r, &lifted);
}

void PickPlaceSequence::placeHeld(const ObjectFace& held, const PlaceGeometry& place_geometry, double yaw,
                                  SequenceResult* r, const Eigen::Isometry3d* lift) {
  const Eigen::Vector3d target = place_geometry.target;
  // The object's enclosing cube, for the planner's moves holding it.
  const HeldCube held_cube = heldCube(held);
  ports_.feedback("place", lift ? "up off the table and on to the target" : "to the target");
  const Eigen::Isometry3d place =
      backOff(placeToolPose(held.pose, held.size, target, yaw), place_geometry.tool_offset);
  // The pre-place as joints on the IK branch whose straight line down reaches the place.
  const auto put_down = straightLineConfigs(tool_, backOff(place, place_geometry.above), place,
                                            put_down_seed_.value_or(config_.q_observe));
  if (!put_down.ok)
    throw TaskFailure(Outcome::kOutOfReach,
                      "pre-place: no straight put-down reaches the place with this grasp");
  // The last centimetres set the cube onto the surface: planned without it. The moves run
  // on without a stop between them. A cube that slipped a little in the fingers meets the
  // surface first and stops the arm short: then it is down.
  const auto moveToPlace = [&](const Eigen::Isometry3d* up, const std::string& what) {
    std::vector<TaskPorts::Move> moves;
    if (up) moves.push_back({true, *up, {}, 0, "lift"});
    moves.push_back({false, Eigen::Isometry3d::Identity(), put_down.from, held_cube.edge, "pre-place",
                     held_cube.centre, held.part, held.part_pose});
    moves.push_back({true, place, {}, 0, "put down"});
    ports_.moveBlended(moves, what);
  };
  try {
    const std::string what = lift ? "lift, pre-place and put down" : "pre-place and put down";
    try {
      moveToPlace(lift, what);
    } catch (const ArmFailure&) {
      throw;
    } catch (const ObjectDropped&) {
      throw;
    } catch (const TaskFailure& f) {
      // Refused before the arm moved: where the lift ends (or the arm is) too near something
      // for a planned move to start (a cube on the floor beside the table, under the edge of
      // its top), the lift goes as far again, once.
      const Eigen::Isometry3d higher = backOff(lift ? *lift : tool_.tipPose(ports_.joints()), config_.lift);
      ports_.feedback("place",
                      std::string(f.what()) + format("; lifting %.0f cm higher", config_.lift * 100));
      moveToPlace(&higher, "lift higher, pre-place and put down");
    }
  } catch (const ArmFailure& f) {
    if (f.code != ArmFailure::kGoalToleranceViolated) throw;
    ports_.feedback("place", std::string(f.what()) + ": the cube met the surface; releasing there");
  }
  if (!ports_.holding()) throw ObjectDropped("on the way to the place: the cube slipped out of the gripper");
  ports_.feedback("release", "open");
  // Only 5 mm clear of the cube each side: fully open (85 mm) fingers knocked the
  // neighbours of a cube placed in a row 7 cm apart (rostest all_cubes, seed 34: 9 deg).
  ports_.release(releaseOpening(grasp_width_), config_.release_clear, "release");
  verify(place, target, yaw, r);
  ports_.feedback("home", "to q_ob");
  // Above the cubes (at the final look, at least the retreat's 10 cm), the fingers open
  // fully for the next first look on the way.
  ports_.startGrip(config_.open, "open for the next pick");
  if (home_tool_)
    ports_.moveTool(*home_tool_, 0, "home");
  else
    ports_.moveJoints(config_.q_observe, 0, "home");
}

// The final look, from final_look_height above the target where the arm reaches that (2 cm
// lower each time it cannot), else from the retreat. The retreat goes straight up to that
// height when it can: one move, not a retreat and a planned one.
void PickPlaceSequence::verify(const Eigen::Isometry3d& place, const Eigen::Vector3d& target, double yaw,
                               SequenceResult* r) {
  ports_.feedback("verify", "looking at the target");
  const double above = above_place_, highest = std::max(config_.final_look_height, above);
  const auto retreat = [&](double h) { ports_.moveLine(backOff(place, h), "retreat to the final look"); };
  if (std::isnan(firstHeightReached(highest, above + 0.005, "verify", retreat))) {
    ports_.moveLine(backOff(place, above), "retreat");
    const auto planned = [&](double h) { ports_.moveTool(backOff(place, h), 0, "to the final look"); };
    firstHeightReached(highest, above + 0.005, "verify", planned, true);
  }
  // The cube nearest the target: others put down before it may be in view too.
  const ObjectFace face = look("final look", {}, &target);
  seen_placed_ = face.centre();
  r->verified_err = (seen_placed_ - target).norm();
  if (r->verified_err > config_.verify_tolerance)
    throw TaskFailure(Outcome::kPlacedOffTarget,
                      format("final look: the cube is %.1f mm from the target (tolerance %.1f mm)",
                             r->verified_err * 1e3, config_.verify_tolerance * 1e3));
  // The top face seen from above is the grasped one, its dot fixing its x axis.
  const double turned = std::abs(std::remainder(faceYaw(face.pose) - yaw, 2 * M_PI));
  if (turned > config_.verify_yaw_tolerance)
    throw TaskFailure(
        Outcome::kPlacedOffTarget,
        format("final look: the cube is turned %.1f deg from the yaw asked (tolerance %.1f deg)",
               turned * 180 / M_PI, config_.verify_yaw_tolerance * 180 / M_PI));
  // The cubes this goal put down beside it, where the frame shows one near its target (a
  // target out of view, or a cube knocked far, is not judged), are still where they were.
  if (!placed_) return;
  const std::vector<ObjectFace> seen = ports_.facesSeen();
  for (size_t i = 0; i < placed_->size(); ++i) {
    const Eigen::Vector3d& p = (*placed_)[i];
    if ((p - target).norm() > config_.crowded) continue;
    const ObjectFace* nearest = nullptr;
    double d = 1e9;
    for (const auto& f : seen) {
      const double df = (f.centre() - p).norm();
      if (df < d) d = df, nearest = &f;
    }
    if (!nearest || d > 3 * config_.verify_tolerance) continue;
    const double off = (p - target).norm() * 1e3;
    if (d > config_.verify_tolerance)
      throw TaskFailure(
          Outcome::kPlacedOffTarget,
          format("final look: the cube put down %.0f mm from this one is %.1f mm off its target", off,
                 d * 1e3));
    // Cubes of one goal share its yaw (the cube under an onto_cube goal has its own); a face
    // seen from above is the one that was grasped.
    if (i < found_below_) continue;
    const double turn = std::abs(std::remainder(faceYaw(nearest->pose) - yaw, 2 * M_PI));
    if (-nearest->pose.linear().col(2).z() > 0.9 && turn > config_.verify_yaw_tolerance)
      throw TaskFailure(Outcome::kPlacedOffTarget,
                        format("final look: the cube put down %.0f mm from this one is turned %.1f deg", off,
                               turn * 180 / M_PI));
  }
}

double PickPlaceSequence::firstHeightReached(double highest, double above, const std::string& state,
                                             const std::function<void(double)>& move,
                                             bool arm_failure_lowers) {
  for (double h = highest; h > above; h -= 0.02) {
    try {
      move(h);
      return h;
    } catch (const ArmFailure& f) {
      if (!arm_failure_lowers) throw;
      ports_.feedback(state, std::string(f.what()) + "; trying 2 cm lower");
    } catch (const TaskFailure& f) {
      ports_.feedback(state, std::string(f.what()) + "; trying 2 cm lower");
    }
  }
  return std::nan("");
}

// One grasp attempt from the cube's top face seen last: pre-grasp, look from above, IBVS,
// look again, straight approach, close.
ObjectFace PickPlaceSequence::pickOnce(ObjectFace face, const PlaceGeometry& place, SequenceResult* r) {
  const Eigen::Isometry3d grasp_seen = chooseGrasp(face, place);
  ports_.feedback("plan_pregrasp", format("to %.0f cm above the face", config_.pregrasp_distance * 100));
  const auto toPregrasp = [&](double h) {
    if (!approach_branch_) return ports_.moveTool(backOff(grasp_seen, h), 0, "pre-grasp");
    // As joints, on the branch whose approach the grasp's choice found clear of the scene.
    const double offset = graspOffset(face);
    const auto line = backingOff(tool_, backOff(grasp_seen, offset), *approach_branch_, h - offset);
    if (line.back().first < h - offset - 0.005)
      throw TaskFailure(Outcome::kPregraspUnreachable,
                        format("pre-grasp: the arm's branch clear of the scene leaves IK %.0f cm ",
                               (line.back().first + offset) * 100) +
                            "above the face");
    ports_.moveJoints(line.back().second, 0, "pre-grasp");
  };
  const double lowest = std::min(config_.lowest_pregrasp, config_.pregrasp_distance);
  // The lowest is tried last on its own, so its refusal is the goal's.
  double above = firstHeightReached(config_.pregrasp_distance, lowest + 1e-6, "plan_pregrasp", toPregrasp);
  if (std::isnan(above)) {
    above = lowest;
    toPregrasp(above);
  }
  // From above, the top face with its dot: the servo's target is built on it. Every look of
  // one pick is of the cube nearest where the last one saw it: with neighbours in view,
  // perception's largest face may be another cube's.
  // The face seen is the one approached, whose normal the tool's axis follows (a cube
  // leaning on a wall has its top face tilted): not a side face.
  Eigen::Vector3d centre = face.centre();
  const Eigen::Vector3d approached = face.pose.linear().col(2);
  face = look("look from the pre-grasp", {}, &centre);
  const double cos_seen = face.pose.linear().col(2).dot(approached);
  if (cos_seen < config_.top_face_min_cos)
    throw RetryableFailure(
        format("from the pre-grasp, the face seen is not the top one (its normal %.0f deg ",
               std::acos(std::clamp(cos_seen, -1.0, 1.0)) * 180 / M_PI) +
        "from the one approached)");
  // The dot fixes the face's x axis, and with it which grasp suits the place: when that is
  // another quarter turn of the wrist, turn by a planned move (IBVS is for small
  // corrections; a large turn about the optical axis makes it retreat).
  const double opened = opening_;
  const Eigen::Isometry3d pregrasp = backOff(chooseGrasp(face, place), above);
  if (opening_ > opened + 1e-6)
    ports_.grip(opening_, format("open to the grasp's width and %.0f mm", config_.narrow_open * 1e3));
  const Eigen::Isometry3d tool_now = tool_.tipPose(ports_.joints());
  if (Eigen::AngleAxisd(tool_now.linear().transpose() * pregrasp.linear()).angle() > 20 * M_PI / 180) {
    ports_.feedback("plan_pregrasp", "turning the wrist to the grasp that suits the place");
    ports_.moveTool(pregrasp, 0, "pre-grasp turn");
  }
  ports_.feedback(
      "servo", face.grip_height >= 0 ? "second look: PBVS on the part's tracked model" : "IBVS second look");
  const ServoOutcome servoed = ports_.servo(face, pregrasp);
  r->ibvs_final_rms_px = servoed.final_rms_px;
  r->ibvs_iterations = servoed.iterations;
  // A servo that did not move the arm leaves the look from the pre-grasp as good as a new one.
  centre = face.centre();
  if (servoed.moved) face = look("second look", {}, &centre);
  const Eigen::Isometry3d grasp = tiltedGrasp(
      graspToolPose(face, tool_.tipPose(ports_.joints()).linear().col(0), wide_grasp_), grasp_tilt_, face);
  ports_.feedback("grasp", "approach and close");
  try {
    ports_.moveLine(backOff(grasp, graspOffset(face)), "approach");
  } catch (const ArmFailure&) {
    throw;
  } catch (const TaskFailure& f) {
    // A refused plan (the line out of IK from where the servo left the arm, seen in the
    // all_cubes rostest): from above the cube again, the pre-grasp is planned afresh.
    throw RetryableFailure(f.what(), f.outcome);
  }
  // The face in the tool frame, with what it knows of the object (a part's reach, its kind
  // and pose); its world-frame shapes do not move with the tool.
  ObjectFace held = face;
  held.pose = grasp.inverse() * face.pose;
  held.part_pose = grasp.inverse() * face.part_pose;
  held.exact.reset();
  held.heights.clear();
  ports_.closingOn(HeldObject{held, picked_, grasp_width_});
  if (!ports_.grip(0.0, "close")) throw RetryableFailure("grasp: the gripper closed on nothing");
  return held;
}

Eigen::Vector3d PickPlaceSequence::cubeSeenNear(const Eigen::Vector3d& point) {
  ports_.feedback("observe", "to q_ob, to find the cube to put this one on");
  toObserve();
  const Eigen::Vector3d flat(point.x(), point.y(), 0);
  double best = 1e9;
  Eigen::Vector3d below = Eigen::Vector3d::Zero();
  ports_.detect("the cube to put it on", {}, &point);
  for (const auto& f : ports_.facesSeen()) {
    const Eigen::Vector3d c = f.centre();
    const double d = (Eigen::Vector3d(c.x(), c.y(), 0) - flat).norm();
    if (d < best) best = d, below = c;
  }
  if (best > SequenceGoal::kOntoCubeRadius)
    throw TaskFailure(Outcome::kNoObjectSeen, format("onto_cube: no cube seen within %.0f mm of (%.3f, ",
                                                     SequenceGoal::kOntoCubeRadius * 1e3, point.x()) +
                                                  format("%.3f) in x and y", point.y()));
  ports_.feedback("detect", format("putting it on the cube at (%.3f, %.3f, ", below.x(), below.y()) +
                                format("%.3f)", below.z()));
  return below;
}

// After a failed attempt: open, straight back up, and look for the cube from there (from
// q_ob when it is not in view).
ObjectFace PickPlaceSequence::recover(const std::string& why, int attempt,
                                      const Eigen::Vector3d& last_centre) {
  ports_.feedback("recover", "attempt " + std::to_string(attempt) + " failed (" + why + "); backing off");
  ports_.grip(opening_, "open");
  const Eigen::Isometry3d tool = tool_.tipPose(ports_.joints());
  try {
    ports_.moveLine(backOff(tool, std::max(0.0, config_.pregrasp_distance - 0.02)), "back off");
  } catch (const TaskFailure&) {
    ports_.moveJoints(config_.q_observe, 0, "back off to q_ob");
  }
  try {
    return topFace(look("look after backing off", {}, &last_centre));
  } catch (const TaskFailure&) {
    ports_.moveJoints(config_.q_observe, 0, "back to q_ob");
    return topFace(look("look again from q_ob", {}, &last_centre));
  }
}

}  // namespace vpp_task
