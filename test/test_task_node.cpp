// rostest of the whole system (task.test): the task picks the cube perception chooses
// and places it; the test alone reads the simulator's ground truth to judge where it went.
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/ObjectPoses.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/PlanToPose.h>
#include <vpp_msgs/ServoToCube.h>
#include <vpp_msgs/SpawnCubes.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "task_test_util.h"
#include "vpp_eval/ground_truth.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_motion/kinematics.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_task/grasp.h"
#include "vpp_task/task_node_params.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/robot_limits.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/tag_model.h"
#include "vpp_world/task_config.h"

using vpp_test::armJoints;
using vpp_test::maxDistanceFromObserve;
using vpp_test::pickAndPlace;
using vpp_test::PickPlaceClient;
using vpp_test::sendAndWait;
using vpp_test::spawnRandom;
using vpp_test::truth;

TEST(Task, ACubeAtARandomPoseIsPlacedOnTheTableSpot) { pickAndPlace(3, "table_spot", 0.3); }

TEST(Task, ACubeAtARandomPoseIsPlacedInTheBowl) { pickAndPlace(6, "bowl", -0.5); }

TEST(Task, ACubeAtARandomPoseIsPlacedOnTheShelf) { pickAndPlace(8, "shelf", 1.2); }

// The release lets the arm go as soon as the fingers are clear of the cube: the retreat's
// trajectory is sent while the release's gripper goal still runs, with the fingers already
// 1.5 mm or more wider than where they stopped on the cube, and the cube stays placed.
TEST(Task, TheRetreatStartsOnceTheFingersAreClearOfTheCubeBeforeTheReleaseEnds) {
  struct Seen {
    std::mutex m;
    double stall = -1, gap = 0, gap_at_retreat = -1;
    ros::Time release_sent, release_done, retreat_sent;
  } seen;
  ros::NodeHandle nh;
  auto results = nh.subscribe<control_msgs::GripperCommandActionResult>(
      "gripper_controller/gripper_cmd/result", 10,
      [&](const control_msgs::GripperCommandActionResultConstPtr& r) {
        std::lock_guard<std::mutex> l(seen.m);
        if (r->result.stalled && seen.stall < 0) seen.stall = r->result.position;
        if (!seen.release_sent.isZero() && seen.release_done.isZero()) seen.release_done = r->header.stamp;
      });
  auto grips = nh.subscribe<control_msgs::GripperCommandActionGoal>(
      "gripper_controller/gripper_cmd/goal", 10,
      [&](const control_msgs::GripperCommandActionGoalConstPtr& g) {
        std::lock_guard<std::mutex> l(seen.m);
        if (seen.stall > 0 && seen.release_sent.isZero() && g->goal.command.position > seen.stall)
          seen.release_sent = g->header.stamp;
      });
  auto arm = nh.subscribe<control_msgs::FollowJointTrajectoryActionGoal>(
      "arm_controller/follow_joint_trajectory/goal", 10,
      [&](const control_msgs::FollowJointTrajectoryActionGoalConstPtr& g) {
        std::lock_guard<std::mutex> l(seen.m);
        if (!seen.release_sent.isZero() && seen.retreat_sent.isZero()) {
          seen.retreat_sent = g->header.stamp;
          seen.gap_at_retreat = seen.gap;
        }
      });
  const std::string finger = vpp_ros::findSpec(vpp_task::taskNodeParams(), "finger_joint").text_default;
  auto joints = nh.subscribe<sensor_msgs::JointState>(
      "joint_states", 100, [&](const sensor_msgs::JointStateConstPtr& j) {
        std::lock_guard<std::mutex> l(seen.m);
        for (size_t k = 0; k < j->name.size() && k < j->position.size(); ++k)
          if (j->name[k] == finger) seen.gap = 2 * j->position[k];
      });
  pickAndPlace(12, "table_spot", -0.4);
  ros::Duration(0.5).sleep();
  std::lock_guard<std::mutex> l(seen.m);
  ASSERT_GT(seen.stall, 0) << "the fingers never stopped on the cube";
  ASSERT_FALSE(seen.release_sent.isZero()) << "no release was seen";
  ASSERT_FALSE(seen.retreat_sent.isZero()) << "no arm goal followed the release";
  ASSERT_FALSE(seen.release_done.isZero()) << "the release never ended";
  std::printf(
      "release: sent %.3f s, retreat sent %.3f s later (fingers %.1f mm, stopped at %.1f), release ended "
      "%.3f s after it\n",
      seen.release_sent.toSec(), (seen.retreat_sent - seen.release_sent).toSec(), seen.gap_at_retreat * 1e3,
      seen.stall * 1e3, (seen.release_done - seen.release_sent).toSec());
  EXPECT_LT(seen.retreat_sent, seen.release_done) << "the retreat waited for the release to end";
  EXPECT_GE(seen.gap_at_retreat, seen.stall + 0.0015) << "the retreat started with the fingers on the cube";
}

TEST(Task, ThreeCubesAreAllPlaced) {
  spawnRandom(3, 21);
  const std::vector<std::pair<std::string, double>> goals = {
      {"bowl", 0.4}, {"shelf", -0.3}, {"table_spot", 1.0}};
  for (const auto& [region, yaw] : goals) {
    vpp_msgs::PickPlaceGoal goal;
    goal.region = region;
    goal.yaw = yaw;
    const auto r = sendAndWait(goal);
    ASSERT_TRUE(r && r->success) << region << ": " << (r ? r->message : "no result");
  }
  const auto scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  const auto cubes = truth();
  ASSERT_EQ(cubes.size(), 3u);
  for (const auto& [region, yaw] : goals) {
    double nearest = 1e9;
    for (const auto& c : cubes)
      nearest = std::min(nearest, (c.translation() - scene.places.at(region)).norm());
    EXPECT_LT(nearest, 0.01) << region;
  }
}

// all_cubes: every cube in view, one after another onto the shelf in a row, until the
// observe pose sees none; then success with the count (the task's own verdict, checked
// here against ground truth: each slot holds a cube, upright, turned as asked).
TEST(Task, EveryCubeInViewIsPlacedInARowUntilNoneIsLeft) {
  // Seed 34 (seed 33's scene, where a pick's later looks may take a neighbour, is clutter.test's).
  const auto r = vpp_test::clearIntoShelfRow(3, 34);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->cube_messages.size(), 3u);
  std::printf("all_cubes: %s in %.1f s simulated\n", r->message.c_str(), r->total_time);
}

// The second look on the whole system: the camera started 3 cm and 10 deg (about an
// oblique axis) off its pre-grasp pose above a cube; the task's IBVS brings the corners
// below 0.5 px and the camera to that pose (the goal pose from ground truth).
// A tagged cube is servoed on its top tag's four corners (perception/tags).
void servoFromOffThePregrasp(bool tagged) {
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  vpp_msgs::SpawnCubes spawn;
  spawn.request.count = 1;
  spawn.request.tagged = tagged ? 1 : 0;
  spawn.request.region = "table";
  spawn.request.rng_seed = 51;
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn) && spawn.response.success);
  ros::Duration(0.5).sleep();
  const auto cubes = truth();
  ASSERT_EQ(cubes.size(), 1u);
  const auto cube = vpp_world::loadCubeSpec(std::string(VPP_CONFIG_DIR) + "/cube.yaml");
  const double e = cube.edge;
  const Eigen::Isometry3d face = tagged ? cubes[0] * vpp_world::cubeTagFrame(e, vpp_world::CubeFace::kPosZ) *
                                              vpp_world::cubeFaceInTagFrame(e)
                                        : cubes[0] * vpp_world::faceFrame(cube, vpp_world::CubeFace::kPosZ);
  ASSERT_GT(-face.linear().col(2).z(), 0.99) << "the cube rests on its bottom face";
  const vpp_motion::Kinematics tool_kin(VPP_URDF, "tool"), camera_kin(VPP_URDF, "camera_optical");
  const vpp_motion::ArmVector q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
  const Eigen::Isometry3d tool_to_camera = tool_kin.tipPose(q_ob).inverse() * camera_kin.tipPose(q_ob);
  double pregrasp_distance =
      vpp_ros::findSpec(vpp_task::taskNodeParams(), "pregrasp_distance").number_default;
  ros::param::get("vpp_task/pregrasp_distance", pregrasp_distance);
  const Eigen::Isometry3d pregrasp = vpp_task::backOff(
      vpp_task::graspToolPose(face, cube.edge, tool_kin.tipPose(q_ob).linear().col(0)), pregrasp_distance);
  const Eigen::Isometry3d camera_goal = pregrasp * tool_to_camera;
  Eigen::Isometry3d camera_start = camera_goal;
  camera_start.translation() += Eigen::Vector3d(0.02, -0.02, 0.01);
  camera_start.linear() =
      camera_start.linear() *
      Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d(1, 1, 1).normalized()).toRotationMatrix();

  vpp_msgs::PlanToPose plan;
  plan.request.goal.header.frame_id = "world";
  plan.request.goal.pose = tf2::toMsg(Eigen::Isometry3d(camera_start * tool_to_camera.inverse()));
  plan.request.options.margin = -1;
  ASSERT_TRUE(ros::service::waitForService("vpp_motion/plan_to_pose", ros::Duration(60)));
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_pose", plan));
  ASSERT_EQ(plan.response.plan.error_code, 0) << plan.response.plan.message;
  actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction> arm(
      "arm_controller/follow_joint_trajectory", true);
  ASSERT_TRUE(arm.waitForServer(ros::Duration(60)));
  control_msgs::FollowJointTrajectoryGoal move;
  move.trajectory = plan.response.plan.trajectory;
  arm.sendGoal(move);
  ASSERT_TRUE(arm.waitForResult(ros::Duration(120)));
  ASSERT_EQ(arm.getResult()->error_code, 0) << arm.getResult()->error_string;

  vpp_msgs::ServoToCube servo;
  ASSERT_TRUE(ros::service::waitForService("vpp_task/servo_to_cube", ros::Duration(60)));
  ASSERT_TRUE(ros::service::call("vpp_task/servo_to_cube", servo));
  std::printf("%s: servo from 3 cm / 10 deg off: %s\n", tagged ? "tagged cube" : "marked cube",
              servo.response.message.c_str());
  EXPECT_TRUE(servo.response.success) << servo.response.message;
  EXPECT_GT(servo.response.initial_rms_px, 30.0) << "it really started far off";
  EXPECT_LT(servo.response.final_rms_px, 0.5);
  ros::Duration(0.3).sleep();  // the arm at rest after the last command
  const auto joints = armJoints();
  ASSERT_EQ(joints.size(), 7u);
  vpp_motion::ArmVector q_end;
  std::copy(joints.begin(), joints.end(), q_end.begin());
  const Eigen::Isometry3d camera_end = camera_kin.tipPose(q_end);
  const double pos_err = (camera_end.translation() - camera_goal.translation()).norm();
  const double rot_err = Eigen::AngleAxisd(camera_end.linear().transpose() * camera_goal.linear()).angle();
  std::printf("camera %.2f mm and %.3f deg from its pre-grasp pose (ground truth)\n", pos_err * 1e3,
              rot_err * 180 / M_PI);
  EXPECT_LT(pos_err, 0.003);
  EXPECT_LT(rot_err, 1.0 * M_PI / 180);
}

TEST(Task, TheSecondLookServoesFromThreeCentimetresAndTenDegreesOffToBelowHalfAPixel) {
  servoFromOffThePregrasp(false);
}

TEST(Task, OnATaggedCubeTheSecondLookServoesOnTheTagsCornersToBelowHalfAPixel) {
  servoFromOffThePregrasp(true);
}

TEST(Task, ATargetOutOfReachIsRefusedAndTheArmWaitsAtTheObservePose) {
  spawnRandom(1, 31);
  vpp_msgs::PickPlaceGoal goal;
  goal.use_target = true;
  goal.target.x = 1.6;  // beyond the iiwa 14's 0.82 m reach from joint 2
  goal.target.y = 0.0;
  goal.target.z = 0.3;
  const auto before = truth();
  const auto r = sendAndWait(goal);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_NE(r->message.find("out of reach"), std::string::npos) << r->message;
  EXPECT_LT(maxDistanceFromObserve(armJoints()), 0.01) << "the arm is back at q_ob";
  const auto after = truth();
  ASSERT_EQ(before.size(), 1u);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_LT((after[0].translation() - before[0].translation()).norm(), 0.002) << "the cube was not touched";
}

TEST(Task, WithTheCameraCoveredTheTaskSeesNoCubeAndDoesNotMoveBlindly) {
  spawnRandom(1, 41);
  std_srvs::SetBool cover;
  cover.request.data = true;
  ASSERT_TRUE(ros::service::call("sim/cover_camera", cover));
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "bowl";
  const auto before = truth();
  const auto r = sendAndWait(goal);
  cover.request.data = false;
  ASSERT_TRUE(ros::service::call("sim/cover_camera", cover));
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_NE(r->message.find("no cube seen: the frames stayed dark"), std::string::npos) << r->message;
  EXPECT_LT(maxDistanceFromObserve(armJoints()), 0.01) << "the arm went to q_ob to look, and no further";
  const auto after = truth();
  ASSERT_EQ(after.size(), 1u);
  EXPECT_LT((after[0].translation() - before[0].translation()).norm(), 0.002) << "the cube was not touched";
}

// Covered for 2 s of wall time as the goal starts: the first look waits for light
// (~dark_frame_wait) and the goal places the cube.
TEST(Task, ACameraCoveredForTwoSecondsIsWaitedOutAndTheCubePlaced) {
  spawnRandom(1, 43);
  std_srvs::SetBool cover;
  cover.request.data = true;
  ASSERT_TRUE(ros::service::call("sim/cover_camera", cover));
  std::thread uncover([] {
    ros::WallDuration(2.0).sleep();
    std_srvs::SetBool c;
    c.request.data = false;
    ros::service::call("sim/cover_camera", c);
  });
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "table_spot";
  const auto r = sendAndWait(goal);
  uncover.join();
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->success) << r->message;
  const auto judged = vpp_eval::judgePlacement(
      truth(), vpp_world::loadCubeSpec(VPP_CONFIG_DIR "/cube.yaml"),
      vpp_world::loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml").places.at("table_spot"), 0.0);
  EXPECT_TRUE(vpp_eval::placed(judged)) << judged.err_m * 1e3 << " mm";
}

// AprilTags: a goal names a tagged cube by the tag on one of its side faces; with a marked
// cube and another tagged cube beside it, that one cube, and no other, ends in the bowl,
// upright and turned as asked (ground truth, by body name).
TEST(Task, ATaggedCubeNamedByOneOfItsTagsIsPlacedAndNoOther) {
  const vpp_sim::SceneInputs scene = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
  ASSERT_GE(scene.tags.cube_count, 2);
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  vpp_msgs::SpawnCubes spawn;
  spawn.request.count = 3;
  spawn.request.tagged = 2;
  spawn.request.region = "table";
  spawn.request.rng_seed = 61;
  spawn.request.random_face = true;
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.5).sleep();
  const std::string named = vpp_sim::cubeBodyName(scene.scene.cube_pool + 1);
  std::vector<std::string> names_before;
  const auto before = vpp_eval::groundTruthCubes(300, &names_before);
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "bowl";
  goal.yaw = 0.6;
  goal.use_tag = true;
  goal.tag_id = scene.tags.tagId(1, vpp_world::CubeFace::kNegY);
  const auto r = sendAndWait(goal);
  ASSERT_TRUE(r);
  ASSERT_TRUE(r->success) << r->message;
  EXPECT_NE(r->message.find("tagged cube 1"), std::string::npos) << r->message;
  std::vector<std::string> names;
  const auto after = vpp_eval::groundTruthCubes(300, &names);
  ASSERT_EQ(after.size(), 3u);
  ASSERT_EQ(names, names_before);
  for (size_t i = 0; i < after.size(); ++i) {
    if (names[i] == named) {
      // The goal's yaw turns a tagged cube's top tag (its M1 to M2).
      const auto judged =
          vpp_eval::judgeTaggedPlacement({after[i]}, scene.tags, scene.scene.places.at("bowl"), goal.yaw);
      EXPECT_TRUE(vpp_eval::placed(judged))
          << named << ": " << judged.err_m * 1e3 << " mm, " << judged.yaw_err * 180 / M_PI << " deg";
      std::printf(
          "tagged cube 1 (tag %d): %.2f mm, %.2f deg from the target, %d IBVS iterations to %.2f px\n",
          goal.tag_id, judged.err_m * 1e3, judged.yaw_err * 180 / M_PI, r->ibvs_iterations,
          r->ibvs_final_rms_px);
    } else {
      EXPECT_LT((after[i].translation() - before[i].translation()).norm(), 0.002) << names[i] << " was moved";
    }
  }
}

// A tagged box (40 x 60 x 30 mm) named by one of its tags, beside a marked cube and the
// other box: it, and nothing else, ends on the shelf with its bottom where a cube's would
// be, turned as asked; the gripper closed on it across its narrower side (the close's
// stall width, from the driver's action result).
TEST(Task, ATaggedBoxNamedByItsTagIsGraspedAcrossItsNarrowSideAndPlaced) {
  const vpp_sim::SceneInputs scene = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
  ASSERT_GE(scene.tags.box_count, 2);
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  vpp_msgs::SpawnCubes spawn;
  spawn.request.count = 3;
  spawn.request.boxes = 2;
  spawn.request.region = "table";
  spawn.request.rng_seed = 17;
  spawn.request.random_face = true;
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.5).sleep();
  const int box = scene.tags.cube_count + 1;  // the second box
  const std::string named = vpp_sim::cubeBodyName(scene.scene.cube_pool + box);
  std::vector<std::string> names_before;
  const auto before = vpp_eval::groundTruthCubes(300, &names_before);
  // The box's top face at the start, and the side the fingers should span.
  double narrow = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    if (names_before[i] != named) continue;
    const Eigen::Vector3d up = (before[i].linear().transpose() * Eigen::Vector3d::UnitZ()).cwiseAbs();
    Eigen::Index axis = 0;
    up.maxCoeff(&axis);
    narrow = 1e9;
    for (int k = 0; k < 3; ++k)
      if (k != axis) narrow = std::min(narrow, scene.tags.box_size[k]);
  }
  ASSERT_GT(narrow, 0) << named << " is not in the scene";
  std::mutex m;
  std::vector<double> stalls;  // the gripper's stall widths, m
  ros::NodeHandle nh;
  auto sub = nh.subscribe<control_msgs::GripperCommandActionResult>(
      "gripper_controller/gripper_cmd/result", 10,
      [&](const control_msgs::GripperCommandActionResultConstPtr& r) {
        std::lock_guard<std::mutex> l(m);
        if (r->result.stalled) stalls.push_back(r->result.position);
      });
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "shelf";
  goal.yaw = -1.2;
  goal.use_tag = true;
  goal.tag_id = scene.tags.tagId(box, vpp_world::CubeFace::kPosX);
  const auto r = sendAndWait(goal);
  ASSERT_TRUE(r);
  ASSERT_TRUE(r->success) << r->message;
  EXPECT_NE(r->message.find("tagged box 1"), std::string::npos) << r->message;
  {
    std::lock_guard<std::mutex> l(m);
    ASSERT_FALSE(stalls.empty()) << "the gripper never closed on anything";
    EXPECT_NEAR(stalls.back(), narrow, 0.003) << "the fingers closed on " << stalls.back() * 1e3 << " mm";
  }
  std::vector<std::string> names;
  const auto after = vpp_eval::groundTruthCubes(300, &names);
  ASSERT_EQ(names, names_before);
  for (size_t i = 0; i < after.size(); ++i) {
    if (names[i] == named) {
      const auto judged = vpp_eval::judgeTaggedPlacement({after[i]}, scene.tags,
                                                         scene.scene.places.at("shelf"), goal.yaw, box);
      EXPECT_TRUE(vpp_eval::placed(judged))
          << named << ": " << judged.err_m * 1e3 << " mm, " << judged.yaw_err * 180 / M_PI << " deg";
      std::printf(
          "tagged box 1 (tag %d): closed on %.1f mm (narrow side %.0f mm), %.2f mm, %.2f deg from the "
          "target\n",
          goal.tag_id, stalls.back() * 1e3, narrow * 1e3, judged.err_m * 1e3, judged.yaw_err * 180 / M_PI);
    } else {
      EXPECT_LT((after[i].translation() - before[i].translation()).norm(), 0.002) << names[i] << " was moved";
    }
  }
}

// A tag on no tagged cube is refused before the arm moves; a tagged cube not in the scene
// is a failure naming it, never a success.
TEST(Task, AnUnknownTagIdIsRefusedAndAnAbsentTaggedCubeIsNotFound) {
  const vpp_world::TagSpec tags = vpp_world::loadTagSpec(VPP_CONFIG_DIR "/tags.yaml");
  spawnRandom(1, 71);  // one marked cube, no tagged one
  const auto joints_before = armJoints();
  vpp_msgs::PickPlaceGoal board;
  board.region = "bowl";
  board.use_tag = true;
  board.tag_id = tags.board.first_id;  // a board tag: on no cube
  const auto r = sendAndWait(board);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_NE(r->message.find("on no tagged cube"), std::string::npos) << r->message;
  vpp_test::expectArmUnmoved(joints_before);
  const auto cubes_before = truth();
  vpp_msgs::PickPlaceGoal absent = board;
  absent.tag_id = tags.tagId(0, vpp_world::CubeFace::kPosZ);
  const auto r2 = sendAndWait(absent);
  ASSERT_TRUE(r2);
  EXPECT_FALSE(r2->success);
  EXPECT_NE(r2->message.find("no tag of tagged cube 0"), std::string::npos) << r2->message;
  const auto cubes_after = truth();
  ASSERT_EQ(cubes_after.size(), 1u);
  EXPECT_LT((cubes_after[0].translation() - cubes_before[0].translation()).norm(), 0.002)
      << "the marked cube was not taken in its place";
}

TEST(Task, AnUnknownRegionANaNTargetANaNYawAndAPileAreRefusedBeforeTheArmMoves) {
  PickPlaceClient client("pick_place", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60)));
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "garage";
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(60)));
  EXPECT_FALSE(client.getResult()->success);
  EXPECT_NE(client.getResult()->message.find("garage"), std::string::npos) << client.getResult()->message;
  const auto before = armJoints();
  vpp_msgs::PickPlaceGoal nan_target;
  nan_target.use_target = true;
  nan_target.target.x = std::nan("");
  const auto r = sendAndWait(nan_target);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_NE(r->message.find("NaN"), std::string::npos) << r->message;
  vpp_msgs::PickPlaceGoal nan_yaw;
  nan_yaw.region = "bowl";
  nan_yaw.yaw = std::nan("");
  const auto r2 = sendAndWait(nan_yaw);
  ASSERT_TRUE(r2);
  EXPECT_FALSE(r2->success);
  EXPECT_NE(r2->message.find("yaw"), std::string::npos) << r2->message;
  vpp_msgs::PickPlaceGoal piled;  // every cube onto one spot
  piled.region = "shelf";
  piled.all_cubes = true;
  const auto r3 = sendAndWait(piled);
  ASSERT_TRUE(r3);
  EXPECT_FALSE(r3->success);
  EXPECT_NE(r3->message.find("row_step"), std::string::npos) << r3->message;
  vpp_test::expectArmUnmoved(before);
}

// Canceled while carrying the cube: the goal stops at its next step, puts the cube back
// where it was picked, ends PREEMPTED with its account, and the next goal places the cube.
TEST(Task, AGoalCanceledWhileCarryingTheCubePutsItBackAndEndsPreempted) {
  spawnRandom(1, 47);
  const auto before = truth();
  ASSERT_EQ(before.size(), 1u);
  PickPlaceClient client("pick_place", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60)));
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "bowl";
  std::atomic<bool> canceled{false};
  client.sendGoal(goal, PickPlaceClient::SimpleDoneCallback(), PickPlaceClient::SimpleActiveCallback(),
                  [&](const vpp_msgs::PickPlaceFeedbackConstPtr& f) {
                    if (f->state == "place" && !canceled.exchange(true)) client.cancelGoal();
                  });
  ASSERT_TRUE(client.waitForResult(ros::Duration(600)));
  ASSERT_TRUE(canceled);
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::PREEMPTED) << client.getState().toString();
  const auto r = client.getResult();
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_NE(r->message.find("canceled by the client"), std::string::npos) << r->message;
  EXPECT_NE(r->message.find("put down"), std::string::npos) << r->message;
  const auto after = truth();
  ASSERT_EQ(after.size(), 1u);
  EXPECT_LT((after[0].translation() - before[0].translation()).norm(), 0.01)
      << "put back where it was picked";
  const auto again = sendAndWait(goal);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->success) << again->message;
}

// A client up before /use_sim_time stamps its goal in wall time (about 1.8e9 s). The goals
// that follow, stamped in simulated time, are still taken in arrival order and each gets the
// task's own account, not RECALLED.
TEST(Task, GoalsAreTakenInArrivalOrderWhateverTheirStamps) {
  ros::NodeHandle nh;
  std::mutex m;
  std::vector<vpp_msgs::PickPlaceActionResult> results;
  ros::Subscriber sub = nh.subscribe<vpp_msgs::PickPlaceActionResult>(
      "pick_place/result", 10, [&](const vpp_msgs::PickPlaceActionResultConstPtr& r) {
        std::lock_guard<std::mutex> l(m);
        results.push_back(*r);
      });
  ros::Publisher pub = nh.advertise<vpp_msgs::PickPlaceActionGoal>("pick_place/goal", 10);
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(60);
  while ((pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0) && ros::WallTime::now() < give_up)
    ros::WallDuration(0.05).sleep();
  ASSERT_GT(pub.getNumSubscribers(), 0u);
  ros::WallDuration(0.5).sleep();
  const std::vector<std::pair<std::string, std::string>> sent = {
      {"wall-stamped", "garage"}, {"sim-stamped-1", "attic"}, {"sim-stamped-2", "cellar"}};
  for (const auto& [id, region] : sent) {
    vpp_msgs::PickPlaceActionGoal g;
    g.goal_id.id = id;
    g.goal_id.stamp = id == "wall-stamped" ? ros::Time(ros::WallTime::now().toSec()) : ros::Time::now();
    g.header.stamp = g.goal_id.stamp;
    g.goal.region = region;
    pub.publish(g);
  }
  while (ros::WallTime::now() < give_up) {
    {
      std::lock_guard<std::mutex> l(m);
      if (results.size() >= sent.size()) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  std::lock_guard<std::mutex> l(m);
  ASSERT_EQ(results.size(), sent.size());
  for (size_t k = 0; k < sent.size(); ++k) {
    EXPECT_EQ(results[k].status.goal_id.id, sent[k].first) << "answered in arrival order";
    EXPECT_EQ(int(results[k].status.status), int(actionlib_msgs::GoalStatus::ABORTED))
        << results[k].status.text;
    EXPECT_NE(results[k].result.message.find(sent[k].second), std::string::npos) << results[k].result.message;
  }
  // And a client's goal after them.
  vpp_msgs::PickPlaceGoal after;
  after.region = "loft";
  PickPlaceClient client("pick_place", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60)));
  client.sendGoal(after);
  ASSERT_TRUE(client.waitForResult(ros::Duration(60)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED) << client.getState().getText();
  EXPECT_NE(client.getResult()->message.find("loft"), std::string::npos) << client.getResult()->message;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_task_node");
  ros::NodeHandle nh;  // keeps the node up between tests (it shuts down with its last handle)
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
