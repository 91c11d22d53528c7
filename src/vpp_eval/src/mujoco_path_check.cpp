#include "vpp_eval/mujoco_path_check.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "vpp_sim/mjcf_builder.h"

namespace vpp_eval {

namespace {

// Where cube 0 waits while nothing is held: 3 m up, beyond the arm's reach and clear of
// every fixture and of the floor (resting on the floor its edges touch it).
const Eigen::Vector3d kParked(-0.8, -0.5, 3.0);

}  // namespace

MujocoPathCheck::MujocoPathCheck(const std::string& urdf, const std::string& config,
                                 const std::vector<std::pair<std::string, std::string>>& excluded)
    : scene_(vpp_sim::loadSceneInputs(urdf, config)),
      m_(vpp_sim::loadModelFromXml(vpp_sim::buildSceneMjcf(scene_))),
      d_(vpp_sim::makeData(m_.get())) {
  // Every pool object (cubes, tagged objects, parts, parked where the scene leaves them) is
  // left out of the check, but cube 0, which stands for the held cube.
  std::set<std::string> pool;
  for (int i = 0; i < scene_.poolSize(); ++i) pool.insert(scene_.bodyName(i));
  for (int g = 0; g < m_->ngeom; ++g) {
    const char* body = mj_id2name(m_.get(), mjOBJ_BODY, m_->geom_bodyid[g]);
    const std::string name = body ? body : "";
    cube_geom_.push_back(pool.count(name) ? (name == vpp_sim::cubeBodyName(0) ? 2 : 1) : 0);
    // The held cube's box, not only its corner spheres, against the world.
    if (name == "cube_0" && m_->geom_contype[g] == vpp_sim::kCubeBoxContype)
      m_->geom_conaffinity[g] |= vpp_sim::kContactWorld;
  }
  auto link = [](const std::string& capsule) { return capsule.substr(0, capsule.find('/')); };
  for (const auto& [a, b] : excluded) {
    const int ba = mj_name2id(m_.get(), mjOBJ_BODY, link(a).c_str());
    const int bb = mj_name2id(m_.get(), mjOBJ_BODY, link(b).c_str());
    if (ba >= 0 && bb >= 0) excluded_.emplace(std::min(ba, bb), std::max(ba, bb));
  }
  for (const char* j : {"gripper_finger_left_joint", "gripper_finger_right_joint"})
    d_->qpos[m_->jnt_qposadr[vpp_sim::jointId(m_.get(), j)]] = 0.0425;
}

int MujocoPathCheck::contacts(const vpp_motion::ArmVector& q, const Eigen::Isometry3d* held) {
  vpp_sim::setArmPositions(m_.get(), d_.get(), std::vector<double>(q.begin(), q.end()));
  if (held)
    vpp_sim::setCubePose(m_.get(), d_.get(), 0, held->translation(), Eigen::Quaterniond(held->linear()));
  else
    vpp_sim::setCubePose(m_.get(), d_.get(), 0, kParked, Eigen::Quaterniond::Identity());
  mj_fwdPosition(m_.get(), d_.get());
  int n = 0;
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& k = d_->contact[c];
    const int a = cube_geom_[k.geom1], b = cube_geom_[k.geom2];
    if (a == 1 || b == 1) continue;  // the table's cubes are not obstacles of this benchmark
    if (k.dist >= 0) continue;
    const int b1 = m_->geom_bodyid[k.geom1], b2 = m_->geom_bodyid[k.geom2];
    if (excluded_.count({std::min(b1, b2), std::max(b1, b2)})) continue;
    if (a == 2 || b == 2) {
      if (!held) continue;  // parked: not part of the query
      const bool robot_a = b1 != 0 && a == 0, robot_b = b2 != 0 && b == 0;
      if (robot_a || robot_b) continue;  // the held cube touching the fingers is holding
    }
    ++n;
    if (std::getenv("VPP_BENCH_DEBUG")) {
      const char* g1 = mj_id2name(m_.get(), mjOBJ_GEOM, k.geom1);
      const char* g2 = mj_id2name(m_.get(), mjOBJ_GEOM, k.geom2);
      std::fprintf(stderr, "contact %s %s dist %.4f\n", g1 ? g1 : "?", g2 ? g2 : "?", k.dist);
    }
  }
  return n;
}

}  // namespace vpp_eval
