// vpp_perception node: a thin adapter over vpp_perception::detectCubes. Subscribes the
// wrist camera (image + CameraInfo: no intrinsics in code or config), publishes
// detections, tf of the chosen cube, a debug image, and answers `perception/detect`.
// It never subscribes to anything under /ground_truth. Interface: vpp_perception/README.md.
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_broadcaster.h>
#include <vpp_msgs/CubeDetections.h>
#include <vpp_msgs/DetectCubes.h>
#include <vpp_msgs/FrameDemand.h>
#include <vpp_msgs/TagDetections.h>

#include <condition_variable>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <set>

#include "part_service.h"
#include "vpp_perception/debug_overlay.h"
#include "vpp_perception/detector.h"
#include "vpp_perception/image_message.h"
#include "vpp_perception/perception_node_params.h"
#include "vpp_perception/tags.h"
#include "vpp_ros/node_main.h"

namespace {

namespace enc = sensor_msgs::image_encodings;
using vpp_perception::FaceStatus;
using vpp_perception::TagStatus;

geometry_msgs::Pose toPose(const Eigen::Isometry3d& t) { return tf2::toMsg(t); }

// The core's statuses as the messages' constants.
uint8_t faceCode(FaceStatus s) {
  using F = vpp_msgs::CubeFace;
  switch (s) {
    case FaceStatus::kOk:
      return F::OK;
    case FaceStatus::kCutByBorder:
      return F::CUT_BY_BORDER;
    case FaceStatus::kNoDot:
      return F::NO_DOT;
    case FaceStatus::kAmbiguousDot:
      return F::AMBIGUOUS_DOT;
    case FaceStatus::kNotQuad:
      return F::NOT_QUAD;
    case FaceStatus::kEdgeOn:
      return F::EDGE_ON;
    case FaceStatus::kPoseFailed:
      return F::POSE_FAILED;
  }
  return F::POSE_FAILED;
}

uint8_t tagCode(TagStatus s) {
  using T = vpp_msgs::TagDetection;
  switch (s) {
    case TagStatus::kOk:
      return T::OK;
    case TagStatus::kUnknownId:
      return T::UNKNOWN_ID;
    case TagStatus::kCutByBorder:
      return T::CUT_BY_BORDER;
    case TagStatus::kTooSmall:
      return T::TOO_SMALL;
    case TagStatus::kPoseFailed:
      return T::POSE_FAILED;
  }
  return T::POSE_FAILED;
}

// A tagged object's face (taggedCubeFaces keeps only tags of known ids).
uint8_t tagFaceCode(TagStatus s) {
  using F = vpp_msgs::CubeFace;
  switch (s) {
    case TagStatus::kOk:
      return F::OK;
    case TagStatus::kCutByBorder:
      return F::CUT_BY_BORDER;
    case TagStatus::kTooSmall:
      return F::TOO_SMALL;
    case TagStatus::kUnknownId:
    case TagStatus::kPoseFailed:
      break;
  }
  return F::POSE_FAILED;
}

class PerceptionNode {
 public:
  PerceptionNode(ros::NodeHandle& nh, vpp_ros::ParamReader& params, const vpp_world::CubeSpec& cube,
                 const vpp_perception::DetectorOptions& options)
      : cube_(cube), options_(options), it_(nh) {
    camera_frame_override_ = params.text("camera_frame");
    publish_debug_ = params.flag("publish_debug_image");
    // Recording the overlay at the camera's 30 Hz and full size fills a bag fast.
    debug_rate_ = params.number("debug_image_rate");
    debug_scale_ = params.number("debug_image_scale");
    const std::string tag_config = params.text("tag_config");
    if (!tag_config.empty()) tags_ = std::make_unique<vpp_world::TagSpec>(vpp_world::loadTagSpec(tag_config));
    // Frames are needed while a detect request waits or someone watches the output; the
    // demand says so to a simulated camera (a real one streams anyway).
    camera_sub_ = it_.subscribeCamera("camera/image_raw", 2, &PerceptionNode::onFrame, this);
    demand_pub_ = nh.advertise<vpp_msgs::FrameDemand>(
        ros::names::parentNamespace(camera_sub_.getTopic()) + "/frame_demand", 1, true);
    detections_pub_ = nh.advertise<vpp_msgs::CubeDetections>(
        "perception/detections", 5, [this](const ros::SingleSubscriberPublisher&) { updateDemand(); },
        [this](const ros::SingleSubscriberPublisher&) { updateDemand(); });
    tags_pub_ = nh.advertise<vpp_msgs::TagDetections>(
        "perception/tags", 5, [this](const ros::SingleSubscriberPublisher&) { updateDemand(); },
        [this](const ros::SingleSubscriberPublisher&) { updateDemand(); });
    debug_pub_ = it_.advertise(
        "perception/debug_image", 1,
        [this](const image_transport::SingleSubscriberPublisher&) { updateDemand(); },
        [this](const image_transport::SingleSubscriberPublisher&) { updateDemand(); });
    demand_timer_ =
        nh.createWallTimer(ros::WallDuration(0.2), [this](const ros::WallTimerEvent&) { updateDemand(); });
    updateDemand();
    detect_srv_ = nh.advertiseService("perception/detect", &PerceptionNode::onDetect, this);
    const std::string parts_config = params.text("parts_config");
    if (!parts_config.empty()) {
      std::string models = params.text("part_models");
      if (models.empty()) models = parts_config.substr(0, parts_config.find_last_of('/') + 1) + "parts";
      parts_ = std::make_unique<vpp_perception_node::PartService>(
          nh, it_, vpp_world::loadPartCatalogue(parts_config), models, params.text("world_frame"),
          camera_frame_override_, tags_.get(),
          [this](const ros::Time& not_before, bool on) { partWait(not_before, on); });
    }
    ROS_INFO("vpp_perception: pose method %s, listening on %s",
             vpp_perception::poseMethodName(options_.pose_method), camera_sub_.getTopic().c_str());
  }

 private:
  void onFrame(const sensor_msgs::ImageConstPtr& img, const sensor_msgs::CameraInfoConstPtr& info) {
    if (parts_) parts_->addColour(img);
    vpp_msgs::CubeDetections out;
    out.header = img->header;
    out.pose_method = vpp_perception::poseMethodName(options_.pose_method);
    out.chosen = -1;
    cv::Mat rgb;
    std::string why;
    if (!vpp_perception::rgbFromMessage(*img, *info, &rgb, &why)) {
      out.status = vpp_msgs::CubeDetections::BAD_IMAGE;
      out.message = why;
      ROS_WARN_THROTTLE(2, "vpp_perception: frame refused: %s", why.c_str());
      deliver(out);
      return;
    }
    const vpp_perception::Intrinsics k = vpp_perception::intrinsicsFromMessage(*info);
    // Tags are looked for while someone watches them, and for detect requests when the
    // scene may hold tagged cubes: the cube pipeline alone keeps its 2 ms a frame.
    std::vector<vpp_perception::TaggedCubeFace> tagged;
    if (tagsWatched() || (tags_ && tags_->objectCount() > 0 && detectWaiting())) {
      std::vector<vpp_perception::TagDetection> found;
      std::string tag_error;
      try {
        found = tag_detector_.detect(rgb, k, vpp_perception::tagSizes(*tags_), vpp_perception::TagOptions{});
      } catch (const std::exception& e) {
        tag_error = e.what();
      }
      if (tagsWatched()) publishTags(img->header, found, tag_error);
      tagged = vpp_perception::taggedCubeFaces(found, *tags_);
    }
    vpp_perception::Detections d;
    try {
      d = vpp_perception::detectCubes(rgb, k, cube_, options_);
    } catch (const std::exception& e) {
      out.status = vpp_msgs::CubeDetections::BAD_IMAGE;
      out.message = e.what();
      deliver(out);
      return;
    }
    std::string largest;  // the largest face's status, in words
    double largest_area = -1;
    for (const auto& f : d.faces) {
      vpp_msgs::CubeFace m = faceMessage(-1, faceCode(f.status), f.camera_T_face, f.camera_T_cube, f.corners,
                                         f.reprojection_rms_px, f.area_px);
      if (f.area_px > largest_area) largest_area = f.area_px, largest = statusName(f.status);
      m.size.x = m.size.y = m.size.z = cube_.edge;
      out.faces.push_back(m);
    }
    for (const auto& t : tagged)
      if (t.area_px > largest_area)
        largest_area = t.area_px, largest = vpp_perception::tagStatusName(t.status);
    addTaggedFaces(tagged, &out);
    if (out.chosen < 0 && d.dark) {
      out.status = vpp_msgs::CubeDetections::DARK_FRAME;
      out.message = "the frame is dark (mean byte below " +
                    std::to_string(int(vpp_perception::kDarkFrameMean)) +
                    " of 255): the lens covered or no light";
    } else if (out.chosen < 0) {
      out.status = vpp_msgs::CubeDetections::NO_CUBE;
      out.message = out.faces.empty() ? "no blue face or cube tag in view"
                                      : "no usable face: the largest is " + largest;
    } else {
      out.status = vpp_msgs::CubeDetections::OK;
      if (d.chosen >= 0 && out.faces[out.chosen].tag_id < 0) broadcast(out.header, d.faces[d.chosen]);
    }
    if (publish_debug_ && debug_pub_.getNumSubscribers() > 0 &&
        (debug_rate_ <= 0 || (img->header.stamp - last_debug_).toSec() >= 1.0 / debug_rate_ ||
         img->header.stamp < last_debug_)) {
      last_debug_ = img->header.stamp;
      publishDebug(*img, rgb, d);
    }
    deliver(out);
  }

  void partWait(const ros::Time& not_before, bool on) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (on) {
        part_waits_.insert(not_before);
      } else if (part_waits_.count(not_before)) {
        part_waits_.erase(part_waits_.find(not_before));
      }
    }
    updateDemand();
  }

  bool tagsWatched() const { return tags_ && tags_pub_.getNumSubscribers() > 0; }

  bool detectWaiting() {
    std::lock_guard<std::mutex> lock(mutex_);
    return !waiting_.empty();
  }

  // A face of a marked cube (tag_id -1) or of a tagged one; poses only when `ok`.
  static vpp_msgs::CubeFace faceMessage(int tag_id, uint8_t status, const Eigen::Isometry3d& camera_T_face,
                                        const Eigen::Isometry3d& camera_T_cube,
                                        const vpp_perception::Quad& corners, double rms_px, double area_px) {
    vpp_msgs::CubeFace m;
    m.tag_id = tag_id;
    m.status = status;
    if (status == vpp_msgs::CubeFace::OK) {
      m.face_pose = toPose(camera_T_face);
      m.cube_pose = toPose(camera_T_cube);
    } else {
      m.face_pose.orientation.w = m.cube_pose.orientation.w = 1;
    }
    for (int i = 0; i < 4; ++i) {
      m.corners[2 * i] = corners[i].x();
      m.corners[2 * i + 1] = corners[i].y();
    }
    m.reprojection_rms_px = rms_px;
    m.area_px = area_px;
    return m;
  }

  // The tagged objects' faces among the marked cubes', all largest first; `chosen` the first ok.
  static void addTaggedFaces(const std::vector<vpp_perception::TaggedCubeFace>& tagged,
                             vpp_msgs::CubeDetections* out) {
    for (const auto& t : tagged) {
      vpp_msgs::CubeFace m = faceMessage(t.tag_id, tagFaceCode(t.status), t.camera_T_face, t.camera_T_cube,
                                         t.corners, t.reprojection_rms_px, t.area_px);
      m.size.x = t.size.x(), m.size.y = t.size.y(), m.size.z = t.size.z();
      out->faces.push_back(m);
    }
    std::stable_sort(
        out->faces.begin(), out->faces.end(),
        [](const vpp_msgs::CubeFace& a, const vpp_msgs::CubeFace& b) { return a.area_px > b.area_px; });
    out->chosen = -1;
    for (size_t i = 0; i < out->faces.size() && out->chosen < 0; ++i)
      if (out->faces[i].status == vpp_msgs::CubeFace::OK) out->chosen = static_cast<int>(i);
  }

  // Every tag of the frame, and tf `tag_<id>` for each with a pose.
  void publishTags(const std_msgs::Header& header, const std::vector<vpp_perception::TagDetection>& found,
                   const std::string& error) {
    vpp_msgs::TagDetections out;
    out.header = header;
    out.status = vpp_msgs::TagDetections::NO_TAG;
    if (!error.empty()) {
      out.status = vpp_msgs::TagDetections::BAD_IMAGE;
      out.message = error;
      tags_pub_.publish(out);
      return;
    }
    for (const auto& t : found) {
      vpp_msgs::TagDetection m;
      m.id = t.id;
      m.status = tagCode(t.status);
      m.size = t.tag_size;
      m.pose.orientation.w = 1;
      if (t.status == vpp_perception::TagStatus::kOk) {
        m.pose = toPose(t.camera_T_tag);
        geometry_msgs::TransformStamped tf = tf2::eigenToTransform(t.camera_T_tag);
        tf.header = header;
        if (!camera_frame_override_.empty()) tf.header.frame_id = camera_frame_override_;
        tf.child_frame_id = "tag_" + std::to_string(t.id);
        tf_.sendTransform(tf);
        out.status = vpp_msgs::TagDetections::OK;
      }
      for (int i = 0; i < 4; ++i) {
        m.corners[2 * i] = t.corners[i].x();
        m.corners[2 * i + 1] = t.corners[i].y();
      }
      m.reprojection_rms_px = t.reprojection_rms_px;
      out.tags.push_back(m);
    }
    if (out.status == vpp_msgs::TagDetections::NO_TAG) {
      out.message = found.empty() ? "no tag36h11 tag in view"
                                  : "no tag with a pose: the first is " +
                                        std::string(vpp_perception::tagStatusName(found[0].status));
    }
    tags_pub_.publish(out);
  }

  void broadcast(const std_msgs::Header& header, const vpp_perception::FaceDetection& f) {
    geometry_msgs::TransformStamped cube = tf2::eigenToTransform(f.camera_T_cube);
    cube.header = header;
    if (!camera_frame_override_.empty()) cube.header.frame_id = camera_frame_override_;
    cube.child_frame_id = "cube_detected";
    geometry_msgs::TransformStamped face = tf2::eigenToTransform(f.camera_T_face);
    face.header = cube.header;
    face.child_frame_id = "cube_detected_face";
    tf_.sendTransform({cube, face});
  }

  void publishDebug(const sensor_msgs::Image& img, const cv::Mat& rgb, const vpp_perception::Detections& d) {
    cv::Mat canvas = vpp_perception::drawDetections(rgb, d);
    if (debug_scale_ < 1) cv::resize(canvas, canvas, cv::Size(), debug_scale_, debug_scale_, cv::INTER_AREA);
    sensor_msgs::Image out;
    out.header = img.header;
    out.encoding = enc::RGB8;
    out.width = canvas.cols;
    out.height = canvas.rows;
    out.step = 3 * canvas.cols;
    out.data.assign(canvas.data, canvas.data + canvas.total() * 3);
    debug_pub_.publish(out);
  }

  void deliver(const vpp_msgs::CubeDetections& out) {
    detections_pub_.publish(out);
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = out;
    ++frames_;
    cv_.notify_all();
  }

  // Publishes the frames this node needs now, when that changed. Deciding and publishing
  // are one step (demand_mutex_): a subscriber leaving and a detect call arriving at once
  // must not publish their demands in the other order, or the camera stops for a detect
  // that then waits its whole timeout.
  void updateDemand() {
    std::lock_guard<std::mutex> one_at_a_time(demand_mutex_);
    vpp_msgs::FrameDemand d;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const bool watched = detections_pub_.getNumSubscribers() > 0 ||
                           (publish_debug_ && debug_pub_.getNumSubscribers() > 0) || tagsWatched();
      d.active = watched || !waiting_.empty() || !part_waits_.empty();
      if (!watched && d.active) {
        d.not_before = ros::TIME_MAX;
        if (!waiting_.empty()) d.not_before = *waiting_.begin();
        if (!part_waits_.empty()) d.not_before = std::min(d.not_before, *part_waits_.begin());
      }
      if (demand_sent_ && d.active == demand_.active && d.not_before == demand_.not_before) return;
      demand_ = d;
      demand_sent_ = true;
    }
    d.header.stamp = ros::Time::now();
    demand_pub_.publish(d);
  }

  bool onDetect(vpp_msgs::DetectCubes::Request& req, vpp_msgs::DetectCubes::Response& res) {
    const double timeout = req.timeout > 0 && std::isfinite(req.timeout) ? req.timeout : 2.0;
    std::unique_lock<std::mutex> lock(mutex_);
    const uint64_t start = frames_;
    const ros::Time not_before = req.not_before;
    const auto waiting = waiting_.insert(not_before);
    lock.unlock();
    updateDemand();
    lock.lock();
    // Wall-clock wait: frames arrive at the simulator's pace.
    const bool seen = cv_.wait_for(lock, std::chrono::duration<double>(timeout),
                                   [&] { return frames_ > start && last_.header.stamp >= not_before; });
    waiting_.erase(waiting);
    const vpp_msgs::CubeDetections last = last_;
    lock.unlock();
    updateDemand();
    if (!seen) {
      res.success = false;
      res.message = "no camera frame within " + std::to_string(timeout) + " s" +
                    (not_before.isZero() ? "" : " stamped after the time asked");
      return true;
    }
    res.detections = last;
    res.success = last.status == vpp_msgs::CubeDetections::OK;
    res.message = res.success ? "ok" : last.message;
    return true;
  }

  vpp_world::CubeSpec cube_;
  vpp_perception::DetectorOptions options_;
  image_transport::ImageTransport it_;
  image_transport::CameraSubscriber camera_sub_;
  image_transport::Publisher debug_pub_;
  ros::Publisher detections_pub_, demand_pub_, tags_pub_;
  std::unique_ptr<vpp_world::TagSpec> tags_;  // null: no tag detection
  vpp_perception::TagDetector tag_detector_;
  ros::WallTimer demand_timer_;
  ros::ServiceServer detect_srv_;
  std::multiset<ros::Time> waiting_;     // not_before of the detect requests waiting for a frame
  std::multiset<ros::Time> part_waits_;  // and of the detect_parts requests
  std::unique_ptr<vpp_perception_node::PartService> parts_;  // null: no ~parts_config
  std::mutex demand_mutex_;
  vpp_msgs::FrameDemand demand_;  // the last one sent
  bool demand_sent_ = false;
  tf2_ros::TransformBroadcaster tf_;
  std::string camera_frame_override_;
  bool publish_debug_ = true;
  double debug_rate_ = 0, debug_scale_ = 1;  // Hz of image time (0: every frame); size factor
  ros::Time last_debug_;
  std::mutex mutex_;
  std::condition_variable cv_;
  vpp_msgs::CubeDetections last_;
  uint64_t frames_ = 0;
};

// The detector's options from the declared ~pose_method, ~segmentation, ~corners and
// ~chroma_threshold.
vpp_perception::DetectorOptions detectorOptions(vpp_ros::ParamReader& params) {
  vpp_perception::DetectorOptions o;
  vpp_perception::parsePoseMethod(params.choice("pose_method"), &o.pose_method);
  if (params.choice("segmentation") == "blue_channel")
    o.segmentation.method = vpp_perception::SegmentationOptions::Method::kBlueChannel;
  if (params.choice("corners") == "harris") o.corners.method = vpp_perception::CornerOptions::Method::kHarris;
  o.segmentation.chroma_threshold = params.number("chroma_threshold");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  return vpp_ros::runNode(
      argc, argv, {"vpp_perception", vpp_perception::perceptionNodeParams(), 3},
      [](ros::NodeHandle& nh, ros::NodeHandle&, vpp_ros::ParamReader& params) {
        const vpp_world::CubeSpec cube = vpp_world::loadCubeSpec(params.required("cube_config"));
        return vpp_ros::StartedNode{
            std::make_shared<PerceptionNode>(nh, params, cube, detectorOptions(params)), {}};
      });
}
