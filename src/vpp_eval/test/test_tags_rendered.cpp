// AprilTag detection and pose on frames from the product's renderer (tags painted from
// the apriltag library's codes), against the simulator's ground truth: the camera at
// q_observe, a tagged cube on the table.
#include <gtest/gtest.h>

#include <cstdio>

#include "vpp_perception/tags.h"
#include "vpp_sim/simulator.h"
#include "vpp_sim/tag_textures.h"
#include "vpp_world/task_config.h"

using namespace vpp_perception;

namespace {

constexpr double kSmallTag = 0.009;  // m: a 36h11 tag about 22 px across at q_observe

class RenderedTags : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vpp_sim::SceneInputs scene = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
    scene.sim.controller.initial_arm = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
    tags_ = vpp_world::loadTagSpec(VPP_CONFIG_DIR "/tags.yaml");
    const Eigen::Vector3d away(2, 2, 0.1);
    for (const vpp_sim::TagMjcf& f : {vpp_sim::taggedCubeMjcf(tags_, "tagged_cube", away, 0),
                                      vpp_sim::singleTagMjcf("tag16h5", 3, 0.04, away, 0),
                                      vpp_sim::singleTagMjcf("tag36h11", 50, kSmallTag, away, 0),
                                      vpp_sim::singleTagMjcf("tag36h11", 300, 0.04, away, 0)}) {
      scene.extra_assets += f.assets;
      scene.extra_worldbody += f.worldbody;
    }
    sim_ = new vpp_sim::Simulator(scene, vpp_sim::GlBackend::kOsmesa);
    EXPECT_TRUE(sim_->spawnCubes({}).ok());  // the painted cubes parked: only tags in view
    table_z_ = scene.scene.spawn_regions.at("table").z;
  }
  static void TearDownTestSuite() { delete sim_; }

  static Intrinsics intrinsics() { return fromPinhole(sim_->wristIntrinsics()); }

  // Only `body` in view, at (x, y) on the table turned by yaw; the others parked away.
  static Eigen::Isometry3d show(const std::string& body, double x, double y, double yaw, double z) {
    for (const char* b : {"tagged_cube", "tag_3", "tag_50", "tag_300"}) {
      EXPECT_TRUE(sim_->placeFixture(b, Eigen::Isometry3d(Eigen::Translation3d(2, 2, 0.1))).ok());
    }
    const Eigen::Isometry3d pose =
        Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    EXPECT_TRUE(sim_->placeFixture(body, pose).ok());
    return pose;
  }

  static cv::Mat frame() {
    vpp_sim::RgbImage img;
    sim_->renderWrist(&img);
    return cv::Mat(img.height, img.width, CV_8UC3, img.data.data()).clone();
  }

  static const TagDetection* find(const std::vector<TagDetection>& d, int id) {
    for (const TagDetection& t : d) {
      if (t.id == id) return &t;
    }
    return nullptr;
  }

  static vpp_sim::Simulator* sim_;
  static vpp_world::TagSpec tags_;
  static double table_z_;
  TagDetector detector_;
};
vpp_sim::Simulator* RenderedTags::sim_ = nullptr;
vpp_world::TagSpec RenderedTags::tags_;
double RenderedTags::table_z_ = 0;

}  // namespace

TEST_F(RenderedTags, TheCubesTopTagIsFoundWithItsIdAndPoseWithin1mmAnd02Degrees) {
  const struct {
    double x, y, yaw;
  } spots[] = {{0.545, 0.0, 0.3}, {0.46, 0.11, -1.1}, {0.63, -0.12, 2.4}, {0.60, 0.13, -2.9}};
  const int top = tags_.cube_ids[static_cast<int>(vpp_world::CubeFace::kPosZ)];
  for (const auto& s : spots) {
    const Eigen::Isometry3d world_T_cube = show("tagged_cube", s.x, s.y, s.yaw, table_z_);
    const Eigen::Isometry3d truth = sim_->wristCameraPose().inverse() * world_T_cube *
                                    vpp_world::cubeTagFrame(tags_.cube_edge, vpp_world::CubeFace::kPosZ);
    const cv::Mat rgb = frame();
    for (int variant = 0; variant < 3; ++variant) {
      TagOptions o;
      o.pose_method = variant == 1 ? PoseMethod::kIppe : PoseMethod::kVisp;
      o.visp_tag_pose = variant == 2;
      const char* name = variant == 0 ? "visp" : variant == 1 ? "ippe" : "visp_tag";
      const std::vector<TagDetection> d = detector_.detect(rgb, intrinsics(), tagSizes(tags_), o);
      const TagDetection* t = find(d, top);
      ASSERT_NE(t, nullptr) << name << " at " << s.x << ", " << s.y;
      ASSERT_EQ(t->status, TagStatus::kOk) << tagStatusName(t->status);
      const double pos_mm = 1e3 * (t->camera_T_tag.translation() - truth.translation()).norm();
      const double rot_deg =
          Eigen::AngleAxisd(t->camera_T_tag.linear().transpose() * truth.linear()).angle() * 180 / M_PI;
      // Yaw: the turn about the tag's normal, what a grasp needs.
      const Eigen::AngleAxisd err(truth.linear().transpose() * t->camera_T_tag.linear());
      const double yaw_deg = std::abs(err.angle() * err.axis().z()) * 180 / M_PI;
      std::printf("%-8s at (%.3f, %.3f): %.3f mm, yaw %.3f deg, rotation %.3f deg, %.1f px side\n", name, s.x,
                  s.y, pos_mm, yaw_deg, rot_deg, t->side_px);
      EXPECT_LT(pos_mm, 1.0) << name << " at " << s.x << ", " << s.y;
      EXPECT_LT(yaw_deg, 0.2) << name << " at " << s.x << ", " << s.y;
      // ViSP's pose on the refined corners meets the 0.2 deg everywhere. IPPE picks
      // the wrong tilt branch of a square seen square-on (0.46 deg at the image centre), and
      // ViSP's own tag pose works on the detector's unrefined corners: looser bounds.
      EXPECT_LT(rot_deg, variant == 0   ? 0.2
                         : variant == 1 ? 1.0
                                        : 0.5)
          << name << " at " << s.x << ", " << s.y;
    }
  }
}

TEST_F(RenderedTags, ATagOfAnotherFamilyIsNotTakenForOne) {
  show("tag_3", 0.545, 0.0, 0.2, table_z_ - 0.024);
  const std::vector<TagDetection> d = detector_.detect(frame(), intrinsics(), tagSizes(tags_), TagOptions{});
  EXPECT_TRUE(d.empty()) << d.size() << " detections, the first id " << d.front().id;
}

TEST_F(RenderedTags, ATagTooSmallOrOfAnUnknownIdGetsAStatusNotAPose) {
  show("tag_50", 0.545, 0.0, 0.2, table_z_ - 0.024);
  const auto small = [](int id) { return id == 50 ? kSmallTag : 0.0; };
  std::vector<TagDetection> d = detector_.detect(frame(), intrinsics(), small, TagOptions{});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].id, 50);
  EXPECT_EQ(d[0].status, TagStatus::kTooSmall) << tagStatusName(d[0].status) << ", side " << d[0].side_px;
  EXPECT_LT(d[0].side_px, TagOptions{}.min_side_px);

  show("tag_300", 0.545, 0.0, 0.2, table_z_ - 0.024);
  d = detector_.detect(frame(), intrinsics(), tagSizes(tags_), TagOptions{});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].id, 300);
  EXPECT_EQ(d[0].status, TagStatus::kUnknownId);
}

TEST_F(RenderedTags, ATagCutByTheImageBorderGivesNoPose) {
  // Walk the tag out of the image: while it is whole, a pose; once cut, never one.
  const int top = tags_.cube_ids[static_cast<int>(vpp_world::CubeFace::kPosZ)];
  int whole = 0, cut = 0;
  for (double dy = 0; dy <= 0.06; dy += 0.0025) {
    show("tagged_cube", 0.545, 0.0, 0.0, table_z_);
    const Eigen::Isometry3d camera = sim_->wristCameraPose();
    // Move along the camera's image y (rows) toward the bottom border.
    const Eigen::Vector3d down = camera.linear().col(1);
    const Eigen::Vector3d centre(0.545, 0.0, table_z_);
    const double depth = (camera.inverse() * centre).z();
    const double edge_offset = depth * (intrinsics().height / 2.0) / intrinsics().fy;
    const Eigen::Vector3d at =
        centre + (edge_offset - 0.07 + dy) * Eigen::Vector3d(down.x(), down.y(), 0).normalized();
    show("tagged_cube", at.x(), at.y(), 0.0, table_z_);
    const std::vector<TagDetection> d =
        detector_.detect(frame(), intrinsics(), tagSizes(tags_), TagOptions{});
    const TagDetection* t = find(d, top);
    bool inside = true;
    if (t) {
      for (const Point2& c : t->corners) inside = inside && c.y() < intrinsics().height - 1 - 2;
    }
    if (t && t->status == TagStatus::kOk) {
      ++whole;
      EXPECT_TRUE(inside) << "a pose from a tag whose corner is at the border";
    } else {
      ++cut;
      if (t) {
        EXPECT_EQ(t->status, TagStatus::kCutByBorder) << tagStatusName(t->status);
      }
    }
  }
  EXPECT_GT(whole, 0);
  EXPECT_GT(cut, 0);
}

// A tagged cube of the simulator's pool, lying turned on the table: perception's face from
// its top tag is the face frame of the marked cubes (centre e/2 inside along each axis), on
// the right cube, and the tag's corners project where tagCornersInFaceFrame puts them.
TEST_F(RenderedTags, APoolTaggedCubeIsSeenAsACubeFaceOfTheRightCube) {
  const vpp_sim::SceneInputs& scene = sim_->scene();
  const int cube = 2;
  ASSERT_LT(cube, tags_.cube_count);
  show("tagged_cube", 2, 2, 0, 0.1);  // the fixture out of view
  const double z = table_z_ + 0.0005;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  // Fill the tagged slots before `cube` with cubes far off the table, out of view.
  std::vector<vpp_sim::CubePose> poses;
  for (int k = 0; k < cube; ++k) poses.push_back({"", Eigen::Vector3d(2 + k, -2, 0.1), q});
  poses.push_back({"", Eigen::Vector3d(0.55, 0.03, z), q});
  ASSERT_TRUE(sim_->spawnCubes(poses, cube + 1).ok());
  const vpp_sim::CubePose truth = sim_->cubePoses().back();
  ASSERT_EQ(truth.name, vpp_sim::cubeBodyName(scene.scene.cube_pool + cube));
  const Eigen::Isometry3d camera = sim_->wristCameraPose();
  const std::vector<TaggedCubeFace> faces =
      taggedCubeFaces(detector_.detect(frame(), intrinsics(), tagSizes(tags_), TagOptions{}), tags_);
  EXPECT_TRUE(sim_->spawnCubes({}).ok());
  ASSERT_FALSE(faces.empty());
  const TaggedCubeFace& top = faces[0];
  ASSERT_EQ(top.status, TagStatus::kOk);
  EXPECT_EQ(top.cube, cube);
  EXPECT_EQ(top.tag_id, tags_.tagId(cube, vpp_world::CubeFace::kPosZ));
  const Eigen::Vector3d centre = camera * top.camera_T_cube.translation();
  EXPECT_LT((centre - truth.position).norm(), 1e-3) << centre.transpose();
  EXPECT_LT((camera * top.camera_T_face * Eigen::Vector3d::Constant(tags_.cube_edge / 2) - centre).norm(),
            1e-9);
  // The face's z points down into the cube.
  EXPECT_LT((camera.linear() * top.camera_T_face.linear().col(2)).z(), -0.999);
  const Intrinsics k = intrinsics();
  const auto model = vpp_world::tagCornersInFaceFrame(tags_, top.tag_id);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = top.camera_T_face * model[i];
    const Eigen::Vector2d px(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
    EXPECT_LT((px - top.corners[i]).norm(), 0.5) << "corner M" << i + 1;
  }
}

// A tagged box of the pool, lying flat and then standing on a long side: perception's face
// from its top tag (30 mm, then 20 mm) has that face's extents, the box's centre within 1 mm
// of the truth, and the tag's corners where the model projects them.
TEST_F(RenderedTags, APoolTaggedBoxIsSeenByItsTopTagWithThatFacesExtents) {
  const vpp_sim::SceneInputs& scene = sim_->scene();
  ASSERT_GT(tags_.box_count, 0);
  const int box = tags_.cube_count;  // the first box
  show("tagged_cube", 2, 2, 0, 0.1);
  const struct {
    vpp_world::CubeFace up;
    double yaw;
  } cases[] = {{vpp_world::CubeFace::kPosZ, 0.7}, {vpp_world::CubeFace::kPosX, -0.4}};
  for (const auto& c : cases) {
    const Eigen::Vector3d normal = vpp_world::faceGeometry(vpp_world::CubeSpec{}, c.up).normal;
    const Eigen::Quaterniond q = Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::Quaterniond::FromTwoVectors(normal, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d extents = vpp_world::faceExtents(tags_.box_size, c.up);
    const double z = table_z_ - tags_.cube_edge / 2 + extents.z() / 2 + 0.0005;
    ASSERT_TRUE(sim_->spawnCubes({{"", Eigen::Vector3d(0.55, 0.03, z), q}}, 0, 1).ok());
    const vpp_sim::CubePose truth = sim_->cubePoses().back();
    ASSERT_EQ(truth.name, vpp_sim::cubeBodyName(scene.scene.cube_pool + box));
    const Eigen::Isometry3d camera = sim_->wristCameraPose();
    const std::vector<TaggedCubeFace> faces =
        taggedCubeFaces(detector_.detect(frame(), intrinsics(), tagSizes(tags_), TagOptions{}), tags_);
    EXPECT_TRUE(sim_->spawnCubes({}).ok());
    ASSERT_FALSE(faces.empty()) << vpp_world::faceName(c.up);
    const TaggedCubeFace& top = faces[0];
    ASSERT_EQ(top.status, TagStatus::kOk);
    EXPECT_EQ(top.cube, box);
    EXPECT_EQ(top.tag_id, tags_.tagId(box, c.up));
    EXPECT_LT((top.size - extents).norm(), 1e-12);
    const Eigen::Vector3d centre = camera * top.camera_T_cube.translation();
    EXPECT_LT((centre - truth.position).norm(), 1e-3)
        << vpp_world::faceName(c.up) << ": " << centre.transpose();
    EXPECT_LT((camera.linear() * top.camera_T_face.linear().col(2)).z(), -0.999);
    const Intrinsics k = intrinsics();
    const auto model = vpp_world::tagCornersInFaceFrame(tags_, top.tag_id);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d p = top.camera_T_face * model[i];
      const Eigen::Vector2d px(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
      EXPECT_LT((px - top.corners[i]).norm(), 0.5) << vpp_world::faceName(c.up) << ": corner M" << i + 1;
    }
  }
}
