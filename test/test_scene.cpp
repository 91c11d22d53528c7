// The compiled MuJoCo 2.2 scene against the URDF and config/: cube size, mass and
// colours, the pool, actuator limits, and where the wrist camera looks at q_ob.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/mujoco_model.h"
#include "vpp_sim/tag_textures.h"
#include "vpp_world/task_config.h"

namespace {

class Scene : public ::testing::Test {
 protected:
  void SetUp() override {
    in_ = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
    model_ = vpp_sim::loadModelFromXml(vpp_sim::buildSceneMjcf(in_));
    data_ = vpp_sim::makeData(model_.get());
  }
  const mjModel* m() const { return model_.get(); }
  vpp_sim::SceneInputs in_;
  vpp_sim::ModelPtr model_;
  vpp_sim::DataPtr data_;
};

}  // namespace

TEST_F(Scene, CompilesWithMujoco222) {
  EXPECT_EQ(mj_version(), 222);
  EXPECT_DOUBLE_EQ(m()->opt.timestep, in_.sim.timestep);
  const int integrator[] = {mjINT_EULER, mjINT_RK4, mjINT_IMPLICIT};
  const char* names[] = {"euler", "rk4", "implicit"};
  for (int k = 0; k < 3; ++k) {
    if (in_.sim.integrator == names[k]) {
      EXPECT_EQ(m()->opt.integrator, integrator[k]);
    }
  }
  // 7 arm joints + 2 fingers + one free joint per pool cube.
  EXPECT_EQ(m()->njnt, 9 + in_.poolSize());
}

TEST_F(Scene, CubesMatchTheCubeConfig) {
  ASSERT_GT(in_.tags.cube_count, 0);
  ASSERT_GT(in_.tags.box_count, 0);
  int boxes = 0;
  for (int i = 0; i < in_.firstPartSlot(); ++i) {  // the tagged cubes' and boxes' bodies too
    const int object = in_.taggedObject(i);
    const bool tagged = object >= 0;
    // A tagged box has its own size and the cube's density.
    const Eigen::Vector3d size =
        tagged ? in_.tags.objectSize(object) : Eigen::Vector3d::Constant(in_.cube.edge);
    boxes += tagged && in_.tags.isBox(object);
    const int body = vpp_sim::bodyId(m(), vpp_sim::cubeBodyName(i));
    EXPECT_NEAR(m()->body_mass[body], in_.cube.mass * size.prod() / std::pow(in_.cube.edge, 3), 1e-12);
    const int geom = mj_name2id(m(), mjOBJ_GEOM, (vpp_sim::cubeBodyName(i) + "_box").c_str());
    ASSERT_GE(geom, 0);
    EXPECT_EQ(m()->geom_type[geom], mjGEOM_BOX);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m()->geom_size[3 * geom + k], size[k] / 2, 1e-12);
    const int mat = m()->geom_matid[geom];
    ASSERT_GE(mat, 0);
    if (!tagged) {
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(m()->mat_rgba[4 * mat + k], in_.cube.mark_rgba[k], 1e-6);
    }
    // Marks: per face a blue plate inside the red border and a red dot, visual only; a
    // tagged cube has a tag plate per face instead, its texture the tag of that face.
    int plates = 0, dots = 0, corners = 0, edges = 0, tags = 0;
    std::vector<double> corner_radii, edge_radii;
    for (int g = 0; g < m()->ngeom; ++g) {
      if (m()->geom_bodyid[g] != body || g == geom) continue;
      if (m()->geom_type[g] == mjGEOM_SPHERE) {
        // Corner spheres (mjcf_builder.h): inside the box, tangent to its three faces.
        ++corners;
        const double r = m()->geom_size[3 * g];
        corner_radii.push_back(r);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(m()->geom_pos[3 * g + k]) + r, size[k] / 2, 1e-12);
        EXPECT_EQ(m()->geom_contype[g], vpp_sim::kCornerContype);
        continue;
      }
      if (m()->geom_type[g] == mjGEOM_CAPSULE) {
        // Edge capsules: as thin as the corners, from one corner sphere's centre to the next.
        ++edges;
        const double r = m()->geom_size[3 * g];
        edge_radii.push_back(r);
        int along = 0;
        for (int k = 0; k < 3; ++k) {
          const double p = std::abs(m()->geom_pos[3 * g + k]);
          if (p < 1e-12 && std::abs(m()->geom_size[3 * g + 1] + r - size[k] / 2) < 1e-12)
            ++along;
          else
            EXPECT_NEAR(p + r, size[k] / 2, 1e-12);
        }
        EXPECT_EQ(along, 1) << "along one axis, its length the box's less a radius at each end";
        EXPECT_EQ(m()->geom_contype[g], vpp_sim::kEdgeContype);
        EXPECT_EQ(m()->geom_conaffinity[g], 0) << "other cubes' edges pass";
        EXPECT_NE(vpp_sim::kWorldConaffinity & vpp_sim::kEdgeContype, 0) << "the world stops it";
        continue;
      }
      EXPECT_EQ(m()->geom_contype[g], 0);
      EXPECT_EQ(m()->geom_conaffinity[g], 0);
      const int gm = m()->geom_matid[g];
      ASSERT_GE(gm, 0);
      if (tagged) {
        const std::string texture = m()->names + m()->name_texadr[m()->mat_texid[gm]];
        bool on_this_cube = false;
        for (int f = 0; f < vpp_world::kNumFaces; ++f)
          on_this_cube = on_this_cube ||
                         texture == vpp_sim::tagTextureName(
                                        in_.tags.family, in_.tags.tagId(in_.taggedObject(i),
                                                                        static_cast<vpp_world::CubeFace>(f)));
        EXPECT_TRUE(on_this_cube) << vpp_sim::cubeBodyName(i) << ": " << texture;
        ++tags;
        continue;
      }
      const bool plate = m()->geom_type[g] == mjGEOM_BOX;
      plates += plate;
      dots += !plate;
      const auto& rgba = plate ? in_.cube.face_rgba : in_.cube.mark_rgba;
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(m()->mat_rgba[4 * gm + k], rgba[k], 1e-6);
      if (plate) {
        const double half = in_.cube.edge / 2 - in_.cube.border_width;
        EXPECT_NEAR(std::max(m()->geom_size[3 * g], m()->geom_size[3 * g + 1]), half, 1e-12) << "2 mm border";
      } else {
        EXPECT_NEAR(m()->geom_size[3 * g], in_.cube.dot_radius, 1e-12);
      }
    }
    EXPECT_EQ(plates, tagged ? 0 : 6);
    EXPECT_EQ(dots, tagged ? 0 : 6);
    EXPECT_EQ(tags, tagged ? 6 : 0);
    EXPECT_EQ(corners, 8);
    EXPECT_EQ(edges, 12);
    for (const double r : edge_radii)
      for (const double c : corner_radii) EXPECT_NEAR(r, c, 1e-12) << "the edges as thin as the corners";
    // The box touches the robot, not the world (MuJoCo 2.2's box-box contact threw cubes).
    const int table = mj_name2id(m(), mjOBJ_GEOM, "table");
    ASSERT_GE(table, 0);
    EXPECT_FALSE((m()->geom_contype[geom] & m()->geom_conaffinity[table]) ||
                 (m()->geom_contype[table] & m()->geom_conaffinity[geom]));
  }
  EXPECT_EQ(boxes, in_.tags.box_count);
}

// A part's bodies in the compiled scene and its .cao model come from one definition: the
// corners of its mesh geoms are the .cao's points, its cylinder geoms the .cao's cylinders,
// and its mass and inertia the definition's.
TEST_F(Scene, EachPartsGeomsAgreeWithItsCaoModelAndMass) {
  ASSERT_GT(in_.parts.pool_copies, 0);
  for (int i = in_.firstPartSlot(); i < in_.poolSize(); ++i) {
    const vpp_world::PartSpec& part = in_.parts.pooled(in_.partOf(i));  // the unknown objects too
    const int body = vpp_sim::bodyId(m(), in_.bodyName(i));
    EXPECT_NEAR(m()->body_mass[body], part.mass, 1e-12) << part.name;
    const Eigen::Vector3d principal(m()->body_inertia[3 * body], m()->body_inertia[3 * body + 1],
                                    m()->body_inertia[3 * body + 2]);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e(part.inertia);
    Eigen::Vector3d sorted = principal;
    std::sort(sorted.data(), sorted.data() + 3);
    EXPECT_LT((sorted - e.eigenvalues()).norm(), 1e-9) << part.name << ": principal inertia";
    const auto& cao = part.surface;
    auto onCao = [&](const Eigen::Vector3d& q) {
      for (const auto& p : cao.points)
        if ((p - q).norm() < 1e-7) return true;
      return false;
    };
    std::vector<bool> cao_point_met(cao.points.size(), false);
    int cylinders = 0, geoms = 0;
    for (int g = 0; g < m()->ngeom; ++g) {
      if (m()->geom_bodyid[g] != body) continue;
      ++geoms;
      Eigen::Isometry3d body_T_geom = Eigen::Isometry3d::Identity();
      body_T_geom.translation() = Eigen::Map<const Eigen::Vector3d>(m()->geom_pos + 3 * g);
      const mjtNum* q = m()->geom_quat + 4 * g;
      body_T_geom.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
      if (m()->geom_type[g] == mjGEOM_MESH) {
        const int mesh = m()->geom_dataid[g];
        for (int v = 0; v < m()->mesh_vertnum[mesh]; ++v) {
          const float* x = m()->mesh_vert + 3 * (m()->mesh_vertadr[mesh] + v);
          const Eigen::Vector3d corner = body_T_geom * Eigen::Vector3d(x[0], x[1], x[2]);
          EXPECT_TRUE(onCao(corner)) << part.name << ": mesh corner " << corner.transpose()
                                     << " not in the .cao";
          for (size_t k = 0; k < cao.points.size(); ++k)
            if ((cao.points[k] - corner).norm() < 1e-6) cao_point_met[k] = true;
        }
      } else {
        ASSERT_EQ(m()->geom_type[g], mjGEOM_CYLINDER) << part.name;
        const double r = m()->geom_size[3 * g], half = m()->geom_size[3 * g + 1];
        const Eigen::Vector3d a = body_T_geom * Eigen::Vector3d(0, 0, -half),
                              b = body_T_geom * Eigen::Vector3d(0, 0, half);
        bool found = false;
        for (const auto& c : cao.cylinders) {
          const Eigen::Vector3d f = cao.points[c.from], t = cao.points[c.to];
          found |= std::abs(c.radius - r) < 1e-9 && (((f - a).norm() < 1e-6 && (t - b).norm() < 1e-6) ||
                                                     ((f - b).norm() < 1e-6 && (t - a).norm() < 1e-6));
        }
        EXPECT_TRUE(found) << part.name << ": cylinder " << a.transpose() << " to " << b.transpose();
        ++cylinders;
      }
    }
    EXPECT_EQ(geoms, static_cast<int>(part.solids.size())) << part.name;
    EXPECT_EQ(cylinders, static_cast<int>(cao.cylinders.size())) << part.name;
    if (part.shape == "prism") {
      for (size_t k = 0; k < cao.points.size(); ++k) {
        EXPECT_TRUE(cao_point_met[k]) << part.name << ": .cao point " << k;
      }
    }
  }
}

TEST_F(Scene, CubesStartWhereTheSceneConfigPutsThem) {
  mj_forward(m(), data_.get());
  for (size_t i = 0; i < in_.scene.initial_cubes.size(); ++i) {
    const int body = vpp_sim::bodyId(m(), vpp_sim::cubeBodyName(static_cast<int>(i)));
    const Eigen::Vector3d p = vpp_sim::bodyPose(m(), data_.get(), body).translation();
    EXPECT_NEAR((p - in_.scene.initial_cubes[i].pos).norm(), 0, 1e-12);
  }
}

// Links 5 and 7 cannot touch, but their URDF collision cylinders overlap at large A6
// bends: the physics must not see that phantom contact (it stalled moves near the shelf).
TEST_F(Scene, LinksFiveAndSevenNeverTouchInThePhysics) {
  const int b5 = vpp_sim::bodyId(m(), "iiwa_link_5"), b7 = vpp_sim::bodyId(m(), "iiwa_link_7");
  std::mt19937 rng(3);
  int contacts = 0;
  for (int t = 0; t < 2000; ++t) {
    for (int j = 0; j < 7; ++j) {
      const int jid = vpp_sim::jointId(m(), vpp_sim::armJointName(j));
      std::uniform_real_distribution<double> u(m()->jnt_range[2 * jid], m()->jnt_range[2 * jid + 1]);
      data_->qpos[m()->jnt_qposadr[jid]] = u(rng);
    }
    mj_fwdPosition(m(), data_.get());
    for (int c = 0; c < data_->ncon; ++c) {
      const int a = m()->geom_bodyid[data_->contact[c].geom1], b = m()->geom_bodyid[data_->contact[c].geom2];
      contacts += (a == b5 && b == b7) || (a == b7 && b == b5);
    }
  }
  EXPECT_EQ(contacts, 0);
}

TEST_F(Scene, ActuatorsStayWithinTheRobotsLimits) {
  const double effort[7] = {320, 320, 176, 176, 110, 40, 40};
  for (int i = 0; i < 7; ++i) {
    const int a = mj_name2id(m(), mjOBJ_ACTUATOR, (vpp_sim::armJointName(i) + "_motor").c_str());
    ASSERT_GE(a, 0);
    EXPECT_EQ(m()->actuator_trnid[2 * a], vpp_sim::jointId(m(), vpp_sim::armJointName(i)));
    EXPECT_DOUBLE_EQ(m()->actuator_ctrlrange[2 * a], -effort[i]);
    EXPECT_DOUBLE_EQ(m()->actuator_ctrlrange[2 * a + 1], effort[i]);
    EXPECT_DOUBLE_EQ(m()->actuator_forcerange[2 * a + 1], effort[i]);
    EXPECT_TRUE(m()->actuator_forcelimited[a]);
    EXPECT_TRUE(m()->actuator_ctrllimited[a]);
  }
  for (const char* name : {"gripper_finger_left_joint_servo", "gripper_finger_right_joint_servo"}) {
    const int g = mj_name2id(m(), mjOBJ_ACTUATOR, name);
    ASSERT_GE(g, 0) << name;
    EXPECT_GE(m()->actuator_forcerange[2 * g + 1], 20.0);
    EXPECT_LE(m()->actuator_forcerange[2 * g + 1], 235.0);
  }
}

TEST_F(Scene, ObstaclesOfTheSceneConfigAreInTheModel) {
  for (const auto& p : in_.scene.obstacles) {
    const int g = mj_name2id(m(), mjOBJ_GEOM, p.name.c_str());
    ASSERT_GE(g, 0) << p.name;
    EXPECT_EQ(m()->geom_contype[g], 1) << p.name << " must collide";
  }
}

TEST_F(Scene, AtTheObservePoseTheWristCameraLooksStraightDownAtTheTable) {
  const auto q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
  vpp_sim::setArmPositions(m(), data_.get(), std::vector<double>(q_ob.begin(), q_ob.end()));
  mj_kinematics(m(), data_.get());
  mj_camlight(m(), data_.get());
  const Eigen::Isometry3d cam =
      vpp_sim::cameraOpticalPose(m(), data_.get(), vpp_sim::cameraId(m(), vpp_sim::kWristCamera));
  // The README's statement: optical axis straight down (world -z) from (0.545, 0, 0.523),
  // image right = world -y, image down = world -x (toward the robot).
  EXPECT_NEAR((cam.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-9);
  EXPECT_NEAR((cam.linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR((cam.linear().col(1) - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR(cam.translation().x(), 0.545, 1e-3);
  EXPECT_NEAR(cam.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(cam.translation().z(), 0.523, 1e-3);
  // The axis meets the table inside its top.
  const vpp_world::Primitive& table = in_.scene.obstacles.at(0);
  const Eigen::Vector3d half = table.box_size / 2;
  const Eigen::Vector3d hit(cam.translation().x(), cam.translation().y(),
                            table.pose.translation().z() + half.z());
  EXPECT_LT(std::abs(hit.x() - table.pose.translation().x()), half.x());
  EXPECT_LT(std::abs(hit.y() - table.pose.translation().y()), half.y());
}
