// The sequence's choices of what to pick and how: the grasp of a face for its place, the
// object among those seen that some grasp takes without touching its neighbours, a spot
// on the table to put an object down to grasp it anew, and a target standing on an object.
#include <algorithm>
#include <cmath>

#include "format.h"
#include "vpp_task/grasp.h"
#include "vpp_task/sequence.h"

namespace vpp_task {

namespace {

// Two faces of one object: centres closer than half the smaller's least side.
bool sameObject(const ObjectFace& a, const ObjectFace& b) {
  return (a.centre() - b.centre()).norm() <= 0.5 * std::min(a.size.minCoeff(), b.size.minCoeff());
}

// Within 3 cm of where a cube of this goal was put down.
bool putDownAt(const std::vector<Eigen::Vector3d>& placed, const Eigen::Vector3d& c) {
  return std::any_of(placed.begin(), placed.end(),
                     [&](const Eigen::Vector3d& p) { return (c - p).norm() < 0.03; });
}

// m from an object's centre: the fixtures the grasps keep clear of, as far as the open
// fingers' outer faces reach (a cube's half side, 5 mm, and a 10 mm finger) and a margin.
constexpr double kFixtureReach = 0.07;

// The scene's obstacles within `reach` of `centre`, each box cut to the box of half-size
// `reach` about it (in the box's own axes) and, standing upright, to no higher than `cut`:
// what the fingers pass beside at a pick, not the whole table or shelf that a link far above
// the pick may pass near.
void addFixturesNear(const vpp_world::SceneSpec& scene, const Eigen::Vector3d& centre, double reach,
                     double cut, std::vector<vpp_motion::Solid>* solids, std::vector<std::string>* names) {
  for (const vpp_world::Primitive& p : scene.obstacles) {
    if (p.type == vpp_world::Primitive::Type::kBox) {
      const Eigen::Vector3d c = p.pose.inverse() * centre, half = p.box_size / 2;
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(reach);
      Eigen::Vector3d lo = (-half).cwiseMax(c - r), hi = half.cwiseMin(c + r);
      if (p.pose.linear()(2, 2) > 1 - 1e-9) hi.z() = std::min(hi.z(), cut - p.pose.translation().z());
      if ((hi - lo).minCoeff() <= 0) continue;
      solids->push_back(vpp_motion::makeBox(p.pose * Eigen::Translation3d(0.5 * (lo + hi)), hi - lo));
    } else {
      const vpp_motion::Solid cylinder = vpp_motion::makeCylinder(p.pose, p.radius, p.length);
      if (vpp_motion::pointSolidDistance(centre, cylinder) > reach) continue;
      solids->push_back(cylinder);
    }
    names->push_back(p.name);
  }
}

// A grasp refusal that another object in view, or the same one later, may not meet.
bool isBlocked(Outcome o) {
  return o == Outcome::kBlockedByNeighbour || o == Outcome::kBlockedByFixture ||
         o == Outcome::kPregraspUnreachable;
}

}  // namespace

using detail::format;

std::optional<Eigen::Vector3d> PickPlaceSequence::stagingSpot(const std::vector<Eigen::Vector3d>& taken,
                                                              const Eigen::Vector3d& from) const {
  const auto region = config_.scene.spawn_regions.find("table");
  if (region == config_.scene.spawn_regions.end()) return std::nullopt;
  const auto& r = region->second;
  constexpr int kSteps = 4;  // spots along x and along y
  std::optional<Eigen::Vector3d> best;
  for (int i = 0; i < kSteps; ++i)
    for (int j = 0; j < kSteps; ++j) {
      const Eigen::Vector3d spot(r.x_min + (r.x_max - r.x_min) * (i + 0.5) / kSteps,
                                 r.y_min + (r.y_max - r.y_min) * (j + 0.5) / kSteps, r.z);
      bool free = true;
      for (const auto& t : taken) free = free && (t - spot).head<2>().norm() >= kStagingClearance;
      if (free && (!best || (spot - from).head<2>().norm() < (*best - from).head<2>().norm())) best = spot;
    }
  return best;
}

bool PickPlaceSequence::reachesFrom(const ObjectFace& top, const Eigen::Vector3d& spot, double lying_yaw,
                                    const Eigen::Vector3d& target, double yaw) const {
  Eigen::Isometry3d body{
      Eigen::Translation3d(spot + Eigen::Vector3d(0, 0, 0.5 * (top.size.z() - config_.edge)))};
  body.rotate(Eigen::AngleAxisd(lying_yaw, Eigen::Vector3d::UnitZ()));
  const ObjectFace there = topFace(objectAt(body, top.size));
  // The grasp choice itself, with no finger check and none of this sequence's state or
  // feedback: the object is not there yet.
  return vpp_task::chooseGrasp(tool_, there, graspOffset(there), placeGeometry(target, yaw, there),
                               Eigen::Vector3d::UnitX(), config_.q_observe, FingerCheck{}, false,
                               config_.move_acceleration, config_.grasp_tilts)
      .ok;
}

PlaceGeometry PickPlaceSequence::placeGeometry(const Eigen::Vector3d& target, double yaw,
                                               const ObjectFace& top) const {
  PlaceGeometry p;
  p.target = target + Eigen::Vector3d(0, 0, 0.5 * (top.size.z() - config_.edge));
  p.yaw = yaw;
  p.tool_offset = graspOffset(top) + config_.put_down_clearance;
  p.above = above_place_;
  return p;
}

// The grasp of `face` for the place, or a failure when none reaches both (or none of those
// that do keeps its fingers off the neighbours). A box is grasped across its narrower side;
// across its wider one only when no narrower grasp will do and that side, with the
// release's opening beyond it, fits the stroke. Sets the fingers' opening for the approach.
Eigen::Isometry3d PickPlaceSequence::chooseGrasp(const ObjectFace& top, const PlaceGeometry& place) {
  // The open fingers pass 1 mm a side at the least (the poses are within 1 mm).
  if (top.graspWidth() + 0.002 > config_.open)
    throw TaskFailure(Outcome::kTooWide,
                      format("the object is %.0f mm across its narrower side: ", top.graspWidth() * 1e3) +
                          format("wider than the gripper opens (%.0f mm)", config_.open * 1e3));
  GraspChoice narrow;
  for (const bool wide : {false, true}) {
    const double width = wide ? top.size.head<2>().maxCoeff() : top.graspWidth();
    if (wide && (width - top.graspWidth() < 1e-6 || width + config_.release_open > config_.open)) break;
    const double opening = std::min(config_.open, width + config_.narrow_open);
    FingerCheck fingers;
    fingers.model = fingers_ && !finger_sets_.empty() ? fingers_ : nullptr;
    fingers.sets = finger_sets_;
    fingers.pick_opening = opening;
    fingers.place_opening = releaseOpening(width);
    fingers.approach = top.size.z() + config_.narrow_open;
    fingers.pregrasp = std::min(config_.lowest_pregrasp, config_.pregrasp_distance) - graspOffset(top);
    fingers.pregrasp_clearance = config_.planned_margin;
    const auto c = vpp_task::chooseGrasp(tool_, top, graspOffset(top), place,
                                         tool_.tipPose(ports_.joints()).linear().col(0), config_.q_observe,
                                         fingers, wide, config_.move_acceleration, config_.grasp_tilts);
    if (!wide) narrow = c;
    if (c.ok) {
      if (wide) ports_.feedback("detect", "no grasp across the narrower side will do: across the wider one");
      if (std::abs(c.tilt) > 1e-9)
        ports_.feedback("detect", format("no grasp from straight above will do: one tilted %.0f deg",
                                         std::abs(c.tilt) * 180 / M_PI));
      wide_grasp_ = wide;
      grasp_tilt_ = c.tilt;
      if (c.other_branch || std::abs(c.tilt) > 1e-9)
        approach_branch_ = c.pick_q;
      else
        approach_branch_.reset();
      grasp_width_ = width;
      put_down_seed_ = c.place.to;
      opening_ = opening;
      return c.grasp;
    }
  }
  if (narrow.blocked > 0)
    throw TaskFailure(outcomeOf(narrow.blocked_kind),
                      "no grasp of the cube clears its neighbours and fixtures (" +
                          std::to_string(narrow.blocked) + " reach the place; " + narrow.blocked_by + ")");
  throw TaskFailure(Outcome::kOutOfReach,
                    "the place target is out of reach (no grasp of the cube reaches it)");
}

ObjectFace PickPlaceSequence::chooseCube(const ObjectFace& chosen, const std::vector<Eigen::Vector3d>& placed,
                                         const Eigen::Vector3d& target, double yaw, bool named_cube) {
  const double e = config_.edge;
  // Perception's choice first, then the other objects not put down, largest first.
  std::vector<ObjectFace> candidates{chosen}, seen = ports_.facesSeen();
  const auto putDown = [&](const Eigen::Vector3d& c) { return putDownAt(placed, c); };
  const auto same = sameObject;
  for (const auto& f : seen)
    if (!named_cube && !same(f, chosen) && !putDown(f.centre())) candidates.push_back(f);
  std::string blocked, detail;  // the first object left with a neighbour or fixture in the way, and why
  Outcome blocked_outcome = Outcome::kBlockedByNeighbour;
  std::string unreachable;  // the first failure of an object whose grasps do not reach
  Outcome unreachable_outcome = Outcome::kOutOfReach;
  bool unreachable_first = false;  // that object is perception's choice
  for (const auto& face : candidates) {
    const Eigen::Vector3d centre = face.centre();
    // The cubes put down are obstacles where this goal put them (its yaw), the others where
    // they are seen.
    std::vector<ObjectFace> others;
    for (const auto& p : placed) {
      Eigen::Isometry3d cube{Eigen::Translation3d(p)};
      cube.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      others.push_back(objectAt(cube, Eigen::Vector3d::Constant(e)));
    }
    for (const auto& f : seen) {
      const Eigen::Vector3d c = f.centre();
      if (same(f, face) || putDown(c)) continue;
      others.push_back(f);
      // Face to face (surely, for boxes): centres their half least sides apart, within what
      // the poses' errors allow.
      if ((c - centre).norm() < 0.5 * (f.size.minCoeff() + face.size.minCoeff()) + 0.003)
        ports_.feedback("detect", format("the object at (%.3f, %.3f) touches ", centre.x(), centre.y()) +
                                      format("the one at (%.3f, %.3f)", c.x(), c.y()));
    }
    ports_.setObstacles(others);
    const ObjectFace top = topFace(face);
    if (fingers_) {
      // The neighbours, and the fixtures beside the object up to its centre, keep
      // finger_clearance: the straight approach is planned at no margin, and lifting a cube
      // that lies against a wall drags a finger along it; the pads reach 10 mm below the
      // centre, the gripper's body is 25 mm above it. The fixtures whole keep
      // fixture_clearance: the body passes over a wall's top. Nothing of the robot is in the
      // scene on the approach from the lowest pre-grasp: a forearm that meets the shelf there
      // leaves the motion node no pre-grasp to plan to.
      ObstacleSet beside{{}, {}, config_.finger_clearance}, whole{{}, {}, config_.fixture_clearance},
          scene{{}, {}, 0.0, true};
      for (const auto& o : others) {
        Eigen::Isometry3d box = o.pose;
        box.translation() = o.centre();
        beside.solids.push_back(vpp_motion::makeBox(box, o.size));
        beside.solids.back().exact = o.exact;
        beside.names.push_back("a neighbour");
      }
      beside.neighbours = others.size();
      addFixturesNear(config_.scene, centre, kFixtureReach, centre.z(), &beside.solids, &beside.names);
      addFixturesNear(config_.scene, centre, kFixtureReach, INFINITY, &whole.solids, &whole.names);
      addFixturesNear(config_.scene, centre, INFINITY, INFINITY, &scene.solids, &scene.names);
      finger_sets_ = {beside, whole, scene};
    }
    try {
      chooseGrasp(top, placeGeometry(target, yaw, top));
      if (!blocked.empty())
        ports_.feedback("detect", blocked + "; picking another first (" + detail + ")");
      else if (!unreachable.empty())
        ports_.feedback("detect", unreachable + "; picking another first");
      return face;
    } catch (const TaskFailure& f) {
      // Out of reach, or too wide for the gripper: the others seen are tried (this face may
      // be a second, spurious one of a cube that is not), and the goal's failure is this
      // one's when none will do either.
      if (!isBlocked(f.outcome)) {
        if (unreachable.empty()) {
          unreachable = f.what(), unreachable_outcome = f.outcome;
          unreachable_first = &face == &candidates.front();
        }
        continue;
      }
      if (blocked.empty()) {
        detail = f.what();
        blocked_outcome = f.outcome;
        blocked = format("the object at (%.3f, %.3f) has ", centre.x(), centre.y()) +
                  (f.outcome == Outcome::kPregraspUnreachable  ? "no grasp whose pre-grasp the arm reaches"
                   : f.outcome == Outcome::kBlockedByNeighbour ? "a neighbour in the way of every grasp"
                                                               : "a fixture in the way of every grasp");
      }
    }
  }
  if (!unreachable.empty() && (blocked.empty() || unreachable_first))
    throw TaskFailure(unreachable_outcome,
                      candidates.size() > 1
                          ? unreachable + ", and no other object in view has a grasp that will do"
                          : unreachable);
  if (named_cube) throw TaskFailure(blocked_outcome, blocked + " (" + detail + ")");
  throw TaskFailure(blocked_outcome, blocked + ", and so has every other object in view (" + detail + ")");
}

void PickPlaceSequence::checkPlaceClear(const ObjectFace& chosen, const std::vector<Eigen::Vector3d>& placed,
                                        const Eigen::Vector3d& target, double yaw) const {
  const ObjectFace held = topFace(chosen);
  const ObjectFace there =
      objectAt(Eigen::Translation3d(target) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()), held.size);
  const double bottom = target.z() - 0.5 * config_.edge;  // the surface under the target
  for (const auto& f : ports_.facesSeen()) {
    const Eigen::Vector3d c = f.centre();
    if (sameObject(f, chosen) || putDownAt(placed, c)) continue;
    if (c.z() + 0.5 * topFace(f).size.z() < bottom + config_.place_clearance) continue;
    const bool in_way = held.reach > 0
                            ? discCloserThan(target.head<2>(), held.reach, f, config_.place_clearance)
                            : footprintsCloserThan(there, f, config_.place_clearance);
    if (in_way)
      throw TaskFailure(
          Outcome::kPlaceOccupied,
          format("the place is not clear: the object seen at (%.3f, %.3f) stands within ", c.x(), c.y()) +
              format("%.0f mm of where the object would be put down at ", config_.place_clearance * 1e3) +
              format("(%.3f, %.3f)", target.x(), target.y()));
  }
}

void PickPlaceSequence::onSupport(Eigen::Vector3d* target, std::vector<Eigen::Vector3d>* placed,
                                  ObjectFace* chosen) {
  const double e = config_.edge;
  const std::vector<ObjectFace> seen = ports_.facesSeen();
  const ObjectFace* under = nullptr;
  for (const auto& f : seen) {
    // Its top where the bottom of a cube at the target would be (within half an edge), and
    // under it (their centres less than an edge apart in x and y).
    const Eigen::Vector3d c = f.centre();
    const double top = c.z() + 0.5 * topFace(f).size.z(), bottom = target->z() - 0.5 * e;
    if ((c - *target).head<2>().norm() < e && std::abs(top - bottom) < 0.5 * e) under = &f;
  }
  if (!under) return;
  const Eigen::Vector3d below = under->centre();
  const auto isUnder = [&](const ObjectFace& f) { return (f.centre() - below).norm() < 0.03; };
  const ObjectFace* other = nullptr;
  if (!isUnder(*chosen)) other = chosen;
  for (const auto& f : seen)
    if (!other && !isUnder(f)) other = &f;
  if (!other)
    throw TaskFailure(
        Outcome::kInvalidGoal,
        format("the target stands on the object at (%.3f, %.3f, ", below.x(), below.y()) +
            format("%.3f), the only one in view: it is not picked to be put on itself", below.z()));
  ports_.feedback("detect", format("the target stands on the object at (%.3f, %.3f, ", below.x(), below.y()) +
                                format("%.3f): putting another on it", below.z()));
  *chosen = *other;
  placed->push_back(below);
  found_below_ = placed->size();
  *target = below + Eigen::Vector3d(0, 0, 0.5 * topFace(*under).size.z() + 0.5 * e);
}

}  // namespace vpp_task
