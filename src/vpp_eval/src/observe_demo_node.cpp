// observe_demo: the simulator's visual self-check, run by `make demo`. Resets the cell,
// drives the arm to q_observe through the trajectory action, grabs the first wrist frame
// and draws the ground-truth cube edges projected with CameraInfo and tf over it. It
// reads ground truth, as evaluation code may; perception never does.
//   params: ~out_dir (where to write), ~task_config (config/task.yaml)
// Writes wrist_first_frame.png, wrist_overlay.png, perception_debug.png and
// observe_summary.json; exits 0 on
// success, 1 with the reason otherwise.
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <vpp_msgs/DetectCubes.h>
#include <vpp_msgs/ObjectPoses.h>

#include <Eigen/Geometry>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "vpp_world/cube_model.h"
#include "vpp_world/robot_limits.h"
#include "vpp_world/task_config.h"

namespace {

int fail(const std::string& why) {
  ROS_ERROR("observe_demo: %s", why.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "observe_demo");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  std::string out_dir, task_config;
  if (!pnh.getParam("out_dir", out_dir) || !pnh.getParam("task_config", task_config)) {
    return fail("set ~out_dir and ~task_config");
  }
  std::vector<double> q_observe;
  double cube_edge = 0.05;
  try {
    const auto q = vpp_world::loadTaskConfig(task_config).q_observe;
    q_observe.assign(q.begin(), q.end());
    cube_edge = vpp_world::loadCubeSpec(task_config.substr(0, task_config.rfind('/')) + "/cube.yaml").edge;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer);
  actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction> arm(
      "arm_controller/follow_joint_trajectory", true);
  if (!ros::service::waitForService("sim/reset", ros::Duration(60)) ||
      !arm.waitForServer(ros::Duration(60))) {
    return fail("the simulator's services did not come up");
  }
  std_srvs::Trigger reset;
  ros::service::call("sim/reset", reset);

  const ros::WallTime wall0 = ros::WallTime::now();
  const ros::Time t0 = ros::Time::now();
  control_msgs::FollowJointTrajectoryGoal goal;
  goal.trajectory.joint_names = vpp_world::armJointNames();
  trajectory_msgs::JointTrajectoryPoint p;
  p.positions = q_observe;
  p.time_from_start = ros::Duration(3.0);
  goal.trajectory.points.push_back(p);
  arm.sendGoal(goal);
  if (!arm.waitForResult(ros::Duration(60)) ||
      arm.getState() != actionlib::SimpleClientGoalState::SUCCEEDED) {
    return fail("the arm did not reach q_observe: " + arm.getResult()->error_string);
  }
  const double move_s = (ros::Time::now() - t0).toSec();
  ros::Duration(0.3).sleep();
  const auto joints = ros::topic::waitForMessage<sensor_msgs::JointState>("joint_states", ros::Duration(10));
  // camera_info comes with the frames; the simulator renders them for whoever takes them.
  const ros::Subscriber frames =
      nh.subscribe<sensor_msgs::Image>("camera/image_raw", 1, [&](const sensor_msgs::ImageConstPtr&) {});
  const auto info =
      ros::topic::waitForMessage<sensor_msgs::CameraInfo>("camera/camera_info", ros::Duration(30));
  const auto image = ros::topic::waitForMessage<sensor_msgs::Image>("camera/image_raw", ros::Duration(30));
  const auto truth =
      ros::topic::waitForMessage<vpp_msgs::ObjectPoses>("ground_truth/cubes", ros::Duration(10));
  if (!joints || !info || !image || !truth)
    return fail("no joint state, camera frame or ground truth arrived");
  if (image->encoding != "rgb8") return fail("unexpected image encoding " + image->encoding);
  double joint_error = 0;
  for (int i = 0; i < 7; ++i)
    joint_error = std::max(joint_error, std::abs(joints->position[i] - q_observe[i]));

  Eigen::Isometry3d world_to_camera;
  try {
    world_to_camera = tf2::transformToEigen(
        tf_buffer.lookupTransform("camera_optical", "world", image->header.stamp, ros::Duration(5)));
  } catch (const tf2::TransformException& e) {
    return fail(std::string("no camera pose from tf: ") + e.what());
  }
  cv::Mat rgb(image->height, image->width, CV_8UC3, const_cast<uint8_t*>(image->data.data()), image->step);
  cv::Mat bgr, overlay;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  overlay = bgr.clone();
  auto project = [&](const Eigen::Vector3d& w, cv::Point2d* px) {
    const Eigen::Vector3d c = world_to_camera * w;
    if (c.z() <= 0.01) return false;
    *px = cv::Point2d(info->K[0] * c.x() / c.z() + info->K[2], info->K[4] * c.y() / c.z() + info->K[5]);
    return true;
  };
  int drawn = 0;
  const double h = cube_edge / 2;
  for (const auto& pose : truth->poses) {
    const Eigen::Isometry3d cube =
        Eigen::Translation3d(pose.position.x, pose.position.y, pose.position.z) *
        Eigen::Quaterniond(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
    cv::Point2d corner[8];
    bool visible = true;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d local((k & 1) ? h : -h, (k & 2) ? h : -h, (k & 4) ? h : -h);
      visible = project(cube * local, &corner[k]) && visible;
    }
    if (!visible) continue;
    // Pixel centres are at integer coordinates: cv::line with 4 fractional bits takes them as they are.
    auto line = [&](int a, int b) {
      cv::line(overlay, corner[a] * 16, corner[b] * 16, cv::Scalar(0, 255, 0), 1, cv::LINE_AA, 4);
    };
    for (int k = 0; k < 8; ++k) {
      if (!(k & 1)) line(k, k | 1);
      if (!(k & 2)) line(k, k | 2);
      if (!(k & 4)) line(k, k | 4);
    }
    ++drawn;
  }
  // Perception, when it runs (demo.launch starts it): its detections against ground truth
  // and its debug image.
  std::ostringstream perception;
  perception << "null";
  if (ros::service::waitForService("perception/detect", ros::Duration(10))) {
    vpp_msgs::DetectCubes detect;
    detect.request.timeout = 30;
    if (ros::service::call("perception/detect", detect) && detect.response.success) {
      const auto& d = detect.response.detections;
      const Eigen::Isometry3d world_T_camera = tf2::transformToEigen(
          tf_buffer.lookupTransform("world", d.header.frame_id, d.header.stamp, ros::Duration(5)));
      double worst_mm = 0;
      int ok = 0;
      for (const auto& f : d.faces) {
        if (f.status != vpp_msgs::CubeFace::OK) continue;
        ++ok;
        Eigen::Isometry3d camera_T_cube;
        tf2::fromMsg(f.cube_pose, camera_T_cube);
        const Eigen::Vector3d seen = (world_T_camera * camera_T_cube).translation();
        double nearest = 1e9;
        for (const auto& t : truth->poses) {
          nearest =
              std::min(nearest, (seen - Eigen::Vector3d(t.position.x, t.position.y, t.position.z)).norm());
        }
        worst_mm = std::max(worst_mm, 1e3 * nearest);
      }
      perception.str("");
      perception << "{\"faces_ok\": " << ok << ", \"pose_method\": \"" << d.pose_method
                 << "\", \"worst_cube_centre_error_mm\": " << worst_mm << "}";
      ROS_INFO("observe_demo: perception found %d cubes, worst centre error %.2f mm against ground truth", ok,
               worst_mm);
      const auto dbg =
          ros::topic::waitForMessage<sensor_msgs::Image>("perception/debug_image", ros::Duration(10));
      if (dbg && dbg->encoding == "rgb8") {
        cv::Mat d_rgb(dbg->height, dbg->width, CV_8UC3, const_cast<uint8_t*>(dbg->data.data()), dbg->step),
            d_bgr;
        cv::cvtColor(d_rgb, d_bgr, cv::COLOR_RGB2BGR);
        cv::imwrite(out_dir + "/perception_debug.png", d_bgr);
      }
    } else {
      perception.str("");
      perception << "{\"error\": \"" << detect.response.message << "\"}";
    }
  }
  const std::string raw_path = out_dir + "/wrist_first_frame.png",
                    overlay_path = out_dir + "/wrist_overlay.png";
  if (!cv::imwrite(raw_path, bgr) || !cv::imwrite(overlay_path, overlay))
    return fail("cannot write to " + out_dir);
  std::ofstream json(out_dir + "/observe_summary.json");
  json << "{\n  \"move_to_observe_sim_s\": " << move_s
       << ",\n  \"move_to_observe_wall_s\": " << (ros::WallTime::now() - wall0).toSec()
       << ",\n  \"joint_error_rad\": " << joint_error << ",\n  \"cubes_in_scene\": " << truth->poses.size()
       << ",\n  \"cubes_drawn\": " << drawn << ",\n  \"perception\": " << perception.str()
       << ",\n  \"image\": \"" << raw_path << "\",\n  \"overlay\": \"" << overlay_path << "\"\n}\n";
  ROS_INFO(
      "observe_demo: at q_observe (max joint error %.2e rad) after %.2f s simulated; %d of %zu cubes drawn; "
      "wrote %s",
      joint_error, move_s, drawn, truth->poses.size(), overlay_path.c_str());
  return 0;
}
