// The simulator's objects: the pool of cubes and tagged objects spawned, parked and
// dropped, and the fixtures that move (mocap bodies).
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "vpp_sim/simulator.h"

namespace vpp_sim {
namespace {

Verdict refuse(TrajectoryError code, const std::string& m) { return Verdict{code, m}; }

}  // namespace

Verdict Simulator::placeFixture(const std::string& body, const Eigen::Isometry3d& world_T_body) {
  const int b = mj_name2id(model_.get(), mjOBJ_BODY, body.c_str());
  if (b < 0 || model_->body_mocapid[b] < 0)
    return refuse(TrajectoryError::kInvalidGoal, "placeFixture: no mocap body '" + body + "' in the scene");
  const int m = model_->body_mocapid[b];
  const Eigen::Quaterniond q(world_T_body.linear());
  for (int k = 0; k < 3; ++k) data_->mocap_pos[3 * m + k] = world_T_body.translation()[k];
  data_->mocap_quat[4 * m] = q.w();
  data_->mocap_quat[4 * m + 1] = q.x();
  data_->mocap_quat[4 * m + 2] = q.y();
  data_->mocap_quat[4 * m + 3] = q.z();
  mj_kinematics(model_.get(), data_.get());
  return {};
}

Verdict Simulator::spawnCubes(const std::vector<CubePose>& poses, int tagged, int boxes,
                              const std::vector<std::string>& parts) {
  const int marked_pool = scene_.scene.cube_pool, tagged_pool = scene_.tags.cube_count,
            box_pool = scene_.tags.box_count;
  const int n = static_cast<int>(poses.size()), n_parts = static_cast<int>(parts.size());
  if (tagged < 0 || boxes < 0 || tagged + boxes + n_parts > n)
    return refuse(TrajectoryError::kInvalidGoal,
                  "tagged, boxes and parts must be at least 0 and together at most the number of poses");
  const int marked = n - tagged - boxes - n_parts;
  if (marked > marked_pool || tagged > tagged_pool || boxes > box_pool) {
    return refuse(TrajectoryError::kInvalidGoal,
                  std::to_string(marked) + " marked cubes, " + std::to_string(tagged) + " tagged cubes and " +
                      std::to_string(boxes) + " tagged boxes asked for, the pool holds " +
                      std::to_string(marked_pool) + ", " + std::to_string(tagged_pool) + " and " +
                      std::to_string(box_pool));
  }
  for (const CubePose& p : poses) {
    const Eigen::Vector4d q = p.orientation.coeffs();
    if (!p.position.allFinite() || !q.allFinite())
      return refuse(TrajectoryError::kInvalidGoal, "object pose holds NaN");
    if (q.norm() < 1e-6)
      return refuse(TrajectoryError::kInvalidGoal, "object orientation is a zero quaternion");
  }
  // Which pose each slot holds (-1: parked). Marked cubes fill the first slots, tagged
  // cubes and boxes theirs, and each part the first free copy of its kind.
  std::vector<int> pose_of(scene_.poolSize(), -1);
  for (int i = 0; i < scene_.firstPartSlot(); ++i) {
    const int t = scene_.taggedObject(i);
    const int b = t - tagged_pool;  // which box, for t >= tagged_pool
    pose_of[i] = t < 0             ? (i < marked ? i : -1)
                 : t < tagged_pool ? (t < tagged ? marked + t : -1)
                                   : (b < boxes ? marked + tagged + b : -1);
  }
  for (int k = 0; k < n_parts; ++k) {
    int slot = -1;
    for (int i = scene_.firstPartSlot(); i < scene_.poolSize() && slot < 0; ++i)
      if (scene_.parts.pooled(scene_.partOf(i)).name == parts[k] && pose_of[i] < 0) slot = i;
    if (slot < 0)
      return refuse(TrajectoryError::kInvalidGoal,
                    scene_.parts.findPooled(parts[k])
                        ? "more " + parts[k] + " parts asked for than the pool's " +
                              std::to_string(scene_.parts.pool_copies)
                        : "no part or unknown object '" + parts[k] + "' in config/parts.yaml");
    pose_of[slot] = n - n_parts + k;
  }
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (int i = 0; i < scene_.poolSize(); ++i) {
    const int k = pose_of[i];
    setCubeActive(i, k >= 0);
    if (k >= 0) {
      placeObject(i, poses[k].position, poses[k].orientation.normalized());
    } else {
      placeObject(i, scene_.scene.parkingPosition(i), Eigen::Quaterniond::Identity());
    }
  }
  pose_of_slot_ = pose_of;
  // Without MuJoCo's multi-point convex collisions a part's mesh or cylinder touches the table
  // or a pad at one point a step: a plain box resting on the table spun at 4 deg/s, a tee held
  // by its pipe crept 7 mm up the pads in a lift. Cube scenes (box on box, which has its own
  // multi-point collider) are left as they were measured.
  if (n_parts > 0 && scene_.sim.part_multiccd)
    model_->opt.enableflags |= mjENBL_MULTICCD;
  else
    model_->opt.enableflags &= ~mjENBL_MULTICCD;
  // The solver's warm start holds the accelerations of the old contacts: from it, the
  // first step after a teleport threw a spawned cube off the table.
  mju_zero(d->qacc_warmstart, m->nv);
  mj_forward(m, d);
  return Verdict{};
}

namespace {
constexpr double kSpawnDrop = 0.0005;  // m
}  // namespace

Verdict Simulator::spawnRandomCubes(const std::string& region_name, int count, uint32_t seed,
                                    bool random_face, double min_separation, std::vector<CubePose>* placed,
                                    int tagged, int boxes, const std::vector<std::string>& parts) {
  const auto it = scene_.scene.spawn_regions.find(region_name);
  if (it == scene_.scene.spawn_regions.end()) {
    return refuse(TrajectoryError::kInvalidGoal, "no spawn region '" + region_name + "' in the scene config");
  }
  if (count < 0 || count > scene_.poolSize()) {
    return refuse(TrajectoryError::kInvalidGoal,
                  "count must be within 0.." + std::to_string(scene_.poolSize()));
  }
  if (!(min_separation >= 0) || !std::isfinite(min_separation)) {
    return refuse(TrajectoryError::kInvalidGoal, "min_separation must be a non-negative number");
  }
  const int n_parts = static_cast<int>(parts.size());
  if (tagged < 0 || boxes < 0 || tagged + boxes + n_parts > count)
    return refuse(TrajectoryError::kInvalidGoal,
                  "tagged, boxes and parts must be at least 0 and together at most count");
  std::vector<const vpp_world::PartSpec*> specs;
  for (const auto& name : parts) {
    specs.push_back(scene_.parts.findPooled(name));
    if (!specs.back())
      return refuse(TrajectoryError::kInvalidGoal,
                    "no part or unknown object '" + name + "' in config/parts.yaml");
  }
  if (min_separation == 0) min_separation = 0.08;
  const vpp_world::SpawnRegion& r = it->second;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(r.x_min, r.x_max), uy(r.y_min, r.y_max), uyaw(-M_PI, M_PI);
  std::uniform_int_distribution<int> uface(0, vpp_world::kNumFaces - 1);
  // Apart by their reach about the centre (a part) or min_separation (two cubes); the
  // cubes' draws are as they were before parts.
  const double cube_reach = 0.5 * std::sqrt(2.0) * scene_.cube.edge;
  auto reach = [&](int k) {
    const int p = k - (count - n_parts);
    return p >= 0 ? specs[p]->half_extents.norm() : cube_reach;
  };
  std::vector<CubePose> out;
  for (int attempt = 0; attempt < 10000 && static_cast<int>(out.size()) < count; ++attempt) {
    // 0.5 mm above the surface, so no contact starts in penetration (0 of 300 seeds
    // moved, test_simulator; the cube's world contacts are its corner spheres).
    const Eigen::Vector3d p(ux(rng), uy(rng), r.z + kSpawnDrop);
    const double yaw = uyaw(rng);
    const int face = random_face ? uface(rng) : static_cast<int>(vpp_world::CubeFace::kPosZ);
    const int k = static_cast<int>(out.size());
    bool clear = true;
    for (int o = 0; o < k; ++o) {
      const double apart = (out[o].position - p).head<2>().norm();
      const bool part = reach(k) != cube_reach || reach(o) != cube_reach;
      clear =
          clear && apart >= (part ? std::max(min_separation, reach(k) + reach(o) + 0.005) : min_separation);
    }
    if (!clear) continue;
    const Eigen::Vector3d up =
        vpp_world::faceGeometry(scene_.cube, static_cast<vpp_world::CubeFace>(face)).normal;
    const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ());
    out.push_back(CubePose{"", p, q});
  }
  if (static_cast<int>(out.size()) < count) {
    return refuse(TrajectoryError::kInvalidGoal, "could not fit " + std::to_string(count) + " objects " +
                                                     std::to_string(min_separation) + " m apart in '" +
                                                     region_name + "'");
  }
  // A box rests on the drawn face: its centre as high over the surface as half its extent
  // along that face's normal.
  for (int k = std::max(0, count - n_parts - boxes); k < count - n_parts; ++k) {
    const Eigen::Vector3d up = out[k].orientation.conjugate() * Eigen::Vector3d::UnitZ();
    out[k].position.z() += 0.5 * (std::abs(up.dot(scene_.tags.box_size)) - scene_.cube.edge);
  }
  // A part rests on one of its resting faces, a kind drawn first (a cylinder's 32 side
  // facets are one kind against its two ends), then a face of that kind, from its own stream.
  std::mt19937 part_rng(seed ^ 0x9e3779b9u);
  const double surface = r.z - 0.5 * scene_.cube.edge;
  for (int p = 0; p < n_parts; ++p) {
    const vpp_world::PartSpec& spec = *specs[p];
    int kinds = 0;
    for (const auto& f : spec.resting_faces) kinds = std::max(kinds, f.kind + 1);
    const int kind = std::uniform_int_distribution<int>(0, random_face ? kinds - 1 : 0)(part_rng);
    std::vector<const vpp_world::RestingFace*> faces;
    for (const auto& f : spec.resting_faces)
      if (f.kind == kind) faces.push_back(&f);
    const auto& f = *faces[std::uniform_int_distribution<size_t>(0, faces.size() - 1)(part_rng)];
    CubePose& o = out[count - n_parts + p];
    const double yaw = uyaw(part_rng);
    o.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * f.orientation();
    o.position.z() = surface + f.origin_height + kSpawnDrop;
  }
  const Verdict v = spawnCubes(out, tagged, boxes, parts);
  for (int k = 0; k < count; ++k)
    for (int i = 0; i < scene_.poolSize(); ++i)
      if (pose_of_slot_[i] == k) out[k].name = scene_.bodyName(i);
  if (v.ok() && placed) *placed = out;
  return v;
}

// The cube is moved down clear of the pads (which reach 20 mm below the tool point) and
// falls on with the velocity it had in the fingers. Only where there is room below its whole
// footprint: moved into a fixture (a thin edge too: a bowl's rim, a board's front), the
// physics would bury the cube there or fling it out.
Verdict Simulator::dropHeldCube() {
  updatePositions();
  const Eigen::Vector3d tool(data_->xpos + 3 * tool_body_);
  const double edge = scene_.cube.edge, drop = edge + 0.01;
  for (int i = 0; i < scene_.poolSize(); ++i) {
    if (!cube_active_[i]) continue;
    double* q = data_->qpos + cube_qpos_[i];
    if ((Eigen::Vector3d(q[0], q[1], q[2]) - tool).norm() > edge) continue;
    const Eigen::Matrix3d r = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).toRotationMatrix();
    const double below_centre = 0.5 * edge * r.row(2).cwiseAbs().sum();
    // Rays down from a 7 x 7 grid over the footprint, 7.4 mm apart: no thinner than the bowl's wall.
    const mjtNum down[3] = {0, 0, -1};
    double room = 1e9;
    int nearest = -1;
    for (int a = 0; a < 7; ++a) {
      for (int b = 0; b < 7; ++b) {
        const Eigen::Vector3d from = Eigen::Vector3d(q[0], q[1], q[2]) +
                                     0.49 * edge * ((a - 3) / 3.0 * r.col(0) + (b - 3) / 3.0 * r.col(1));
        const mjtNum start[3] = {from.x(), from.y(), q[2]};
        int hit = -1;
        const double below = mj_ray(model_.get(), data_.get(), start, down, nullptr, 1, cube_body_[i], &hit);
        if (below >= 0 && below - below_centre < room) room = below - below_centre, nearest = hit;
      }
    }
    if (room < drop + 0.002) {
      const char* what = nearest >= 0 ? mj_id2name(model_.get(), mjOBJ_GEOM, nearest) : nullptr;
      return refuse(TrajectoryError::kInvalidGoal, "no room below the held cube to slip out (" +
                                                       std::to_string(int(room * 1e3)) + " mm above " +
                                                       (what ? what : "a surface") + ")");
    }
    q[2] -= drop;
    updatePositions();
    const double* axis = data_->xmat + 9 * tool_body_;  // column 2: the tool's z axis
    mjtNum velocity[6];
    mj_objectVelocity(model_.get(), data_.get(), mjOBJ_BODY, tool_body_, velocity, 0);
    char what[120];
    std::snprintf(what, sizeof what, "the tool %.0f deg from straight down, moving at %.2f m/s",
                  std::acos(std::clamp(-axis[8], -1.0, 1.0)) * 180 / M_PI,
                  Eigen::Vector3d(velocity[3], velocity[4], velocity[5]).norm());
    return Verdict{TrajectoryError::kOk, what};
  }
  return refuse(TrajectoryError::kInvalidGoal, "no cube is between the fingers");
}

std::vector<CubePose> Simulator::cubePoses() const {
  std::vector<CubePose> out;
  for (int i = 0; i < scene_.poolSize(); ++i) {
    if (!cube_active_[i]) continue;
    const double* q = data_->qpos + cube_qpos_[i];
    out.push_back(CubePose{scene_.bodyName(i), Eigen::Vector3d(q[0], q[1], q[2]),
                           Eigen::Quaterniond(q[3], q[4], q[5], q[6])});
  }
  return out;
}

}  // namespace vpp_sim
