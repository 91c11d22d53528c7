// Forward kinematics from three independent sources agree: KDL on the URDF, MuJoCo on
// the compiled scene, and the report's DH table (corrected, see test/README.md).
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <random>

#include "seed_dh.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/mujoco_model.h"
#include "vpp_world/task_config.h"

namespace {

Eigen::Isometry3d toEigen(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    t.translation()[r] = f.p[r];
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
  }
  return t;
}

double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

class FkAgreement : public ::testing::Test {
 protected:
  void SetUp() override {
    KDL::Tree tree;
    ASSERT_TRUE(kdl_parser::treeFromFile(VPP_URDF, tree));
    ASSERT_TRUE(tree.getChain("iiwa_link_0", "iiwa_link_ee", flange_chain_));
    ASSERT_TRUE(tree.getChain("iiwa_link_0", "camera_optical", camera_chain_));
    ASSERT_TRUE(tree.getChain("iiwa_link_ee", "camera_optical", flange_to_camera_chain_));
    ASSERT_EQ(flange_chain_.getNrOfJoints(), 7u);
    ASSERT_EQ(camera_chain_.getNrOfJoints(), 7u);
    const auto in = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
    model_ = vpp_sim::loadModelFromXml(vpp_sim::buildSceneMjcf(in));
    data_ = vpp_sim::makeData(model_.get());
  }

  Eigen::Isometry3d kdlFk(const KDL::Chain& chain, const std::array<double, 7>& q) {
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::JntArray jq(chain.getNrOfJoints());
    for (unsigned i = 0; i < chain.getNrOfJoints(); ++i) jq(i) = q[i];
    KDL::Frame f;
    EXPECT_GE(fk.JntToCart(jq, f), 0);
    return toEigen(f);
  }

  void mujocoFk(const std::array<double, 7>& q) {
    vpp_sim::setArmPositions(model_.get(), data_.get(), std::vector<double>(q.begin(), q.end()));
    mj_kinematics(model_.get(), data_.get());
    mj_camlight(model_.get(), data_.get());  // camera poses are not part of mj_kinematics
  }

  Eigen::Isometry3d mujocoBody(const char* name) {
    return vpp_sim::bodyPose(model_.get(), data_.get(), vpp_sim::bodyId(model_.get(), name));
  }

  KDL::Chain flange_chain_, camera_chain_, flange_to_camera_chain_;
  vpp_sim::ModelPtr model_;
  vpp_sim::DataPtr data_;
};

}  // namespace

TEST_F(FkAgreement, KdlMujocoAndSeedDhAgreeOn1000RandomConfigurations) {
  const double limit[7] = {2.96706, 2.09440, 2.96706, 2.09440, 2.96706, 2.09440, 3.05433};
  std::mt19937 rng(42);
  const auto table = vpp_test::correctedSeedDhTable();
  const Eigen::Isometry3d flange_to_camera = kdlFk(flange_to_camera_chain_, {});
  const int wrist = vpp_sim::cameraId(model_.get(), vpp_sim::kWristCamera);
  double worst_pos = 0, worst_rot = 0;
  for (int n = 0; n < 1000; ++n) {
    std::array<double, 7> q;
    for (int i = 0; i < 7; ++i) q[i] = std::uniform_real_distribution<double>(-limit[i], limit[i])(rng);
    const Eigen::Isometry3d kdl_flange = kdlFk(flange_chain_, q);
    const Eigen::Isometry3d kdl_camera = kdlFk(camera_chain_, q);
    mujocoFk(q);
    const Eigen::Isometry3d mj_flange = mujocoBody("iiwa_link_ee");
    const Eigen::Isometry3d mj_camera = mujocoBody("camera_optical");
    const Eigen::Isometry3d mj_render_camera = vpp_sim::cameraOpticalPose(model_.get(), data_.get(), wrist);
    const Eigen::Isometry3d dh_flange = vpp_test::dhFlange(table, q);
    const Eigen::Isometry3d dh_camera = dh_flange * flange_to_camera;
    const std::pair<Eigen::Isometry3d, Eigen::Isometry3d> pairs[] = {{kdl_flange, mj_flange},
                                                                     {kdl_flange, dh_flange},
                                                                     {kdl_camera, mj_camera},
                                                                     {kdl_camera, dh_camera},
                                                                     {kdl_camera, mj_render_camera}};
    const char* kPairNames[] = {"KDL/MuJoCo flange", "KDL/DH flange", "KDL/MuJoCo camera body",
                                "KDL/DH camera", "KDL/MuJoCo rendering camera"};
    for (int k = 0; k < 5; ++k) {
      const auto& p = pairs[k];
      const double dp = (p.first.translation() - p.second.translation()).norm();
      const double dr = rotationError(p.first, p.second);
      worst_pos = std::max(worst_pos, dp);
      worst_rot = std::max(worst_rot, dr);
      if (dp > 1e-6 || dr > 1e-6)
        ADD_FAILURE() << kPairNames[k] << " differ by " << dp << " m, " << dr << " rad";
    }
    if (HasFailure()) break;
  }
  EXPECT_LT(worst_pos, 1e-6) << "metres";
  EXPECT_LT(worst_rot, 1e-6) << "radians";
}

TEST_F(FkAgreement, FlangeIsWhereFactsSayAtZeroAndAtTheObservePose) {
  const Eigen::Isometry3d zero = kdlFk(flange_chain_, {});
  EXPECT_NEAR((zero.translation() - Eigen::Vector3d(0, 0, 1.306)).norm(), 0, 1e-9);
  const std::array<double, 7> q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
  const Eigen::Isometry3d ob = kdlFk(flange_chain_, q_ob);
  EXPECT_NEAR(ob.translation().x(), 0.610, 5e-4);
  EXPECT_NEAR(ob.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(ob.translation().z(), 0.598, 5e-4);
  EXPECT_NEAR(ob.linear().col(2).z(), -1.0, 1e-9) << "flange z points straight down at q_ob";
}

TEST_F(FkAgreement, TheSeedTableAsPrintedDoesNotDescribeTheRobot) {
  // Documents why the corrected table exists: at q = 0 the printed table puts the
  // flange 0.25 m too low, pointing down.
  const Eigen::Isometry3d printed = vpp_test::seedDhAsPrintedFlange({});
  EXPECT_GT((printed.translation() - Eigen::Vector3d(0, 0, 1.306)).norm(), 0.2);
}
