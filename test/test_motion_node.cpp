// rostest of vpp_motion's motion_node (motion.test): plans through the services, checked
// densely here against an independent copy of the collision model and the URDF's limits,
// then run by the simulator; every kind of bad request gets its code and the node stays up.
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <vpp_msgs/MotionLimits.h>
#include <vpp_msgs/PlanCartesian.h>
#include <vpp_msgs/PlanSequence.h>
#include <vpp_msgs/PlanToJoints.h>
#include <vpp_msgs/PlanToPose.h>

#include <mutex>
#include <random>

#include "ros_fixture.h"
#include "vpp_motion/collision_model.h"
#include "vpp_motion/fcl_world.h"
#include "vpp_motion/motion_node_params.h"
#include "vpp_motion/time_parameterization.h"

namespace {

using TrajectoryClient = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;
const std::vector<double> kObserve = vpp_test::observeJoints();

geometry_msgs::PoseStamped toolDown(double x, double y, double z, double yaw) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = "world";
  p.pose.position.x = x, p.pose.position.y = y, p.pose.position.z = z;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  p.pose.orientation.w = q.w(), p.pose.orientation.x = q.x(), p.pose.orientation.y = q.y(),
  p.pose.orientation.z = q.z();
  return p;
}

class MotionNode : public vpp_test::RosSuite {
 protected:
  static void SetUpTestSuite() {
    RosSuite::SetUpTestSuite();
    kin_ = new vpp_motion::Kinematics(VPP_URDF);
    scene_ = new vpp_world::SceneSpec(vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml"));
    model_ = new vpp_motion::CollisionModel(*kin_, VPP_URDF, *scene_);
  }

  void SetUp() override {
    ASSERT_TRUE(ros::service::waitForService("sim/reset", ros::Duration(30)));
    ASSERT_TRUE(ros::service::waitForService("vpp_motion/plan_to_pose", ros::Duration(30)));
    joints_sub_ = nh_->subscribe<sensor_msgs::JointState>("joint_states", 10, [this](const auto& m) {
      std::lock_guard<std::mutex> l(mutex_);
      last_joints_ = *m;
    });
    trajectory_ = std::make_unique<TrajectoryClient>("arm_controller/follow_joint_trajectory", true);
    ASSERT_TRUE(trajectory_->waitForServer(ros::Duration(30)));
  }

  std::vector<double> currentArm() {
    for (int i = 0; i < 200; ++i) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (last_joints_.position.size() >= 7) {
          std::vector<double> q(7);
          for (size_t k = 0; k < last_joints_.name.size(); ++k)
            for (int j = 0; j < 7; ++j)
              if (last_joints_.name[k] == vpp_world::armJointNames()[j]) q[j] = last_joints_.position[k];
          return q;
        }
      }
      ros::WallDuration(0.05).sleep();
    }
    ADD_FAILURE() << "no joint states";
    return {};
  }

  // The subscriber's callback writes members: stop it before they are destroyed.
  void TearDown() override {
    joints_sub_.shutdown();
    trajectory_.reset();
  }

  Eigen::Vector3d toolOfSimulatedArm() {
    ros::WallDuration(0.1).sleep();  // a joint state from after the motion
    const auto q = currentArm();
    vpp_motion::ArmVector a;
    for (int i = 0; i < 7; ++i) a[i] = q[i];
    return kin_->tipPose(a).translation();
  }

  // Runs a planned trajectory on the simulator; true when it succeeds.
  bool execute(const trajectory_msgs::JointTrajectory& t) {
    control_msgs::FollowJointTrajectoryGoal g;
    g.trajectory = t;
    trajectory_->sendGoal(g);
    if (!trajectory_->waitForResult(ros::Duration(120))) return false;
    return trajectory_->getResult()->error_code == 0;
  }

  // Dense check of a returned trajectory: limits, collision between the knots, ends.
  void checkTrajectory(const vpp_msgs::MotionPlan& plan, const std::vector<double>& start) {
    const auto& t = plan.trajectory;
    ASSERT_EQ(t.joint_names, vpp_world::armJointNames());
    ASSERT_GE(t.points.size(), 2u);
    std::vector<vpp_motion::TimedPoint> traj;
    for (const auto& p : t.points) {
      ASSERT_EQ(p.positions.size(), 7u);
      ASSERT_EQ(p.velocities.size(), 7u);
      vpp_motion::TimedPoint tp;
      for (int i = 0; i < 7; ++i) tp.q[i] = p.positions[i], tp.qd[i] = p.velocities[i];
      tp.t = p.time_from_start.toSec();
      if (!traj.empty()) {
        ASSERT_GT(tp.t, traj.back().t);
      }
      traj.push_back(tp);
    }
    EXPECT_EQ(traj.front().t, 0.0);
    for (int i = 0; i < 7; ++i) {
      EXPECT_NEAR(traj.front().q[i], start[i], 1e-9);
      EXPECT_EQ(traj.front().qd[i], 0.0);
      EXPECT_EQ(traj.back().qd[i], 0.0);
    }
    const auto& lim = kin_->limits();
    // The node's own limit: its parameter, else its declared default.
    double acceleration = vpp_ros::findSpec(vpp_motion::motionNodeParams(), "acceleration").number_default;
    ros::param::get("vpp_motion/acceleration", acceleration);
    const auto timing = vpp_motion::timingLimits(*kin_, acceleration);
    const auto c = vpp_motion::checkTiming(traj, timing);
    // Times travel as ros::Duration (whole nanoseconds): limits hold to 1e-4.
    EXPECT_LE(c.velocity_ratio, 1 + 1e-4);
    EXPECT_LE(c.acceleration_ratio, 1 + 1e-4);
    double worst = 1e9;
    for (double s = 0; s <= traj.back().t; s += 0.002) {
      const auto q = vpp_motion::sampleTrajectory(traj, s);
      for (int i = 0; i < 7; ++i) {
        ASSERT_GE(q[i], lim[i].lower);
        ASSERT_LE(q[i], lim[i].upper);
      }
      worst = std::min(worst, model_->clearance(q));
    }
    EXPECT_GT(worst, 0.004) << "closest approach along the trajectory";
    EXPECT_NEAR(plan.duration, traj.back().t, 1e-6);
  }

  static vpp_motion::Kinematics* kin_;
  static vpp_world::SceneSpec* scene_;
  static vpp_motion::CollisionModel* model_;
  ros::Subscriber joints_sub_;
  std::unique_ptr<TrajectoryClient> trajectory_;
  std::mutex mutex_;
  sensor_msgs::JointState last_joints_;
};

vpp_motion::Kinematics* MotionNode::kin_ = nullptr;
vpp_world::SceneSpec* MotionNode::scene_ = nullptr;
vpp_motion::CollisionModel* MotionNode::model_ = nullptr;

}  // namespace

// What the node plans with is told by the node: its parameters, else its declared defaults.
TEST_F(MotionNode, TheLimitsServiceAnswersTheMarginAndAccelerationItPlansWith) {
  const auto declared = [](const char* name) {
    double v = vpp_ros::findSpec(vpp_motion::motionNodeParams(), name).number_default;
    ros::param::get(std::string("vpp_motion/") + name, v);
    return v;
  };
  vpp_msgs::MotionLimits s;
  ASSERT_TRUE(ros::service::call("vpp_motion/limits", s));
  EXPECT_DOUBLE_EQ(s.response.margin, declared("margin"));
  EXPECT_DOUBLE_EQ(s.response.acceleration, declared("acceleration"));
  EXPECT_DOUBLE_EQ(s.response.velocity_margin, declared("velocity_margin"));
  EXPECT_GT(s.response.margin, 0);
}

TEST_F(MotionNode, PlansToQobThenToAPoseAndDownAndTheSimulatorRunsThem) {
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call("sim/reset", reset));
  ros::WallDuration(0.3).sleep();
  // From wherever the arm is (start empty: the node's /joint_states) to q_ob.
  vpp_msgs::PlanToJoints home;
  home.request.goal = kObserve;
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", home));
  ASSERT_EQ(home.response.plan.error_code, 0) << home.response.plan.message;
  checkTrajectory(home.response.plan, home.response.plan.trajectory.points.front().positions);
  ASSERT_TRUE(execute(home.response.plan.trajectory));
  ros::WallDuration(0.2).sleep();  // joint states from after the end (they lag under load)
  const auto at_ob = currentArm();
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(at_ob[i], kObserve[i], 2e-3);
  // Already there: a trajectory that holds still, which the simulator also finishes.
  vpp_msgs::PlanToJoints again;
  again.request.goal = kObserve;
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", again));
  ASSERT_EQ(again.response.plan.error_code, 0) << again.response.plan.message;
  EXPECT_GE(again.response.plan.trajectory.points.size(), 2u);
  ASSERT_TRUE(execute(again.response.plan.trajectory));

  // A pre-grasp 20 cm above a cube on the table.
  vpp_msgs::PlanToPose pose;
  pose.request.start = at_ob;
  pose.request.goal = toolDown(0.55, 0.05, 0.40, 0.4);
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_pose", pose));
  ASSERT_EQ(pose.response.plan.error_code, 0) << pose.response.plan.message;
  checkTrajectory(pose.response.plan, at_ob);
  vpp_motion::ArmVector last;
  for (int i = 0; i < 7; ++i) last[i] = pose.response.plan.trajectory.points.back().positions[i];
  EXPECT_LT((kin_->tipPose(last).translation() - Eigen::Vector3d(0.55, 0.05, 0.40)).norm(), 1e-5);
  ASSERT_TRUE(execute(pose.response.plan.trajectory));
  // Where the simulated tool is: FK of the simulator's joint states after the motion.
  EXPECT_LT((toolOfSimulatedArm() - Eigen::Vector3d(0.55, 0.05, 0.40)).norm(), 0.002);

  // Straight down 15 cm (no margin: the approach ends near the cube), executed too.
  vpp_msgs::PlanCartesian down;
  down.request.goal = toolDown(0.55, 0.05, 0.25, 0.4);
  down.request.options.margin = 0.0;
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_cartesian", down));
  ASSERT_EQ(down.response.plan.error_code, 0) << down.response.plan.message;
  EXPECT_DOUBLE_EQ(down.response.plan.fraction, 1.0);
  ASSERT_TRUE(execute(down.response.plan.trajectory));
  EXPECT_LT((toolOfSimulatedArm() - Eigen::Vector3d(0.55, 0.05, 0.25)).norm(), 0.002);
}

// A cube the task saw beside the one it picks, sent as an obstacle of the request.
vpp_msgs::Box cubeBox(const std::string& name, const Eigen::Vector3d& centre, double edge) {
  vpp_msgs::Box b;
  b.name = name;
  b.pose.position.x = centre.x(), b.pose.position.y = centre.y(), b.pose.position.z = centre.z();
  b.pose.orientation.w = 1;
  b.size.x = b.size.y = b.size.z = edge;
  return b;
}

Eigen::Isometry3d toEigen(const geometry_msgs::PoseStamped& p) {
  Eigen::Isometry3d t;
  tf2::fromMsg(p.pose, t);
  return t;
}

TEST_F(MotionNode, APlanGoesAroundACubeOfTheRequestAndAStraightLineThroughOneIsRefused) {
  std::mt19937 rng(1);
  vpp_motion::ArmVector q_ob;
  for (int i = 0; i < 7; ++i) q_ob[i] = kObserve[i];
  // Straight down from 20 cm above a spot onto a cube standing in the line.
  const auto above = kin_->solveIk(toEigen(toolDown(0.55, 0.05, 0.40, 0.4)), q_ob, {}, &rng);
  ASSERT_TRUE(above.ok);
  vpp_msgs::PlanCartesian down;
  down.request.start.assign(above.q.begin(), above.q.end());
  down.request.goal = toolDown(0.55, 0.05, 0.25, 0.4);
  down.request.options.margin = 0.0;
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_cartesian", down));
  ASSERT_EQ(down.response.plan.error_code, 0) << "free without the cube: " << down.response.plan.message;
  // Under the gripper's body (between the open fingers a cube on the table would pass).
  down.request.options.obstacles.push_back(cubeBox("cube 7", Eigen::Vector3d(0.55, 0.05, 0.30), 0.045));
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_cartesian", down));
  EXPECT_EQ(down.response.plan.error_code, vpp_msgs::MotionPlan::CARTESIAN_BROKEN);
  EXPECT_NE(down.response.plan.message.find("cube 7"), std::string::npos) << down.response.plan.message;

  // A joint-space move with a box where the straight joint path's tool passes: around it.
  const auto goal = kin_->solveIk(toEigen(toolDown(0.40, -0.25, 0.45, 0.0)), q_ob, {}, &rng);
  ASSERT_TRUE(goal.ok);
  vpp_motion::ArmVector mid;
  for (int i = 0; i < 7; ++i) mid[i] = 0.5 * (q_ob[i] + goal.q[i]);
  const Eigen::Vector3d in_the_way = kin_->tipPose(mid).translation();
  const auto box = cubeBox("cube 8", in_the_way, 0.04);
  model_->setRequestObstacles({vpp_motion::makeBox(Eigen::Isometry3d(Eigen::Translation3d(in_the_way)),
                                                   Eigen::Vector3d::Constant(0.04))},
                              {"cube 8"});
  ASSERT_LT(model_->clearance(mid), 0.0) << "the straight joint path goes through the box";
  ASSERT_GT(model_->clearance(q_ob), 0.02) << "the start is clear of it";
  ASSERT_GT(model_->clearance(goal.q), 0.02) << "and the goal";
  vpp_msgs::PlanToJoints around;
  around.request.start = kObserve;
  around.request.goal.assign(goal.q.begin(), goal.q.end());
  around.request.options.margin = -1;
  around.request.options.obstacles.push_back(box);
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", around));
  ASSERT_EQ(around.response.plan.error_code, 0) << around.response.plan.message;
  checkTrajectory(around.response.plan, kObserve);  // against the model with the box
  model_->setRequestObstacles({}, {});

  // Nonsense obstacles and openings are refused; the next request plans without them.
  auto bad = around;
  bad.request.options.obstacles[0].pose.orientation.w = std::nan("");
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", bad));
  EXPECT_EQ(bad.response.plan.error_code, vpp_msgs::MotionPlan::INVALID_REQUEST);
  bad = around;
  bad.request.options.obstacles[0].size.z = 0;
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", bad));
  EXPECT_EQ(bad.response.plan.error_code, vpp_msgs::MotionPlan::INVALID_REQUEST);
  bad = around;
  bad.request.options.planner = "baseline_prm";
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", bad));
  EXPECT_EQ(bad.response.plan.error_code, vpp_msgs::MotionPlan::INVALID_REQUEST);
  bad = around;
  bad.request.options.finger_opening = 0.2;
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", bad));
  EXPECT_EQ(bad.response.plan.error_code, vpp_msgs::MotionPlan::INVALID_REQUEST);
  // A box naming a part: no part of parts.yaml, a part_pose of NaN, a part reaching out of
  // its box (the tee is 80 mm long, the box 40 mm) are refused, saying why.
  const auto refused = [&](const std::string& part, double qx, const std::string& why) {
    auto request = around;
    request.request.options.obstacles[0].part = part;
    request.request.options.obstacles[0].part_pose = request.request.options.obstacles[0].pose;
    request.request.options.obstacles[0].part_pose.orientation.x = qx;
    ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", request));
    EXPECT_EQ(request.response.plan.error_code, vpp_msgs::MotionPlan::INVALID_REQUEST) << part;
    EXPECT_NE(request.response.plan.message.find(why), std::string::npos) << request.response.plan.message;
  };
  refused("teapot", 0, "no part of parts.yaml");
  refused("t_fitting", std::nan(""), "part_pose with NaN");
  refused("t_fitting", 0, "reaches outside its box");
  // A held part that is no part, or reaches out of its held cube, is refused.
  for (const double edge : {0.04, 0.0}) {
    auto held = around;
    held.request.options.held_object_edge = edge;
    held.request.options.held_part = edge > 0 ? "t_fitting" : "cylinder";
    held.request.options.held_part_pose.orientation.w = 1;
    ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", held));
    EXPECT_EQ(held.response.plan.error_code, vpp_msgs::MotionPlan::INVALID_REQUEST);
    EXPECT_NE(held.response.plan.message.find("held_part"), std::string::npos) << held.response.plan.message;
  }
  // A height map whose grid is not whole (3 values in rows of 2) is refused too.
  auto uneven = around;
  uneven.request.options.obstacles[0].cell_size = 0.02;
  uneven.request.options.obstacles[0].cells_x = 2;
  uneven.request.options.obstacles[0].heights = {0.01f, 0.02f, 0.03f};
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", uneven));
  EXPECT_EQ(uneven.response.plan.error_code, vpp_msgs::MotionPlan::INVALID_REQUEST);
  EXPECT_NE(uneven.response.plan.message.find("heights need"), std::string::npos)
      << uneven.response.plan.message;
  uneven.request.options.obstacles[0].heights.push_back(
      0.04f);  // whole: 2 x 2 cells of 2 cm in the 4 cm cube
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", uneven));
  EXPECT_EQ(uneven.response.plan.error_code, 0) << uneven.response.plan.message;
  // A tee lying with its branch up in a box that bounds it, where the straight path's tool
  // passes: planned around its solids, kept the margin and parts.yaml's allowance from them.
  const vpp_world::PartCatalogue parts = vpp_world::loadPartCatalogue(VPP_CONFIG_DIR "/parts.yaml");
  const vpp_world::PartSpec* tee = parts.find("t_fitting");
  ASSERT_TRUE(tee);
  const Eigen::Isometry3d tee_pose(Eigen::Translation3d(in_the_way - Eigen::Vector3d(0, 0, 0.011)));
  const Eigen::Isometry3d tee_box{Eigen::Translation3d(in_the_way)};
  const Eigen::Vector3d tee_size(0.082, 0.028, 0.050);
  auto with_tee = around;
  with_tee.request.options.obstacles[0].name = "a tee";
  with_tee.request.options.obstacles[0].pose = tf2::toMsg(tee_box);
  with_tee.request.options.obstacles[0].size.x = tee_size.x();
  with_tee.request.options.obstacles[0].size.y = tee_size.y();
  with_tee.request.options.obstacles[0].size.z = tee_size.z();
  with_tee.request.options.obstacles[0].part = "t_fitting";
  with_tee.request.options.obstacles[0].part_pose = tf2::toMsg(tee_pose);
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_joints", with_tee));
  ASSERT_EQ(with_tee.response.plan.error_code, 0) << with_tee.response.plan.message;
  vpp_motion::Solid solids = vpp_motion::makeBox(tee_box, tee_size);
  solids.exact = vpp_motion::partShape(*tee, tee_pose, parts.pose_allowance);
  model_->setRequestObstacles({solids}, {"a tee"});
  ASSERT_LT(model_->clearance(mid), 0.0) << "the straight joint path goes through the tee";
  checkTrajectory(with_tee.response.plan, kObserve);  // against the model with the tee's solids
  model_->setRequestObstacles({}, {});
  down.request.options.obstacles.clear();
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_cartesian", down));
  EXPECT_EQ(down.response.plan.error_code, 0) << down.response.plan.message;
}

TEST_F(MotionNode, EveryBadRequestGetsItsCodeAndTheNodeKeepsPlanning) {
  auto joints = [](std::vector<double> start, std::vector<double> goal, const std::string& planner = "",
                   double timeout = 0) {
    vpp_msgs::PlanToJoints s;
    s.request.start = start;
    s.request.goal = goal;
    s.request.options.planner = planner;
    s.request.options.timeout = timeout;
    s.request.options.margin = -1;
    EXPECT_TRUE(ros::service::call("vpp_motion/plan_to_joints", s));
    EXPECT_FALSE(s.response.plan.message.empty() && s.response.plan.error_code != 0);
    return s.response.plan.error_code;
  };
  auto nan_goal = kObserve;
  nan_goal[3] = std::nan("");
  EXPECT_EQ(joints(kObserve, nan_goal), vpp_msgs::MotionPlan::INVALID_REQUEST);
  EXPECT_EQ(joints(kObserve, {0, 0, 0}), vpp_msgs::MotionPlan::INVALID_REQUEST);
  auto beyond = kObserve;
  beyond[0] = 3.5;
  EXPECT_EQ(joints(kObserve, beyond), vpp_msgs::MotionPlan::INVALID_REQUEST);
  EXPECT_EQ(joints(kObserve, kObserve, "dijkstra"), vpp_msgs::MotionPlan::INVALID_REQUEST);
  auto in_table = kObserve;
  in_table[1] = 1.2;
  EXPECT_EQ(joints(kObserve, in_table), vpp_msgs::MotionPlan::GOAL_IN_COLLISION);
  EXPECT_EQ(joints(in_table, kObserve), vpp_msgs::MotionPlan::START_IN_COLLISION);
  // A goal whose straight line goes through the table (a reach below its top, turned about
  // A1 from one side to the other), with no time to plan: the planner gives up. (A goal the
  // straight line reaches needs no planner.)
  const std::vector<double> beside = {-1.6098, 0.9740, 0.3187, -1.4901, -0.3940, 0.7413, -2.8705};
  std::vector<double> other_side = beside;
  other_side[0] = 1.3902;
  EXPECT_EQ(joints(beside, other_side, "rrtconnect", 1e-7), vpp_msgs::MotionPlan::NO_PATH);

  auto pose = [](geometry_msgs::PoseStamped goal) {
    vpp_msgs::PlanToPose s;
    s.request.start = kObserve;
    s.request.goal = goal;
    s.request.options.margin = -1;
    EXPECT_TRUE(ros::service::call("vpp_motion/plan_to_pose", s));
    return s.response.plan.error_code;
  };
  EXPECT_EQ(pose(toolDown(1.6, 0.0, 0.5, 0)), vpp_msgs::MotionPlan::UNREACHABLE);
  EXPECT_EQ(pose(toolDown(0.6, 0.0, 0.10, 0)), vpp_msgs::MotionPlan::GOAL_IN_COLLISION);
  auto wrong_frame = toolDown(0.5, 0, 0.4, 0);
  wrong_frame.header.frame_id = "camera_optical";
  EXPECT_EQ(pose(wrong_frame), vpp_msgs::MotionPlan::INVALID_REQUEST);
  auto bad_quat = toolDown(0.5, 0, 0.4, 0);
  bad_quat.pose.orientation.w = 3;
  EXPECT_EQ(pose(bad_quat), vpp_msgs::MotionPlan::INVALID_REQUEST);

  vpp_msgs::PlanCartesian through;
  through.request.start = kObserve;
  through.request.goal = toolDown(0.61, 0.0, 0.05, 0);  // down through the table top
  through.request.options.margin = 0.0;
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_cartesian", through));
  EXPECT_EQ(through.response.plan.error_code, vpp_msgs::MotionPlan::CARTESIAN_BROKEN);
  EXPECT_GT(through.response.plan.fraction, 0.0);
  EXPECT_LT(through.response.plan.fraction, 1.0);

  // Still planning.
  vpp_msgs::PlanToPose ok;
  ok.request.start = kObserve;
  ok.request.goal = toolDown(0.45, -0.10, 0.40, -0.9);
  ok.request.options.margin = -1;
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_pose", ok));
  EXPECT_EQ(ok.response.plan.error_code, 0) << ok.response.plan.message;
}

// plan_sequence: each bad request refused with its code and the step it names; the node
// plans a good sequence after them.
TEST_F(MotionNode, EveryBadSequenceIsRefusedNamingItsStepAndTheNodeKeepsPlanning) {
  vpp_msgs::PlanToPose pre;
  pre.request.start = kObserve;
  pre.request.goal = toolDown(0.55, 0.05, 0.40, 0.4);
  ASSERT_TRUE(ros::service::call("vpp_motion/plan_to_pose", pre));
  ASSERT_EQ(pre.response.plan.error_code, 0) << pre.response.plan.message;
  vpp_msgs::PlanStep to_pre, down;
  to_pre.joints = pre.response.plan.trajectory.points.back().positions;
  to_pre.options.margin = -1;
  down.pose = toolDown(0.55, 0.05, 0.25, 0.4);
  down.options.margin = 0.0;
  auto sequence = [](std::vector<double> start, const std::vector<vpp_msgs::PlanStep>& steps) {
    vpp_msgs::PlanSequence s;
    s.request.start = start;
    s.request.steps = steps;
    s.request.blend = true;
    EXPECT_TRUE(ros::service::call("vpp_motion/plan_sequence", s));
    return s.response;
  };
  auto refused = [&](std::vector<double> start, const std::vector<vpp_msgs::PlanStep>& steps, int code,
                     const std::string& says) {
    const auto r = sequence(start, steps);
    EXPECT_EQ(r.plan.error_code, code) << r.plan.message;
    EXPECT_NE(r.plan.message.find(says), std::string::npos) << r.plan.message;
    EXPECT_TRUE(r.plan.trajectory.points.empty());
  };
  refused(kObserve, {}, vpp_msgs::MotionPlan::INVALID_REQUEST, "1 to 8 steps, got 0");
  refused(kObserve, std::vector<vpp_msgs::PlanStep>(9, to_pre), vpp_msgs::MotionPlan::INVALID_REQUEST,
          "1 to 8 steps, got 9");
  refused({0, 0, 0}, {to_pre, down}, vpp_msgs::MotionPlan::INVALID_REQUEST, "start");
  vpp_msgs::PlanStep nan_joints = to_pre;
  nan_joints.joints[3] = std::nan("");
  refused(kObserve, {to_pre, nan_joints}, vpp_msgs::MotionPlan::INVALID_REQUEST, "step 2: ");
  vpp_msgs::PlanStep bad_quat = down;
  bad_quat.pose.pose.orientation.w = 3;
  refused(kObserve, {to_pre, bad_quat}, vpp_msgs::MotionPlan::INVALID_REQUEST, "step 2: ");
  vpp_msgs::PlanStep too_fast = down;
  too_fast.options.velocity_scale = 2;
  refused(kObserve, {to_pre, too_fast}, vpp_msgs::MotionPlan::INVALID_REQUEST,
          "step 2: options out of range");
  vpp_msgs::PlanStep through = down;
  through.pose = toolDown(0.55, 0.05, 0.05, 0.4);  // down through the table top
  refused(kObserve, {to_pre, through}, vpp_msgs::MotionPlan::CARTESIAN_BROKEN, "step 2: ");

  // Still planning: to the pre-grasp and down, blended, each step's end given.
  const auto good = sequence(kObserve, {to_pre, down});
  ASSERT_EQ(good.plan.error_code, 0) << good.plan.message;
  ASSERT_EQ(good.step_ends.size(), 2u);
  EXPECT_GT(good.step_ends[1], good.step_ends[0]);
  vpp_motion::ArmVector last;
  for (int i = 0; i < 7; ++i) last[i] = good.plan.trajectory.points.back().positions[i];
  EXPECT_LT((kin_->tipPose(last).translation() - Eigen::Vector3d(0.55, 0.05, 0.25)).norm(), 1e-4);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_motion_node");
  return RUN_ALL_TESTS();
}
