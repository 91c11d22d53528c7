#include "vpp_sim/contact_monitor.h"

#include <algorithm>
#include <cstdio>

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

// Runs every physics step: the containers are members, so a step allocates nothing once warm.
void SceneContactMonitor::update(const mjModel* m, const mjData* d) {
  // Which cubes touch which fingers (bit k: fingers_[k]).
  finger_touches_.clear();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > 0) continue;
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    for (size_t k = 0; k < fingers_.size(); ++k) {
      const int cube = b1 == fingers_[k] && kind_[b2] == Kind::kCube   ? b2
                       : b2 == fingers_[k] && kind_[b1] == Kind::kCube ? b1
                                                                       : -1;
      if (cube < 0) continue;
      auto it = std::find_if(finger_touches_.begin(), finger_touches_.end(),
                             [&](const std::pair<int, int>& t) { return t.first == cube; });
      if (it == finger_touches_.end()) it = finger_touches_.insert(finger_touches_.end(), {cube, 0});
      it->second |= 1 << k;
    }
  }
  const int both = (1 << fingers_.size()) - 1;
  auto held = [&](int b) {
    return std::any_of(finger_touches_.begin(), finger_touches_.end(),
                       [&](const std::pair<int, int>& t) { return t.first == b && t.second == both; });
  };
  now_.clear();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > 0) continue;
    int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    Kind k1 = kind_[b1], k2 = kind_[b2];
    if (k1 > k2) std::swap(b1, b2), std::swap(k1, k2);  // kWorld < kRobot < kFinger < kCube
    const bool robot2 = k2 == Kind::kRobot || k2 == Kind::kFinger;
    const bool collision = (k1 == Kind::kWorld && robot2) || (k1 == Kind::kRobot && k2 == Kind::kCube) ||
                           (k1 == Kind::kCube && k2 == Kind::kCube && (held(b1) || held(b2)));
    if (collision) now_.push_back(std::minmax(b1, b2));
  }
  std::sort(now_.begin(), now_.end());
  now_.erase(std::unique(now_.begin(), now_.end()), now_.end());
  for (const auto& p : now_) {
    if (std::binary_search(touching_.begin(), touching_.end(), p)) continue;
    ++count_;
    const char* n1 = mj_id2name(m, mjOBJ_BODY, p.first);
    const char* n2 = mj_id2name(m, mjOBJ_BODY, p.second);
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s vs %s at %.3f s", n1 ? n1 : "world", n2 ? n2 : "world", d->time);
    last_ = buf;
  }
  touching_.swap(now_);
}

}  // namespace vpp_sim
