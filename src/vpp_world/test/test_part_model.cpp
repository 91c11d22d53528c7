// The parts of config/parts.yaml: mass properties against closed forms, convex pieces, stable
// resting faces, grasp widths from the geometry, outward faces, and the committed .cao models
// and meshes equal to what the definition writes.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "vpp_world/config_error.h"
#include "vpp_world/part_model.h"

namespace {

using vpp_world::PartSpec;

const vpp_world::PartCatalogue& catalogue() {
  static const vpp_world::PartCatalogue c = vpp_world::loadPartCatalogue(VPP_CONFIG_DIR "/parts.yaml");
  return c;
}

const PartSpec& part(const std::string& name) {
  const PartSpec* p = catalogue().find(name);
  if (!p) throw std::runtime_error("no part " + name);
  return *p;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int kinds(const PartSpec& p) {
  int k = 0;
  for (const auto& f : p.resting_faces) k = std::max(k, f.kind + 1);
  return k;
}

TEST(PartModel, TheCatalogueHoldsTheFiveParts) {
  ASSERT_EQ(catalogue().parts.size(), 5u);
  for (const char* n : {"cylinder", "l_bracket", "t_fitting", "hex_prism", "plain_box"})
    EXPECT_TRUE(catalogue().find(n)) << n;
}

// The wedge is pooled for the simulator but is no part: find() never returns it, so
// perception and the task, which look parts up by find(), cannot know it.
TEST(PartModel, AnUnknownObjectIsPooledButNoPart) {
  const auto& c = catalogue();
  ASSERT_EQ(c.unknown_objects.size(), 1u);
  EXPECT_EQ(c.find("wedge"), nullptr);
  ASSERT_NE(c.findPooled("wedge"), nullptr);
  EXPECT_EQ(c.findPooled("cylinder"), c.find("cylinder"));
  ASSERT_EQ(c.pooledKinds(), 6);
  EXPECT_EQ(c.pooled(5).name, "wedge");
  EXPECT_EQ(&c.pooled(0), &c.parts[0]);
  const PartSpec& w = *c.findPooled("wedge");
  EXPECT_TRUE(w.grasps.empty());
  EXPECT_NEAR(w.volume, 0.5 * 0.070 * 0.050 * 0.040, 1e-9);
  // Its two triangular ends, its base and its two slanted sides.
  EXPECT_EQ(w.resting_faces.size(), 5u);
}

TEST(PartModel, MassPropertiesMatchClosedForms) {
  const PartSpec& box = part("plain_box");
  EXPECT_NEAR(box.volume, 0.04 * 0.06 * 0.03, 1e-12);
  EXPECT_NEAR(box.com.norm(), 0, 1e-12);
  const double m = box.mass;
  EXPECT_NEAR(box.inertia(0, 0), m / 12 * (0.06 * 0.06 + 0.03 * 0.03), 1e-12);
  EXPECT_NEAR(box.inertia(1, 1), m / 12 * (0.04 * 0.04 + 0.03 * 0.03), 1e-12);
  EXPECT_NEAR(box.inertia(2, 2), m / 12 * (0.04 * 0.04 + 0.06 * 0.06), 1e-12);
  EXPECT_NEAR(box.inertia(0, 1), 0, 1e-14);
  const PartSpec& cyl = part("cylinder");
  EXPECT_NEAR(cyl.volume, M_PI * 0.02 * 0.02 * 0.07, 1e-12);
  EXPECT_NEAR(cyl.inertia(2, 2), cyl.mass * 0.02 * 0.02 / 2, 1e-12);
  EXPECT_NEAR(cyl.inertia(0, 0), cyl.mass * (3 * 0.02 * 0.02 + 0.07 * 0.07) / 12, 1e-12);
  const PartSpec& l = part("l_bracket");
  EXPECT_NEAR(l.volume, (0.05 * 0.01 + 0.01 * 0.03) * 0.03, 1e-12);
  // Its centre of mass: the legs' areas' mean of their centres.
  const double a1 = 0.05 * 0.01, a2 = 0.01 * 0.03;
  EXPECT_NEAR(l.com.x(), (a1 * 0 + a2 * -0.02) / (a1 + a2), 1e-12);
  EXPECT_NEAR(l.com.y(), (a1 * -0.015 + a2 * 0.005) / (a1 + a2), 1e-12);
  for (const auto& p : catalogue().parts) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e(p.inertia);
    EXPECT_GT(e.eigenvalues().minCoeff(), 0) << p.name;
    EXPECT_TRUE((p.com.cwiseAbs().array() < p.half_extents.array()).all()) << p.name;
  }
}

TEST(PartModel, AConcaveProfileIsCutIntoConvexPiecesOfTheSameArea) {
  const std::vector<Eigen::Vector2d> l = {{-0.025, -0.02}, {0.025, -0.02}, {0.025, -0.01},
                                          {-0.015, -0.01}, {-0.015, 0.02}, {-0.025, 0.02}};
  const auto pieces = vpp_world::convexPieces(l);
  EXPECT_EQ(pieces.size(), 2u);
  double area = 0;
  for (const auto& p : pieces) {
    for (size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d a = p[(i + 1) % p.size()] - p[i],
                            b = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
      EXPECT_GE(a.x() * b.y() - a.y() * b.x(), -1e-12) << "convex, counter-clockwise";
    }
    for (size_t i = 0; i < p.size(); ++i)
      area += (p[i].x() * p[(i + 1) % p.size()].y() - p[(i + 1) % p.size()].x() * p[i].y()) / 2;
  }
  EXPECT_NEAR(area, 0.05 * 0.01 + 0.01 * 0.03, 1e-12);
  EXPECT_EQ(part("hex_prism").solids.size(), 1u) << "a convex profile stays whole";
}

TEST(PartModel, RestingFacesAreTheStableHullFacesByKind) {
  const PartSpec& box = part("plain_box");
  EXPECT_EQ(box.resting_faces.size(), 6u);
  EXPECT_EQ(kinds(box), 3);
  for (const auto& f : box.resting_faces) {
    const double h = std::abs(f.normal.x()) > 0.5 ? 0.02 : std::abs(f.normal.y()) > 0.5 ? 0.03 : 0.015;
    EXPECT_NEAR(f.origin_height, h, 1e-9) << f.normal.transpose();
    EXPECT_TRUE((f.orientation() * f.normal).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
  }
  const PartSpec& cyl = part("cylinder");
  EXPECT_EQ(cyl.resting_faces.size(), 2u + vpp_world::kRingSegments) << "two ends and the side's facets";
  EXPECT_EQ(kinds(cyl), 2);
  EXPECT_EQ(kinds(part("hex_prism")), 2);
  // The bracket rests on its two ends, the outer faces of its legs and the two legs' tips;
  // never on a leg's end face alone (its centre of mass is far outside it).
  const PartSpec& l = part("l_bracket");
  for (const auto& f : l.resting_faces) {
    EXPECT_GE(f.tip_angle, vpp_world::kMinTipAngle);
    EXPECT_FALSE(f.normal.isApprox(Eigen::Vector3d::UnitX(), 1e-9)) << "the long leg's end";
  }
  EXPECT_GE(l.resting_faces.size(), 4u);
  const PartSpec& tee = part("t_fitting");
  bool on_pipe_with_branch_up = false;
  for (const auto& f : tee.resting_faces)
    on_pipe_with_branch_up |= f.normal.isApprox(-Eigen::Vector3d::UnitZ(), 1e-6);
  EXPECT_FALSE(on_pipe_with_branch_up) << "its centre of mass above the pipe's axis: it rolls over";
}

TEST(PartModel, GraspWidthsComeFromTheGeometry) {
  EXPECT_NEAR(part("cylinder").grasps[0].width, 0.040, 1e-9);
  EXPECT_NEAR(part("l_bracket").grasps[0].width, 0.030, 1e-9);
  EXPECT_NEAR(part("l_bracket").grasps[2].width, 0.010, 1e-9) << "the long leg's thickness";
  EXPECT_NEAR(part("t_fitting").grasps[0].width, 0.026, 1e-9);
  EXPECT_NEAR(part("t_fitting").grasps[2].width, 0.022, 1e-9);
  EXPECT_NEAR(part("hex_prism").grasps[0].width, 0.036, 1e-9);
  EXPECT_NEAR(part("plain_box").grasps[2].width, 0.060, 1e-9);
}

TEST(PartModel, EveryFaceOfTheModelLooksOutward) {
  for (const auto& p : catalogue().parts) {
    const auto& pts = p.surface.points;
    for (const auto& f : p.surface.polygons) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();  // Newell's normal
      for (size_t i = 0; i < f.size(); ++i) n += pts[f[i]].cross(pts[f[(i + 1) % f.size()]]);
      n.normalize();
      // A point of the face (its first three corners' centre: inside a concave one too).
      const Eigen::Vector3d on = (pts[f[0]] + pts[f[1]] + pts[f[2]]) / 3;
      EXPECT_TRUE(p.contains(on - 1e-4 * n)) << p.name << ": behind its face";
      // (A cylinder's facets lie inside it, a tee's branch facets partly in its pipe.)
      if (p.surface.polygon_names[&f - &p.surface.polygons[0]].empty()) {
        EXPECT_FALSE(p.contains(on + 1e-4 * n)) << p.name << ": in front of its face";
      }
    }
  }
}

TEST(PartModel, TheSignedDistanceIsExactOffFacesAndSides) {
  const PartSpec& box = part("plain_box");
  EXPECT_NEAR(box.distance({0, 0, 0.025}), 0.010, 1e-12);
  EXPECT_NEAR(box.distance({0, 0, 0}), -0.015, 1e-12) << "inside: to the nearest face";
  const double beyond = box.distance({0.03, 0.04, 0});  // beyond an edge: a lower bound
  EXPECT_GE(beyond, 0.010);
  EXPECT_LE(beyond, std::hypot(0.01, 0.01));
  const PartSpec& cyl = part("cylinder");
  EXPECT_NEAR(cyl.distance({0.03, 0, 0}), 0.010, 1e-12);
  EXPECT_NEAR(cyl.distance({0, 0, 0.045}), 0.010, 1e-12);
  EXPECT_NEAR(cyl.distance({0.03, 0, 0.045}), std::hypot(0.01, 0.01), 1e-12);
  const PartSpec& l = part("l_bracket");
  EXPECT_NEAR(l.distance({0, 0, 0}), 0.010, 1e-12) << "in the bracket's inner corner, 10 mm off both legs";
}

TEST(PartModel, TheCommittedModelsAreWhatTheDefinitionWrites) {
  for (const auto& p : catalogue().parts) {
    EXPECT_EQ(readFile(VPP_CONFIG_DIR "/parts/" + p.name + ".cao"), vpp_world::caoModel(p))
        << p.name << ".cao: run `make part-models`";
    EXPECT_EQ(readFile(VPP_CONFIG_DIR "/parts/" + p.name + ".obj"), vpp_world::objMesh(p))
        << p.name << ".obj: run `make part-models`";
  }
}

TEST(PartModel, NonsenseIsRefusedNamingTheKey) {
  const std::string path = testing::TempDir() + "parts_bad.yaml";
  auto refused = [&](const std::string& yaml, const std::string& key) {
    std::ofstream(path) << yaml;
    try {
      vpp_world::loadPartCatalogue(path);
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const vpp_world::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  const std::string box =
      "pool_copies: 1\nrolling_friction: 0.001\nparts:\n  - name: b\n    shape: prism\n    profile: "
      "[[0,0],[0.04,0],[0.04,0.04],[0,0.04]]\n    "
      "height: 0.03\n"
      "    mass: 0.1\n    rgba: [1,1,1,1]\n";
  refused(box + "    grasps:\n      - {centre: [0.1, 0, 0], close_along: [1, 0, 0]}\n", "centre");
  refused(box + "    grasps:\n      - {centre: [0.02, 0.02, 0], close_along: [0, 0, 0]}\n", "close_along");
  refused(box + "    grasps: []\n", "grasps");
  refused(
      "pool_copies: 1\nrolling_friction: 0.001\nparts:\n  - name: b\n    shape: prism\n    profile: "
      "[[0,0],[0,0.04],[0.04,0.04],[0.04,0]]\n    "
      "height: 0.03\n"
      "    mass: 0.1\n    rgba: [1,1,1,1]\n    grasps:\n      - {centre: [0.02, 0.02, 0], close_along: [1, "
      "0, 0]}\n",
      "counter-clockwise");
  refused(
      "pool_copies: 1\nrolling_friction: 0.001\nparts:\n  - name: b\n    shape: sphere\n    mass: 0.1\n    "
      "rgba: [1,1,1,1]\n",
      "shape");
  refused("pool_copies: -1\nparts: []\n", "pool_copies");
  refused("pool_copies: 1\nrolling_friction: -0.001\nparts: []\n", "rolling_friction");
  // An unknown object of a part's name is refused; of its own name it loads, with no grasp.
  const std::string with_grasp =
      box + "    grasps:\n      - {centre: [0.02, 0.02, 0], close_along: [1, 0, 0]}\n";
  const auto unknown = [](const std::string& name) {
    return "unknown_objects:\n  - name: " + name +
           "\n    shape: prism\n    profile: [[0,0],[0.04,0],[0.04,0.04],[0,0.04]]\n"
           "    height: 0.03\n    mass: 0.1\n    rgba: [1,1,1,1]\n";
  };
  refused(with_grasp + unknown("b"), "named twice");
  std::ofstream(path) << with_grasp + unknown("u");
  EXPECT_EQ(vpp_world::loadPartCatalogue(path).unknown_objects.at(0).name, "u");
  std::remove(path.c_str());
}

}  // namespace
