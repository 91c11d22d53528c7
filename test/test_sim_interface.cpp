// rostest of the vpp_sim node through its real ROS interface (sim.test): rates, the
// camera against its CameraInfo and tf, trajectory following and refusals, the gripper,
// bad input. Ground truth is read here, as evaluation code may.
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <vpp_msgs/FrameDemand.h>
#include <vpp_msgs/GripperState.h>
#include <vpp_msgs/ObjectPoses.h>
#include <vpp_msgs/SpawnCubes.h>

#include <Eigen/Geometry>
#include <atomic>
#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>

#include "blue_face.h"
#include "ros_fixture.h"

namespace {

using TrajectoryClient = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;
using GripperClient = actionlib::SimpleActionClient<control_msgs::GripperCommandAction>;
const std::vector<double> kObserve = vpp_test::observeJoints();
const std::vector<std::string> kJoints = {"iiwa_joint_1", "iiwa_joint_2", "iiwa_joint_3", "iiwa_joint_4",
                                          "iiwa_joint_5", "iiwa_joint_6", "iiwa_joint_7"};

class SimInterface : public vpp_test::RosSuite {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ros::service::waitForService("sim/reset", ros::Duration(30)));
    std_srvs::Trigger reset;
    ASSERT_TRUE(ros::service::call("sim/reset", reset));
    joints_sub_ = nh_->subscribe<sensor_msgs::JointState>("joint_states", 10, [this](const auto& m) {
      std::lock_guard<std::mutex> l(mutex_);
      last_joints_ = *m;
    });
    trajectory_ = std::make_unique<TrajectoryClient>("arm_controller/follow_joint_trajectory", true);
    ASSERT_TRUE(trajectory_->waitForServer(ros::Duration(30)));
  }

  static control_msgs::FollowJointTrajectoryGoal goalTo(const std::vector<double>& q, double seconds) {
    control_msgs::FollowJointTrajectoryGoal g;
    g.trajectory.joint_names = kJoints;
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions = q;
    p.time_from_start = ros::Duration(seconds);
    g.trajectory.points.push_back(p);
    return g;
  }

  // The arm's joints from the latest joint_states; the subscriber of this test's SetUp may
  // not have had one yet, so wait for it (up to 5 s wall).
  std::vector<double> armPositions() {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(5.0);
    for (;;) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (last_joints_.position.size() >= 7)
          return std::vector<double>(last_joints_.position.begin(), last_joints_.position.begin() + 7);
      }
      if (ros::WallTime::now() > until) {
        ADD_FAILURE() << "no joint_states with the arm's 7 joints in 5 s";
        return std::vector<double>(7, 0.0);
      }
      ros::WallDuration(0.01).sleep();
    }
  }

  void moveToObserve() {
    trajectory_->sendGoal(goalTo(kObserve, 3.0));
    ASSERT_TRUE(trajectory_->waitForResult(ros::Duration(60)));
    ASSERT_EQ(trajectory_->getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
        << trajectory_->getResult()->error_string;
  }

  std::mutex mutex_;
  sensor_msgs::JointState last_joints_;
  ros::Subscriber joints_sub_;
  std::unique_ptr<TrajectoryClient> trajectory_;
};

}  // namespace

TEST_F(SimInterface, PublishesEverythingAtTheExpectedRatesOnSimulatedTime) {
  std::atomic<int> clock{0}, joints{0}, images{0}, infos{0}, gripper{0}, truth{0};
  auto s1 = nh_->subscribe<rosgraph_msgs::Clock>("/clock", 1000, [&](const auto&) { ++clock; });
  auto s2 = nh_->subscribe<sensor_msgs::JointState>("joint_states", 100, [&](const auto&) { ++joints; });
  auto s3 = nh_->subscribe<sensor_msgs::Image>("camera/image_raw", 10, [&](const auto&) { ++images; });
  auto s4 = nh_->subscribe<sensor_msgs::CameraInfo>("camera/camera_info", 10, [&](const auto&) { ++infos; });
  auto s5 = nh_->subscribe<vpp_msgs::GripperState>("gripper/state", 100, [&](const auto&) { ++gripper; });
  auto s6 = nh_->subscribe<vpp_msgs::ObjectPoses>("ground_truth/cubes", 100, [&](const auto&) { ++truth; });
  // Every subscription connected (wall time: the simulator may run many times faster).
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60);
  while (!(clock && joints && images && infos && gripper && truth) && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_TRUE(clock && joints && images && infos && gripper && truth) << "a topic never arrived";
  clock = joints = images = infos = gripper = truth = 0;
  const double seconds = 3.0;
  ros::Duration(seconds).sleep();
  EXPECT_NEAR(joints / seconds, 100, 15);
  EXPECT_NEAR(images / seconds, 30, 5);
  EXPECT_NEAR(infos / seconds, 30, 5);
  EXPECT_NEAR(gripper / seconds, 50, 10);
  EXPECT_NEAR(truth / seconds, 30, 5);
  // 1 kHz are published; a busy subscriber may drop some, so only the granularity is asserted.
  EXPECT_GT(clock / seconds, 200) << "clock messages received per simulated second";
}

TEST_F(SimInterface, CameraInfoIsDerivedFromTheCameraModel) {
  // camera_info comes with the frames, and frames are rendered for someone who takes them.
  auto frames =
      nh_->subscribe<sensor_msgs::Image>("camera/image_raw", 1, [&](const sensor_msgs::ImageConstPtr&) {});
  const auto info =
      ros::topic::waitForMessage<sensor_msgs::CameraInfo>("camera/camera_info", ros::Duration(30));
  ASSERT_TRUE(info);
  EXPECT_EQ(info->width, 1024u);
  EXPECT_EQ(info->height, 1024u);
  EXPECT_NEAR(info->K[0], 512.0 / std::tan(M_PI / 6), 1e-6);
  EXPECT_NEAR(info->K[4], 512.0 / std::tan(M_PI / 6), 1e-6);
  EXPECT_DOUBLE_EQ(info->K[2], 511.5);
  EXPECT_DOUBLE_EQ(info->K[5], 511.5);
  EXPECT_EQ(info->header.frame_id, "camera_optical");
}

// The depth stream: registered to the colour frames (the same stamps, frame and K), reading
// a cube's top and the table where tf and ground truth put them, within its noise.
TEST_F(SimInterface, TheDepthStreamIsRegisteredToTheColourFramesAndReadsACubesTopAndTheTable) {
  moveToObserve();
  vpp_msgs::SpawnCubes spawn;
  geometry_msgs::Pose pose;
  pose.position.x = 0.56;
  pose.position.y = -0.05;
  pose.position.z = 0.175;
  pose.orientation.w = 1;
  spawn.request.poses.push_back(pose);
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.3).sleep();
  std::mutex m;
  std::map<double, sensor_msgs::ImageConstPtr> colour;
  sensor_msgs::ImageConstPtr depth;
  auto cs =
      nh_->subscribe<sensor_msgs::Image>("camera/image_raw", 10, [&](const sensor_msgs::ImageConstPtr& i) {
        std::lock_guard<std::mutex> l(m);
        colour[i->header.stamp.toSec()] = i;
      });
  auto ds = nh_->subscribe<sensor_msgs::Image>("camera/depth/image_rect_raw", 10,
                                               [&](const sensor_msgs::ImageConstPtr& i) {
                                                 std::lock_guard<std::mutex> l(m);
                                                 if (!depth) depth = i;
                                               });
  const auto info =
      ros::topic::waitForMessage<sensor_msgs::CameraInfo>("camera/camera_info", ros::Duration(30));
  const auto depth_info =
      ros::topic::waitForMessage<sensor_msgs::CameraInfo>("camera/depth/camera_info", ros::Duration(30));
  ASSERT_TRUE(info && depth_info);
  for (int k = 0; k < 9; ++k) EXPECT_DOUBLE_EQ(depth_info->K[k], info->K[k]) << "K[" << k << "]";
  EXPECT_EQ(depth_info->header.frame_id, "camera_optical");
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(30);
  auto registered = [&] {
    std::lock_guard<std::mutex> l(m);
    return depth && colour.count(depth->header.stamp.toSec());
  };
  while (!registered() && ros::WallTime::now() < until) ros::WallDuration(0.01).sleep();
  ASSERT_TRUE(registered()) << "no depth frame with a colour frame of the same stamp";
  ASSERT_EQ(depth->encoding, "16UC1");
  ASSERT_EQ(depth->header.frame_id, "camera_optical");
  ASSERT_EQ(depth->width, info->width);
  ASSERT_EQ(depth->height, info->height);
  ASSERT_EQ(depth->step, 2 * depth->width);
  const cv::Mat mm(depth->height, depth->width, CV_16UC1, const_cast<uint8_t*>(depth->data.data()),
                   depth->step);
  EXPECT_GT(cv::countNonZero(mm), 0.9 * mm.total()) << "at most a tenth of the frame without a reading";
  const Eigen::Isometry3d world_to_camera = tf2::transformToEigen(
      tf_buffer_->lookupTransform("camera_optical", "world", depth->header.stamp, ros::Duration(5)));
  const auto truth =
      ros::topic::waitForMessage<vpp_msgs::ObjectPoses>("ground_truth/cubes", ros::Duration(30));
  ASSERT_TRUE(truth && truth->poses.size() == 1u);
  const auto& c = truth->poses[0].position;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(c.x, c.y, c.z + 0.025), Eigen::Vector3d(0.45, 0.10, 0.15)}) {
    const Eigen::Vector3d q = world_to_camera * p;
    const int u = static_cast<int>(std::lround(info->K[0] * q.x() / q.z() + info->K[2]));
    const int v = static_cast<int>(std::lround(info->K[4] * q.y() / q.z() + info->K[5]));
    std::vector<double> readings;  // a 7 x 7 patch's readings: their median
    for (int dv = -3; dv <= 3; ++dv)
      for (int du = -3; du <= 3; ++du)
        if (mm.at<uint16_t>(v + dv, u + du) > 0) readings.push_back(mm.at<uint16_t>(v + dv, u + du));
    ASSERT_GT(readings.size(), 40u) << "at " << p.transpose();
    std::nth_element(readings.begin(), readings.begin() + readings.size() / 2, readings.end());
    EXPECT_NEAR(readings[readings.size() / 2], 1000 * q.z(), 1.5) << "mm at " << p.transpose();
  }
}

TEST_F(SimInterface, FollowsATrajectoryToTheObservePoseWithin1mrad) {
  moveToObserve();
  ros::Duration(0.5).sleep();
  const std::vector<double> q = armPositions();
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(q[i], kObserve[i], 1e-3) << kJoints[i];
}

TEST_F(SimInterface, ASpawnedCubeAppearsWhereItsProjectionSays) {
  moveToObserve();
  vpp_msgs::SpawnCubes spawn;
  geometry_msgs::Pose pose;
  pose.position.x = 0.50;
  pose.position.y = 0.06;
  pose.position.z = 0.175;
  pose.orientation.w = std::cos(0.2);
  pose.orientation.z = std::sin(0.2);
  spawn.request.poses.push_back(pose);
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.3).sleep();
  auto frames =
      nh_->subscribe<sensor_msgs::Image>("camera/image_raw", 1, [&](const sensor_msgs::ImageConstPtr&) {});
  const auto info =
      ros::topic::waitForMessage<sensor_msgs::CameraInfo>("camera/camera_info", ros::Duration(30));
  const auto image = ros::topic::waitForMessage<sensor_msgs::Image>("camera/image_raw", ros::Duration(30));
  ASSERT_TRUE(info && image);
  ASSERT_EQ(image->encoding, "rgb8");
  const geometry_msgs::TransformStamped t =
      tf_buffer_->lookupTransform("camera_optical", "world", image->header.stamp, ros::Duration(5));
  const Eigen::Isometry3d world_to_camera = tf2::transformToEigen(t);
  const Eigen::Vector3d top = world_to_camera * Eigen::Vector3d(0.50, 0.06, 0.2);
  const Eigen::Vector2d expected(info->K[0] * top.x() / top.z() + info->K[2],
                                 info->K[4] * top.y() / top.z() + info->K[5]);
  // Largest blue region, holes filled: its centroid is the top face's centre.
  const cv::Mat rgb(image->height, image->width, CV_8UC3, const_cast<uint8_t*>(image->data.data()),
                    image->step);
  Eigen::Vector2d seen;
  ASSERT_TRUE(vpp_test::blueFaceCentroid(rgb, &seen));
  EXPECT_LT((seen - expected).norm(), 2.0)
      << "seen " << seen.transpose() << " expected " << expected.transpose();
  // Ground truth agrees with what was spawned.
  const auto truth =
      ros::topic::waitForMessage<vpp_msgs::ObjectPoses>("ground_truth/cubes", ros::Duration(300));
  ASSERT_TRUE(truth);
  ASSERT_EQ(truth->poses.size(), 1u);
  EXPECT_NEAR(truth->poses[0].position.x, 0.50, 1e-3);
}

TEST_F(SimInterface, EachMalformedTrajectoryIsRejectedWithItsCodeAndTheNodeKeepsRunning) {
  using R = control_msgs::FollowJointTrajectoryResult;
  struct Case {
    const char* what;
    control_msgs::FollowJointTrajectoryGoal goal;
    int code;
    const char* reason;  // what error_string starts with
  };
  std::vector<Case> cases;
  auto unknown = goalTo(kObserve, 3);
  unknown.trajectory.joint_names[2] = "wrist";
  cases.push_back({"unknown joint", unknown, R::INVALID_JOINTS, "unknown joint"});
  auto times = goalTo(kObserve, 3);
  times.trajectory.points.push_back(times.trajectory.points[0]);
  cases.push_back({"non-increasing times", times, R::INVALID_GOAL, "times not increasing"});
  auto beyond = goalTo({0, 2.5, 0, 0, 0, 0, 0}, 5);
  cases.push_back({"position beyond the limit", beyond, R::INVALID_GOAL, "limit violation"});
  auto fast = goalTo(kObserve, 3);
  fast.trajectory.points[0].velocities.assign(7, 10.0);
  cases.push_back({"velocity beyond the limit", fast, R::INVALID_GOAL, "limit violation"});
  auto far = goalTo(kObserve, 0.05);
  cases.push_back({"start far from the current state", far, R::INVALID_GOAL, "start too far"});
  auto nan = goalTo(kObserve, 3);
  nan.trajectory.points[0].positions[0] = std::nan("");
  cases.push_back({"NaN position", nan, R::INVALID_GOAL, "point 0 holds NaN"});
  auto huge = goalTo(kObserve, 3);
  huge.trajectory.points[0].positions[0] = 1e300;
  cases.push_back({"huge position", huge, R::INVALID_GOAL, "limit violation"});
  auto empty = goalTo(kObserve, 3);
  empty.trajectory.points.clear();
  cases.push_back({"no points", empty, R::INVALID_GOAL, "the trajectory has no points"});
  while (ros::Time::now().toSec() < 2.0) ros::Duration(0.1).sleep();
  auto old = goalTo(kObserve, 0.5);
  old.trajectory.header.stamp = ros::Time::now() - ros::Duration(1.0);
  cases.push_back({"stamped long ago", old, R::OLD_HEADER_TIMESTAMP, "the trajectory ended"});
  auto tolerance = goalTo(kObserve, 3);
  control_msgs::JointTolerance typo;
  typo.name = "iiwa_joint_8";
  typo.position = 0.1;
  tolerance.path_tolerance.push_back(typo);
  cases.push_back(
      {"tolerance of an unknown joint", tolerance, R::INVALID_JOINTS, "path_tolerance for unknown"});
  for (const Case& c : cases) {
    trajectory_->sendGoal(c.goal);
    ASSERT_TRUE(trajectory_->waitForResult(ros::Duration(30))) << c.what;
    EXPECT_EQ(trajectory_->getState(), actionlib::SimpleClientGoalState::REJECTED) << c.what;
    EXPECT_EQ(trajectory_->getResult()->error_code, c.code)
        << c.what << ": " << trajectory_->getResult()->error_string;
    EXPECT_EQ(trajectory_->getResult()->error_string.rfind(c.reason, 0), 0u)
        << c.what << ": " << trajectory_->getResult()->error_string;
  }
  // Bad velocity commands are ignored too.
  ros::Publisher vel = nh_->advertise<sensor_msgs::JointState>("joint_velocity_command", 1, true);
  sensor_msgs::JointState bad;
  bad.name = kJoints;
  bad.velocity.assign(7, std::nan(""));
  ros::Duration(0.2).sleep();
  vel.publish(bad);
  ros::Duration(0.3).sleep();
  const std::vector<double> q = armPositions();
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(q[i], 0.0, 1e-3) << "the arm did not move";
  moveToObserve();  // and the node still follows a valid trajectory
}

TEST_F(SimInterface, TheGripperClosesOnNothingAndRefusesBadCommands) {
  GripperClient gripper("gripper_controller/gripper_cmd", true);
  ASSERT_TRUE(gripper.waitForServer(ros::Duration(30)));
  auto command = [&](double position, double max_effort) {
    control_msgs::GripperCommandGoal g;
    g.command.position = position;
    g.command.max_effort = max_effort;
    gripper.sendGoal(g);
    EXPECT_TRUE(gripper.waitForResult(ros::Duration(30)));
    return gripper.getState();
  };
  EXPECT_EQ(command(0.0, 500), actionlib::SimpleClientGoalState::REJECTED);  // beyond 235 N
  ASSERT_EQ(command(0.0, 60), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_TRUE(gripper.getResult()->reached_goal);
  EXPECT_FALSE(gripper.getResult()->stalled);
  EXPECT_LT(gripper.getResult()->position, 0.002);
}

TEST_F(SimInterface, AStampInTheFutureSchedulesTheStart) {
  // The arm's path in time, by the joint states' stamps (the simulator's time; this node's
  // clock lags it while physics runs free).
  std::mutex m;
  std::vector<std::pair<ros::Time, std::vector<double>>> path;
  auto sub = nh_->subscribe<sensor_msgs::JointState>(
      "joint_states", 1000, [&](const sensor_msgs::JointStateConstPtr& js) {
        std::lock_guard<std::mutex> l(m);
        path.emplace_back(js->header.stamp,
                          std::vector<double>(js->position.begin(), js->position.begin() + 7));
      });
  auto g = goalTo(kObserve, 3.0);
  const ros::Time start = ros::Time::now() + ros::Duration(1.0);
  g.trajectory.header.stamp = start;
  const std::vector<double> before = armPositions();  // where an earlier test left it
  trajectory_->sendGoal(g);
  ASSERT_TRUE(trajectory_->waitForResult(ros::Duration(60)));
  ASSERT_EQ(trajectory_->getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
      << trajectory_->getResult()->error_string;
  // The result can overtake the motion's last joint_states by a lot under load: read the
  // path once a message from after the trajectory's end has come in (up to 10 s wall).
  const ros::Time after_end = start + ros::Duration(3.2);
  for (const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(10.0);
       ros::WallTime::now() < until; ros::WallDuration(0.01).sleep()) {
    std::lock_guard<std::mutex> l(m);
    if (!path.empty() && path.back().first >= after_end) break;
  }
  // A single point without velocities is followed at constant speed: the joint that travels
  // furthest passes a quarter and three quarters of its travel at 0.75 s and 2.25 s after the
  // stamp (plus the tracking lag, a few milliseconds).
  int j = 0;
  for (int i = 1; i < 7; ++i)
    if (std::abs(kObserve[i] - before[i]) > std::abs(kObserve[j] - before[j])) j = i;
  ASSERT_GT(std::abs(kObserve[j] - before[j]), 0.3) << "the test needs a motion to time";
  auto passes = [&](double fraction) {
    const double level = before[j] + fraction * (kObserve[j] - before[j]);
    const double sign = kObserve[j] > before[j] ? 1.0 : -1.0;
    for (size_t k = 1; k < path.size(); ++k) {
      const double q0 = path[k - 1].second[j], q1 = path[k].second[j];
      if (sign * (q0 - level) < 0 && sign * (q1 - level) >= 0) {
        const double s = (level - q0) / (q1 - q0);
        return (path[k - 1].first - start).toSec() + s * (path[k].first - path[k - 1].first).toSec();
      }
    }
    return -1.0;
  };
  {
    std::lock_guard<std::mutex> l(m);
    ASSERT_GE(path.back().first, after_end) << "no joint_states from after the trajectory's end";
    // Still until the stamp, by the joint states' own stamps (this node's clock, which lags,
    // once read the arm moving after a sleep it counted as 0.8 s).
    int waited = 0;
    for (const auto& [stamp, q] : path) {
      if (stamp >= start) break;
      ++waited;
      for (int i = 0; i < 7; ++i) ASSERT_NEAR(q[i], before[i], 1e-3) << "moved before its start";
    }
    EXPECT_GT(waited, 50) << "joint states at 100 Hz in the second before the start";
    const double quarter = passes(0.25), three_quarters = passes(0.75);
    EXPECT_NEAR(quarter, 0.75, 0.05) << "a quarter of the way " << quarter << " s after the stamp";
    EXPECT_NEAR(three_quarters, 2.25, 0.05) << "three quarters " << three_quarters << " s after the stamp";
  }
  ros::Duration(0.5).sleep();
  const std::vector<double> q = armPositions();
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(q[i], kObserve[i], 0.003);
}

TEST_F(SimInterface, ATightPathToleranceAbortsAndAnUncheckedOneDoesNot) {
  using R = control_msgs::FollowJointTrajectoryResult;
  // Tracking a fast move takes more than 0.1 mrad on the shoulder: aborted on the way.
  auto tight = goalTo(kObserve, 2.0);
  control_msgs::JointTolerance t;
  t.name = "iiwa_joint_2";
  t.position = 1e-4;
  tight.path_tolerance.push_back(t);
  trajectory_->sendGoal(tight);
  ASSERT_TRUE(trajectory_->waitForResult(ros::Duration(60)));
  EXPECT_EQ(trajectory_->getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(trajectory_->getResult()->error_code, R::PATH_TOLERANCE_VIOLATED)
      << trajectory_->getResult()->error_string;
  EXPECT_NE(trajectory_->getResult()->error_string.find("iiwa_joint_2"), std::string::npos)
      << trajectory_->getResult()->error_string;
  // -1: unchecked, and a goal tolerance of 0.05 rad with 0.5 s to meet it.
  auto loose = goalTo(kObserve, 2.0);
  t.position = -1;
  loose.path_tolerance.push_back(t);
  control_msgs::JointTolerance g;
  g.name = "iiwa_joint_2";
  g.position = 0.05;
  loose.goal_tolerance.push_back(g);
  loose.goal_time_tolerance = ros::Duration(0.5);
  trajectory_->sendGoal(loose);
  ASSERT_TRUE(trajectory_->waitForResult(ros::Duration(60)));
  EXPECT_EQ(trajectory_->getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
      << trajectory_->getResult()->error_string;
}

TEST_F(SimInterface, ANewGoalPreemptsTheRunningOne) {
  TrajectoryClient second("arm_controller/follow_joint_trajectory", true);
  ASSERT_TRUE(second.waitForServer(ros::Duration(30)));
  trajectory_->sendGoal(goalTo(kObserve, 4.0));
  ros::Duration(0.5).sleep();
  second.sendGoal(goalTo(std::vector<double>(7, 0.0), 2.0));
  ASSERT_TRUE(trajectory_->waitForResult(ros::Duration(30)));
  EXPECT_EQ(trajectory_->getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  ASSERT_TRUE(second.waitForResult(ros::Duration(60)));
  EXPECT_EQ(second.getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
      << second.getResult()->error_string;
}

// Physics runs free only while the robot moves: while it holds still, the nodes think and
// their thinking must take its real time in simulated time (~idle_realtime_factor 1).
TEST_F(SimInterface, SimulatedTimeRunsNoFasterThanWallTimeWhileTheRobotHoldsStill) {
  ros::Duration(0.5).sleep();  // the reset's transients are over
  const ros::Time t0 = ros::Time::now();
  const ros::WallTime w0 = ros::WallTime::now();
  ros::WallDuration(1.5).sleep();
  const double sim = (ros::Time::now() - t0).toSec(), wall = (ros::WallTime::now() - w0).toSec();
  EXPECT_LT(sim, 1.25 * wall) << sim << " s simulated in " << wall << " s wall";
  EXPECT_GT(sim, 0.0);
}

// A consumer that sends camera/frame_demand (as perception does) is served on demand: while
// its demand is inactive no frame (nor its camera_info) is published;
// once active, frames come from its not_before on. The demand stays active at the end, so
// this node's later subscriptions get every frame. Runs last for that reason.
TEST_F(SimInterface, AConsumerThatSendsFrameDemandsGetsOnlyTheFramesItAsksFor) {
  std::atomic<int> images{0}, infos{0};
  std::mutex m;
  ros::Time first_stamp;
  ros::Publisher demand = nh_->advertise<vpp_msgs::FrameDemand>("camera/frame_demand", 1, true);
  vpp_msgs::FrameDemand d;
  d.active = false;
  demand.publish(d);
  auto si =
      nh_->subscribe<sensor_msgs::Image>("camera/image_raw", 10, [&](const sensor_msgs::ImageConstPtr& img) {
        std::lock_guard<std::mutex> l(m);
        if (first_stamp.isZero()) first_stamp = img->header.stamp;
        ++images;
      });
  auto sc = nh_->subscribe<sensor_msgs::CameraInfo>("camera/camera_info", 10, [&](const auto&) { ++infos; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30);
  while ((demand.getNumSubscribers() == 0 || si.getNumPublishers() == 0) && ros::WallTime::now() < deadline)
    ros::WallDuration(0.01).sleep();
  ASSERT_GT(demand.getNumSubscribers(), 0u) << "the simulator does not take camera/frame_demand";
  ros::Duration(0.3).sleep();  // frames rendered before the demand arrived are gone
  images = 0;
  infos = 0;
  ros::Duration(1.0).sleep();
  EXPECT_EQ(images, 0) << "frames rendered while the only consumer demanded none";
  EXPECT_EQ(infos, 0) << "camera_info without its frame";
  {
    std::lock_guard<std::mutex> l(m);
    first_stamp = ros::Time();
  }
  const ros::Time from = ros::Time::now() + ros::Duration(0.5);
  d.active = true;
  d.not_before = from;
  demand.publish(d);
  const ros::WallTime deadline2 = ros::WallTime::now() + ros::WallDuration(30);
  while (images == 0 && ros::WallTime::now() < deadline2) ros::WallDuration(0.01).sleep();
  ASSERT_GT(images, 0) << "no frame after an active demand";
  std::lock_guard<std::mutex> l(m);
  EXPECT_GE(first_stamp, from) << "a frame from before the demand's not_before";
  d.not_before = ros::Time();
  demand.publish(d);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_interface");
  return RUN_ALL_TESTS();
}
