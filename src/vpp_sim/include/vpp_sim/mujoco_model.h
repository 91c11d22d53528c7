// Owning handles for MuJoCo's model and data, and loading a model from MJCF text.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace vpp_sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Makes MuJoCo's fatal errors throw std::runtime_error instead of waiting for a key
// press; loadModelFromXml() installs it, call it first in code that does not use that.
void installMujocoErrorHandler();

// Compiles MJCF text held in memory (through MuJoCo's virtual file system); throws
// std::runtime_error with MuJoCo's own message when it does not compile.
ModelPtr loadModelFromXml(const std::string& xml);
DataPtr makeData(const mjModel* m);

// Ids by name; throw std::runtime_error naming what is missing.
int bodyId(const mjModel* m, const std::string& name);
int jointId(const mjModel* m, const std::string& name);
int cameraId(const mjModel* m, const std::string& name);

// World pose of a body, of a camera in the REP-103 optical convention (z forward,
// y down; MuJoCo's own camera frame looks along -z with y up).
Eigen::Isometry3d bodyPose(const mjModel* m, const mjData* d, int body);
Eigen::Isometry3d cameraOpticalPose(const mjModel* m, const mjData* d, int camera);

// Sets the 7 arm joints (qpos) by name; `q` must have 7 values.
void setArmPositions(const mjModel* m, mjData* d, const std::vector<double>& q);

// Puts pool cube `i` at a world position and orientation, at rest.
void setCubePose(const mjModel* m, mjData* d, int i, const Eigen::Vector3d& pos, const Eigen::Quaterniond& q);

}  // namespace vpp_sim
