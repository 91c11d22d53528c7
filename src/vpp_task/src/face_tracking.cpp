#include "vpp_task/face_tracking.h"

#include <cmath>

namespace vpp_task {

int trackFace(const std::vector<FaceSighting>& sightings, const Eigen::Vector3d& previous_centre,
              double max_jump) {
  const double front = std::cos(M_PI / 4);
  int best = -1;
  double best_d = max_jump;
  for (size_t i = 0; i < sightings.size(); ++i) {
    const FaceSighting& s = sightings[i];
    if (!s.ok || s.face_z.normalized().z() < front) continue;
    const double d = (s.cube_centre - previous_centre).norm();
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

int firstFaceAwayFrom(const std::vector<FaceSighting>& sightings, const Eigen::Isometry3d& camera_in_world,
                      const std::vector<Eigen::Vector3d>& placed, double radius) {
  for (size_t i = 0; i < sightings.size(); ++i) {
    if (!sightings[i].ok) continue;
    const Eigen::Vector3d c = camera_in_world * sightings[i].cube_centre;
    bool away = true;
    for (const auto& p : placed) away = away && (c - p).norm() > radius;
    if (away) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace vpp_task
