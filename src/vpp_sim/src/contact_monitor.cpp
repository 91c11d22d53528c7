#include "vpp_sim/contact_monitor.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace vpp_sim {

SceneContactMonitor::SceneContactMonitor(const mjModel* m, int robot_body, const std::vector<int>& fingers,
                                         const std::vector<int>& cube_bodies)
    : kind_(m->nbody, Kind::kWorld), fingers_(fingers) {
  const int robot_root = m->body_rootid[robot_body];
  for (int b = 1; b < m->nbody; ++b)
    if (m->body_rootid[b] == robot_root) kind_[b] = Kind::kRobot;
  for (int b : fingers) kind_[b] = Kind::kFinger;
  for (int b : cube_bodies) kind_[b] = Kind::kCube;
}

void SceneContactMonitor::update(const mjModel* m, const mjData* d) {
  // Which cubes touch which fingers (bit k: fingers_[k]).
  std::map<int, int> finger_touches;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > 0) continue;
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    for (size_t k = 0; k < fingers_.size(); ++k) {
      if (b1 == fingers_[k] && kind_[b2] == Kind::kCube) finger_touches[b2] |= 1 << k;
      if (b2 == fingers_[k] && kind_[b1] == Kind::kCube) finger_touches[b1] |= 1 << k;
    }
  }
  const int both = (1 << fingers_.size()) - 1;
  auto held = [&](int b) {
    const auto it = finger_touches.find(b);
    return it != finger_touches.end() && it->second == both;
  };
  std::set<std::pair<int, int>> now;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > 0) continue;
    int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    Kind k1 = kind_[b1], k2 = kind_[b2];
    if (k1 > k2) std::swap(b1, b2), std::swap(k1, k2);  // kWorld < kRobot < kFinger < kCube
    const bool robot2 = k2 == Kind::kRobot || k2 == Kind::kFinger;
    const bool collision = (k1 == Kind::kWorld && robot2) || (k1 == Kind::kRobot && k2 == Kind::kCube) ||
                           (k1 == Kind::kCube && k2 == Kind::kCube && (held(b1) || held(b2)));
    if (collision) now.insert(std::minmax(b1, b2));
  }
  for (const auto& p : now) {
    if (touching_.count(p)) continue;
    ++count_;
    const char* n1 = mj_id2name(m, mjOBJ_BODY, p.first);
    const char* n2 = mj_id2name(m, mjOBJ_BODY, p.second);
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s vs %s at %.3f s", n1 ? n1 : "world", n2 ? n2 : "world", d->time);
    last_ = buf;
  }
  touching_.swap(now);
}

}  // namespace vpp_sim
