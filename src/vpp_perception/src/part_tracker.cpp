#include "vpp_perception/part_tracker.h"

#include <visp3/core/vpImageConvert.h>
#include <visp3/mbt/vpMbGenericTracker.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "visp_pose.h"
#include "vpp_world/part_model.h"

namespace vpp_perception {

namespace {

constexpr const char* kColour = "Camera1";
constexpr const char* kDepth = "Camera2";

bool usesDepth(PartFeatures f) { return f == PartFeatures::kEdgesDepth || f == PartFeatures::kEdgesKltDepth; }
bool usesKlt(PartFeatures f) { return f == PartFeatures::kEdgesKlt || f == PartFeatures::kEdgesKltDepth; }

// ViSP prints the model's counts on loading and "roiPts.size() <= 2" for a face clipped to a
// sliver while tracking, to the standard streams; its failures come as exceptions.
class QuietStreams {
 public:
  QuietStreams() : out_(std::cout.rdbuf(sink_.rdbuf())), err_(std::cerr.rdbuf(sink_.rdbuf())) {}
  ~QuietStreams() {
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
  }

 private:
  std::ostringstream sink_;
  std::streambuf* out_;
  std::streambuf* err_;
};

// A .cao model's 3D points (m, the part's frame): its polygons' corners, the part within
// their hull.
std::vector<Eigen::Vector3d> caoPoints(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  auto next = [&]() {
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#' && line.find_first_not_of(" \t\r") != std::string::npos)
        return true;
    return false;
  };
  if (!next() || !next()) throw std::invalid_argument("PartTracker: no 3D points in " + path);
  const int n = std::stoi(line);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n && next(); ++i) {
    std::istringstream xyz(line);
    double x = 0, y = 0, z = 0;
    xyz >> x >> y >> z;
    points.emplace_back(x, y, z);
  }
  if (points.empty()) throw std::invalid_argument("PartTracker: no 3D points in " + path);
  return points;
}

}  // namespace

const char* featuresName(PartFeatures f) {
  switch (f) {
    case PartFeatures::kEdges:
      return "edges";
    case PartFeatures::kEdgesKlt:
      return "edges+klt";
    case PartFeatures::kEdgesDepth:
      return "edges+depth";
    case PartFeatures::kEdgesKltDepth:
      return "edges+klt+depth";
  }
  return "?";
}

// The tracker sees a window of the frame about the part (the box of the model's projection at
// the pose it starts from, and a margin for the pose's error and the edges' search), a camera of the same
// pose with its principal point shifted: fewer depth points and moving-edge sites to visit, and
// with the scan-line test (KLT) a polygon map the window's size, not the frame's.
struct PartTracker::Impl {
  PartTrackerOptions options;
  vpp_world::PinholeIntrinsics k;       // the whole frame's
  std::vector<Eigen::Vector3d> points;  // the model's (m, the part's frame)
  std::unique_ptr<vpMbGenericTracker> tracker;
  vpImage<unsigned char> image;
  std::vector<vpColVector> cloud;
  cv::Rect window;         // of the frame, the image the tracker has
  cv::Rect refine_window;  // the last refine's
  bool initialised = false;

  // The window about the model at `camera_T_part`; the whole frame when a point of it is not
  // in front of the camera.
  cv::Rect windowAt(const Eigen::Isometry3d& camera_T_part) const {
    const cv::Rect frame(0, 0, k.width, k.height);
    double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
    for (const auto& p : points) {
      const Eigen::Vector3d c = camera_T_part * p;
      if (!(c.z() > 0.01)) return frame;
      const double u = k.fx * c.x() / c.z() + k.cx, v = k.fy * c.y() / c.z() + k.cy;
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
    const double margin = 2.0 * options.edge_range + 20;  // px
    if (!(u1 - u0 < 4 * k.width && v1 - v0 < 4 * k.height)) return frame;
    const cv::Rect w(static_cast<int>(std::floor(u0 - margin)), static_cast<int>(std::floor(v0 - margin)),
                     static_cast<int>(std::ceil(u1 - u0 + 2 * margin)),
                     static_cast<int>(std::ceil(v1 - v0 + 2 * margin)));
    const cv::Rect in = w & frame;
    return in.area() > 0 ? in : frame;
  }

  // The image and the camera of `w`.
  void setWindow(const cv::Mat& grey, const cv::Rect& w) {
    if (grey.type() != CV_8UC1) throw std::invalid_argument("PartTracker: the image must be 8-bit grey");
    if (grey.cols != k.width || grey.rows != k.height)
      throw std::invalid_argument("PartTracker: the image is not of the camera's size");
    window = w;
    // A continuous copy: ViSP 3.5 copies a strided cv::Mat row by its step, past a window's width.
    vpImageConvert::convert(grey(w).clone(), image);
    const vpCameraParameters cam = camera();
    if (usesDepth(options.features))
      tracker->setCameraParameters(cam, cam);
    else
      tracker->setCameraParameters(cam);
  }

  vpCameraParameters camera() const {
    return vpCameraParameters(k.fx, k.fy, k.cx - window.x, k.cy - window.y);
  }

  void setCloud(const DepthView& d) {
    const size_t n = static_cast<size_t>(window.width) * window.height;
    if (cloud.size() != n) cloud.assign(n, vpColVector(3, 0.0));
    for (int v = 0; v < window.height; ++v)
      for (int u = 0; u < window.width; ++u) {
        const float z = d.at(window.x + u, window.y + v);
        vpColVector& p = cloud[static_cast<size_t>(v) * window.width + u];
        if (!(z > 0)) {
          p[0] = p[1] = p[2] = 0;
          continue;
        }
        p[0] = z * (window.x + u - d.k.cx) / d.k.fx;
        p[1] = z * (window.y + v - d.k.cy) / d.k.fy;
        p[2] = z;
      }
  }

  PartTrackResult run(const DepthView* depth, int passes) {
    const QuietStreams quiet;
    PartTrackResult r;
    if (usesDepth(options.features) && !depth) {
      r.why = "the features use depth and the frame has none";
      return r;
    }
    try {
      if (usesDepth(options.features)) {
        if (depth->width != k.width || depth->height != k.height)
          throw vpException(vpException::dimensionError, "the depth is not of the camera's size");
        setCloud(*depth);  // one frame: the same points every pass
      }
      for (int pass = 0; pass < passes; ++pass) {
        if (usesDepth(options.features)) {
          std::map<std::string, const vpImage<unsigned char>*> images = {{kColour, &image},
                                                                         {kDepth, nullptr}};
          std::map<std::string, const std::vector<vpColVector>*> clouds = {{kDepth, &cloud}};
          std::map<std::string, unsigned int> widths = {{kDepth, static_cast<unsigned>(window.width)}};
          std::map<std::string, unsigned int> heights = {{kDepth, static_cast<unsigned>(window.height)}};
          tracker->track(images, clouds, widths, heights);
        } else {
          tracker->track(image);
        }
      }
      vpHomogeneousMatrix cMo;
      tracker->getPose(cMo);
      r.camera_T_part = fromVisp(cMo);
      r.projection_error_deg = tracker->computeCurrentProjectionError(image, cMo, camera());
      r.edge_features = static_cast<int>(tracker->getNbFeaturesEdge());
      r.klt_features = static_cast<int>(tracker->getNbFeaturesKlt());
      r.depth_features = static_cast<int>(tracker->getNbFeaturesDepthDense());
      r.ok = true;
    } catch (const vpException& e) {
      r.why = std::string("the tracker failed: ") + e.getStringMessage();
    } catch (const std::exception& e) {
      // ViSP 3.5's dense depth features size a face's points from its box cut to the image,
      // negative for a face wholly past the window's right or bottom edge: a std::length_error.
      r.why = std::string("the tracker failed: ") + e.what();
    }
    return r;
  }
};

PartTracker::PartTracker(const std::string& cao_path, const vpp_world::PinholeIntrinsics& k,
                         const PartTrackerOptions& options)
    : impl_(new Impl) {
  const QuietStreams quiet;
  impl_->options = options;
  impl_->k = k;
  impl_->points = caoPoints(cao_path);
  const int colour =
      vpMbGenericTracker::EDGE_TRACKER | (usesKlt(options.features) ? vpMbGenericTracker::KLT_TRACKER : 0);
  const vpCameraParameters cam(k.fx, k.fy, k.cx, k.cy);
  vpMe me;
  me.setMaskSize(5);
  me.setMaskNumber(180);
  me.setRange(options.edge_range);
  me.setSampleStep(options.edge_step);
  me.setMu1(0.5);
  me.setMu2(0.5);
  if (usesDepth(options.features)) {
    impl_->tracker = std::make_unique<vpMbGenericTracker>(
        std::vector<std::string>{kColour, kDepth},
        std::vector<int>{colour, vpMbGenericTracker::DEPTH_DENSE_TRACKER});
    impl_->tracker->loadModel(cao_path, cao_path);
    impl_->tracker->setCameraParameters(cam, cam);
    // The depth is registered to the colour frame: one camera pose for both.
    impl_->tracker->setCameraTransformationMatrix(std::map<std::string, vpHomogeneousMatrix>{
        {kColour, vpHomogeneousMatrix()}, {kDepth, vpHomogeneousMatrix()}});
    impl_->tracker->setDepthDenseSamplingStep(options.depth_step, options.depth_step);
    std::map<std::string, vpMe> mes = {{kColour, me}};
    impl_->tracker->setMovingEdge(mes);
  } else {
    impl_->tracker = std::make_unique<vpMbGenericTracker>(std::vector<int>{colour});
    impl_->tracker->loadModel(cao_path);
    impl_->tracker->setCameraParameters(cam);
    impl_->tracker->setMovingEdge(me);
  }
  if (usesKlt(options.features)) {
    vpKltOpencv klt;
    klt.setMaxFeatures(300);
    klt.setWindowSize(5);
    klt.setQuality(0.01);
    klt.setMinDistance(5);
    klt.setHarrisFreeParameter(0.01);
    klt.setBlockSize(3);
    klt.setPyramidLevels(3);
    if (usesDepth(options.features)) {
      std::map<std::string, vpKltOpencv> klts = {{kColour, klt}};
      impl_->tracker->setKltOpencv(klts);
    } else {
      impl_->tracker->setKltOpencv(klt);
    }
  }
  impl_->tracker->setNearClippingDistance(0.05);
  impl_->tracker->setFarClippingDistance(1.5);
  impl_->tracker->setClipping(vpPolygon3D::NEAR_CLIPPING | vpPolygon3D::FAR_CLIPPING);
  impl_->tracker->setAngleAppear(vpMath::rad(85));
  impl_->tracker->setAngleDisappear(vpMath::rad(89));
  const bool scan_line =
      options.visibility == PartTrackerOptions::Visibility::kScanLine ||
      (options.visibility == PartTrackerOptions::Visibility::kAuto && usesKlt(options.features));
  impl_->tracker->setScanLineVisibilityTest(scan_line);
  impl_->tracker->setProjectionErrorComputation(true);
  // A cylinder's facets are no edges in the image: its limbs and end circles are.
  impl_->tracker->setUseEdgeTracking(vpp_world::kDepthOnly, false);
}

PartTracker::~PartTracker() = default;

PartTrackResult PartTracker::refine(const cv::Mat& grey, const DepthView* depth,
                                    const Eigen::Isometry3d& camera_T_part) {
  impl_->refine_window = impl_->windowAt(camera_T_part);
  impl_->setWindow(grey, impl_->refine_window);
  const QuietStreams quiet;
  try {
    if (usesDepth(impl_->options.features)) {
      std::map<std::string, const vpImage<unsigned char>*> images = {{kColour, &impl_->image},
                                                                     {kDepth, &impl_->image}};
      std::map<std::string, vpHomogeneousMatrix> poses = {{kColour, toVisp(camera_T_part)},
                                                          {kDepth, toVisp(camera_T_part)}};
      impl_->tracker->initFromPose(images, poses);
    } else {
      impl_->tracker->initFromPose(impl_->image, toVisp(camera_T_part));
    }
  } catch (const vpException& e) {
    PartTrackResult r;
    r.why = std::string("the tracker did not start: ") + e.getStringMessage();
    return r;
  } catch (const std::exception& e) {
    PartTrackResult r;
    r.why = std::string("the tracker did not start: ") + e.what();
    return r;
  }
  impl_->initialised = true;
  return impl_->run(depth, impl_->options.passes);
}

double PartTracker::projectionError(const cv::Mat& grey, const Eigen::Isometry3d& camera_T_part) {
  impl_->setWindow(grey, impl_->windowAt(camera_T_part));
  try {
    return impl_->tracker->computeCurrentProjectionError(impl_->image, toVisp(camera_T_part),
                                                         impl_->camera());
  } catch (const std::exception&) {  // vpException is one
    return std::numeric_limits<double>::quiet_NaN();
  }
}

PartTrackResult PartTracker::track(const cv::Mat& grey, const DepthView* depth) {
  if (!impl_->initialised) {
    PartTrackResult r;
    r.why = "track() before refine(): the tracker has no pose to start from";
    return r;
  }
  impl_->setWindow(grey, impl_->refine_window);  // KLT's points are of its image
  return impl_->run(depth, 1);
}

}  // namespace vpp_perception
