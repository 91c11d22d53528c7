// Parts without markers found and posed on frames of the product's renderer and depth sensor
// model, against the simulator's ground truth: the camera at q_observe.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "vpp_eval/part_pose_error.h"
#include "vpp_perception/part_detector.h"
#include "vpp_perception/part_pose.h"
#include "vpp_sim/depth_sensor.h"
#include "vpp_sim/simulator.h"
#include "vpp_world/task_config.h"

namespace {

class RenderedParts : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new vpp_sim::SceneInputs(vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR));
    scene_->sim.controller.initial_arm = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
    sim_ = new vpp_sim::Simulator(*scene_, vpp_sim::GlBackend::kOsmesa);
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete scene_;
  }

  // A settled frame, its depth through the sensor model, and what the depth shows.
  struct Frame {
    vpp_sim::RgbImage rgb;
    vpp_sim::DepthImage depth;
    cv::Mat grey;
    vpp_perception::DepthView view;
    vpp_perception::DepthScene found;
  };
  static void look(uint32_t seed, Frame* f) {
    for (int i = 0; i < 500; ++i) sim_->step();
    vpp_sim::DepthImage ideal;
    sim_->renderWrist(&f->rgb, &ideal);
    vpp_sim::DepthSensor(scene_->camera.depth, sim_->wristIntrinsics(), seed).apply(ideal, f->rgb, &f->depth);
    cv::cvtColor(cv::Mat(f->rgb.height, f->rgb.width, CV_8UC3, f->rgb.data.data()), f->grey,
                 cv::COLOR_RGB2GRAY);
    f->view.width = f->depth.width, f->view.height = f->depth.height, f->view.metres = f->depth.metres.data();
    f->view.k = sim_->wristIntrinsics();
    f->view.world_T_camera = sim_->wristCameraPose();
    f->found = vpp_perception::findDepthObjects(f->view, scene_->parts, {}, seed);
  }
  static Eigen::Isometry3d truth(const std::string& body) {
    for (const auto& c : sim_->cubePoses())
      if (c.name == body) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() = c.position;
        t.linear() = c.orientation.toRotationMatrix();
        return t;
      }
    ADD_FAILURE() << "no " << body << " in the scene";
    return Eigen::Isometry3d::Identity();
  }
  // The object seen nearest a world point on the table.
  static const vpp_perception::DepthObject* near(const Frame& f, const Eigen::Vector3d& p) {
    const vpp_perception::DepthObject* best = nullptr;
    for (const auto& o : f.found.objects)
      if (!best || (o.cluster.centre - p.head<2>()).norm() < (best->cluster.centre - p.head<2>()).norm())
        best = &o;
    return best;
  }

  static vpp_sim::SceneInputs* scene_;
  static vpp_sim::Simulator* sim_;
};
vpp_sim::SceneInputs* RenderedParts::scene_ = nullptr;
vpp_sim::Simulator* RenderedParts::sim_ = nullptr;

TEST_F(RenderedParts, EachPartOnRandomFacesIsFoundAndPosedWithin1point5mmAnd1Deg) {
  for (const auto& part : scene_->parts.parts) {
    const auto symmetries = part.symmetries;
    vpp_perception::PartTracker tracker(VPP_CONFIG_DIR "/parts/" + part.name + ".cao",
                                        sim_->wristIntrinsics(), {});
    for (const uint32_t seed : {11u, 12u, 13u}) {
      std::vector<vpp_sim::CubePose> placed;
      ASSERT_TRUE(sim_->spawnRandomCubes("table", 1, seed, true, 0, &placed, 0, 0, {part.name}).ok());
      Frame f;
      look(seed, &f);
      ASSERT_TRUE(f.found.plane_found);
      const std::string where = part.name + " seed " + std::to_string(seed);
      ASSERT_EQ(f.found.objects.size(), 1u) << where;
      const auto& object = f.found.objects[0];
      ASSERT_TRUE(object.known()) << where << ": no part fits its cluster";
      EXPECT_EQ(scene_->parts.parts[object.hypotheses[0].part].name, part.name) << where;
      const vpp_perception::PartPose pose =
          vpp_perception::refinePartPose(object, f.found.plane, scene_->parts, &tracker, f.grey, f.view);
      const auto err = vpp_eval::partPoseError(part, symmetries, pose.world_T_part, truth(placed[0].name));
      EXPECT_LT(err.position, 1.5e-3) << where;
      EXPECT_LT(err.angle, 1.0 * M_PI / 180) << where;
      EXPECT_GT(pose.fit.inlier_fraction, 0.9) << where << ": its confidence";
    }
  }
}

// The parts one limb of which can hide another: the pose kept with faces seen when they turn
// to the camera (the default) is the pose kept with ViSP's scan-line hidden-face test.
TEST_F(RenderedParts, AConcavePartIsPosedAsWellWithoutTheScanLineHiddenFaceTest) {
  using Visibility = vpp_perception::PartTrackerOptions::Visibility;
  for (const auto& part : scene_->parts.parts) {
    if (part.name != "t_fitting" && part.name != "l_bracket") continue;
    const std::string cao = VPP_CONFIG_DIR "/parts/" + part.name + ".cao";
    vpp_perception::PartTrackerOptions facing, scan_line;
    facing.visibility = Visibility::kFacing, scan_line.visibility = Visibility::kScanLine;
    vpp_perception::PartTracker fast(cao, sim_->wristIntrinsics(), facing);
    vpp_perception::PartTracker exact(cao, sim_->wristIntrinsics(), scan_line);
    for (const uint32_t seed : {21u, 22u}) {
      std::vector<vpp_sim::CubePose> placed;
      ASSERT_TRUE(sim_->spawnRandomCubes("table", 1, seed, true, 0, &placed, 0, 0, {part.name}).ok());
      Frame f;
      look(seed, &f);
      const std::string where = part.name + " seed " + std::to_string(seed);
      ASSERT_EQ(f.found.objects.size(), 1u) << where;
      ASSERT_TRUE(f.found.objects[0].known()) << where;
      const auto a = vpp_perception::refinePartPose(f.found.objects[0], f.found.plane, scene_->parts, &fast,
                                                    f.grey, f.view);
      const auto b = vpp_perception::refinePartPose(f.found.objects[0], f.found.plane, scene_->parts, &exact,
                                                    f.grey, f.view);
      const Eigen::Isometry3d real = truth(placed[0].name);
      for (const auto* pose : {&a, &b}) {
        const auto err = vpp_eval::partPoseError(part, part.symmetries, pose->world_T_part, real);
        EXPECT_LT(err.position, 1.5e-3) << where << (pose == &a ? " facing" : " scan line");
        EXPECT_LT(err.angle, 1.0 * M_PI / 180) << where << (pose == &a ? " facing" : " scan line");
      }
    }
  }
}

TEST_F(RenderedParts, ACubeIsNoPartAndIsReportedUnknownBesideTwoPartsFoundWhereTheyAre) {
  std::vector<vpp_sim::CubePose> placed;
  ASSERT_TRUE(sim_->spawnRandomCubes("table", 3, 7, true, 0, &placed, 0, 0, {"cylinder", "l_bracket"}).ok());
  Frame f;
  look(7, &f);
  ASSERT_EQ(f.found.objects.size(), 3u);
  const auto* cube = near(f, placed[0].position);
  ASSERT_TRUE(cube);
  EXPECT_FALSE(cube->known()) << "a 50 mm cube fits no part";
  for (int k = 1; k <= 2; ++k) {
    const auto* o = near(f, placed[k].position);
    ASSERT_TRUE(o && o->known()) << placed[k].name;
    EXPECT_EQ(scene_->parts.parts[o->hypotheses[0].part].name + "_0", placed[k].name);
    EXPECT_LT((o->hypotheses[0].world_T_part.translation() - truth(placed[k].name).translation()).norm(),
              2e-3)
        << placed[k].name;
  }
}

// A tagged box has the plain box's shape: with its decoded tag's centre given, PartDetector
// reports it unknown and refines only the plain box beside it; with no tag, both are boxes.
TEST_F(RenderedParts, ATaggedBoxIsNoPlainBoxWhenItsTagIsDecoded) {
  const double surface = scene_->scene.spawn_regions.at("table").z - 0.5 * scene_->cube.edge;
  const Eigen::Vector3d tagged(0.50, 0.06, surface + 0.015), plain(0.60, -0.06, surface + 0.015);
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  ASSERT_TRUE(sim_->spawnCubes({{"", tagged, level}, {"", plain, level}}, 0, 1, {"plain_box"}).ok());
  Frame f;
  look(3, &f);
  vpp_perception::PartDetector detector(scene_->parts, VPP_CONFIG_DIR "/parts");
  const Eigen::Vector3d tag = tagged + Eigen::Vector3d(0, 0, 0.015);  // its top face's centre
  const auto nearest = [](const vpp_perception::PartScene& s, const Eigen::Vector3d& p) {
    const vpp_perception::PartObservation* best = nullptr;
    for (const auto& o : s.objects)
      if (!best || (o.cluster.centre - p.head<2>()).norm() < (best->cluster.centre - p.head<2>()).norm())
        best = &o;
    return best;
  };
  const vpp_perception::PartScene with_tag = detector.detect(f.grey, f.view, {"plain_box"}, 3, {tag});
  ASSERT_EQ(with_tag.objects.size(), 2u);
  const auto* box = nearest(with_tag, tagged);
  const auto* part = nearest(with_tag, plain);
  ASSERT_NE(box, part);
  EXPECT_LT(box->part, 0) << "the tagged box is unknown";
  EXPECT_FALSE(box->refined);
  ASSERT_GE(part->part, 0);
  EXPECT_EQ(scene_->parts.parts[part->part].name, "plain_box");
  EXPECT_TRUE(part->refined);
  EXPECT_LT((part->world_T_part.translation() - plain).norm(), 2e-3);
  const vpp_perception::PartScene no_tag = detector.detect(f.grey, f.view, {}, 3, {});
  ASSERT_EQ(no_tag.objects.size(), 2u);
  for (const auto& o : no_tag.objects) {
    ASSERT_GE(o.part, 0);
    EXPECT_EQ(scene_->parts.parts[o.part].name, "plain_box");
  }
  // Not a kind asked to refine: each keeps its depth hypothesis's pose and confidence.
  const vpp_perception::PartScene unrefined = detector.detect(f.grey, f.view, {"l_bracket"}, 3, {});
  ASSERT_EQ(unrefined.objects.size(), 2u);
  for (const auto& o : unrefined.objects) {
    EXPECT_FALSE(o.refined);
    EXPECT_GT(o.fit.inlier_fraction, 0.9) << "its confidence";
  }
}

// The wedge (parts.yaml's unknown object) on each kind of its resting faces, at two yaws: seen,
// where it is, and fitted by no part.
TEST_F(RenderedParts, TheUnknownWedgeOnEachOfItsFacesIsSeenAndMatchesNoPart) {
  const vpp_world::PartSpec& wedge = *scene_->parts.findPooled("wedge");
  const double surface = scene_->scene.spawn_regions.at("table").z - 0.5 * scene_->cube.edge;
  std::vector<int> seen_kind;
  for (const auto& face : wedge.resting_faces) {
    if (std::find(seen_kind.begin(), seen_kind.end(), face.kind) != seen_kind.end()) continue;
    seen_kind.push_back(face.kind);
    for (const double yaw : {0.4, 2.2}) {
      const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * face.orientation();
      const Eigen::Vector3d at(0.55, -0.02, surface + face.origin_height + 0.0005);
      ASSERT_TRUE(sim_->spawnCubes({vpp_sim::CubePose{"", at, q}}, 0, 0, {"wedge"}).ok());
      Frame f;
      look(5, &f);
      const std::string where = "face kind " + std::to_string(face.kind) + " yaw " + std::to_string(yaw);
      ASSERT_EQ(f.found.objects.size(), 1u) << where;
      EXPECT_LT((f.found.objects[0].cluster.centre - at.head<2>()).norm(), 0.02) << where;
      EXPECT_FALSE(f.found.objects[0].known())
          << where << ": taken for a " << scene_->parts.parts[f.found.objects[0].hypotheses[0].part].name;
    }
  }
  EXPECT_GE(seen_kind.size(), 3u);  // its ends, its base, its sides
}

// Lying on its end, an L-bracket's footprint and height are a plain box's on its 40 x 60 face;
// only the table seen through its notch tells them apart (and it from its mirror image).
TEST_F(RenderedParts, AnLBracketOnItsEndIsNotTakenForABoxTheCameraSeesThrough) {
  const vpp_world::PartSpec& l = *scene_->parts.find("l_bracket");
  const vpp_world::RestingFace* end = nullptr;
  for (const auto& f : l.resting_faces)
    if (f.normal.z() < -0.99) end = &f;
  ASSERT_TRUE(end);
  const double surface = scene_->scene.spawn_regions.at("table").z - 0.5 * scene_->cube.edge;
  for (const double yaw : {0.3, 2.0}) {
    const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * end->orientation();
    ASSERT_TRUE(
        sim_->spawnCubes(
                {vpp_sim::CubePose{"", Eigen::Vector3d(0.56, -0.02, surface + end->origin_height + 5e-4), q}},
                0, 0, {"l_bracket"})
            .ok());
    Frame f;
    look(21, &f);
    ASSERT_EQ(f.found.objects.size(), 1u);
    const auto& o = f.found.objects[0];
    ASSERT_TRUE(o.known());
    for (const auto& h : o.hypotheses) {
      EXPECT_EQ(scene_->parts.parts[h.part].name, "l_bracket") << "yaw " << yaw;
      EXPECT_LE(h.see_through, 0.1);
    }
    EXPECT_LT((o.hypotheses[0].world_T_part.translation() - truth("l_bracket_0").translation()).norm(),
              1.5e-3);
  }
}

// Leaning on its legs' ends near a corner of the table, an L-bracket shows q_observe's camera one
// leg's outer face near grazing, which reads no depth: its footprint reads 41 mm of 64.
TEST_F(RenderedParts, AnLBracketLeaningWithOneFaceUnreadIsStillFound) {
  const vpp_world::PartSpec& l = *scene_->parts.find("l_bracket");
  const vpp_world::RestingFace* leaning = nullptr;
  for (const auto& f : l.resting_faces)
    if (std::abs(f.normal.x()) > 0.3 && std::abs(f.normal.y()) > 0.3) leaning = &f;
  ASSERT_TRUE(leaning);
  const double surface = scene_->scene.spawn_regions.at("table").z - 0.5 * scene_->cube.edge;
  const double where[][3] = {
      {0.43, -0.14, M_PI / 2}, {0.43, 0.14, 0}, {0.68, -0.14, M_PI}, {0.68, 0.14, -M_PI / 2}};
  for (const auto& w : where) {
    const Eigen::Quaterniond q = Eigen::AngleAxisd(w[2], Eigen::Vector3d::UnitZ()) * leaning->orientation();
    ASSERT_TRUE(
        sim_->spawnCubes({vpp_sim::CubePose{
                             "", Eigen::Vector3d(w[0], w[1], surface + leaning->origin_height + 5e-4), q}},
                         0, 0, {"l_bracket"})
            .ok());
    Frame f;
    look(5, &f);
    const std::string at =
        "at " + std::to_string(w[0]) + ", " + std::to_string(w[1]) + " yaw " + std::to_string(w[2]);
    ASSERT_EQ(f.found.objects.size(), 1u) << at;
    const auto& o = f.found.objects[0];
    ASSERT_TRUE(o.known()) << at << ": a cluster " << o.cluster.length * 1e3 << " x " << o.cluster.width * 1e3
                           << " x " << o.cluster.height * 1e3 << " mm";
    EXPECT_EQ(scene_->parts.parts[o.hypotheses[0].part].name, "l_bracket") << at;
    EXPECT_LT((o.hypotheses[0].world_T_part.translation() - truth("l_bracket_0").translation()).norm(), 3e-3)
        << at;
  }
}

TEST_F(RenderedParts, AnEmptyTableShowsThePlaneAndNoObject) {
  ASSERT_TRUE(sim_->spawnCubes({}).ok());
  Frame f;
  look(3, &f);
  ASSERT_TRUE(f.found.plane_found);
  EXPECT_NEAR(f.found.plane.offset, scene_->scene.spawn_regions.at("table").z - 0.025, 1e-3)
      << "the table's top";
  EXPECT_TRUE(f.found.objects.empty());
}

// A tee standing on its branch, seen from above as a pipe: the tracker's passes slide the pose
// along the pipe until faces leave its window (ViSP then throws std::length_error): PartDetector
// keeps the object, posed by the depth.
TEST_F(RenderedParts, ATeeOnItsBranchIsPosedWhenTheTrackerSlidesAlongItsPipe) {
  std::vector<vpp_sim::CubePose> placed;
  ASSERT_TRUE(sim_->spawnRandomCubes("table", 1, 2492220736u, true, 0, &placed, 0, 0, {"t_fitting"}).ok());
  vpp_perception::PartDetector detector(scene_->parts, VPP_CONFIG_DIR "/parts");
  for (const uint32_t seed : {1u, 2u}) {
    Frame f;
    look(seed, &f);
    vpp_perception::PartScene scene;
    ASSERT_NO_THROW(scene = detector.detect(f.grey, f.view, {}, seed)) << "seed " << seed;
    ASSERT_EQ(scene.objects.size(), 1u) << "seed " << seed;
    const auto& o = scene.objects[0];
    ASSERT_GE(o.part, 0) << "seed " << seed;
    const auto& spec = scene_->parts.parts[o.part];
    EXPECT_EQ(spec.name, "t_fitting") << "seed " << seed;
    const auto err = vpp_eval::partPoseError(spec, spec.symmetries, o.world_T_part, truth(placed[0].name));
    EXPECT_LT(err.position, 3e-3) << "seed " << seed;
    EXPECT_LT(err.angle, 1.0 * M_PI / 180) << "seed " << seed;
  }
}

}  // namespace
