#include "vpp_sim/mujoco_model.h"

#include <cstring>
#include <stdexcept>

#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/tag_textures.h"

namespace vpp_sim {
namespace {

// MuJoCo's default error handler prints and waits for Enter, which would hang a headless
// node; raise an exception instead.
void throwMujocoError(const char* msg) { throw std::runtime_error(std::string("MuJoCo error: ") + msg); }

int idOf(const mjModel* m, int type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error(std::string("the MuJoCo model has no ") + what + " '" + name + "'");
  return id;
}

}  // namespace

void installMujocoErrorHandler() { mju_user_error = throwMujocoError; }

ModelPtr loadModelFromXml(const std::string& xml) {
  installMujocoErrorHandler();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo's virtual file system is full");
  }
  const int slot = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[slot], xml.data(), xml.size());
  char error[1024] = "";
  ModelPtr m(mj_loadXML(kName, vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo could not compile the scene: ") + error);
  paintTagTextures(m.get());
  return m;
}

DataPtr makeData(const mjModel* m) {
  DataPtr d(mj_makeData(m));
  if (!d) throw std::runtime_error("MuJoCo could not allocate mjData");
  return d;
}

int bodyId(const mjModel* m, const std::string& name) { return idOf(m, mjOBJ_BODY, name, "body"); }
int jointId(const mjModel* m, const std::string& name) { return idOf(m, mjOBJ_JOINT, name, "joint"); }
int cameraId(const mjModel* m, const std::string& name) { return idOf(m, mjOBJ_CAMERA, name, "camera"); }

Eigen::Isometry3d bodyPose(const mjModel*, const mjData* d, int body) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  t.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
  return t;
}

Eigen::Isometry3d cameraOpticalPose(const mjModel*, const mjData* d, int camera) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * camera);
  const Eigen::Matrix3d r =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->cam_xmat + 9 * camera);
  // Optical x = camera x, optical y = -camera y, optical z = -camera z.
  t.linear() << r.col(0), -r.col(1), -r.col(2);
  return t;
}

void setArmPositions(const mjModel* m, mjData* d, const std::vector<double>& q) {
  if (q.size() != 7) throw std::invalid_argument("setArmPositions needs 7 joint values");
  for (int i = 0; i < 7; ++i) d->qpos[m->jnt_qposadr[jointId(m, armJointName(i))]] = q[i];
}

void setCubePose(const mjModel* m, mjData* d, int i, const Eigen::Vector3d& pos,
                 const Eigen::Quaterniond& q) {
  const int j = jointId(m, cubeJointName(i));
  double* qp = d->qpos + m->jnt_qposadr[j];
  qp[0] = pos.x();
  qp[1] = pos.y();
  qp[2] = pos.z();
  qp[3] = q.w();
  qp[4] = q.x();
  qp[5] = q.y();
  qp[6] = q.z();
  double* qv = d->qvel + m->jnt_dofadr[j];
  for (int k = 0; k < 6; ++k) qv[k] = 0;
}

}  // namespace vpp_sim
