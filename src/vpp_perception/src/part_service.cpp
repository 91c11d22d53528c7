#include "part_service.h"

#include <sensor_msgs/image_encodings.h>
#include <tf2_eigen/tf2_eigen.h>

#include <opencv2/imgproc.hpp>

#include "vpp_perception/image_message.h"

namespace vpp_perception_node {

namespace enc = sensor_msgs::image_encodings;

namespace {
constexpr size_t kKept = 6;     // frames of each stream kept for pairing
constexpr double kLingerS = 5;  // s the depth stays subscribed after the last request
constexpr double kDefaultTimeout = 3;
}  // namespace

PartService::PartService(ros::NodeHandle& nh, image_transport::ImageTransport& it,
                         vpp_world::PartCatalogue parts, const std::string& model_dir,
                         const std::string& world_frame, const std::string& camera_frame,
                         const vpp_world::TagSpec* tags, std::function<void(const ros::Time&, bool)> wait)
    : nh_(nh),
      it_(it),
      tf_listener_(tf_buffer_),
      detector_(std::move(parts), model_dir),
      tags_(tags && tags->objectCount() > 0 ? std::make_unique<vpp_world::TagSpec>(*tags) : nullptr),
      world_frame_(world_frame),
      camera_frame_(camera_frame),
      wait_(std::move(wait)) {
  srv_ = nh_.advertiseService("perception/detect_parts", &PartService::onDetect, this);
  linger_ = nh_.createWallTimer(ros::WallDuration(1), [this](const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (waiting_ == 0 && depth_sub_ && (ros::WallTime::now() - last_request_).toSec() > kLingerS) {
      depth_sub_.shutdown();
      depth_.clear();
    }
  });
  ROS_INFO("vpp_perception: %zu part kinds, perception/detect_parts on %s", detector_.parts().parts.size(),
           nh_.resolveName("camera/depth/image_rect_raw").c_str());
}

void PartService::addColour(const sensor_msgs::ImageConstPtr& img) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (waiting_ == 0) return;
  colour_.push_back(img);
  while (colour_.size() > kKept) colour_.pop_front();
  cv_.notify_all();
}

void PartService::onDepth(const sensor_msgs::ImageConstPtr& img,
                          const sensor_msgs::CameraInfoConstPtr& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  depth_.emplace_back(img, info);
  while (depth_.size() > kKept) depth_.pop_front();
  cv_.notify_all();
}

bool PartService::pairReady(const ros::Time& not_before, sensor_msgs::ImageConstPtr* depth,
                            sensor_msgs::CameraInfoConstPtr* info, sensor_msgs::ImageConstPtr* colour) const {
  for (auto d = depth_.rbegin(); d != depth_.rend(); ++d) {
    if (d->first->header.stamp < not_before) break;
    for (const auto& c : colour_) {
      if (c->header.stamp != d->first->header.stamp) continue;
      *depth = d->first, *info = d->second, *colour = c;
      return true;
    }
  }
  return false;
}

bool PartService::onDetect(vpp_msgs::DetectParts::Request& req, vpp_msgs::DetectParts::Response& res) {
  const double timeout = req.timeout > 0 && std::isfinite(req.timeout) ? req.timeout : kDefaultTimeout;
  const ros::Time not_before = req.not_before;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++waiting_;
    last_request_ = ros::WallTime::now();
    if (!depth_sub_)
      depth_sub_ = it_.subscribeCamera("camera/depth/image_rect_raw", 2, &PartService::onDepth, this);
  }
  wait_(not_before, true);
  sensor_msgs::ImageConstPtr depth, colour;
  sensor_msgs::CameraInfoConstPtr info;
  bool seen;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    seen = cv_.wait_for(lock, std::chrono::duration<double>(timeout),
                        [&] { return pairReady(not_before, &depth, &info, &colour); });
    if (--waiting_ == 0) colour_.clear();
    last_request_ = ros::WallTime::now();
  }
  wait_(not_before, false);
  if (!seen) {
    res.success = false;
    res.message = "no depth frame with its colour frame within " + std::to_string(timeout) + " s" +
                  (not_before.isZero() ? "" : " stamped after the time asked") + " (depth on " +
                  depth_sub_.getTopic() + ")";
    return true;
  }
  std::lock_guard<std::mutex> one_at_a_time(detect_mutex_);
  try {
    detect(*depth, *info, *colour, req.refine, &res.detections);
  } catch (const std::exception& e) {
    res.detections.objects.clear();  // the header, set first by detect(), stays
    res.detections.status = vpp_msgs::PartDetections::FAILED;
    res.detections.message = std::string("the detector failed on the frame: ") + e.what();
    ROS_ERROR("vpp_perception: detect_parts: %s", res.detections.message.c_str());
  }
  res.success = res.detections.status == vpp_msgs::PartDetections::OK;
  res.message = res.success ? "ok" : res.detections.message;
  return true;
}

void PartService::detect(const sensor_msgs::Image& depth, const sensor_msgs::CameraInfo& info,
                         const sensor_msgs::Image& colour, const std::vector<std::string>& refine,
                         vpp_msgs::PartDetections* out) {
  using D = vpp_msgs::PartDetections;
  out->header = depth.header;
  if (!camera_frame_.empty()) out->header.frame_id = camera_frame_;
  std::vector<float> metres;
  std::string why;
  cv::Mat rgb, grey;
  if (!vpp_perception::depthFromMessage(depth, info, &metres, &why) ||
      !vpp_perception::rgbFromMessage(colour, info, &rgb, &why)) {
    out->status = D::BAD_IMAGE;
    out->message = why;
    ROS_WARN_THROTTLE(2, "vpp_perception: depth frame refused: %s", why.c_str());
    return;
  }
  for (const auto& name : refine) {
    if (!detector_.parts().find(name)) {
      out->status = D::BAD_IMAGE;
      out->message = "no part kind '" + name + "' in the catalogue";
      return;
    }
  }
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  vpp_perception::DepthView view;
  view.width = static_cast<int>(depth.width), view.height = static_cast<int>(depth.height);
  view.metres = metres.data();
  view.k = {info.K[0], info.K[4], info.K[2], info.K[5], view.width, view.height};
  try {
    const auto t = tf_buffer_.lookupTransform(world_frame_, out->header.frame_id, depth.header.stamp,
                                              ros::Duration(0.5));
    view.world_T_camera = tf2::transformToEigen(t);
  } catch (const tf2::TransformException& e) {
    out->status = D::NO_TRANSFORM;
    out->message = std::string("the camera's pose in ") + world_frame_ + " at the frame's stamp: " + e.what();
    return;
  }
  std::vector<Eigen::Vector3d> tag_centres;
  if (tags_) {
    try {
      for (const auto& t :
           tag_detector_.detect(rgb, vpp_perception::intrinsicsFromMessage(info),
                                vpp_perception::tagSizes(*tags_), vpp_perception::TagOptions{}))
        if (t.status == vpp_perception::TagStatus::kOk)
          tag_centres.push_back(view.world_T_camera * t.camera_T_tag.translation());
    } catch (const std::exception& e) {
      ROS_WARN_THROTTLE(2, "vpp_perception: detect_parts: no tag detection on the frame: %s", e.what());
    }
  }
  const vpp_perception::PartScene scene = detector_.detect(
      grey, view, refine, static_cast<uint32_t>(depth.header.stamp.toNSec() & 0xffffffffu), tag_centres);
  out->refine_time = scene.refine_seconds;
  out->plane = {scene.plane.normal.x(), scene.plane.normal.y(), scene.plane.normal.z(), scene.plane.offset};
  if (!scene.plane_found) {
    out->status = D::NO_PLANE;
    out->message = "no support plane in view";
    return;
  }
  const Eigen::Isometry3d camera_T_world = view.world_T_camera.inverse();
  for (const auto& o : scene.objects) {
    vpp_msgs::PartDetection m;
    m.resting_face = o.face;
    m.pose.orientation.w = m.world_pose.orientation.w = 1;
    if (o.part >= 0) {
      m.kind = detector_.parts().parts[o.part].name;
      m.world_pose = tf2::toMsg(o.world_T_part);
      m.pose = tf2::toMsg(camera_T_world * o.world_T_part);
      m.confidence = o.fit.inlier_fraction;
      m.fit_mm = 1e3 * o.fit.mean_distance;
      m.refined = o.refined;
      m.tracked = o.tracked;
    }
    m.footprint_centre.x = o.cluster.centre.x();
    m.footprint_centre.y = o.cluster.centre.y();
    const Eigen::Vector3d& n = scene.plane.normal;  // within 10 deg of world z
    m.footprint_centre.z =
        (scene.plane.offset - n.x() * m.footprint_centre.x - n.y() * m.footprint_centre.y) / n.z();
    m.footprint_yaw = o.cluster.yaw;
    m.footprint.x = o.cluster.length, m.footprint.y = o.cluster.width, m.footprint.z = o.cluster.height;
    m.touches_border = o.cluster.touches_border;
    if (o.part < 0) {
      const vpp_perception::HeightMap h =
          vpp_perception::clusterHeights(o.cluster, scene.plane, detector_.options().height_cell);
      m.cell_size = h.cell;
      m.cells_x = static_cast<uint32_t>(h.cells_x), m.cells_y = static_cast<uint32_t>(h.cells_y);
      m.heights = h.heights;
    }
    out->objects.push_back(m);
  }
  out->status = out->objects.empty() ? D::NO_OBJECT : D::OK;
  if (out->objects.empty()) out->message = "nothing stands on the support plane";
}

}  // namespace vpp_perception_node
