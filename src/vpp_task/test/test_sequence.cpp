// The task's state machine on a kinematic world: the arm goes where IK puts it, the camera
// sees the cubes inside its view cone that the scene does not hide, the fingers hold a cube whose centre is
// where a grasp puts it, a released cube drops onto the surface below it. Faults are injected to drive every
// recovery and failure path; the whole system is tested by rostest (task.test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "vpp_task/grasp.h"
#include "vpp_task/sequence.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/tag_model.h"
#include "vpp_world/task_config.h"

namespace {

const vpp_motion::ArmVector kObserve = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;

class KinematicWorld : public vpp_task::TaskPorts {
 public:
  // Faults: grasps that close on nothing, servo runs that lose the cube, a cube slipping
  // out after the pre-place move, a put-down stopped short by the surface, a cube landing
  // off its spot.
  int misses = 0, losses = 0, refused_approaches = 0;
  bool servo_moves = true;   // false: the servo ends at its first frame, the arm not moved
  int detects = 0;           // detect calls
  int slips_in_transit = 0;  // the cube lands on the surface below it, or at slip_lands_at
  Eigen::Vector3d slip_lands_at = Eigen::Vector3d::Constant(NAN);
  double slip_lands_turned = NAN;  // and there, flat, turned so about z (rad)
  int wrong_looks_after_slip = 0;  // after the slip, looks that see the cube 10 cm below where it is
  int blind_looks_after_slip = 0;  // and before those, looks that would see it see none (cut by the border)
  bool stall_put_down = false;
  std::string refuse_move;                    // the next planned moves of this name fail,
  int refusals = 1;                           // this many times
  std::vector<vpp_task::HeldObject> closing;  // closingOn's, in order
  // Perception's largest face is this cube's in every look after the first while it is in
  // view (a neighbour seen larger than the cube being picked).
  int largest_in_later_looks = -1;
  Eigen::Vector3d nudge_on_release = Eigen::Vector3d::Zero();
  // The second release pushes the cube released first by this much (a neighbour knocked).
  Eigen::Vector3d nudge_first_on_second_release = Eigen::Vector3d::Zero();

  std::vector<Eigen::Isometry3d> cubes;      // centre poses, world
  std::vector<Eigen::Vector3d> sizes;        // along the body axes; cubes past its end are marked cubes
  std::vector<Eigen::Isometry3d> obstacles;  // the last setObstacles' centres
  Eigen::Isometry3d grasped_with = Eigen::Isometry3d::Identity();  // the tool at the last close
  vpp_motion::ArmVector grasped_q{};                               // and the arm
  std::vector<double> openings;                                    // every grip's and startGrip's, in order
  std::vector<double> started;                                     // startGrip's
  double released_at = -1;  // the opening of the last grip that let go of a cube
  std::vector<std::string> moves, states;
  std::vector<Eigen::Isometry3d> tool_after;  // the tool after each of `moves`
  int stops = 0;
  vpp_motion::ArmVector q = kObserve;

  KinematicWorld() {
    for (const auto& [name, p] : scene.places) surfaces.push_back(p.z());
    surfaces.push_back(scene.spawn_regions.at("table").z);
    surfaces.push_back(cube.edge / 2);  // the floor
  }

  vpp_motion::ArmVector joints() override { return q; }
  void moveJoints(const vpp_motion::ArmVector& goal, double, const std::string& what) override {
    if (what == refuse_move) {
      if (--refusals <= 0) refuse_move.clear();
      throw vpp_task::PlanFailure(what + ": planning failed (-5): no plan in the time allowed", -5);
    }
    q = goal;
    moved(what);
  }
  void moveTool(const Eigen::Isometry3d& pose, double, const std::string& what) override {
    reach(pose, what);
  }
  void moveLine(const Eigen::Isometry3d& pose, const std::string& what) override {
    if (what == "approach" && refused_approaches > 0) {
      --refused_approaches;
      throw vpp_task::PlanFailure(what + ": planning failed (-6): no IK within the limits at 55% of the line",
                                  -6);
    }
    if (stall_put_down && what == "put down") {
      reach(vpp_task::backOff(pose, 0.001), what);
      throw vpp_task::ArmFailure(what + ": final error exceeds the goal tolerance",
                                 vpp_task::ArmFailure::kGoalToleranceViolated);
    }
    reach(pose, what);
  }
  void startGrip(double opening, const std::string& what) override {
    if (held >= 0) throw std::logic_error(what + ": startGrip while holding a cube");
    started.push_back(opening);
    openings.push_back(opening);
  }
  bool grip(double opening, const std::string&) override {
    const Eigen::Isometry3d t = tool.tipPose(q);
    openings.push_back(opening);
    // The sequence closes to 0; any wider command opens (a held object falls out).
    if (opening < 0.005) grasped_with = t, grasped_q = q;
    if (opening >= 0.005) {
      if (held >= 0) {
        released_at = opening;
        cubes[held].translation() += nudge_on_release;
        land(&cubes[held]);
        if (++releases == 1) first_released = held;
        if (releases == 2) cubes[first_released].translation() += nudge_first_on_second_release;
      }
      held = -1;
      return false;
    }
    if (misses > 0) return --misses, false;
    for (size_t i = 0; i < cubes.size(); ++i) {
      const Eigen::Vector3d p = t.inverse() * cubes[i].translation();  // the cube in the tool frame
      // The fingers (closing along the tool's y) span a side within the 85 mm stroke.
      const Eigen::Vector3d span = (cubes[i].linear().transpose() * t.linear().col(1)).cwiseAbs();
      if (span.dot(sizeOf(i)) > 0.085) continue;
      // The pads (20 mm either side of the tool point along the approach) overlap the object
      // by 10 mm or more, and the palm (20 mm back) stays 3 mm clear of its top.
      const double h = (cubes[i].linear().transpose() * t.linear().col(2)).cwiseAbs().dot(sizeOf(i));
      const double overlap = std::min(0.02, p.z() + h / 2) - std::max(-0.02, p.z() - h / 2);
      if (std::hypot(p.x(), p.y()) < 0.003 && overlap >= 0.01 && p.z() - h / 2 >= -0.02 + 0.003) {
        held = static_cast<int>(i);
        held_in_tool = t.inverse() * cubes[i];
        return true;
      }
    }
    return false;
  }
  bool holding() override { return held >= 0; }
  void closingOn(const vpp_task::HeldObject& object) override { closing.push_back(object); }
  int heldCube() const { return held; }
  std::vector<vpp_task::ObjectFace> facesSeen() override {
    std::vector<vpp_task::ObjectFace> out;
    const Eigen::Isometry3d cam = camera.tipPose(q);
    for (size_t i = 0; i < cubes.size(); ++i) {
      const Eigen::Vector3d in_cam = cam.inverse() * cubes[i].translation();
      if (static_cast<int>(i) == held || in_cam.z() < 0.05 ||
          std::atan2(in_cam.head<2>().norm(), in_cam.z()) > 30 * M_PI / 180 || hidden(cam, i))
        continue;
      out.push_back(topOf(i));
    }
    return out;
  }
  void setObstacles(const std::vector<vpp_task::ObjectFace>& objects) override {
    obstacles.clear();
    for (const auto& o : objects) {
      Eigen::Isometry3d c = o.pose;
      c.translation() = o.centre();
      obstacles.push_back(c);
    }
  }
  vpp_task::ObjectFace detect(const std::string&, const std::vector<Eigen::Vector3d>& placed,
                              const Eigen::Vector3d* near) override {
    const Eigen::Isometry3d cam = camera.tipPose(q);
    ++detects;
    const bool later_look = looks++ > 0;
    int best = -1;
    double best_d = 1e9;
    for (size_t i = 0; i < cubes.size(); ++i) {
      if (static_cast<int>(i) == held) continue;
      const Eigen::Vector3d c = cubes[i].translation(), in_cam = cam.inverse() * c;
      if (in_cam.z() < 0.05 || std::atan2(in_cam.head<2>().norm(), in_cam.z()) > 30 * M_PI / 180 ||
          hidden(cam, i))
        continue;
      bool was_placed = false;
      for (const auto& p : placed) was_placed = was_placed || (p - c).norm() < 0.03;
      if (was_placed) continue;
      double d = near ? (c - *near).norm() : in_cam.norm();  // the nearest looks largest
      if (!near && later_look && static_cast<int>(i) == largest_in_later_looks) d = -1;
      if (d < best_d) best_d = d, best = static_cast<int>(i);
    }
    if (best < 0 || (blind_looks > 0 && later_look && --blind_looks >= 0))
      throw vpp_task::NoObjectSeen("no cube seen in three frames (no_cube)");
    vpp_task::ObjectFace face = topOf(best);
    if (wrong_looks > 0) --wrong_looks, face.pose.translation().z() -= 0.1;
    return face;
  }
  vpp_task::ServoOutcome servo(const vpp_task::ObjectFace&, const Eigen::Isometry3d& pregrasp) override {
    if (losses > 0) {
      --losses;
      throw vpp_task::RetryableFailure("servo: the cube was lost from view");
    }
    if (!servo_moves) return {0.3, 1, false};  // the look before it was within the goal
    reach(pregrasp, "servo");                  // an ideal servo
    return {0.3, 40};
  }
  void stop() override { ++stops; }
  void feedback(const std::string& state, const std::string& message) override {
    states.push_back(state + ": " + message);
  }

  Eigen::Vector3d sizeOf(size_t i) const {
    return i < sizes.size() ? sizes[i] : Eigen::Vector3d::Constant(cube.edge);
  }
  // Cube i's top face (it lies on its -z face): a marked cube's by its dot, a box's by the
  // tag frame's convention.
  vpp_task::ObjectFace topOf(size_t i) const {
    if (i >= sizes.size())
      return {cubes[i] * vpp_world::faceFrame(cube, vpp_world::CubeFace::kPosZ), sizeOf(i)};
    const Eigen::Vector3d e = vpp_world::faceExtents(sizes[i], vpp_world::CubeFace::kPosZ);
    return {cubes[i] * vpp_world::objectTagFrame(sizes[i], vpp_world::CubeFace::kPosZ) *
                vpp_world::faceInTagFrame(e),
            e};
  }

  // The scene hides cube i's top face from the camera (its centre, 1 mm above it).
  bool hidden(const Eigen::Isometry3d& cam, size_t i) const {
    const vpp_task::ObjectFace face = topOf(i);  // its frame's z points into the cube
    const Eigen::Vector3d top = face.pose * Eigen::Vector3d(face.size.x() / 2, face.size.y() / 2, -0.001);
    return !scene.hiding(cam.translation(), top).empty();
  }

  bool said(const std::string& text) const {
    for (const auto& s : states)
      if (s.find(text) != std::string::npos) return true;
    return false;
  }

  vpp_motion::Kinematics tool{VPP_URDF, "tool"}, camera{VPP_URDF, "camera_optical"};
  vpp_world::CubeSpec cube = vpp_world::loadCubeSpec(std::string(VPP_CONFIG_DIR) + "/cube.yaml");
  vpp_world::SceneSpec scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");

 private:
  void reach(const Eigen::Isometry3d& pose, const std::string& what) {
    std::mt19937 rng(1);
    const auto r = tool.solveIk(pose, q, {}, &rng);
    if (!r.ok) throw vpp_task::PlanFailure(what + ": planning failed (-4): no IK solution", -4);
    q = r.q;
    moved(what);
  }
  void moved(const std::string& what) {
    moves.push_back(what);
    tool_after.push_back(tool.tipPose(q));
    if (held >= 0) cubes[held] = tool.tipPose(q) * held_in_tool;
    if (slips_in_transit > 0 && what == "pre-place" && held >= 0) {
      --slips_in_transit;
      wrong_looks = wrong_looks_after_slip;
      blind_looks = blind_looks_after_slip;
      if (slip_lands_at.allFinite()) cubes[held].translation() = slip_lands_at;
      if (std::isfinite(slip_lands_turned))
        cubes[held].linear() =
            Eigen::AngleAxisd(slip_lands_turned, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      land(&cubes[held]);
      held = -1;
    }
  }
  void land(Eigen::Isometry3d* c) const {
    // The height a cube's centre rests at; a box's is lower or higher by half the difference.
    const double raise = 0.5 * (sizeOf(c - cubes.data()).z() - cube.edge);
    double rest = -1e9;  // the highest surface under it, a cube's top among them
    for (double z : surfaces)
      if (z + raise <= c->translation().z() + 1e-6) rest = std::max(rest, z + raise);
    for (const auto& other : cubes) {
      const Eigen::Vector3d d = c->translation() - other.translation();
      if (&other != c && d.head<2>().norm() < 0.8 * cube.edge && d.z() > 0.5 * cube.edge)
        rest = std::max(rest, other.translation().z() + cube.edge);
    }
    c->translation().z() = rest;
  }

  std::vector<double> surfaces;  // heights a cube's centre rests at
  int held = -1, looks = 0, releases = 0, first_released = -1, wrong_looks = 0, blind_looks = 0;
  Eigen::Isometry3d held_in_tool = Eigen::Isometry3d::Identity();
};

struct Sequence : ::testing::Test {
  KinematicWorld world;
  vpp_task::SequenceConfig config;

  Sequence() {
    config.q_observe = kObserve;
    config.edge = world.cube.edge;
    config.camera_in_tool = world.tool.tipPose(kObserve).inverse() * world.camera.tipPose(kObserve);
    config.scene = world.scene;
  }

  void addCube(double x, double y, double yaw) {
    Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
    c.translation() = Eigen::Vector3d(x, y, world.scene.spawn_regions.at("table").z);
    c.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    world.cubes.push_back(c);
  }

  vpp_task::SequenceResult run(const vpp_task::SequenceGoal& goal) {
    return vpp_task::PickPlaceSequence(world.tool, config, world).run(goal);
  }

  // With the grasps checked on the robot's own collision model against the cubes seen.
  vpp_task::SequenceResult runWithFingers(const vpp_task::SequenceGoal& goal) {
    vpp_motion::CollisionModel fingers(world.tool, VPP_URDF, vpp_world::SceneSpec{});
    return vpp_task::PickPlaceSequence(world.tool, config, world, &fingers).run(goal);
  }

  // The cube picked at (0.50, 0) slips out on the way to the shelf and lands on the floor
  // beside it, 0.99 m out (out of the view from above the place); the first `wrong_looks` looks after the
  // slip see it wrongly. The grasps are checked against the scene.
  vpp_task::SequenceResult slipOntoTheFloorBesideTheShelf(int wrong_looks = 0) {
    addCube(0.50, 0.0, 0.0);
    world.slips_in_transit = 1;
    world.slip_lands_at = Eigen::Vector3d(0.70, 0.70, 0.04);
    world.wrong_looks_after_slip = wrong_looks;
    return runWithFingers(goalAt("shelf", 0));
  }

  // The cube picked at (0.50, 0) for `place` slips out on the way and lands at `at` (on the
  // surface below it), turned `turned` about z (NaN: as it was held); the grasps are checked
  // against the scene.
  vpp_task::SequenceResult slipOnTheWayTo(const std::string& place, const Eigen::Vector3d& at, double turned,
                                          double yaw) {
    addCube(0.50, 0.0, 0.0);
    world.slips_in_transit = 1;
    world.slip_lands_at = at;
    world.slip_lands_turned = turned;
    return runWithFingers(goalAt(place, yaw));
  }

  // The cube picked at (0.50, 0) for the bowl slips out over it and lands in it (or on the
  // floor) at (x, y), turned `turned` about z (NaN: as it was held).
  vpp_task::SequenceResult slipIntoTheBowl(double x, double y, double turned, double yaw,
                                           bool floor = false) {
    const double z = floor ? 0.5 * world.cube.edge : world.scene.places.at("bowl").z();
    return slipOnTheWayTo("bowl", Eigen::Vector3d(x, y, z + 0.001), turned, yaw);
  }

  // The cube lands 2 mm from the bowl's wall on the `radial` side of its centre; picked
  // again, it goes to the bowl's centre.
  void graspAgainstTheBowlsWall(const Eigen::Vector3d& radial) {
    const Eigen::Vector3d bowl = world.scene.places.at("bowl");
    const double gap = 0.09 - 0.5 * world.cube.edge - 0.002;  // the bowl's inner radius: scene.yaml
    const Eigen::Vector3d at = bowl + gap * radial;
    const auto r = slipIntoTheBowl(at.x(), at.y(), NAN, 0);
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_EQ(r.drops, 1);
    EXPECT_LT(std::abs(world.grasped_with.linear().col(1).dot(radial)), 0.2)
        << "the fingers close across the wall";
    EXPECT_LT((world.cubes[0].translation() - bowl).norm(), 1e-5);
  }

  vpp_task::SequenceGoal goalAt(const std::string& region, double yaw) const {
    vpp_task::SequenceGoal g;
    g.target = world.scene.places.at(region);
    g.yaw = yaw;
    const auto approach = world.scene.place_approach.find(region);  // as task_node does
    if (approach != world.scene.place_approach.end()) g.above_place = approach->second;
    return g;
  }

  // The top face's yaw error of cube i against `yaw` (rad, modulo nothing: the dot fixes x).
  double yawError(int i, double yaw) const {
    const Eigen::Isometry3d face =
        world.cubes[i] * vpp_world::faceFrame(world.cube, vpp_world::CubeFace::kPosZ);
    return std::abs(std::remainder(vpp_task::faceYaw(face) - yaw, 2 * M_PI));
  }

  double fromObserve() const {
    double d = 0;
    for (int j = 0; j < 7; ++j) d = std::max(d, std::abs(world.q[j] - kObserve[j]));
    return d;
  }
};

}  // namespace

TEST_F(Sequence, ACubeGoesWhereAskedTurnedAsAskedAndTheArmEndsAtTheObservePose) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.45, 0.65), uy(-0.12, 0.12), uyaw(-M_PI, M_PI);
  for (const std::string region : {"table_spot", "shelf", "bowl"}) {
    world.cubes.clear();
    addCube(ux(rng), uy(rng), uyaw(rng));
    const double yaw = uyaw(rng);
    const auto r = run(goalAt(region, yaw));
    ASSERT_TRUE(r.success) << region << ": " << r.message;
    EXPECT_EQ(r.cubes_placed, 1);
    EXPECT_EQ(r.pick_attempts, 1);
    EXPECT_LT((world.cubes[0].translation() - world.scene.places.at(region)).norm(), 1e-5) << region;
    EXPECT_LT(yawError(0, yaw), 1e-5) << region;
    EXPECT_LT(r.verified_err, 1e-5);
    EXPECT_LT(fromObserve(), 1e-9);
    EXPECT_EQ(world.stops, 0);
    // Opened for the pick on the way to the pre-grasp, only the cube and narrow_open; fully for the
    // next first look on the way home.
    ASSERT_EQ(world.started.size(), 2u) << region;
    EXPECT_NEAR(world.started[0], world.cube.edge + config.narrow_open, 1e-9);
    EXPECT_EQ(world.started[1], config.open);
    world.started.clear();
    // The final look is where the retreat ends: one straight move up, no planned one after
    // (from the bowl's 24 cm approach, higher than the pre-grasp's 20 cm, the retreat's end).
    const auto moved = [&](const char* what) {
      return std::count(world.moves.begin(), world.moves.end(), std::string(what));
    };
    const bool high = region == "bowl";
    EXPECT_EQ(moved(high ? "retreat" : "retreat to the final look"), 1) << region;
    EXPECT_EQ(moved("to the final look") + moved(high ? "retreat to the final look" : "retreat"), 0)
        << region;
    // The put-down starts the place's approach height above where it ends.
    const auto at = [&](const char* what) {
      const auto it = std::find(world.moves.begin(), world.moves.end(), std::string(what));
      EXPECT_NE(it, world.moves.end()) << what;
      return world.tool_after[it - world.moves.begin()].translation();
    };
    EXPECT_NEAR((at("pre-place") - at("put down")).z(), high ? 0.24 : config.above_place, 1e-4) << region;
    world.moves.clear();
    world.tool_after.clear();
  }
}

// A cube leaning 30 deg (on a wall, say) is approached along its top face's normal: the look
// from the pre-grasp sees that face 30 deg from straight down, which is the face approached.
// It is put down flat where asked.
TEST_F(Sequence, ACubeLeaningIsApproachedAlongItsTopFaceAndPutDownFlat) {
  addCube(0.55, 0.02, 0.4);
  world.cubes[0].rotate(Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitX()));
  world.cubes[0].translation().z() += 0.01;
  const auto r = run(goalAt("table_spot", -0.2));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.pick_attempts, 1);
  EXPECT_NEAR(world.grasped_with.linear().col(2).z(), -std::cos(30 * M_PI / 180), 1e-3);
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("table_spot")).norm(), 1e-5);
  EXPECT_GT(world.cubes[0].linear().col(2).z(), 1 - 1e-9) << "flat";
  EXPECT_LT(yawError(0, -0.2), 1e-5);
}

// A servo that ended at its first frame (the pre-grasp look's) did not move the arm: that
// look is the second one, no other is taken, and the cube is placed as well.
TEST_F(Sequence, AServoThatDidNotMoveTheArmTakesNoSecondLook) {
  addCube(0.55, 0.02, 0.3);
  const auto moving = run(goalAt("table_spot", 0.5));
  ASSERT_TRUE(moving.success) << moving.message;
  const int looks_moving = world.detects;
  world.cubes.clear();
  world.detects = 0;
  addCube(0.55, 0.02, 0.3);
  world.servo_moves = false;
  const auto r = run(goalAt("table_spot", 0.5));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(world.detects, looks_moving - 1);
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("table_spot")).norm(), 1e-5);
  EXPECT_LT(yawError(0, 0.5), 1e-5);
}

// A neighbour that perception sees larger from above the cube being picked (the seed-33
// scene of the all_cubes rostest): every look of the pick stays on the cube the first look
// chose, and the neighbour is not touched.
TEST_F(Sequence, EveryLookOfOnePickIsOfTheCubeTheFirstLookChose) {
  addCube(0.55, 0.02, 0.3);
  addCube(0.55, 0.10, -0.4);  // 8 cm away: in view from the pre-grasp above the first
  const Eigen::Isometry3d neighbour = world.cubes[1];
  world.largest_in_later_looks = 1;
  const auto r = run(goalAt("shelf", 0.5));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.outcome, vpp_task::Outcome::kSucceeded);
  EXPECT_EQ(r.pick_attempts, 1);
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("shelf")).norm(), 1e-5);
  EXPECT_LT((world.cubes[1].translation() - neighbour.translation()).norm(), 1e-9) << "the neighbour moved";
}

// Beside a neighbour 62 mm away (12 mm between faces), the fingers open only narrow_open
// beyond the edge and close across the gap's direction, never into it; the neighbour is an
// obstacle of every motion of the pick.
TEST_F(Sequence, TheGraspsFingersStayOutOfTheGapToANeighbour) {
  const Eigen::Vector3d under = world.camera.tipPose(kObserve).translation();
  addCube(under.x(), under.y(), 0.0);
  addCube(under.x(), under.y() + 0.062, 0.0);
  const Eigen::Isometry3d neighbour = world.cubes[1];
  const auto r = runWithFingers(goalAt("shelf", 0.5));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("shelf")).norm(), 1e-5);
  EXPECT_LT((world.cubes[1].translation() - neighbour.translation()).norm(), 1e-9);
  EXPECT_LT(std::abs(world.grasped_with.linear().col(1).y()), 0.2) << "the fingers close across y";
  // The last opening before the close is the edge and narrow_open, not the full 85 mm.
  const auto close = std::find(world.openings.begin(), world.openings.end(), 0.0);
  ASSERT_TRUE(close != world.openings.begin() && close != world.openings.end());
  EXPECT_NEAR(*(close - 1), world.cube.edge + config.narrow_open, 1e-9);
  ASSERT_EQ(world.obstacles.size(), 1u) << "the neighbour";
  EXPECT_LT((world.obstacles[0].translation() - neighbour.translation()).norm(), 1e-6);
}

// Two cubes face to face: the contact is reported, the fingers close across its normal and
// the neighbour stays.
TEST_F(Sequence, ACubeTouchingANeighbourIsReportedAndGraspedAcrossTheContact) {
  const Eigen::Vector3d under = world.camera.tipPose(kObserve).translation();
  addCube(under.x(), under.y(), 0.0);
  addCube(under.x(), under.y() + 0.0505, 0.0);
  const Eigen::Isometry3d neighbour = world.cubes[1];
  const auto r = runWithFingers(goalAt("shelf", 0.5));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(world.said("touches the one at")) << "the contact is reported";
  EXPECT_LT(std::abs(world.grasped_with.linear().col(1).y()), 0.2) << "the fingers close across y";
  EXPECT_LT((world.cubes[1].translation() - neighbour.translation()).norm(), 1e-9);
}

// A cube with neighbours 62 mm off along both of its axes has no grasp that clears them: a
// neighbour that has one is picked first.
TEST_F(Sequence, ACubeBlockedOnEveryAxisIsLeftAndAnotherPickedFirst) {
  const Eigen::Vector3d under = world.camera.tipPose(kObserve).translation();
  addCube(under.x(), under.y(), 0.0);          // under the camera: perception's choice
  addCube(under.x(), under.y() + 0.062, 0.0);  // beside it along y
  addCube(under.x() - 0.062, under.y(), 0.0);  // and along x
  const Eigen::Isometry3d blocked = world.cubes[0];
  const auto r = runWithFingers(goalAt("shelf", 0.5));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(world.said("has a neighbour in the way of every grasp; picking another first"));
  EXPECT_LT((world.cubes[0].translation() - blocked.translation()).norm(), 1e-9) << "left where it was";
  double nearest = 1e9;
  for (const auto& c : world.cubes)
    nearest = std::min(nearest, (c.translation() - world.scene.places.at("shelf")).norm());
  EXPECT_LT(nearest, 1e-5) << "another cube is on the shelf";
}

// Perception's choice is a box wider than the gripper opens: it is left, said so, and the
// cube beside it placed. Alone, it is the goal's failure, and nothing is moved.
TEST_F(Sequence, AnObjectWiderThanTheGripperOpensIsLeftAndAnotherPicked) {
  const Eigen::Vector3d under = world.camera.tipPose(kObserve).translation();
  addCube(under.x(), under.y(), 0.0);  // under the camera: perception's choice
  addCube(under.x() - 0.12, under.y(), 0.3);
  world.sizes = {Eigen::Vector3d(0.10, 0.09, 0.05)};
  const Eigen::Isometry3d box = world.cubes[0];
  const auto r = runWithFingers(goalAt("shelf", 0.5));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(
      world.said("the object is 90 mm across its narrower side: wider than the gripper opens (85 mm); "
                 "picking another first"));
  EXPECT_LT((world.cubes[0].translation() - box.translation()).norm(), 1e-9) << "left where it was";
  EXPECT_LT((world.cubes[1].translation() - world.scene.places.at("shelf")).norm(), 1e-5);
  world.cubes.resize(1);
  world.cubes[0] = box;
  world.moves.clear();
  const auto alone = runWithFingers(goalAt("shelf", 0.5));
  EXPECT_FALSE(alone.success);
  EXPECT_EQ(alone.outcome, vpp_task::Outcome::kTooWide);
  EXPECT_EQ(alone.message,
            "the object is 90 mm across its narrower side: wider than the gripper opens (85 mm)");
  EXPECT_TRUE(world.moves.empty());
}

// A goal naming its cube (a tag id) with that cube blocked: a failure saying so, and no
// other cube taken in its place.
TEST_F(Sequence, ANamedCubeBlockedOnEveryAxisFailsAndNoOtherIsTaken) {
  const Eigen::Vector3d under = world.camera.tipPose(kObserve).translation();
  addCube(under.x(), under.y(), 0.0);
  addCube(under.x(), under.y() + 0.062, 0.0);
  addCube(under.x() - 0.062, under.y(), 0.0);
  const std::vector<Eigen::Isometry3d> before = world.cubes;
  vpp_task::SequenceGoal goal = goalAt("shelf", 0.5);
  goal.named_cube = true;
  const auto r = runWithFingers(goal);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, vpp_task::Outcome::kBlockedByNeighbour) << r.message;
  EXPECT_NE(r.message.find("has a neighbour in the way of every grasp"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("every other cube"), std::string::npos) << r.message;
  for (size_t i = 0; i < before.size(); ++i)
    EXPECT_LT((world.cubes[i].translation() - before[i].translation()).norm(), 1e-9) << "cube " << i;
  goal.all_cubes = true;
  goal.row_step = Eigen::Vector3d(0, 0.07, 0);
  const auto refused = runWithFingers(goal);
  EXPECT_EQ(refused.outcome, vpp_task::Outcome::kInvalidGoal);
  EXPECT_NE(refused.message.find("not with all_cubes"), std::string::npos);
}

// Another object standing where the cube would be put down: the goal is refused before the
// pick, nothing moved; 6.5 cm from the target (15 mm between the faces), the cube goes there.
TEST_F(Sequence, ATargetAnotherObjectStandsOnIsRefusedBeforeThePickAndOneBesideItIsNot) {
  const Eigen::Vector3d under = world.camera.tipPose(kObserve).translation();
  const Eigen::Vector3d spot = world.scene.places.at("table_spot");
  addCube(under.x(), under.y(), 0.3);
  addCube(spot.x(), spot.y() - 0.04, 0.7);
  const std::vector<Eigen::Isometry3d> before = world.cubes;
  const auto r = run(goalAt("table_spot", 0.0));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, vpp_task::Outcome::kPlaceOccupied) << r.message;
  EXPECT_NE(r.message.find("the place is not clear"), std::string::npos) << r.message;
  for (size_t i = 0; i < before.size(); ++i)
    EXPECT_LT((world.cubes[i].translation() - before[i].translation()).norm(), 1e-9) << "cube " << i;
  EXPECT_LT(fromObserve(), 1e-9);
  world.cubes = before;
  world.cubes[1].translation() = spot - Eigen::Vector3d(0, 0.065, 0);
  world.cubes[1].linear().setIdentity();
  const auto placed = run(goalAt("table_spot", 0.0));
  EXPECT_TRUE(placed.success) << placed.message;
  EXPECT_LT((world.cubes[0].translation() - spot).norm(), 1e-5);
}

// A missed grasp, a refused straight approach, a cube lost while servoing: each is retried
// once, from above or from q_ob, and its cause reported.
struct RetryCase {
  int KinematicWorld::*fault;
  double x, y, cube_yaw;
  const char* region;
  double yaw;
  const char* said;
};

struct SequenceRetry : Sequence, ::testing::WithParamInterface<RetryCase> {};

TEST_P(SequenceRetry, TheFaultIsRetriedAndItsCauseReported) {
  const RetryCase& c = GetParam();
  addCube(c.x, c.y, c.cube_yaw);
  world.*c.fault = 1;
  const auto r = run(goalAt(c.region, c.yaw));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.pick_attempts, 2);
  EXPECT_TRUE(world.said(c.said)) << c.said;
}

INSTANTIATE_TEST_SUITE_P(
    Faults, SequenceRetry,
    ::testing::Values(RetryCase{&KinematicWorld::misses, 0.55, 0.05, 0.3, "bowl", 0,
                                "attempt 1 failed (grasp: the gripper closed on nothing)"},
                      RetryCase{&KinematicWorld::refused_approaches, 0.55, 0.05, 0.3, "shelf", 0.5,
                                "attempt 1 failed (approach: planning failed (-6)"},
                      RetryCase{&KinematicWorld::losses, 0.60, -0.10, -1.0, "shelf", 0.5, "lost from view"}));

TEST_F(Sequence, TheThirdMissedGraspEndsTheGoalWithTheCubeLeftWhereItWas) {
  addCube(0.55, 0.05, 0.3);
  world.misses = 5;
  const auto r = run(goalAt("bowl", 0));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, vpp_task::Outcome::kGraspFailed);
  EXPECT_EQ(r.message, "grasp: the gripper closed on nothing (after 3 attempts)");
  EXPECT_EQ(r.cube_messages.size(), 1u);
  EXPECT_EQ(world.stops, 1);
  EXPECT_LT((world.cubes[0].translation() - Eigen::Vector3d(0.55, 0.05, 0.175)).norm(), 1e-9) << "not moved";
}

// A place's approach height that is no height is refused before anything moves.
TEST_F(Sequence, ANonsenseApproachHeightIsRefusedBeforeAnyMove) {
  addCube(0.55, 0.0, 0.3);
  for (double above : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    vpp_task::SequenceGoal g = goalAt("bowl", 0);
    g.above_place = above;
    const auto r = run(g);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.outcome, vpp_task::Outcome::kInvalidGoal);
    EXPECT_EQ(r.message, "above_place must be zero (the task's) or a positive height");
    EXPECT_TRUE(world.moves.empty());
    EXPECT_LT((world.cubes[0].translation() - Eigen::Vector3d(0.55, 0.0, 0.175)).norm(), 1e-9);
  }
}

TEST_F(Sequence, NoCubeInViewEndsTheGoalAtTheObservePoseWithoutAMove) {
  const auto r = run(goalAt("bowl", 0));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, vpp_task::Outcome::kNoObjectSeen);
  EXPECT_NE(r.message.find("no cube seen"), std::string::npos) << r.message;
  EXPECT_TRUE(world.moves.empty()) << "the arm starts at q_ob";
  EXPECT_EQ(world.stops, 1);
}

// Over the bowl it lands on the floor beside it, out of view from q_ob: looked for from
// above where it slipped out, found, and placed.
TEST_F(Sequence, ACubeSlippingOutOfViewInTransitIsLookedForWhereItSlippedOutAndPlaced) {
  addCube(0.50, 0.0, 0.0);
  world.slips_in_transit = 1;
  world.slip_lands_at = Eigen::Vector3d(0.47, -0.45, 0.1);
  const auto r = run(goalAt("bowl", 0));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.drops, 1);
  EXPECT_TRUE(world.said("where it slipped out"));
  EXPECT_NE(std::find(world.moves.begin(), world.moves.end(), "to look where it slipped out"),
            world.moves.end());
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("bowl")).norm(), 1e-5);
  ASSERT_TRUE(r.last_seen) << "the final look's";
  EXPECT_LT((*r.last_seen - world.cubes[0].translation()).norm(), 1e-5);
}

// Placing far out, the cube slips out above the place. The look from q_ob's height puts the
// camera, not the tool, over it (the tool over it is out of reach there).
TEST_F(Sequence, ALookWhereItSlippedOutPutsTheCameraOverThePoint) {
  addCube(0.50, 0.0, 0.0);
  world.slips_in_transit = 1;
  auto goal = goalAt("table_spot", 0);
  goal.target = Eigen::Vector3d(0.75, 0.0, world.scene.spawn_regions.at("table").z);
  world.slip_lands_at = goal.target;
  const auto r = run(goal);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.drops, 1);
  const auto at = std::find(world.moves.begin(), world.moves.end(), "to look where it slipped out");
  ASSERT_NE(at, world.moves.end());
  const Eigen::Isometry3d look = world.tool_after[at - world.moves.begin()];
  const Eigen::Vector3d camera = look * config.camera_in_tool.translation();
  EXPECT_LT((camera.head<2>() - goal.target.head<2>()).norm(), 0.005);
  EXPECT_NEAR(camera.z(), world.camera.tipPose(kObserve).translation().z(), 1e-6) << "at q_ob's height";
  EXPECT_LT((world.cubes[0].translation() - goal.target).norm(), 1e-5);
}

// Beside the table towards the bowl, the wrist turned as at q_ob cannot take the camera over
// where the cube slipped out; turned, it can: found from q_ob's height and placed.
TEST_F(Sequence, ALookOutOfReachWithTheWristAsAtTheObservePoseIsTakenTurned) {
  addCube(0.50, 0.0, 0.0);
  world.slips_in_transit = 1;
  auto goal = goalAt("table_spot", 0);
  goal.target = Eigen::Vector3d(0.60, -0.40, world.scene.spawn_regions.at("table").z);
  world.slip_lands_at = goal.target;
  const auto r = run(goal);
  ASSERT_TRUE(r.success) << r.message;
  const auto at = std::find(world.moves.begin(), world.moves.end(), "to look where it slipped out");
  ASSERT_NE(at, world.moves.end());
  const Eigen::Isometry3d look = world.tool_after[at - world.moves.begin()];
  const Eigen::Isometry3d ob = world.tool.tipPose(kObserve);
  EXPECT_NEAR((look * config.camera_in_tool).translation().z(),
              world.camera.tipPose(kObserve).translation().z(), 1e-6);
  EXPECT_LT(std::abs(look.linear().col(0).dot(ob.linear().col(0))), 0.1) << "a quarter turn";
  // The same camera place with the wrist as at q_ob: out of reach.
  Eigen::Isometry3d unturned = ob;
  unturned.translation() =
      look * config.camera_in_tool.translation() - ob.linear() * config.camera_in_tool.translation();
  std::mt19937 rng(1);
  EXPECT_FALSE(world.tool.solveIk(unturned, kObserve, {}, &rng).ok);
  EXPECT_LT((world.cubes[0].translation() - goal.target).norm(), 1e-5);
}

// Landed where no look sees it (far past the table): never a success, and said so.
TEST_F(Sequence, ACubeSlippingOutOfEveryViewInTransitIsNeverASuccess) {
  addCube(0.50, 0.0, 0.0);
  world.slips_in_transit = 1;
  world.slip_lands_at = Eigen::Vector3d(1.6, 0.0, 0.3);
  const auto r = run(goalAt("shelf", 0));
  EXPECT_FALSE(r.success);
  // Each look accounted for: above where it slipped out, then 20 and 40 cm on (out of reach
  // past the shelf).
  EXPECT_EQ(r.message.rfind(
                "on the way to the place: the cube slipped out of the gripper; not seen again from q_ob, "
                "nor from above where it slipped out, ",
                0),
            0u)
      << r.message;
  // Then from the side, at most six views, each aim named once: the floor under the shelf is
  // hidden from every view, the open floor in front of it is not.
  EXPECT_NE(r.message.find("nor from the side at (0.49, 0.62, 0.03)"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("nor from the side at (0.30, 0.62, 0.03)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("hidden by the scene"), std::string::npos) << r.message;
  const auto side_looks = std::count(world.moves.begin(), world.moves.end(), "to look from the side");
  EXPECT_GE(side_looks, 1);
  EXPECT_LE(side_looks, 6);
  EXPECT_EQ(r.cubes_placed, 0);
  EXPECT_EQ(r.drops, 1);
  ASSERT_EQ(r.cube_messages.size(), 1u);
  EXPECT_EQ(r.cube_messages[0], "cube 1: " + r.message);
  // Where it was seen last is where it was picked, not where it went: no claim to know.
  ASSERT_TRUE(r.last_seen);
  EXPECT_LT((r.last_seen->head<2>() - Eigen::Vector2d(0.50, 0.0)).norm(), 1e-3);
}

// On the way to the shelf it lands on the floor far out, where no look straight down is
// within the arm's reach nor sees it: a look from the side, aimed at the open floor nearest
// below where it slipped out, finds it. No grasp reaches it there: the goal fails saying so,
// and the result says where the cube is.
TEST_F(Sequence, ACubeSlippingOutBeyondEveryLookFromAboveIsFoundFromTheSide) {
  const auto r = slipOntoTheFloorBesideTheShelf();
  EXPECT_EQ(r.drops, 1);
  EXPECT_TRUE(world.said("looking from the side at (0.49, 0.62, ")) << r.message;
  EXPECT_EQ(std::count(world.moves.begin(), world.moves.end(), "to look from the side"), 1);
  EXPECT_EQ(std::count(world.moves.begin(), world.moves.end(), "to look closer"), 1) << "from 30 cm";
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.message, "the place target is out of reach (no grasp of the cube reaches it)");
  ASSERT_TRUE(r.last_seen);
  EXPECT_LT((*r.last_seen - world.cubes[0].translation()).norm(), 1e-6);
}

// Knocked onto the floor in front of the shelf: every grasp that keeps the arm out of the shelf leaves the
// shelf's place out of reach. One reaches a spot on the table: the cube is put down there, grasped anew from
// straight above, and placed on the shelf.
TEST_F(Sequence, ACubeNoGraspTakesToTheTargetIsPutDownOnTheTableAndGraspedAnew) {
  addCube(0.50, 0.0, 0.0);
  world.slips_in_transit = 1;
  world.slip_lands_at = Eigen::Vector3d(0.557, 0.542, 0.026);
  world.slip_lands_turned = 0.1;
  const auto r = runWithFingers(goalAt("shelf", -0.7));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(world.said("has a fixture in the way of every grasp")) << r.message;
  EXPECT_TRUE(world.said("; putting it down on the table at (")) << r.message;
  EXPECT_EQ(r.drops, 1);
  EXPECT_EQ(r.cubes_placed, 1);
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("shelf")).norm(), 1e-5);
  EXPECT_LT(yawError(0, -0.7), 1e-5);
  // Three closes: at the first pick, on the floor (tilted), and on the table from straight above.
  ASSERT_EQ(world.closing.size(), 3u);
  EXPECT_LT(world.grasped_with.linear().col(2).z(), -0.999) << "from straight above";
  // The spot: in the table's spawn region.
  const Eigen::Vector3d spot = world.closing[2].picked.centre();
  const auto& region = world.scene.spawn_regions.at("table");
  EXPECT_NEAR(spot.z(), region.z, 1e-5);
  EXPECT_GE(spot.x(), region.x_min);
  EXPECT_LE(spot.x(), region.x_max);
  EXPECT_GE(spot.y(), region.y_min);
  EXPECT_LE(spot.y(), region.y_max);
  EXPECT_NEAR(world.closing[1].picked.centre().z(), 0.5 * world.cube.edge, 2e-3) << "the second on the floor";
}

// Knocked out on the way to the shelf onto the floor in front of it, 0.68 m from the base:
// from straight above, a link meets the shelf at every
// grasp. Tilted about its closing axis, a grasp keeps the arm out of the shelf, and the cube
// is placed; the arm at the close is clear of the scene.
TEST_F(Sequence, ACubeOnTheFloorInFrontOfTheShelfIsPickedWithATiltedGrasp) {
  const auto r = slipOnTheWayTo("shelf", Eigen::Vector3d(0.514, 0.448, 0.026), 0.5, 0);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_TRUE(world.said("no grasp from straight above will do: one tilted")) << r.message;
  const Eigen::Vector3d approach = world.grasped_with.linear().col(2);
  EXPECT_GT(std::acos(-approach.z()), 0.25) << "tilted";
  // Off the floor back the way in (straight up, the gripper meets the low board's edge).
  const auto lift = std::find(world.moves.rbegin(), world.moves.rend(), "lift");
  ASSERT_NE(lift, world.moves.rend());
  const Eigen::Isometry3d lifted = world.tool_after[world.moves.rend() - lift - 1];
  EXPECT_LT((lifted.translation() - vpp_task::backOff(world.grasped_with, config.lift).translation()).norm(),
            1e-4);
  const vpp_motion::CollisionModel scene(world.tool, VPP_URDF, world.scene);
  vpp_motion::ClosestPair worst;
  EXPECT_GT(scene.clearance(world.grasped_q, 0.5, &worst), 0) << worst.first << " in " << worst.second;
  EXPECT_EQ(r.drops, 1);
}

// From straight above alone, the same landing is refused before a move, naming the shelf.
TEST_F(Sequence, ACubeOnTheFloorInFrontOfTheShelfIsRefusedWithoutTiltedGrasps) {
  config.grasp_tilts = {0.0};
  const auto r = slipOnTheWayTo("shelf", Eigen::Vector3d(0.514, 0.448, 0.026), 0.5, 0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, vpp_task::Outcome::kBlockedByFixture) << r.message;
  EXPECT_NE(r.message.find("has a fixture in the way of every grasp"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("shelf_"), std::string::npos) << r.message;
}

// Knocked out on the way to the shelf, it bounces off the boards onto the floor in front of
// them, 13 cm from below where it slipped out, behind the shelf's side as seen from the robot:
// the looks aimed under the boards see nothing there, the open floor in front of them is
// looked at from where the side does not hide it.
TEST_F(Sequence, ACubeBouncingOffTheShelfIsLookedForOnTheOpenFloorInFrontNotUnderTheBoards) {
  addCube(0.50, 0.0, 0.0);
  world.slips_in_transit = 1;
  world.slip_lands_at = Eigen::Vector3d(0.476, 0.51, 0.025);
  const auto r = run(goalAt("shelf", 0));
  EXPECT_EQ(r.drops, 1);
  EXPECT_FALSE(world.said("looking from the side at (0.30, 0.62, 0.03)"));
  ASSERT_TRUE(r.last_seen) << r.message;
  EXPECT_LT((*r.last_seen - world.cubes[0].translation()).norm(), 1e-6) << r.message;
}

// Knocked into the bowl, it lands against the wall: the grasp picking it again closes along
// the wall, not across it, where a finger would go down between the cube and the wall (the
// approach is planned at no margin). At the +x wall and at the -y wall, so not by luck of
// the grasp preferred.
TEST_F(Sequence, ACubeAgainstTheBowlsWallIsGraspedWithTheFingersAlongTheWall) {
  graspAgainstTheBowlsWall(Eigen::Vector3d(1, 0, 0));
}
TEST_F(Sequence, ACubeAgainstTheBowlsOtherWallIsGraspedWithTheFingersAlongThatWall) {
  graspAgainstTheBowlsWall(Eigen::Vector3d(0, -1, 0));
}

// Knocked into the bowl it lands against the wall where no grasp keeps 3 mm from it (fingers
// 2 to 3 mm from the wall touch it as the lift drags the cube up along it): it is left, and the goal fails
// saying what is in the way and where the cube is.
TEST_F(Sequence, ACubeAgainstTheBowlsWallWithNoGraspClearOfItIsLeftAndSaidWhere) {
  const auto r = slipIntoTheBowl(0.404, -0.601, 2.12, 2.38);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, vpp_task::Outcome::kBlockedByFixture) << r.message;
  EXPECT_NE(r.message.find("has a fixture in the way of every grasp"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("from bowl/wall_"), std::string::npos) << r.message;
  EXPECT_EQ(std::count(world.moves.begin(), world.moves.end(), "approach"), 1) << "the first pick's only";
  ASSERT_TRUE(r.last_seen);
  EXPECT_LT((*r.last_seen - world.cubes[0].translation()).norm(), 1e-6);
}

// 33 and 51 mm off the bowl's centre the picks are clear of
// the wall: the gripper's body passes 2 to 3 mm over the wall's top, which is not in the way.
TEST_F(Sequence, ACubeInTheBowlOffItsCentreIsPickedWithTheGrippersBodyOverTheWall) {
  for (const Eigen::Vector3d& at :
       {Eigen::Vector3d(0.392, -0.538, 0.7), Eigen::Vector3d(0.396, -0.565, 2.0)}) {
    SCOPED_TRACE(at.transpose());
    world.cubes.clear();
    const auto r = slipIntoTheBowl(at.x(), at.y(), at.z(), 0.2);
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_EQ(r.drops, 1);
    EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("bowl")).norm(), 1e-5);
  }
}

// Knocked out over the bowl it lands on the floor beside it, 25 mm from its outer wall, whose
// top (60 mm) is above the cube's (50 mm): the gripper's 130 mm body must not lie across the
// wall (the fingers, 10 mm from it, would clear it), so they close along it. On the +x side
// and on the -y side, so not by luck of the grasp preferred.
TEST_F(Sequence, ACubeOnTheFloorBesideTheBowlIsGraspedWithTheGrippersBodyAlongTheWall) {
  const Eigen::Vector3d bowl = world.scene.places.at("bowl");
  const double out = 0.098 + 0.025 + 0.5 * world.cube.edge;  // outer radius: scene.yaml
  for (const Eigen::Vector3d& radial : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0)}) {
    SCOPED_TRACE(radial.transpose());
    world.cubes.clear();
    const Eigen::Vector3d at = bowl + out * radial;
    const auto r = slipIntoTheBowl(at.x(), at.y(), 0.0, 0.0, true);
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_LT(std::abs(world.grasped_with.linear().col(1).dot(radial)), 0.2) << "the body across the wall";
  }
}

// A look that puts the cube below the floor (a corner hidden, a mirrored pose of an oblique
// face) is not taken for the cube: the next view is.
TEST_F(Sequence, ALookPuttingTheSlippedCubeBelowTheFloorIsNotBelieved) {
  const auto r = slipOntoTheFloorBesideTheShelf(1);
  EXPECT_EQ(std::count(world.moves.begin(), world.moves.end(), "to look from the side"), 2);
  ASSERT_TRUE(r.last_seen);
  EXPECT_LT((*r.last_seen - world.cubes[0].translation()).norm(), 1e-6);
}

// Knocked out during the shelf's put-down (chaos, knocks on the way to the shelf, seed 41 run
// 15), it lands on the top board 6 cm from the place: the look above where it slipped out
// does not see it whole, the arm does not reach further on, and the side looks are aimed at
// the floor. From above the place it is seen, and placed (with a tilted grasp: from straight
// above, the arm does not reach the lowest pre-grasp 0.72 m out).
TEST_F(Sequence, ACubeSlippingOutAtTheShelfIsLookedForFromAboveThePlace) {
  const Eigen::Vector3d on_board(0.355, 0.626, world.scene.places.at("shelf").z());
  world.blind_looks_after_slip = 1;  // from above where it slipped out
  const auto r = slipOnTheWayTo("shelf", on_board, 0.4, 0);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.drops, 1);
  EXPECT_TRUE(world.said("looking from 30 cm above the place")) << r.message;
  EXPECT_EQ(std::count(world.moves.begin(), world.moves.end(), "to look at the place"), 1);
  EXPECT_EQ(std::count(world.moves.begin(), world.moves.end(), "to look from the side"), 0);
}

// Knocked out during the shelf's put-down, it lands on the top board 3 cm from the place:
// 0.7 m out, the arm does not reach 20 cm above it, but lower down it does.
TEST_F(Sequence, ACubeSlippingOntoTheShelfIsPickedFromALowerPreGraspWhereTheUsualIsOutOfReach) {
  addCube(0.50, 0.0, 0.0);
  world.slips_in_transit = 1;
  const Eigen::Vector3d on_board(0.28, 0.638, world.scene.places.at("shelf").z());
  world.slip_lands_at = on_board;
  Eigen::Isometry3d usual = Eigen::Isometry3d::Identity();
  usual.translation() = on_board + Eigen::Vector3d(0, 0, 0.5 * world.cube.edge + config.pregrasp_distance);
  usual.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // tool down
  std::mt19937 rng(1);
  for (int turn = 0; turn < 8; ++turn) {
    Eigen::Isometry3d turned = usual;
    turned.linear() = Eigen::AngleAxisd(turn * M_PI / 4, Eigen::Vector3d::UnitZ()) * usual.linear();
    EXPECT_FALSE(world.tool.solveIk(turned, kObserve, {}, &rng).ok) << "reached " << turn * 45 << " deg";
  }
  const auto r = run(goalAt("shelf", 0));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(world.said("trying 2 cm lower"));
  // The first pre-grasp (over the table) at the usual height, the last (over the board) lower.
  const auto first = std::find(world.moves.begin(), world.moves.end(), "pre-grasp");
  const auto last = std::find(world.moves.rbegin(), world.moves.rend(), "pre-grasp");
  ASSERT_NE(last, world.moves.rend());
  const double usual_above = world.tool_after[first - world.moves.begin()].translation().z() -
                             world.scene.spawn_regions.at("table").z;
  const double lower_above = world.tool_after[world.moves.rend() - last - 1].translation().z() - on_board.z();
  EXPECT_LE(lower_above, usual_above - 0.02 + 1e-6);
  EXPECT_GE(lower_above, usual_above - (config.pregrasp_distance - config.lowest_pregrasp) - 1e-6)
      << "not below lowest_pregrasp";
  EXPECT_EQ(r.drops, 1);
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("shelf")).norm(), 1e-5);
}

TEST_F(Sequence, ACubeSlippingBackOntoTheTableIsPickedAgainAndPlacedButOnlyOnce) {
  addCube(0.50, 0.0, 0.0);
  world.slips_in_transit = 1;
  world.slip_lands_at = Eigen::Vector3d(0.56, 0.05, 0.3);
  const auto r = run(goalAt("table_spot", 0.2));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.drops, 1);
  EXPECT_TRUE(world.said("slipped out of the gripper; looking for it again from q_ob"));
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("table_spot")).norm(), 1e-5);

  world.slips_in_transit = 2;  // slips twice: reported, not tried a third time
  world.cubes[0].translation() = Eigen::Vector3d(0.50, 0.0, world.scene.spawn_regions.at("table").z);
  const auto twice = run(goalAt("table_spot", 0.2));
  EXPECT_FALSE(twice.success);
  EXPECT_EQ(twice.message, "on the way to the place: the cube slipped out of the gripper");
  EXPECT_EQ(twice.drops, 1);
}

TEST_F(Sequence, APutDownStoppedShortByTheSurfaceReleasesThere) {
  addCube(0.58, 0.08, 2.0);
  world.stall_put_down = true;
  const auto r = run(goalAt("table_spot", -0.4));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(world.said("the cube met the surface; releasing there"));
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("table_spot")).norm(), 1e-5);
}

TEST_F(Sequence, ACubeLandingOffItsSpotFailsTheFinalLook) {
  addCube(0.52, -0.05, 0.7);
  world.nudge_on_release = Eigen::Vector3d(0.02, 0, 0);
  const auto r = run(goalAt("table_spot", 0));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, vpp_task::Outcome::kPlacedOffTarget);
  EXPECT_EQ(r.message, "final look: the cube is 20.0 mm from the target (tolerance 10.0 mm)");
  EXPECT_NEAR(r.verified_err, 0.02, 1e-5);
  ASSERT_TRUE(r.last_seen) << "the result says where the cube is";
  EXPECT_LT((*r.last_seen - world.cubes[0].translation()).norm(), 1e-5);
}

// The cubes go to the table spot in a row, inside the observe view: the ones put down are
// seen again and must be passed over, and the goal ends when no other cube is left.
// A cube put down and then knocked 15 mm off its target by the next placement: the next
// final look sees it and the goal fails saying so, never a success for both.
TEST_F(Sequence, AllCubesFailsWhenTheFinalLookSeesACubePutDownBeforeKnockedOff) {
  addCube(0.50, -0.10, 0.2);
  addCube(0.62, 0.02, -2.0);
  world.nudge_first_on_second_release = Eigen::Vector3d(0.015, 0, 0);
  vpp_task::SequenceGoal g = goalAt("table_spot", 0.0);
  g.all_cubes = true;
  g.row_step = Eigen::Vector3d(0.07, 0, 0);
  const auto r = run(g);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.cubes_placed, 1);
  EXPECT_EQ(r.message.rfind("final look: the cube put down 70 mm from this one is 15.0 mm off its target", 0),
            0u)
      << r.message;
}

TEST_F(Sequence, AllCubesGoInARowUntilNoneIsLeftPassingOverThosePutDown) {
  addCube(0.50, -0.10, 0.2);
  addCube(0.62, 0.02, -2.0);
  addCube(0.56, -0.15, 1.1);
  vpp_task::SequenceGoal g = goalAt("table_spot", 0.0);
  g.all_cubes = true;
  g.row_step = Eigen::Vector3d(0.07, 0, 0);
  {
    // The first slot is in view from q_ob (30 deg: half the 60 deg field of view), so
    // passing over placed cubes is exercised.
    const Eigen::Vector3d in_cam = world.camera.tipPose(kObserve).inverse() * g.target;
    ASSERT_LT(std::atan2(in_cam.head<2>().norm(), in_cam.z()), 30 * M_PI / 180);
  }
  const auto r = run(g);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.cubes_placed, 3);
  EXPECT_EQ(r.message, "3 cubes placed");
  ASSERT_EQ(r.cube_messages.size(), 3u);
  EXPECT_EQ(r.cube_messages[2].rfind("cube 3: placed", 0), 0u) << r.cube_messages[2];
  EXPECT_TRUE(world.said("no cube left in view"));
  for (int k = 0; k < 3; ++k) {
    double nearest = 1e9;
    for (const auto& c : world.cubes)
      nearest = std::min(nearest, (c.translation() - (g.target + k * g.row_step)).norm());
    EXPECT_LT(nearest, 1e-5) << "slot " << k;
  }
}

TEST_F(Sequence, AStackGoalBuildsATowerOfEveryCubeEachOnTheOneBelow) {
  addCube(0.50, -0.10, 0.2);
  addCube(0.62, 0.02, -2.0);
  addCube(0.56, -0.13, 1.1);
  vpp_task::SequenceGoal g = goalAt("table_spot", 0.4);
  g.stack = true;
  const auto r = run(g);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.cubes_placed, 3);
  EXPECT_EQ(r.message, "a tower of 3 cubes built");
  std::vector<double> heights;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d d = world.cubes[i].translation() - g.target;
    EXPECT_LT(d.head<2>().norm(), 1e-5) << "cube " << i;
    EXPECT_LT(yawError(i, 0.4), 1e-5) << "cube " << i;
    heights.push_back(d.z());
  }
  std::sort(heights.begin(), heights.end());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(heights[k], k * world.cube.edge, 1e-5) << "level " << k;
}

TEST_F(Sequence, OntoCubePutsTheOtherCubeOnTheOneSeenNearTheTarget) {
  addCube(0.50, -0.10, 0.2);
  addCube(0.62, 0.05, -2.0);
  vpp_task::SequenceGoal g;
  g.onto_cube = true;
  g.target = Eigen::Vector3d(0.51, -0.08, 0.0);  // 22 mm from cube 0 in x and y; z not used
  g.yaw = 0.2;
  const Eigen::Vector3d below = world.cubes[0].translation();
  const auto r = run(g);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT((world.cubes[0].translation() - below).norm(), 1e-9) << "the cube below moved";
  EXPECT_LT((world.cubes[1].translation() - (below + Eigen::Vector3d(0, 0, world.cube.edge))).norm(), 1e-5);
  // No cube near the point: refused at q_ob, nothing touched.
  world.moves.clear();
  const auto before = world.cubes;
  g.target = Eigen::Vector3d(0.45, 0.12, 0.0);
  const auto refused = run(g);
  EXPECT_FALSE(refused.success);
  EXPECT_NE(refused.message.find("onto_cube: no cube seen within 50 mm"), std::string::npos)
      << refused.message;
  EXPECT_TRUE(world.moves.empty()) << "the arm starts at q_ob";
  for (size_t i = 0; i < before.size(); ++i)
    EXPECT_LT((world.cubes[i].translation() - before[i].translation()).norm(), 1e-9);
}

// A target given as a point one edge above a cube (onto_cube not asked): the cube under it
// is never the one picked; another seen goes on top of it, and alone it is refused.
TEST_F(Sequence, ATargetStandingOnACubeHasAnotherPutOnItAndAloneIsRefusedBeforeAnyMove) {
  const Eigen::Vector3d under = world.camera.tipPose(kObserve).translation();
  addCube(under.x(), under.y(), 0.2);  // under the camera: perception's choice
  addCube(under.x() - 0.12, under.y() + 0.05, -1.0);
  const Eigen::Vector3d below = world.cubes[0].translation();
  vpp_task::SequenceGoal g;
  g.target = below + Eigen::Vector3d(0.004, -0.003, world.cube.edge);
  g.yaw = 0.2;
  const auto r = run(g);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT((world.cubes[0].translation() - below).norm(), 1e-9) << "the cube below moved";
  EXPECT_LT((world.cubes[1].translation() - (below + Eigen::Vector3d(0, 0, world.cube.edge))).norm(), 1e-5)
      << "the other cube is on it, as onto_cube puts it";
  EXPECT_TRUE(world.said("): putting another on it"));
  world.cubes.resize(1);
  world.moves.clear();
  const auto alone = run(g);
  EXPECT_FALSE(alone.success);
  EXPECT_EQ(alone.outcome, vpp_task::Outcome::kInvalidGoal) << alone.message;
  EXPECT_NE(alone.message.find("the only one in view: it is not picked to be put on itself"),
            std::string::npos)
      << alone.message;
  EXPECT_TRUE(world.moves.empty()) << "the arm starts at q_ob";
  EXPECT_LT((world.cubes[0].translation() - below).norm(), 1e-9);
}

TEST_F(Sequence, BadGoalsAndAnUnreachableTargetAreRefusedBeforeTheCubeIsTouched) {
  addCube(0.55, 0.0, 0.0);
  vpp_task::SequenceGoal nan_target = goalAt("bowl", 0);
  nan_target.target.x() = std::nan("");
  EXPECT_EQ(run(nan_target).message, "the target holds NaN or infinity");
  vpp_task::SequenceGoal nan_yaw = goalAt("bowl", std::nan(""));
  EXPECT_EQ(run(nan_yaw).message, "the target yaw is not a number");
  vpp_task::SequenceGoal pile = goalAt("bowl", 0);
  pile.all_cubes = true;
  pile.row_step = Eigen::Vector3d(0.05, 0, 0);  // one edge: cubes would touch
  EXPECT_NE(run(pile).message.find("row_step"), std::string::npos);
  vpp_task::SequenceGoal turned = goalAt("bowl", M_PI / 4);  // 7 cm apart, 70.7 mm long along the row
  turned.all_cubes = true;
  turned.row_step = Eigen::Vector3d(0.07, 0, 0);
  EXPECT_NE(run(turned).message.find("70.7 mm long along it; a row_step of 70.0 mm would have them touch"),
            std::string::npos)
      << run(turned).message;
  vpp_task::SequenceGoal both = goalAt("bowl", 0);
  both.all_cubes = both.stack = true;
  both.row_step = Eigen::Vector3d(0.07, 0, 0);
  EXPECT_EQ(run(both).message, "stack and all_cubes exclude each other");
  EXPECT_TRUE(world.moves.empty());
  vpp_task::SequenceGoal far = goalAt("bowl", 0);
  far.target = Eigen::Vector3d(1.6, 0, 0.175);
  const auto r = run(far);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("out of reach"), std::string::npos) << r.message;
  EXPECT_TRUE(world.moves.empty()) << "the arm starts at q_ob";
  EXPECT_LT((world.cubes[0].translation() - Eigen::Vector3d(0.55, 0, 0.175)).norm(), 1e-9);
}

// A box (40 x 60 x 30 mm, lying flat) is grasped across its 40 mm side, held, and put down
// with its bottom where a cube's would be: its centre 10 mm lower than a cube's target.
TEST_F(Sequence, ABoxIsGraspedAcrossItsNarrowSideAndPutDownOnItsBottom) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.45, 0.65), uy(-0.12, 0.12), uyaw(-M_PI, M_PI);
  const Eigen::Vector3d size(0.04, 0.06, 0.03);
  const double raise = 0.5 * (size.z() - world.cube.edge);
  for (const std::string region : {"table_spot", "shelf", "bowl"}) {
    world.cubes.clear();
    addCube(ux(rng), uy(rng), uyaw(rng));
    world.sizes = {size};
    world.cubes[0].translation().z() += raise;
    const double yaw = uyaw(rng);
    const Eigen::Isometry3d before = world.cubes[0];
    const auto r = run(goalAt(region, yaw));
    ASSERT_TRUE(r.success) << region << ": " << r.message;
    EXPECT_EQ(r.pick_attempts, 1) << "the fingers closed across the wide side";
    // The grasp closed across the box's x (its 40 mm side), the tool as high over the table
    // as over a cube (the palm clears cube-high neighbours).
    EXPECT_GT(std::abs(world.grasped_with.linear().col(1).dot(before.linear().col(0))), 0.999);
    EXPECT_NEAR(world.grasped_with.translation().z(),
                world.scene.spawn_regions.at("table").z + config.grasp_offset, 1e-6);
    const Eigen::Vector3d target = world.scene.places.at(region) + Eigen::Vector3d(0, 0, raise);
    EXPECT_LT((world.cubes[0].translation() - target).norm(), 1e-5) << region;
    EXPECT_LT(std::abs(std::remainder(vpp_task::faceYaw(world.topOf(0).pose) - yaw, 2 * M_PI)), 1e-5);
    EXPECT_LT(r.verified_err, 1e-5);
    // The fingers release at the box's width and 1 cm.
    EXPECT_NEAR(world.released_at, size.x() + config.release_open, 1e-9);
  }
}

// A box whose grasps across its narrower side would put a finger on a neighbour beside it
// (another box 50 mm along that side, 10 mm between them) is grasped across its wider side
// instead, said so, and released at that width and 1 cm.
TEST_F(Sequence, ABoxBlockedAcrossItsNarrowSideIsGraspedAcrossItsWiderOne) {
  const Eigen::Vector3d under = world.camera.tipPose(kObserve).translation();
  const Eigen::Vector3d size(0.04, 0.06, 0.03);
  addCube(under.x(), under.y(), 0.0);
  addCube(under.x() + 0.050, under.y(), 0.0);
  world.sizes = {size, size};
  for (auto& c : world.cubes) c.translation().z() += 0.5 * (size.z() - world.cube.edge);
  const Eigen::Isometry3d before = world.cubes[0];
  vpp_task::SequenceGoal goal = goalAt("shelf", 0.5);
  goal.named_cube = true;
  const auto r = runWithFingers(goal);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(world.said("across the wider one"));
  EXPECT_GT(std::abs(world.grasped_with.linear().col(1).dot(before.linear().col(1))), 0.999)
      << "the fingers close along the box's 60 mm side";
  EXPECT_NEAR(world.released_at, size.y() + config.release_open, 1e-9);
  const Eigen::Vector3d target =
      world.scene.places.at("shelf") + Eigen::Vector3d(0, 0, 0.5 * (size.z() - world.cube.edge));
  EXPECT_LT((world.cubes[0].translation() - target).norm(), 1e-5);
}

TEST(HeldObject, RoundTripsThroughItsNumbersAndRefusesAnyOtherCountOrANaN) {
  vpp_task::HeldObject h;
  h.in_tool.pose =
      Eigen::Translation3d(0.001, -0.002, 0.03) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX());
  h.in_tool.size = Eigen::Vector3d(0.05, 0.05, 0.05);
  h.picked.pose = Eigen::Translation3d(0.55, 0.1, 0.05) * Eigen::AngleAxisd(-2.1, Eigen::Vector3d::UnitZ());
  h.picked.size = Eigen::Vector3d(0.04, 0.06, 0.03);
  h.in_tool.grip_height = h.picked.grip_height = 0.012;  // a part's grasp
  h.in_tool.reach = h.picked.reach = 0.056;
  h.grasp_width = 0.04;
  h.gap = 0.0395;
  const std::vector<double> v = h.toNumbers();
  ASSERT_EQ(v.size(), 26u);
  vpp_task::HeldObject back;
  ASSERT_TRUE(vpp_task::HeldObject::fromNumbers(v, &back));
  EXPECT_TRUE(back.in_tool.pose.isApprox(h.in_tool.pose, 1e-12));
  EXPECT_TRUE(back.picked.pose.isApprox(h.picked.pose, 1e-12));
  EXPECT_EQ(back.picked.size, h.picked.size);
  EXPECT_EQ(back.grasp_width, h.grasp_width);
  EXPECT_EQ(back.gap, h.gap);
  for (const auto* f : {&back.in_tool, &back.picked}) {
    EXPECT_EQ(f->grip_height, 0.012);
    EXPECT_EQ(f->reach, 0.056);
  }
  EXPECT_FALSE(vpp_task::HeldObject::fromNumbers(std::vector<double>(v.begin(), v.end() - 1), &back));
  std::vector<double> bad = v;
  bad[4] = std::nan("");
  EXPECT_FALSE(vpp_task::HeldObject::fromNumbers(bad, &back));
  bad = v;
  for (int k = 3; k < 7; ++k) bad[k] = 0;  // no rotation
  EXPECT_FALSE(vpp_task::HeldObject::fromNumbers(bad, &back));
}

// The fingers' object is told to the ports before they close on it (a task that dies then
// can still put it down); from the record alone, a new sequence (a restarted task's) puts
// the cube back where it was picked, turned as it was, and goes to q_ob.
TEST_F(Sequence, TheObjectClosedOnIsToldBeforeTheCloseAndPutBackWhereItWasPickedFromTheRecord) {
  addCube(0.57, -0.05, 0.4);
  const Eigen::Isometry3d was = world.cubes[0];
  world.refuse_move = "pre-place";  // the goal fails in transit, the cube in the fingers:
  world.refusals = 2;               // a lift higher does not help
  const auto failed = run(goalAt("shelf", 1.0));
  ASSERT_FALSE(failed.success);
  ASSERT_EQ(world.heldCube(), 0) << failed.message;
  ASSERT_EQ(world.closing.size(), 1u);
  vpp_task::HeldObject h = world.closing.back();
  // The record matches the grasp: the cube's centre in the grasp frame (the tool closes
  // grasp_offset above it), where it was seen.
  EXPECT_NEAR((world.grasped_with * h.in_tool.centre() - was.translation()).norm(), config.grasp_offset,
              1e-6);
  EXPECT_LT((h.picked.centre() - was.translation()).norm(), 1e-6);
  EXPECT_NEAR(h.grasp_width, world.cube.edge, 1e-9);
  vpp_task::HeldObject from_record;
  ASSERT_TRUE(vpp_task::HeldObject::fromNumbers(h.toNumbers(), &from_record));
  world.moves.clear();
  const auto r = vpp_task::PickPlaceSequence(world.tool, config, world)
                     .putDown(from_record, from_record.pickedTarget(world.cube.edge),
                              vpp_task::faceYaw(from_record.picked.pose));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(world.heldCube(), -1);
  EXPECT_LT((world.cubes[0].translation() - was.translation()).norm(), 1e-5);
  EXPECT_LT(yawError(0, vpp_task::faceYaw(h.picked.pose)), 1e-5);
  EXPECT_LT(fromObserve(), 1e-9);
  ASSERT_FALSE(world.moves.empty());
  EXPECT_EQ(world.moves.front(), "lift");
  EXPECT_TRUE(world.said("putting down the object the fingers hold"));
}

// The pre-place is refused from the lift's end (a cube picked from the floor beside the
// table: the lift ends under the edge of its top, too near it for a planned move to start):
// the lift goes as far again, and the cube is placed; not left in the fingers.
TEST_F(Sequence, APrePlaceRefusedFromTheLiftsEndIsPlannedFromALiftAsHighAgain) {
  addCube(0.57, -0.05, 0.4);
  world.refuse_move = "pre-place";
  const auto r = run(goalAt("table_spot", 0.3));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(world.said("; lifting 10 cm higher"));
  std::vector<double> lifts;
  for (size_t i = 0; i < world.moves.size(); ++i)
    if (world.moves[i] == "lift") lifts.push_back(world.tool_after[i].translation().z());
  ASSERT_EQ(lifts.size(), 2u);
  EXPECT_NEAR(lifts[1] - lifts[0], config.lift, 1e-6);
  EXPECT_EQ(world.heldCube(), -1);
  EXPECT_LT((world.cubes[0].translation() - world.scene.places.at("table_spot")).norm(), 1e-5);
}

TEST_F(Sequence, APutDownToANonFiniteTargetIsRefusedWithoutAMove) {
  vpp_task::HeldObject h;
  const auto r =
      vpp_task::PickPlaceSequence(world.tool, config, world).putDown(h, Eigen::Vector3d(NAN, 0, 0), 0.0);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("not finite"), std::string::npos) << r.message;
  EXPECT_TRUE(world.moves.empty());
}
